// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERPOLATED_METRIC_FIELD_H
#define CGAL_LCT_INTERPOLATED_METRIC_FIELD_H

#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/core.h>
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
  closest point of the background mesh. Linear interpolation of SPD tensors stays SPD.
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

  /// \throws Invalid_input_error if a tensor is not SPD, an index is out of range, a simplex is
  /// degenerate, or the mesh is empty
  Interpolated_metric_field(const std::vector<Point>& points, const std::vector<Simplex>& simplices,
                            const std::vector<Tensor>& tensors)
    : m_p(points), m_t(simplices), m_m(tensors)
  {
    const std::string who = D == 2 ? "Interpolated_metric_field_2: " : "Interpolated_metric_field_3: ";
    const std::string what = D == 2 ? "triangle " : "tetrahedron ";
    if(m_p.empty() || m_t.empty()) throw Invalid_input_error(who + "empty background mesh");
    if(m_m.size() != m_p.size())
      throw Invalid_input_error(who + std::to_string(m_m.size()) + " tensors for " + std::to_string(m_p.size()) +
                                " vertices");
    for(std::size_t i = 0; i < m_m.size(); ++i)
      if(!internal::is_spd<D>(m_m[i]))
        throw Invalid_input_error(who + "the tensor of vertex " + std::to_string(i + 1) +
                                  " is not symmetric positive definite (or not finite)");
    for(std::size_t i = 0; i < m_p.size(); ++i)
      if(!m_p[i].allFinite()) throw Invalid_input_error(who + "vertex " + std::to_string(i + 1) + " is not finite");
    for(std::size_t t = 0; t < m_t.size(); ++t) {
      internal::Simplex_points<D> P;
      for(int k = 0; k <= D; ++k) {
        if(m_t[t][k] < 0 || m_t[t][k] >= int(m_p.size()))
          throw Invalid_input_error(who + what + std::to_string(t + 1) + " has a vertex index out of range");
        P[k] = m_p[m_t[t][k]];
      }
      if(internal::signed_volume<D>(P) == 0.) throw Invalid_input_error(who + what + std::to_string(t + 1) + " is degenerate");
    }
    build_grid();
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
    locate(x, t, b);
    Tensor M = Tensor::Zero();
    for(int k = 0; k <= D; ++k) M += b[k] * m_m[m_t[t][k]];
    return M;
  }

  /// {xmin, xmax, ymin, ymax} in 2D, {xmin, xmax, ymin, ymax, zmin, zmax} in 3D, of the background mesh
  std::array<double, 2 * D> bounding_box() const
  {
    std::array<double, 2 * D> r;
    for(int k = 0; k < D; ++k) { r[2 * k] = m_lo[k]; r[2 * k + 1] = m_hi[k]; }
    return r;
  }

