// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_SURFACE_GEOMETRY_H
#define CGAL_LCT_INTERNAL_SURFACE_GEOMETRY_H

// The surface adapter of the triangle drivers (Triangle_optimizer.h), Section 3.3 "Boundary
// handling" and Section 3.4 "Geometric error control":
// - Reference_surface: closest-point queries on a copy of the reference triangles (CGAL AABB
//   tree), reference normals, and per-vertex tensors interpolated barycentrically at the closest
//   point (the curvature metric of the reference, or user tensors);
// - Surface_geometry: each triangle is evaluated in its own plane with the tangent metric
//   B^T H B; a vertex star is expressed in the vertex's tangent plane (normal: area-weighted mean
//   of its triangle normals, which also handles vertices on creases) and relaxed by the generic
//   core update of vertex_relaxation.h (the same Newton step and line search as in the plane),
//   every trial position projected back onto the reference (or onto the vertex's feature curve);
//   a move is kept only if the true 3D star energy decreased and no triangle folded. New
//   triangles of flips, splits and collapses are tested against folds (normal deviation from the
//   replaced triangles and from the reference normal at their centre) and, for collapses,
//   against the geometric tolerance.

#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/Triangle_mesh.h>
#include <CGAL/LCT/internal/Planar_geometry_2.h> // Local_triangle
#include <CGAL/LCT/Exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// closest-point queries, normals and tensor interpolation on a copy of a triangle soup
class Reference_surface
{
public:
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef std::vector<K::Triangle_3>::const_iterator Iterator;
  typedef AABB_triangle_primitive<K, Iterator> Primitive;
  typedef AABB_tree<AABB_traits<K, Primitive>> Tree;
  typedef Eigen::Vector3d V3;
  typedef Eigen::Matrix3d M3;

  Reference_surface(const std::vector<V3>& p, const std::vector<std::array<int, 3>>& f,
                    std::vector<M3> vertex_tensors = {})
    : m_points(p), m_tensors(std::move(vertex_tensors))
  {
    if(f.empty()) throw Invalid_input_error("reference surface: no triangle");
    if(!m_tensors.empty() && m_tensors.size() != p.size())
      throw Invalid_input_error("reference surface: " + std::to_string(m_tensors.size()) + " tensors for " +
                                std::to_string(p.size()) + " vertices");
    for(std::size_t i = 0; i < p.size(); ++i)
      if(!p[i].allFinite()) throw Invalid_input_error("reference surface: vertex " + std::to_string(i + 1) + " is not finite");
    for(std::size_t t = 0; t < f.size(); ++t) {
      for(int k = 0; k < 3; ++k)
        if(f[t][k] < 0 || f[t][k] >= int(p.size()))
          throw Invalid_input_error("reference surface: face " + std::to_string(t + 1) + " has a vertex index out of range");
      K::Triangle_3 tr(pt(p[f[t][0]]), pt(p[f[t][1]]), pt(p[f[t][2]]));
      if(tr.is_degenerate()) continue;
      m_tris.push_back(tr);
      m_faces.push_back(f[t]);
      m_input_face.push_back(int(t));
      const V3 n = (p[f[t][1]] - p[f[t][0]]).cross(p[f[t][2]] - p[f[t][0]]);
      m_normals.push_back(n.normalized());
    }
    if(m_tris.empty()) throw Invalid_input_error("reference surface: all faces are degenerate");
    m_tree = std::make_unique<Tree>(m_tris.begin(), m_tris.end());
    m_tree->accelerate_distance_queries();
    std::size_t cache_size = 64;
    while(cache_size < 4096 && cache_size < m_tris.size()) cache_size *= 2;
    m_cache.resize(cache_size);
    V3 lo = p[0], hi = p[0];
    for(const V3& x : p) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
    m_diagonal = (hi - lo).norm();
  }

  struct Location
  {
    V3 point;
    int face = -1;      // index among the non-degenerate faces
    V3 barycentric;
  };

