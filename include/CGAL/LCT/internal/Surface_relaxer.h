// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_SURFACE_RELAXER_H
#define CGAL_LCT_INTERNAL_SURFACE_RELAXER_H

// Groundwork for surface remeshing (issue #4): LCT relaxation of the vertices of a closed
// triangle surface given as arrays, constrained to the tangent plane and projected back onto a
// reference surface (Section 3.3, "Boundary handling"). Each vertex star is expressed in the
// tangent frame (U, V) of the vertex, with the tangent metrics (U V)^T M (U V), and the update is
// the generic 2D core vertex update of vertex_relaxation.h: the same Newton step and line search
// as in the plane. The moved vertex is projected onto the reference (CGAL AABB tree over a copy of
// the reference triangles); a move that would fold a triangle (its normal turning by more than
// `max_normal_deviation`) is undone. Features, flips, regularisation and error control are still
// to come.

#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/Exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// closest-point queries on a copy of a triangle soup
class Reference_surface
{
public:
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef std::vector<K::Triangle_3>::const_iterator Iterator;
  typedef AABB_triangle_primitive<K, Iterator> Primitive;
  typedef AABB_tree<AABB_traits<K, Primitive>> Tree;

  Reference_surface(const std::vector<Eigen::Vector3d>& p, const std::vector<std::array<int, 3>>& f)
  {
    if(f.empty()) throw Invalid_input_error("reference surface: no triangle");
    for(std::size_t t = 0; t < f.size(); ++t) {
      for(int k = 0; k < 3; ++k)
        if(f[t][k] < 0 || f[t][k] >= int(p.size()))
          throw Invalid_input_error("reference surface: face " + std::to_string(t + 1) + " has a vertex index out of range");
      K::Triangle_3 tr(pt(p[f[t][0]]), pt(p[f[t][1]]), pt(p[f[t][2]]));
      if(tr.is_degenerate()) continue;
      m_tris.push_back(tr);
    }
    if(m_tris.empty()) throw Invalid_input_error("reference surface: all faces are degenerate");
    m_tree = std::make_unique<Tree>(m_tris.begin(), m_tris.end());
    m_tree->accelerate_distance_queries();
  }

  Eigen::Vector3d project(const Eigen::Vector3d& x) const
  {
    const K::Point_3 c = m_tree->closest_point(pt(x));
    return Eigen::Vector3d(c.x(), c.y(), c.z());
  }
  /// unit normal of the closest reference triangle
  Eigen::Vector3d normal(const Eigen::Vector3d& x) const
  {
    const auto pp = m_tree->closest_point_and_primitive(pt(x));
    const K::Vector_3 n = pp.second->supporting_plane().orthogonal_vector();
    return Eigen::Vector3d(n.x(), n.y(), n.z()).normalized();
  }

private:
  static K::Point_3 pt(const Eigen::Vector3d& x) { return K::Point_3(x[0], x[1], x[2]); }
  std::vector<K::Triangle_3> m_tris;
  std::unique_ptr<Tree> m_tree;
};

/// E_tau of a triangle in 3D (Eq. 5 with its own area and the 3x3 tensor H)
inline double surface_triangle_energy(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                      const Eigen::Matrix3d& H)
{
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const Eigen::Vector3d e[3] = {b - a, c - b, a - c};
  double F = 0.;
  for(const auto& x : e) F += x.dot(H * x);
  return area * 0.5 * F / 12.;
}

template <typename MetricField>
class Surface_relaxer
{
public:
  typedef Eigen::Vector3d V3;
  typedef Eigen::Matrix3d M3;

  /// `faces` consistently oriented (outward for a closed surface); `metric` returns 3x3 symmetric
  /// tensors positive definite on the tangent planes (a curvature metric is 0 along the normal)
  Surface_relaxer(std::vector<V3>& points, const std::vector<std::array<int, 3>>& faces, const MetricField& metric,
                  const Reference_surface& reference, double quality_guard = 0.3, double max_normal_deviation_deg = 60.)
    : m_p(points), m_f(faces), m_metric(metric), m_ref(reference), m_guard(quality_guard),
      m_cos_dev(std::cos(max_normal_deviation_deg * M_PI / 180.))
  {
    if(m_f.empty()) throw Invalid_input_error("empty surface: no triangle");
    m_incident.assign(m_p.size(), {});
    for(std::size_t t = 0; t < m_f.size(); ++t)
      for(int k = 0; k < 3; ++k) {
        if(m_f[t][k] < 0 || m_f[t][k] >= int(m_p.size()))
          throw Invalid_input_error("face " + std::to_string(t + 1) + " has a vertex index out of range");
        m_incident[m_f[t][k]].push_back(int(t));
      }
    m_M.resize(m_p.size());
    for(std::size_t i = 0; i < m_p.size(); ++i) m_M[i] = m_metric(m_p[i]);
  }

