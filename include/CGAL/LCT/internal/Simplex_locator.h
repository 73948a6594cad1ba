// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_SIMPLEX_LOCATOR_H
#define CGAL_LCT_INTERNAL_SIMPLEX_LOCATOR_H

// Point location in a simplicial mesh (triangles in 2D, tetrahedra in 3D) with a uniform bucket
// grid: the simplex containing a point and its barycentric coordinates, or, outside the mesh,
// the closest point of the mesh. Used by the interpolated metric field and by the transfer of
// fields and metrics from one mesh to another.

#include <CGAL/LCT/internal/core.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

template <int D>
class Simplex_locator
{
public:
  typedef Eigen::Matrix<double, D, 1> Point;
  typedef Eigen::Matrix<double, D, D> Tensor;
  typedef std::array<int, D + 1> Simplex;

  Simplex_locator() = default;
  /// the mesh must be non-empty, its indices in range and its simplices non-degenerate
  Simplex_locator(std::vector<Point> points, std::vector<Simplex> simplices)
    : m_p(std::move(points)), m_t(std::move(simplices))
  {
    build_grid();
  }

  const std::vector<Point>& points() const { return m_p; }
  const std::vector<Simplex>& simplices() const { return m_t; }
  const Point& lower() const { return m_lo; }
  const Point& upper() const { return m_hi; }

  /// the simplex t containing x, or closest to it, and the barycentric coordinates b of x (of
  /// its closest point on t)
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
  /// the grid column of coordinate x along axis k, clamped to the grid; the clamping is done
  /// before the conversion to int, which overflows (undefined behaviour) for a point far outside
  /// the grid, and a NaN goes to column 0
  int cell(int k, double x) const
  {
    const double c = (x - m_lo[k]) / m_cell[k];
    if(!(c > 0.)) return 0;
    if(c >= double(m_n[k] - 1)) return m_n[k] - 1;
    return int(c);
  }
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

  std::vector<Point> m_p;
  std::vector<Simplex> m_t;
  std::vector<Tensor> m_inv; // inverse edge matrix of each simplex
  Point m_lo, m_hi, m_cell;
  std::array<int, D> m_n;
  std::vector<std::vector<int>> m_grid;
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_SIMPLEX_LOCATOR_H
