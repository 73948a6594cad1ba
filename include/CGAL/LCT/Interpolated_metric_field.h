// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERPOLATED_METRIC_FIELD_H
#define CGAL_LCT_INTERPOLATED_METRIC_FIELD_H

#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/Simplex_locator.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/Exceptions.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTClasses
  A metric field of dimension `D` (2 or 3) linearly interpolated from per-vertex tensors on a
  background simplicial mesh (triangles in 2D, tetrahedra in 3D), for instance a Medit `.mesh`
  with a `.sol` file of `SolAtVertices` tensors (type 3; order m11 m12 m22 in 2D and
  m11 m12 m22 m13 m23 m33 in 3D, as written by MMG, BAMG or Gmsh). Points are located with a
  uniform bucket grid. Outside the background mesh, the tensor is the one interpolated at the
  closest point of the background mesh. Linear interpolation of SPD tensors stays SPD; the
  log-Euclidean one (`LOG_EUCLIDEAN`) also keeps the determinant from swelling between tensors of
  different orientations.
  Model of `MetricField`. `Interpolated_metric_field_2` and `Interpolated_metric_field_3` are the
  two instances.
*/
template <int D>
class Interpolated_metric_field
{
  static_assert(D == 2 || D == 3, "Interpolated_metric_field: dimension 2 or 3");

public:
  static constexpr int dimension = D;
  typedef Eigen::Matrix<double, D, 1> Point;
  typedef Eigen::Matrix<double, D, D> Tensor;
  typedef std::array<int, D + 1> Simplex;

  /// how the tensors are interpolated inside a simplex
  enum Interpolation {
    LINEAR,       ///< \f$ \sum_k b_k M_k \f$ (the default)
    LOG_EUCLIDEAN ///< \f$ \exp(\sum_k b_k \log M_k) \f$ (Arsigny et al. 2006): no swelling of the determinant
  };

  /// \throws Invalid_input_error if a tensor is not SPD, an index is out of range, a simplex is
  /// degenerate, or the mesh is empty
  Interpolated_metric_field(const std::vector<Point>& points, const std::vector<Simplex>& simplices,
                            const std::vector<Tensor>& tensors, Interpolation interpolation = LINEAR)
    : m_m((check(points, simplices, tensors), tensors)), m_interpolation(interpolation), m_loc(points, simplices)
  {
    if(m_interpolation == LOG_EUCLIDEAN)
      for(auto& M : m_m) M = internal::spd_logarithm<D>(M);
  }

  /// reads a Medit mesh of dimension `D` (Triangles in 2D, Tetrahedra in 3D) and a .sol file
  /// with one tensor per vertex
  static Interpolated_metric_field from_medit(const std::string& mesh_file, const std::string& sol_file)
  {
    return from_medit(IO::read_medit_mesh(mesh_file), mesh_file, sol_file);
  }

  /// the same with the background mesh `m` already read (from a Medit or a Gmsh file, for
  /// instance with `IO::read_mesh_file()`); `mesh_file` names it in the error messages
  static Interpolated_metric_field from_medit(const IO::Medit_mesh& m, const std::string& mesh_file,
                                              const std::string& sol_file)
  {
    if(m.dimension != D) throw File_format_error(mesh_file, 0, "background mesh must be " + std::to_string(D) + "D");
    std::vector<Simplex> simplices;
    if constexpr(D == 2) simplices = m.triangles;
    else simplices = m.tetrahedra;
    if(simplices.empty())
      throw File_format_error(mesh_file, 0, std::string("background mesh has no ") + (D == 2 ? "Triangles" : "Tetrahedra"));
    const IO::Medit_sol s = IO::read_medit_sol(sol_file);
    if(s.dimension != D) throw File_format_error(sol_file, 0, "solution must be " + std::to_string(D) + "D");
    if(s.n_vertices != m.vertices.size())
      throw File_format_error(sol_file, 0, "has " + std::to_string(s.n_vertices) + " values but " + mesh_file +
                                             " has " + std::to_string(m.vertices.size()) + " vertices");
    std::vector<Tensor> T;
    auto add = [&](const double* v, std::size_t i) {
      Tensor M;
      for(int r = 0; r < D; ++r)
        for(int c = 0; c < D; ++c) M(r, c) = v[r * D + c];
      if(!internal::is_spd<D>(M))
        throw File_format_error(sol_file, 0, "tensor of vertex " + std::to_string(i + 1) + " is not symmetric positive definite");
      T.push_back(M);
    };
    if constexpr(D == 2) {
      const auto ten = IO::sol_to_tensors_2(s);
      for(std::size_t i = 0; i < ten.size(); ++i) add(ten[i].data(), i);
    } else {
      const auto ten = IO::sol_to_tensors_3(s);
      for(std::size_t i = 0; i < ten.size(); ++i) add(ten[i].data(), i);
    }
    std::vector<Point> pts;
    for(const auto& p : m.vertices) {
      Point x;
      for(int k = 0; k < D; ++k) x[k] = p[k];
      pts.push_back(x);
    }
    return Interpolated_metric_field(pts, simplices, T);
  }

