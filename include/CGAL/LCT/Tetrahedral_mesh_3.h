// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_TETRAHEDRAL_MESH_3_H
#define CGAL_LCT_TETRAHEDRAL_MESH_3_H

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  A tetrahedral mesh as arrays (0-based): the input and output of the array-level volume entry
  points. `boundary_faces` are oriented outwards, with their surface patch in `boundary_patches`
  (output only; they include the faces between two subdomains, oriented outwards from the smaller
  subdomain index);
  `tensors` are the metric tensors at the vertices (output only).
*/
struct Tetrahedral_mesh_3
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> tetrahedra;
  std::vector<int> subdomains; ///< per tetrahedron; empty = all 1
  std::vector<std::array<int, 3>> boundary_faces;
  std::vector<int> boundary_patches;
  std::vector<Eigen::Matrix3d> tensors;
  /// per vertex (output only): 3 interior, 2 on a boundary patch, 1 on a feature curve, 0 corner
  std::vector<int> dimensions;
};

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_TETRAHEDRAL_MESH_3_H