  Location locate(const V3& x) const
  {
    // the last answer also answers its own point: a projected position is located again at once
    // for its metric (Surface_geometry::metric), which then costs no second query
    if(m_last_valid && (x == m_last_query || x == m_last.point)) return m_last;
    // a point asked before (the line searches, the error scans and the flips ask the same edge
    // midpoints and trial positions again): a small direct-mapped cache of exact queries
    Cached& slot = m_cache[cache_slot(x)];
    if(slot.valid && slot.query == x) {
      m_last_query = x;
      m_last = slot.location;
      return m_last;
    }
    const auto pp = m_tree->closest_point_and_primitive(pt(x));
    Location l;
    l.point = V3(pp.first.x(), pp.first.y(), pp.first.z());
    l.face = int(pp.second - m_tris.begin());
    const auto& f = m_faces[l.face];
    const V3 a = m_points[f[0]], b = m_points[f[1]], c = m_points[f[2]];
    const V3 e0 = b - a, e1 = c - a, d = l.point - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = d.dot(e0), d21 = d.dot(e1);
    const double den = d00 * d11 - d01 * d01;
    double v = den != 0 ? (d11 * d20 - d01 * d21) / den : 0., w = den != 0 ? (d00 * d21 - d01 * d20) / den : 0.;
    v = std::max(0., std::min(1., v));
    w = std::max(0., std::min(1. - v, w));
    l.barycentric = V3(1. - v - w, v, w);
    m_last_query = x;
    m_last = l;
    m_last_valid = true;
    slot.query = x;
    slot.location = l;
    slot.valid = true;
    return l;
  }

  V3 project(const V3& x) const { return locate(x).point; }
  /// unit normal of the closest reference triangle
  V3 normal(const V3& x) const { return m_normals[locate(x).face]; }
  double squared_distance(const V3& x) const { return (locate(x).point - x).squaredNorm(); }
  bool has_tensors() const { return !m_tensors.empty(); }
  /// the vertex tensors interpolated at the closest point of x
  M3 tensor(const V3& x) const
  {
    const Location l = locate(x);
    const auto& f = m_faces[l.face];
    return l.barycentric[0] * m_tensors[f[0]] + l.barycentric[1] * m_tensors[f[1]] + l.barycentric[2] * m_tensors[f[2]];
  }
  double bbox_diagonal() const { return m_diagonal; }
  const std::vector<V3>& points() const { return m_points; }
  const std::vector<std::array<int, 3>>& faces() const { return m_faces; }
  /// the index in the constructor's `f` of face k of faces() (the degenerate input faces are left out)
  int input_face(int k) const { return m_input_face[std::size_t(k)]; }

private:
  static K::Point_3 pt(const V3& x) { return K::Point_3(x[0], x[1], x[2]); }
  struct Cached
  {
    V3 query;
    Location location;
    bool valid = false;
  };
  std::size_t cache_slot(const V3& x) const
  {
    std::uint64_t h = 0;
    for(int i = 0; i < 3; ++i) {
      std::uint64_t b;
      std::memcpy(&b, &x[i], sizeof b);
      h = (h ^ b) * 0x9E3779B97F4A7C15ull;
    }
    return std::size_t(h >> 32) & (m_cache.size() - 1);
  }
  std::vector<V3> m_points;
  std::vector<M3> m_tensors;
  std::vector<K::Triangle_3> m_tris;
  std::vector<std::array<int, 3>> m_faces;
  std::vector<int> m_input_face;
  std::vector<V3> m_normals;
  std::unique_ptr<Tree> m_tree;
  double m_diagonal = 1.;
  mutable V3 m_last_query;
  mutable Location m_last;
  mutable bool m_last_valid = false;
  mutable std::vector<Cached> m_cache; // a power of two: 64 to 4096 entries, about one per triangle
};

/// The metric field of a reference surface's vertex tensors, interpolated at the closest point
class Reference_tensor_field
{
public:
  explicit Reference_tensor_field(const Reference_surface& r) : m_ref(r)
  {
    if(!r.has_tensors()) throw Invalid_input_error("reference surface has no vertex tensors");
  }
  Eigen::Matrix3d operator()(const Eigen::Vector3d& x) const { return m_ref.tensor(x); }
  const Reference_surface& reference() const { return m_ref; }

private:
  const Reference_surface& m_ref;
};

/// the 2D coordinates of triangle (a, b, c) in its own plane and the tangent metric B^T H B
inline Local_triangle surface_local_triangle(const Vec<3>& a, const Vec<3>& b, const Vec<3>& c, const Mat<3>& H)
{
  Local_triangle L;
  const Vec<3> e = b - a, f = c - a;
  const double le = e.norm();
  const Vec<3> n = e.cross(f);
  const double ln = n.norm();
  if(!(le > 0) || !(ln > 0)) {
    L.P = {{Vec<2>::Zero(), Vec<2>::Zero(), Vec<2>::Zero()}};
    L.H = Mat<2>::Identity();
    return L;
  }
  const Vec<3> u = e / le, w = n.cross(e) / (ln * le);
  L.P = {{Vec<2>::Zero(), Vec<2>(le, 0.), Vec<2>(f.dot(u), f.dot(w))}};
  Eigen::Matrix<double, 3, 2> B;
  B.col(0) = u;
  B.col(1) = w;
  const Mat<2> T = B.transpose() * H * B;
  L.H = 0.5 * (T + T.transpose());
  return L;
}