  double total_energy() const
  {
    double e = 0.;
    for(const auto& t : m_f)
      e += surface_triangle_energy(m_p[t[0]], m_p[t[1]], m_p[t[2]], (m_M[t[0]] + m_M[t[1]] + m_M[t[2]]) / 3.);
    return e;
  }

  V3 face_normal(int t) const
  {
    const auto& f = m_f[t];
    return (m_p[f[1]] - m_p[f[0]]).cross(m_p[f[2]] - m_p[f[0]]);
  }

  /// one tangent-plane Newton update of vertex v; returns the metric length of the move
  double relax_vertex(int v)
  {
    if(m_incident[v].empty()) return 0.;
    const V3 p0 = m_p[v];
    const V3 N = m_ref.normal(p0);
    const V3 a = std::abs(N[0]) < 0.9 ? V3::UnitX() : V3::UnitY();
    const V3 U = (a - a.dot(N) * N).normalized();
    const V3 W = N.cross(U);
    Eigen::Matrix<double, 3, 2> B;
    B.col(0) = U;
    B.col(1) = W;
    auto tangent = [&](const M3& M) { Eigen::Matrix2d T = B.transpose() * M * B; return Eigen::Matrix2d(0.5 * (T + T.transpose())); };
    auto to2 = [&](const V3& x) { return Vec<2>((x - p0).dot(U), (x - p0).dot(W)); };
    m_star.clear();
    std::vector<V3> old_normals;
    for(int t : m_incident[v]) {
      const auto& f = m_f[t];
      int k = 0;
      while(f[k] != v) ++k;
      const int b = f[(k + 1) % 3], c = f[(k + 2) % 3];
      Star_simplex<2> s;
      s.q = {{to2(m_p[b]), to2(m_p[c])}};
      s.tensor_sum = tangent(m_M[b]) + tangent(m_M[c]);
      m_star.push_back(s);
      old_normals.push_back(face_normal(t).normalized());
    }
    auto metric2 = [&](const Vec<2>& d) {
      const V3 x = m_ref.project(p0 + d[0] * U + d[1] * W);
      const Eigen::Matrix2d T = tangent(m_metric(x));
      return T;
    };
    auto eval = [](const Simplex_points<2>& P, const Eigen::Matrix2d& H, double* q) { return triangle_energy_quality(P, H, q); };
    ++m_stats_updates;
    const Vertex_update<2> u = internal::relax_vertex<2, 2>(Vec<2>::Zero(), tangent(m_M[v]), m_star, Eigen::Matrix2d::Identity(),
                                                            metric2, [](const Vec<2>& d) { return d; }, eval, m_guard);
    if(!u.moved) return 0.;
    const V3 x = m_ref.project(p0 + u.p[0] * U + u.p[1] * W);
    m_p[v] = x;
    // undo a move that folds a triangle
    std::size_t k = 0;
    for(int t : m_incident[v]) {
      const V3 n = face_normal(t);
      if(!(n.norm() > 0) || n.normalized().dot(old_normals[k]) < m_cos_dev) { m_p[v] = p0; return 0.; }
      ++k;
    }
    m_M[v] = m_metric(x);
    ++m_stats_moves;
    return u.metric_move;
  }

  void relax(int sweeps)
  {
    for(int s = 0; s < sweeps; ++s)
      for(int v = 0; v < int(m_p.size()); ++v) relax_vertex(v);
  }

  std::size_t accepted_moves() const { return m_stats_moves; }

private:
  std::vector<V3>& m_p;
  const std::vector<std::array<int, 3>>& m_f;
  const MetricField& m_metric;
  const Reference_surface& m_ref;
  double m_guard, m_cos_dev;
  std::vector<std::vector<int>> m_incident;
  std::vector<M3> m_M;
  std::vector<Star_simplex<2>> m_star;
  std::size_t m_stats_updates = 0, m_stats_moves = 0;
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_SURFACE_RELAXER_H
