// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERPOLATED_METRIC_FIELD_2_H
#define CGAL_LCT_INTERPOLATED_METRIC_FIELD_2_H

#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/Exceptions.h>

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
  A 2D metric field linearly interpolated from per-vertex tensors on a background triangle mesh
  (for instance a Medit `.mesh` with a `.sol` file of `SolAtVertices` tensors, type 3, order
  m11 m12 m22, as written by MMG, BAMG or Gmsh). Points are located with a uniform bucket grid.
  Outside the background mesh, the tensor is the one interpolated at the closest point of the
  background mesh. Linear interpolation of SPD tensors stays SPD. Model of `MetricField`.
*/
class Interpolated_metric_field_2
{
public:
  static constexpr int dimension = 2;
  typedef Eigen::Vector2d Point;
  typedef Eigen::Matrix2d Tensor;

  /// \throws Invalid_input_error if a tensor is not SPD, an index is out of range, a triangle is
  /// degenerate, or the mesh is empty
  Interpolated_metric_field_2(const std::vector<Point>& points, const std::vector<std::array<int, 3>>& triangles,
                              const std::vector<Tensor>& tensors)
    : m_p(points), m_t(triangles), m_m(tensors)
  {
    if(m_p.empty() || m_t.empty()) throw Invalid_input_error("Interpolated_metric_field_2: empty background mesh");
    if(m_m.size() != m_p.size())
      throw Invalid_input_error("Interpolated_metric_field_2: " + std::to_string(m_m.size()) + " tensors for " +
                                std::to_string(m_p.size()) + " vertices");
    for(std::size_t i = 0; i < m_m.size(); ++i)
      if(!internal::is_spd<2>(m_m[i]))
        throw Invalid_input_error("Interpolated_metric_field_2: the tensor of vertex " + std::to_string(i + 1) +
                                  " is not symmetric positive definite (or not finite)");
    for(std::size_t t = 0; t < m_t.size(); ++t) {
      for(int k = 0; k < 3; ++k)
        if(m_t[t][k] < 0 || m_t[t][k] >= int(m_p.size()))
          throw Invalid_input_error("Interpolated_metric_field_2: triangle " + std::to_string(t + 1) +
                                    " has a vertex index out of range");
      if(internal::signed_volume<2>({{m_p[m_t[t][0]], m_p[m_t[t][1]], m_p[m_t[t][2]]}}) == 0.)
        throw Invalid_input_error("Interpolated_metric_field_2: triangle " + std::to_string(t + 1) + " is degenerate");
    }
    build_grid();
  }

  /// reads a 2D Medit mesh and a .sol file with one tensor per vertex
  static Interpolated_metric_field_2 from_medit(const std::string& mesh_file, const std::string& sol_file)
  {
    const IO::Medit_mesh m = IO::read_medit_mesh(mesh_file);
    if(m.dimension != 2) throw File_format_error(mesh_file, 0, "background mesh must be 2D");
    if(m.triangles.empty()) throw File_format_error(mesh_file, 0, "background mesh has no Triangles");
    const IO::Medit_sol s = IO::read_medit_sol(sol_file);
    if(s.n_vertices != m.vertices.size())
      throw File_format_error(sol_file, 0, "has " + std::to_string(s.n_vertices) + " values but " + mesh_file +
                                             " has " + std::to_string(m.vertices.size()) + " vertices");
    const auto ten = IO::sol_to_tensors_2(s);
    std::vector<Point> pts;
    for(const auto& p : m.vertices) pts.emplace_back(p[0], p[1]);
    std::vector<Tensor> T;
    for(std::size_t i = 0; i < ten.size(); ++i) {
      Tensor M;
      M << ten[i][0], ten[i][1], ten[i][2], ten[i][3];
      if(!internal::is_spd<2>(M))
        throw File_format_error(sol_file, 0, "tensor of vertex " + std::to_string(i + 1) + " is not symmetric positive definite");
      T.push_back(M);
    }
    return Interpolated_metric_field_2(pts, m.triangles, T);
  }

  Tensor operator()(const Point& x) const
  {
    int t;
    double b[3];
    locate(x, t, b);
    return b[0] * m_m[m_t[t][0]] + b[1] * m_m[m_t[t][1]] + b[2] * m_m[m_t[t][2]];
  }