/// the surface adapter; MetricField maps a point of R^3 to a symmetric 3x3 tensor that is
/// positive definite on the tangent planes (a curvature metric is 0 along the normal)
template <typename MetricField>
struct Surface_geometry
{
  static constexpr int N = 3;
  static constexpr bool checks_splits = true;
  static constexpr bool concurrent_relaxation = false; // the reference surface's locate cache is not thread-safe
  typedef Triangle_mesh<3> Mesh;
  typedef Vec<3> Point;
  typedef Mat<3> Tensor;

  Surface_geometry(const MetricField& m, const Reference_surface& r, double tolerance, double max_normal_deviation_deg = 60.)
    : metric_field(m), reference(r), tolerance(tolerance),
      cos_fold(std::cos(max_normal_deviation_deg * M_PI / 180.))
  {}
  const MetricField& metric_field;
  const Reference_surface& reference;
  double tolerance;  // geometric tolerance (absolute); 0 disables the error tests
  bool project_vertices = true; // false (do_project(false)): free vertices are not projected onto the reference
  /// a free vertex position: projected onto the reference, unless projection is off
  Point onto(const Point& y) const { return project_vertices ? reference.project(y) : y; }
  double cos_fold;   // new triangles: normal within this angle of the replaced triangles' normal

  static bool tensor_ok(const Tensor& M)
  {
    if(!M.allFinite()) return false;
    if(std::abs(M(0, 1) - M(1, 0)) > 1e-9 * (std::abs(M(0, 1)) + 1e-300) + 1e-12 * M.cwiseAbs().maxCoeff() ||
       std::abs(M(0, 2) - M(2, 0)) > 1e-9 * (std::abs(M(0, 2)) + 1e-300) + 1e-12 * M.cwiseAbs().maxCoeff() ||
       std::abs(M(1, 2) - M(2, 1)) > 1e-9 * (std::abs(M(1, 2)) + 1e-300) + 1e-12 * M.cwiseAbs().maxCoeff())
      return false;
    return M(0, 0) >= 0 && M(1, 1) >= 0 && M(2, 2) >= 0 && M.trace() > 0;
  }
  Tensor metric(const Point& p) const
  {
    const Tensor M = metric_field(p);
    if(!tensor_ok(M)) {
      std::ostringstream os;
      os << "metric field: the tensor at (" << p[0] << ", " << p[1] << ", " << p[2]
         << ") is not symmetric positive semi-definite or not finite";
      throw Invalid_input_error(os.str());
    }
    return M;
  }
  Tensor metric_unchecked(const Point& p) const { return metric_field(p); }
  bool metric_ok(const Tensor& M) const { return tensor_ok(M); }

  Local_triangle local(const Point& a, const Point& b, const Point& c, const Tensor& H) const
  {
    return surface_local_triangle(a, b, c, H);
  }
  /// the (new) triangle does not fold: its normal is within the bound of `old_normal`, the
  /// normal of the triangle(s) it replaces (any length), and of the reference normal at its
  /// centre. The second test also keeps triangles from cutting across tight creases of the
  /// reference (measured on fertility at 12480 vertices: D_H 1.9e-3 with the first test only,
  /// 1.3e-3 with both)
  bool fold_free(const Point& a, const Point& b, const Point& c, const Vec<3>& old_normal) const
  {
    const Vec<3> n = (b - a).cross(c - a);
    const double ln = n.norm(), lo = old_normal.norm();
    if(!(ln > 0) || !(lo > 0)) return false;
    if(!(n.dot(old_normal) > cos_fold * ln * lo)) return false;
    return n.dot(reference.normal((a + b + c) / 3.)) > cos_fold * ln;
  }
  Vec<3> area_normal(const Point& a, const Point& b, const Point& c) const { return (b - a).cross(c - a); }
  Point project_free(const Point& p) const { return onto(p); }
  /// a collapse may not create a triangle whose centre or edge midpoints leave the tolerance
  bool collapse_keeps_error(const Point& t, const Point& x, const Point& y) const
  {
    if(!(tolerance > 0)) return true;
    const double e2 = tolerance * tolerance;
    return reference.squared_distance((t + x + y) / 3.) <= e2 && reference.squared_distance(0.5 * (t + x)) <= e2 &&
           reference.squared_distance(0.5 * (t + y)) <= e2;
  }
  bool has_error_control() const { return tolerance > 0; }
  /// the point is within the tolerance of one of the triangles
  bool covered_by(const Point& r, const std::vector<std::array<Point, 3>>& fan) const
  {
    typedef Exact_predicates_inexact_constructions_kernel EK;
    const EK::Point_3 q(r[0], r[1], r[2]);
    const double e2 = tolerance * tolerance;
    for(const auto& t : fan) {
      const EK::Triangle_3 tr(EK::Point_3(t[0][0], t[0][1], t[0][2]), EK::Point_3(t[1][0], t[1][1], t[1][2]),
                              EK::Point_3(t[2][0], t[2][1], t[2][2]));
      if(tr.is_degenerate()) continue;
      if(CGAL::squared_distance(q, tr) <= e2) return true;
    }
    return false;
  }
  bool beyond_tolerance(const Point& x) const { return reference.squared_distance(x) > tolerance * tolerance; }
  double absolute_tolerance() const { return tolerance; }

