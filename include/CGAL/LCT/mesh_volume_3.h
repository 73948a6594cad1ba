// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_MESH_VOLUME_3_H
#define CGAL_LCT_MESH_VOLUME_3_H

// The paper's volume pipeline from a closed surface (Section 4): TetGen constrained
// tetrahedralisation of the boundary vertices only, then the alternating refine/relax loop and
// the sliver pass of lct_optimize_mesh_3.h. Needs TetGen (Debian libtet1.5-dev, link -ltet).

#include <CGAL/lct_optimize_mesh_3.h>
#include <CGAL/LCT/internal/tetgen_interface.h>
#include <CGAL/LCT/internal/Volume_boundary_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/LCT/internal/Self_intersection_check.h>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  Meshes the volume bounded by the closed, consistently oriented triangle surface
  (`points`, `faces`) for `metric`: TetGen tetrahedralises the surface with its vertices only, then
  the mesh is refined and relaxed (same named parameters as `optimize_tetrahedral_mesh()`).
  \throws Invalid_input_error on an empty, open, non-manifold, degenerate or self-intersecting
  surface, or a non-SPD metric
*/
template <typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
Mesh_optimization_return_code mesh_volume_from_surface(const std::vector<Eigen::Vector3d>& points,
                                                       const std::vector<std::array<int, 3>>& faces,
                                                       const MetricField& metric, Tetrahedral_mesh_3& out,
                                                       const CGAL_NP_CLASS& np = parameters::default_values(),
                                                       Volume_statistics* stats = nullptr)
{
  internal::Optimizer_options o;
  internal::Tet_options to;
  std::size_t target = 0;
  double feature_angle = internal::defaults::feature_angle;
  internal::volume_options_from_np(np, o, to, target, feature_angle);
  const internal::Volume_boundary_3 b = internal::build_volume_boundary(points, faces, feature_angle);
  {
    typedef Exact_predicates_inexact_constructions_kernel K;
    std::vector<K::Point_3> pts;
    for(const auto& p : points) pts.emplace_back(p[0], p[1], p[2]);
    std::vector<std::vector<std::size_t>> polys;
    for(const auto& f : faces) polys.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
    Surface_mesh<K::Point_3> sm;
    Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, sm);
    internal::check_no_self_intersection(sm, "the boundary surface");
  }
  std::vector<Eigen::Vector3d> tp;
  std::vector<std::array<int, 4>> tt;
  internal::tetgen_tetrahedralize_surface(points, faces, tp, tt);
  std::vector<int> bmap(points.size());
  for(std::size_t i = 0; i < bmap.size(); ++i) bmap[i] = int(i);
  internal::Tet_mesh_3 m = internal::make_tet_mesh(tp, tt, {}, b, bmap);
  const Mesh_optimization_return_code rc = internal::optimize_tet_mesh(m, b, metric, o, to, target, stats);
  internal::export_tet_mesh(m, out);
  return rc;
}

/*!
  \ingroup PkgLCTRef
  The surface of the box [lo, hi] as triangles, `n` segments per box edge, oriented outwards
  (the domain of the paper's Figs.\ 14 and 15).
*/
inline void box_surface(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int n,
                        std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& faces)
{
  internal::box_surface(lo, hi, n, points, faces);
}

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_MESH_VOLUME_3_H