  /// {xmin, xmax, ymin, ymax} of the background mesh
  std::array<double, 4> bounding_box() const { return {{m_lo[0], m_hi[0], m_lo[1], m_hi[1]}}; }

private:
  void build_grid()
  {
    m_lo = m_p[0]; m_hi = m_p[0];
    for(const auto& p : m_p) { m_lo = m_lo.cwiseMin(p); m_hi = m_hi.cwiseMax(p); }
    Point ext = (m_hi - m_lo).cwiseMax(Point::Constant(1e-300));
    const double cells = std::max(1., std::sqrt(double(m_t.size())));
    m_nx = std::max(1, int(cells * std::sqrt(ext[0] / ext[1])));
    m_ny = std::max(1, int(cells * std::sqrt(ext[1] / ext[0])));
    m_nx = std::min(m_nx, 4096); m_ny = std::min(m_ny, 4096);
    m_cell = Point(ext[0] / m_nx, ext[1] / m_ny);
    m_grid.assign(std::size_t(m_nx) * m_ny, {});
    for(int t = 0; t < int(m_t.size()); ++t) {
      Point lo = m_p[m_t[t][0]], hi = lo;
      for(int k = 1; k < 3; ++k) { lo = lo.cwiseMin(m_p[m_t[t][k]]); hi = hi.cwiseMax(m_p[m_t[t][k]]); }
      const int i0 = cx(lo[0]), i1 = cx(hi[0]), j0 = cy(lo[1]), j1 = cy(hi[1]);
      for(int i = i0; i <= i1; ++i)
        for(int j = j0; j <= j1; ++j) m_grid[std::size_t(j) * m_nx + i].push_back(t);
    }
  }
  int cx(double x) const { return std::max(0, std::min(m_nx - 1, int((x - m_lo[0]) / m_cell[0]))); }
  int cy(double y) const { return std::max(0, std::min(m_ny - 1, int((y - m_lo[1]) / m_cell[1]))); }

  // barycentric coordinates of x in t, clamped to the closest point; returns the squared distance
  double closest_barycentric(int t, const Point& x, double b[3]) const
  {
    const Point& a = m_p[m_t[t][0]];
    const Point& p1 = m_p[m_t[t][1]];
    const Point& p2 = m_p[m_t[t][2]];
    const Point e1 = p1 - a, e2 = p2 - a, d = x - a;
    const double det = e1[0] * e2[1] - e1[1] * e2[0];
    const double s = (d[0] * e2[1] - d[1] * e2[0]) / det;
    const double r = (e1[0] * d[1] - e1[1] * d[0]) / det;
    if(s >= -1e-12 && r >= -1e-12 && s + r <= 1 + 1e-12) {
      b[0] = 1 - s - r; b[1] = s; b[2] = r;
      return 0.;
    }
    // closest point on the three edges
    double best = std::numeric_limits<double>::max();
    const Point P[3] = {a, p1, p2};
    for(int k = 0; k < 3; ++k) {
      const Point& u = P[k];
      const Point& w = P[(k + 1) % 3];
      const Point e = w - u;
      const double l = std::max(0., std::min(1., (x - u).dot(e) / e.squaredNorm()));
      const double dist = (u + l * e - x).squaredNorm();
      if(dist < best) {
        best = dist;
        b[k] = 1 - l; b[(k + 1) % 3] = l; b[(k + 2) % 3] = 0;
      }
    }
    return best;
  }

  void locate(const Point& x, int& t_out, double b[3]) const
  {
    const int i = cx(x[0]), j = cy(x[1]);
    double best = std::numeric_limits<double>::max();
    double bb[3];
    t_out = -1;
    for(int t : m_grid[std::size_t(j) * m_nx + i]) {
      const double d = closest_barycentric(t, x, bb);
      if(d < best) { best = d; t_out = t; b[0] = bb[0]; b[1] = bb[1]; b[2] = bb[2]; if(d == 0.) return; }
    }
    // outside (or in an empty cell): expanding rings of cells until the best distance is certain
    for(int r = 1; r < std::max(m_nx, m_ny) + 1; ++r) {
      const double ring_dist = (r - 1) * std::min(m_cell[0], m_cell[1]);
      if(t_out >= 0 && ring_dist * ring_dist > best) break;
      for(int ii = i - r; ii <= i + r; ++ii)
        for(int jj = j - r; jj <= j + r; ++jj) {
          if(std::max(std::abs(ii - i), std::abs(jj - j)) != r) continue;
          if(ii < 0 || jj < 0 || ii >= m_nx || jj >= m_ny) continue;
          for(int t : m_grid[std::size_t(jj) * m_nx + ii]) {
            const double d = closest_barycentric(t, x, bb);
            if(d < best) { best = d; t_out = t; b[0] = bb[0]; b[1] = bb[1]; b[2] = bb[2]; }
          }
        }
    }
    if(t_out < 0) { // cannot happen with a non-empty mesh; be safe
      t_out = 0; b[0] = 1; b[1] = b[2] = 0;
    }
  }

  std::vector<Point> m_p;
  std::vector<std::array<int, 3>> m_t;
  std::vector<Tensor> m_m;
  Point m_lo, m_hi, m_cell;
  int m_nx = 1, m_ny = 1;
  std::vector<std::vector<int>> m_grid;
};

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERPOLATED_METRIC_FIELD_2_H