  /// The reference vertices farther than the tolerance from the mesh (the other one-sided
  /// distance: a mesh triangle bridging a groove of the reference has its centre and midpoints
  /// close to the groove's sides while the groove's bottom is far), farthest first.
  std::vector<Uncovered_point<Point>> reference_points_beyond_tolerance(const Mesh& m) const
  {
    std::vector<Uncovered_point<Point>> out;
    if(!(tolerance > 0) || !project_vertices) return out;
    typedef Reference_surface::K K;
    typedef std::vector<K::Triangle_3>::const_iterator It;
    typedef AABB_triangle_primitive<K, It> Prim;
    typedef AABB_tree<AABB_traits<K, Prim>> Tree;
    std::vector<K::Triangle_3> tris;
    std::vector<int> ids;
    auto pt = [](const Point& x) { return K::Point_3(x[0], x[1], x[2]); };
    for(int t = 0; t < int(m.v.size()); ++t) {
      if(!m.alive[t]) continue;
      K::Triangle_3 tr(pt(m.point[m.v[t][0]]), pt(m.point[m.v[t][1]]), pt(m.point[m.v[t][2]]));
      if(tr.is_degenerate()) continue;
      tris.push_back(tr);
      ids.push_back(t);
    }
    if(tris.empty()) return out;
    Tree tree(tris.begin(), tris.end());
    tree.accelerate_distance_queries();
    const double e2 = tolerance * tolerance;
    for(const Point& x : reference.points()) {
      const auto cp = tree.closest_point_and_primitive(pt(x));
      const Point q(cp.first.x(), cp.first.y(), cp.first.z());
      const double d2 = (q - x).squaredNorm();
      if(!(d2 > e2)) continue;
      const int t = ids[cp.second - tris.begin()];
      // barycentric coordinates of q in t: a side when one is (about) 0
      const Point a = m.point[m.v[t][0]], b = m.point[m.v[t][1]], c = m.point[m.v[t][2]];
      const Vec<3> e0 = b - a, e1 = c - a, d = q - a;
      const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = d.dot(e0), d21 = d.dot(e1);
      const double den = d00 * d11 - d01 * d01;
      int edge = -1;
      if(den > 0) {
        const double w1 = (d11 * d20 - d01 * d21) / den, w2 = (d00 * d21 - d01 * d20) / den, w0 = 1. - w1 - w2;
        const double small = 1e-3;
        if(w0 < small) edge = 0;
        else if(w1 < small) edge = 1;
        else if(w2 < small) edge = 2;
      }
      out.push_back({d2, t, edge, x});
    }
    std::sort(out.begin(), out.end(), [](const Uncovered_point<Point>& u, const Uncovered_point<Point>& v) {
      return u.squared_distance > v.squared_distance;
    });
    return out;
  }
  double area_scale(const Mesh&) const { return reference.bbox_diagonal() * reference.bbox_diagonal(); }

  /// area-weighted normal of the star of a
  Vec<3> star_normal(const Mesh& m, int a, const std::vector<int>& star) const
  {
    Vec<3> n = Vec<3>::Zero();
    for(int t : star) n += (m.point[m.v[t][1]] - m.point[m.v[t][0]]).cross(m.point[m.v[t][2]] - m.point[m.v[t][0]]);
    (void)a;
    const double l = n.norm();
    return l > 0 ? Vec<3>(n / l) : reference.normal(m.point[a]);
  }