  Tensor operator()(const Point& x) const
  {
    int t;
    std::array<double, D + 1> b;
    m_loc.locate(x, t, b);
    Tensor M = Tensor::Zero();
    const Simplex& s = m_loc.simplices()[t];
    for(int k = 0; k <= D; ++k) M += b[k] * m_m[s[k]];
    return m_interpolation == LOG_EUCLIDEAN ? internal::spd_exponential<D>(M) : M;
  }

  /// {xmin, xmax, ymin, ymax} in 2D, {xmin, xmax, ymin, ymax, zmin, zmax} in 3D, of the background mesh
  std::array<double, 2 * D> bounding_box() const
  {
    std::array<double, 2 * D> r;
    for(int k = 0; k < D; ++k) { r[2 * k] = m_loc.lower()[k]; r[2 * k + 1] = m_loc.upper()[k]; }
    return r;
  }

private:
  static bool check(const std::vector<Point>& points, const std::vector<Simplex>& simplices,
                    const std::vector<Tensor>& tensors)
  {
    const std::string who = D == 2 ? "Interpolated_metric_field_2: " : "Interpolated_metric_field_3: ";
    const std::string what = D == 2 ? "triangle " : "tetrahedron ";
    if(points.empty() || simplices.empty()) throw Invalid_input_error(who + "empty background mesh");
    if(tensors.size() != points.size())
      throw Invalid_input_error(who + std::to_string(tensors.size()) + " tensors for " + std::to_string(points.size()) +
                                " vertices");
    for(std::size_t i = 0; i < tensors.size(); ++i)
      if(!internal::is_spd<D>(tensors[i]))
        throw Invalid_input_error(who + "the tensor of vertex " + std::to_string(i + 1) +
                                  " is not symmetric positive definite (or not finite)");
    for(std::size_t i = 0; i < points.size(); ++i)
      if(!points[i].allFinite()) throw Invalid_input_error(who + "vertex " + std::to_string(i + 1) + " is not finite");
    for(std::size_t t = 0; t < simplices.size(); ++t) {
      internal::Simplex_points<D> P;
      for(int k = 0; k <= D; ++k) {
        if(simplices[t][k] < 0 || simplices[t][k] >= int(points.size()))
          throw Invalid_input_error(who + what + std::to_string(t + 1) + " has a vertex index out of range");
        P[k] = points[simplices[t][k]];
      }
      if(internal::signed_volume<D>(P) == 0.) throw Invalid_input_error(who + what + std::to_string(t + 1) + " is degenerate");
    }
    return true;
  }

  std::vector<Tensor> m_m; // the tensors, or their logarithms (LOG_EUCLIDEAN)
  Interpolation m_interpolation;
  internal::Simplex_locator<D> m_loc;
};

/// \ingroup PkgLCTClasses
/// a 2D metric field interpolated on a background triangle mesh
typedef Interpolated_metric_field<2> Interpolated_metric_field_2;
/// \ingroup PkgLCTClasses
/// a 3D metric field interpolated on a background tetrahedral mesh
typedef Interpolated_metric_field<3> Interpolated_metric_field_3;

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERPOLATED_METRIC_FIELD_H
