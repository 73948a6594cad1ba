// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_PLANAR_GEOMETRY_2_H
#define CGAL_LCT_INTERNAL_PLANAR_GEOMETRY_2_H

// The planar adapter of the triangle optimizer (a model of the geometry policy documented in
// doc/LCT_mesh_optimization/Concepts/LCTTriangleGeometry.h; the surface adapter is
// Surface_geometry.h): triangles are their own local coordinates, the metric must be SPD, a
// midpoint split is always valid, there is no fold and no error control.

#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/Triangle_mesh.h>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// A triangle mapped into 2D coordinates of its own plane, with its 2x2 simplex metric
struct Local_triangle
{
  Simplex_points<2> P;
  Mat<2> H;
};

/// The planar adapter: triangles are their own local coordinates, the metric must be SPD
template <typename MetricField>
struct Planar_geometry_2
{
  static constexpr int N = 2;
  static constexpr bool checks_splits = false; // a midpoint split is always valid in the plane
  static constexpr bool concurrent_relaxation = true; // relax() on several threads at once (the metric field's
                                                      // operator() is const and must be safe to call concurrently)
  typedef Triangle_mesh<2> Mesh;
  typedef Vec<2> Point;
  typedef Mat<2> Tensor;

  explicit Planar_geometry_2(const MetricField& m) : metric_field(m) {}
  const MetricField& metric_field;

  Tensor metric(const Point& p) const
  {
    Tensor M = metric_field(p);
    check_spd<2>(M, p, "metric field");
    return M;
  }
  Tensor metric_unchecked(const Point& p) const { return metric_field(p); }
  bool metric_ok(const Tensor& M) const { return is_spd<2>(M); }
  Local_triangle local(const Point& a, const Point& b, const Point& c, const Tensor& H) const
  {
    return {{{a, b, c}}, H};
  }
  bool fold_free(const Point&, const Point&, const Point&, const Vec<3>&) const { return true; }
  Vec<3> area_normal(const Point&, const Point&, const Point&) const { return Vec<3>::UnitZ(); }
  Point project_free(const Point& p) const { return p; }
  bool collapse_keeps_error(const Point&, const Point&, const Point&) const { return true; }
  bool has_error_control() const { return false; }
  template <typename Fan> bool covered_by(const Point&, const Fan&) const { return true; }
  bool beyond_tolerance(const Point&) const { return false; }
  double absolute_tolerance() const { return 0.; }
  std::vector<Uncovered_point<Point>> reference_points_beyond_tolerance(const Mesh&) const { return {}; }
  /// the domain's measure scale for the area floor: the bounding-box area
  double area_scale(const Mesh& m) const
  {
    Point lo = Point::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for(int i = 0; i < int(m.point.size()); ++i)
      if(m.vertex_alive(i)) { lo = lo.cwiseMin(m.point[i]); hi = hi.cwiseMax(m.point[i]); }
    return (hi - lo).prod();
  }
  /// the point at offset d (2D, in the vertex's tangent plane) from `base`, for free vertex a
  Point displaced(const Mesh&, int, const Point& base, const Vec<2>& d) const { return base + d; }

  /// the core vertex update on the star (triangles `star`) of vertex a
  template <typename Eval>
  Vertex_update<2> relax(const Mesh& m, int a, const std::vector<int>& star, std::vector<Star_simplex<2>>& buf,
                         const Eval& eval, double guard) const
  {
    buf.resize(star.size());
    for(std::size_t k = 0; k < star.size(); ++k) {
      const int t = star[k];
      const int i = m.index_in(t, a);
      const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
      buf[k].q = {{m.point[b], m.point[c]}};
      buf[k].tensor_sum = m.tensor[b] + m.tensor[c];
    }
    if(m.kind[a] == SEGMENT_VERTEX) {
      const Segment_2& s = m.segments[m.seg[a]];
      const Eigen::Matrix<double, 2, 1> B = (s.b - s.a).normalized();
      return internal::relax_vertex<2, 1>(m.point[a], m.tensor[a], buf, B, metric_field,
                                          [&s](const Point& p) { return s.project(p); }, eval, guard);
    }
    return internal::relax_vertex<2, 2>(m.point[a], m.tensor[a], buf, Tensor::Identity(), metric_field,
                                        [](const Point& p) { return p; }, eval, guard);
  }
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_PLANAR_GEOMETRY_2_H