  Point displaced(const Mesh& m, int a, const Point& base, const Vec<2>& d) const
  {
    std::vector<int> star;
    m.star(a, star);
    const Eigen::Matrix<double, 3, 2> B = tangent_basis(star_normal(m, a, star));
    return onto(Point(base + B * d));
  }

  /// sum of E_tau over the star of a with a at (p, Mp), in 3D (each triangle in its own plane)
  double star_energy_3(const Mesh& m, int a, const std::vector<int>& star, const Point& p, const Tensor& Mp) const
  {
    double e = 0.;
    for(int t : star) {
      const int i = m.index_in(t, a);
      const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
      const Local_triangle L = local(p, m.point[b], m.point[c], (Mp + m.tensor[b] + m.tensor[c]) / 3.);
      e += triangle_energy_quality(L.P, L.H, nullptr);
    }
    return e;
  }

  template <typename Eval>
  Vertex_update<3> relax(const Mesh& m, int a, const std::vector<int>& star, std::vector<Star_simplex<2>>& buf,
                         const Eval& eval, double guard) const
  {
    Vertex_update<3> r;
    r.p = m.point[a];
    r.M = m.tensor[a];
    const Point p0 = m.point[a];
    const Eigen::Matrix<double, 3, 2> B = tangent_basis(star_normal(m, a, star));
    auto tangent = [&B](const Tensor& M) { const Mat<2> T = B.transpose() * M * B; return Mat<2>(0.5 * (T + T.transpose())); };
    auto to2 = [&](const Point& x) { return Vec<2>(B.transpose() * (x - p0)); };
    buf.resize(star.size());
    std::vector<Vec<3>> old_normals(star.size());
    for(std::size_t k = 0; k < star.size(); ++k) {
      const int t = star[k];
      const int i = m.index_in(t, a);
      const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
      buf[k].q = {{to2(m.point[b]), to2(m.point[c])}};
      buf[k].tensor_sum = tangent(m.tensor[b]) + tangent(m.tensor[c]);
      old_normals[k] = (m.point[b] - p0).cross(m.point[c] - p0).normalized();
    }
    // trial positions: lifted from the tangent plane and projected onto the reference or the
    // vertex's feature curve; the metric is evaluated at the projected point
    const bool on_curve = m.kind[a] == SEGMENT_VERTEX;
    const Polyline_curve_3* curve = on_curve ? &m.segments[m.seg[a]] : nullptr;
    Point last_x = p0;
    Vec<2> last_2 = Vec<2>::Zero();
    auto project = [&](const Vec<2>& d) {
      const Point y = p0 + B * d;
      last_x = curve ? curve->project(y) : onto(y);
      last_2 = to2(last_x);
      return last_2;
    };
    auto metric2 = [&](const Vec<2>& d) {
      const Point x = (d == last_2) ? last_x : onto(Point(p0 + B * d));
      return tangent(metric(x));
    };
    Vertex_update<2> u;
    if(on_curve) {
      Vec<2> T = B.transpose() * curve->tangent(p0);
      if(!(T.norm() > 1e-12)) return r;
      const Eigen::Matrix<double, 2, 1> B1 = T.normalized();
      u = internal::relax_vertex<2, 1>(Vec<2>::Zero(), tangent(m.tensor[a]), buf, B1, metric2, project, eval, guard);
    } else {
      u = internal::relax_vertex<2, 2>(Vec<2>::Zero(), tangent(m.tensor[a]), buf, Mat<2>::Identity(), metric2, project,
                                       eval, guard);
    }
    if(!u.moved) return r;
    const Point x = (u.p == last_2) ? last_x : (curve ? curve->project(Point(p0 + B * u.p)) : onto(Point(p0 + B * u.p)));
    const Tensor Mx = metric(x);
    // no folded or degenerate triangle, and the true 3D star energy must decrease
    for(std::size_t k = 0; k < star.size(); ++k) {
      const int t = star[k];
      const int i = m.index_in(t, a);
      const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
      const Vec<3> n = (m.point[b] - x).cross(m.point[c] - x);
      const double ln = n.norm();
      if(!(ln > 0) || n.dot(old_normals[k]) < cos_fold * ln) return r;
    }
    if(!(star_energy_3(m, a, star, x, Mx) < star_energy_3(m, a, star, p0, m.tensor[a]))) return r;
    r.moved = true;
    r.p = x;
    r.M = Mx;
    const Vec<3> d = x - p0;
    r.metric_move = std::sqrt(std::max(0., d.dot(m.tensor[a] * d)));
    return r;
  }
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_SURFACE_GEOMETRY_H