private:
  void build_grid()
  {
    m_lo = m_p[0]; m_hi = m_p[0];
    for(const auto& p : m_p) { m_lo = m_lo.cwiseMin(p); m_hi = m_hi.cwiseMax(p); }
    const Point ext = (m_hi - m_lo).cwiseMax(Point::Constant(1e-300));
    // about one simplex per cell, cells as cubic as the box allows, at most 2^24 cells
    const double vol = ext.prod();
    const double side = std::pow(vol / double(m_t.size()), 1. / D);
    std::size_t total = 1;
    for(int k = 0; k < D; ++k) {
      m_n[k] = std::max(1, std::min(D == 2 ? 4096 : 256, int(ext[k] / side)));
      total *= std::size_t(m_n[k]);
    }
    for(int k = 0; k < D; ++k) m_cell[k] = ext[k] / m_n[k];
    m_grid.assign(total, {});
    m_inv.resize(m_t.size());
    for(std::size_t t = 0; t < m_t.size(); ++t) {
      Tensor E;
      for(int k = 0; k < D; ++k) E.col(k) = m_p[m_t[t][k + 1]] - m_p[m_t[t][0]];
      m_inv[t] = E.inverse();
    }
    for(int t = 0; t < int(m_t.size()); ++t) {
      Point lo = m_p[m_t[t][0]], hi = lo;
      for(int k = 1; k <= D; ++k) { lo = lo.cwiseMin(m_p[m_t[t][k]]); hi = hi.cwiseMax(m_p[m_t[t][k]]); }
      std::array<int, D> c0, c1;
      for(int k = 0; k < D; ++k) { c0[k] = cell(k, lo[k]); c1[k] = cell(k, hi[k]); }
      for_box(c0, c1, [&](const std::array<int, D>& c) { m_grid[index(c)].push_back(t); });
    }
  }
  int cell(int k, double x) const { return std::max(0, std::min(m_n[k] - 1, int((x - m_lo[k]) / m_cell[k]))); }
  std::size_t index(const std::array<int, D>& c) const
  {
    std::size_t i = 0;
    for(int k = D - 1; k >= 0; --k) i = i * std::size_t(m_n[k]) + std::size_t(c[k]);
    return i;
  }
  template <typename F>
  static void for_box(const std::array<int, D>& c0, const std::array<int, D>& c1, const F& f)
  {
    std::array<int, D> c = c0;
    while(true) {
      f(c);
      int k = 0;
      while(k < D && c[k] == c1[k]) { c[k] = c0[k]; ++k; }
      if(k == D) return;
      ++c[k];
    }
  }

  // closest point of x on the face of simplex t spanned by the vertices in `face` (local indices
  // 0..D): barycentric coordinates b (zero off the face), returns the squared distance
  double closest_on_face(int t, const Point& x, const int* face, int n, std::array<double, D + 1>& b) const
  {
    const Point& a = m_p[m_t[t][face[0]]];
    b.fill(0.);
    if(n == 1) { b[face[0]] = 1.; return (x - a).squaredNorm(); }
    // fixed maximal sizes: no heap allocation
    Eigen::Matrix<double, D, Eigen::Dynamic, 0, D, D> E(D, n - 1);
    for(int k = 1; k < n; ++k) E.col(k - 1) = m_p[m_t[t][face[k]]] - a;
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, D, D> G = E.transpose() * E;
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, D, 1> l = G.ldlt().solve(E.transpose() * (x - a));
    const double tol = 1e-12;
    bool inside = l.sum() <= 1 + tol;
    for(int k = 0; k < n - 1; ++k) inside = inside && l[k] >= -tol;
    if(inside) {
      b[face[0]] = 1 - l.sum();
      for(int k = 1; k < n; ++k) b[face[k]] = l[k - 1];
      return n == D + 1 ? 0. : (a + E * l - x).squaredNorm(); // inside the simplex: exactly 0
    }
    // the closest point is on a facet of this face
    double best = std::numeric_limits<double>::max();
    std::array<double, D + 1> bb;
    int sub[D + 1];
    for(int skip = 0; skip < n; ++skip) {
      int m = 0;
      for(int k = 0; k < n; ++k) if(k != skip) sub[m++] = face[k];
      const double d = closest_on_face(t, x, sub, m, bb);
      if(d < best) { best = d; b = bb; }
    }
    return best;
  }
  // inside: the precomputed inverse edge matrix gives the barycentric coordinates
  bool contains(int t, const Point& x, std::array<double, D + 1>& b) const
  {
    const Point l = m_inv[t] * (x - m_p[m_t[t][0]]);
    const double tol = 1e-12;
    if(!(l.minCoeff() >= -tol && l.sum() <= 1 + tol)) return false;
    b[0] = 1 - l.sum();
    for(int k = 0; k < D; ++k) b[k + 1] = l[k];
    return true;
  }
  double closest_barycentric(int t, const Point& x, std::array<double, D + 1>& b) const
  {
    if(contains(t, x, b)) return 0.;
    int all[D + 1];
    for(int k = 0; k <= D; ++k) all[k] = k;
    const double d = closest_on_face(t, x, all, D + 1, b);
    return d;
  }

  void locate(const Point& x, int& t_out, std::array<double, D + 1>& b) const
  {
    std::array<int, D> c;
    for(int k = 0; k < D; ++k) c[k] = cell(k, x[k]);
    double best = std::numeric_limits<double>::max();
    std::array<double, D + 1> bb;
    t_out = -1;
    for(int t : m_grid[index(c)]) // first the cheap containment test
      if(contains(t, x, b)) { t_out = t; return; }
    for(int t : m_grid[index(c)]) {
      const double d = closest_barycentric(t, x, bb);
      if(d < best) { best = d; t_out = t; b = bb; if(d == 0.) return; }
    }
    // outside (or in an empty cell): expanding shells of cells until the best distance is certain
    const double min_cell = m_cell.minCoeff();
    const int max_r = *std::max_element(m_n.begin(), m_n.end()) + 1;
    for(int r = 1; r < max_r; ++r) {
      const double shell_dist = (r - 1) * min_cell;
      if(t_out >= 0 && shell_dist * shell_dist > best) break;
      std::array<int, D> c0, c1;
      for(int k = 0; k < D; ++k) { c0[k] = std::max(0, c[k] - r); c1[k] = std::min(m_n[k] - 1, c[k] + r); }
      for_box(c0, c1, [&](const std::array<int, D>& q) {
        int cheb = 0;
        for(int k = 0; k < D; ++k) cheb = std::max(cheb, std::abs(q[k] - c[k]));
        if(cheb != r) return;
        for(int t : m_grid[index(q)]) {
          const double d = closest_barycentric(t, x, bb);
          if(d < best) { best = d; t_out = t; b = bb; }
        }
      });
    }
    if(t_out < 0) { // cannot happen with a non-empty mesh; be safe
      t_out = 0; b.fill(0.); b[0] = 1.;
    }
  }

  std::vector<Point> m_p;
  std::vector<Simplex> m_t;
  std::vector<Tensor> m_m;
  std::vector<Tensor> m_inv; // inverse edge matrix of each simplex
  Point m_lo, m_hi, m_cell;
  std::array<int, D> m_n;
  std::vector<std::vector<int>> m_grid;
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
