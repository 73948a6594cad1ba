// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_RELAXER_3_H
#define CGAL_LCT_INTERNAL_TET_RELAXER_3_H

// Groundwork for the volume pipeline (issue #3): LCT relaxation of the interior vertices of a
// tetrahedral mesh given as arrays, with the generic core vertex update of vertex_relaxation.h
// (the same Newton step and line search as in 2D, instantiated for D = 3). Boundary vertices are
// kept fixed here; flips, regularisation, boundary sliding and the sliver pass are still to come.

#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/Exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

struct Tet_relaxation_statistics
{
  std::size_t vertex_updates = 0, accepted_moves = 0;
  int sweeps = 0;
};

template <typename MetricField>
class Tet_relaxer_3
{
public:
  typedef Vec<3> V3;
  typedef Mat<3> M3;

  /// \throws Invalid_input_error on an index out of range, an inverted or degenerate tetrahedron,
  /// a non-finite coordinate or a non-SPD metric
  Tet_relaxer_3(std::vector<V3>& points, const std::vector<std::array<int, 4>>& tets, const MetricField& metric,
                double quality_guard = 0.3)
    : m_p(points), m_t(tets), m_metric(metric), m_guard(quality_guard)
  {
    if(m_t.empty()) throw Invalid_input_error("empty domain: the mesh has no tetrahedron");
    m_incident.assign(m_p.size(), {});
    for(std::size_t t = 0; t < m_t.size(); ++t) {
      for(int k = 0; k < 4; ++k) {
        if(m_t[t][k] < 0 || m_t[t][k] >= int(m_p.size()))
          throw Invalid_input_error("tetrahedron " + std::to_string(t + 1) + " has a vertex index out of range");
        m_incident[m_t[t][k]].push_back(int(t));
      }
      const double v = signed_volume<3>({{m_p[m_t[t][0]], m_p[m_t[t][1]], m_p[m_t[t][2]], m_p[m_t[t][3]]}});
      if(!(v > 0))
        throw Invalid_input_error("tetrahedron " + std::to_string(t + 1) +
                                  (v < 0 ? " is inverted (negative orientation)" : " is degenerate (zero volume)"));
    }
    for(std::size_t i = 0; i < m_p.size(); ++i)
      if(!m_p[i].allFinite()) throw Invalid_input_error("vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
    // boundary vertices: on a face used by one tetrahedron only
    std::map<std::array<int, 3>, int> faces;
    for(const auto& t : m_t)
      for(int k = 0; k < 4; ++k) {
        std::array<int, 3> f = {{t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]}};
        std::sort(f.begin(), f.end());
        faces[f]++;
      }
    m_boundary.assign(m_p.size(), 0);
    for(const auto& kv : faces) {
      if(kv.second > 2) throw Invalid_input_error("non-manifold face shared by more than two tetrahedra");
      if(kv.second == 1) for(int v : kv.first) m_boundary[v] = 1;
    }
    m_M.resize(m_p.size());
    for(std::size_t i = 0; i < m_p.size(); ++i) {
      m_M[i] = m_metric(m_p[i]);
      check_spd<3>(m_M[i], m_p[i], "metric field");
    }
  }

  bool is_boundary(int v) const { return m_boundary[v] != 0; }

  double total_energy() const
  {
    double e = 0.;
    for(const auto& t : m_t)
      e += simplex_energy<3>({{m_p[t[0]], m_p[t[1]], m_p[t[2]], m_p[t[3]]}},
                             (m_M[t[0]] + m_M[t[1]] + m_M[t[2]] + m_M[t[3]]) / 4.);
    return e;
  }

  /// one Newton update with line search of interior vertex v; returns the metric move
  double relax_vertex(int v)
  {
    if(m_boundary[v]) return 0.;
    m_star.clear();
    for(int t : m_incident[v]) {
      Star_simplex<3> s;
      int m = 0;
      for(int k = 0; k < 4; ++k)
        if(m_t[t][k] != v) { s.q[m++] = m_p[m_t[t][k]]; }
      s.tensor_sum = M3::Zero();
      for(int k = 0; k < 4; ++k)
        if(m_t[t][k] != v) s.tensor_sum += m_M[m_t[t][k]];
      if(signed_volume<3>(s.points(m_p[v])) < 0) std::swap(s.q[1], s.q[2]);
      m_star.push_back(s);
    }
    auto eval = [](const Simplex_points<3>& P, const M3& H, double* q) {
      if(q) *q = tetrahedron_mean_ratio(P, H);
      return simplex_energy<3>(P, H);
    };
    ++m_stats.vertex_updates;
    const Vertex_update<3> u = internal::relax_vertex<3, 3>(m_p[v], m_M[v], m_star, M3::Identity(), m_metric,
                                                            [](const V3& p) { return p; }, eval, m_guard);
    if(!u.moved) return 0.;
    ++m_stats.accepted_moves;
    m_p[v] = u.p;
    m_M[v] = u.M;
    return u.metric_move;
  }

  /// sweeps over the interior vertices, in decreasing order of their previous move, until the
  /// mean of the largest 1/500 moves is below `convergence` or `max_sweeps` is reached; returns
  /// the last value of that measure
  double relax(int max_sweeps = 100, double convergence = 0.02)
  {
    double measure = 0.;
    std::vector<double> last(m_p.size(), std::numeric_limits<double>::max());
    std::vector<int> order;
    std::vector<double> moves;
    for(int s = 0; s < max_sweeps; ++s) {
      order.clear();
      for(int v = 0; v < int(m_p.size()); ++v)
        if(!m_boundary[v] && !m_incident[v].empty()) order.push_back(v);
      std::sort(order.begin(), order.end(), [&](int a, int b) { return last[a] > last[b]; });
      moves.clear();
      for(int v : order) moves.push_back(last[v] = relax_vertex(v));
      ++m_stats.sweeps;
      if(moves.empty()) break;
      const std::size_t k = std::max<std::size_t>(1, moves.size() / 500);
      std::nth_element(moves.begin(), moves.begin() + (k - 1), moves.end(), std::greater<double>());
      double mean = 0.;
      for(std::size_t i = 0; i < k; ++i) mean += moves[i];
      measure = mean / double(k);
      if(measure < convergence) break;
    }
    return measure;
  }

  const std::vector<M3>& tensors() const { return m_M; }

  const Tet_relaxation_statistics& statistics() const { return m_stats; }

private:
  std::vector<V3>& m_p;
  const std::vector<std::array<int, 4>>& m_t;
  const MetricField& m_metric;
  double m_guard;
  std::vector<std::vector<int>> m_incident;
  std::vector<char> m_boundary;
  std::vector<M3> m_M;
  std::vector<Star_simplex<3>> m_star;
  Tet_relaxation_statistics m_stats;
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#include <CGAL/LCT/internal/Tet_flips_3.h>

namespace CGAL {
namespace LCT {
namespace internal {

/// Relaxation with the vertex count kept (the paper's "MMG3D-LCT" mode, without the sliver pass
/// yet): alternates relaxation sweeps of the interior vertices and energy flip passes until the
/// moves are below `convergence` and no flip applies, or `max_iterations`. Returns the number of
/// iterations done.
template <typename MetricField>
int relax_tetrahedral_mesh_3(std::vector<Vec<3>>& points, std::vector<std::array<int, 4>>& tets,
                             const MetricField& metric, int max_iterations = 20, double convergence = 0.02,
                             double quality_guard = 0.3)
{
  int it = 0;
  for(; it < max_iterations; ++it) {
    Tet_relaxer_3<MetricField> r(points, tets, metric, quality_guard);
    const double measure = r.relax(10, convergence);
    const std::vector<Mat<3>> M = r.tensors();
    Tet_flipper_3 f(points, M, tets, 1e-8, quality_guard);
    const std::size_t nf = f.flip_all();
    if(nf == 0 && measure < convergence) { ++it; break; }
  }
  return it;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_RELAXER_3_H
