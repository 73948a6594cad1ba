// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_WORST_ELEMENT_H
#define CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_WORST_ELEMENT_H

// Triangle_optimizer: the final worst-element pass (the 2D counterpart of the paper's sliver elimination,
// Section 3.4: run once at the end; it maximises the smallest quality locally and is not an energy
// descent).
// Included by Triangle_optimizer.h.

#include <CGAL/LCT/internal/Triangle_optimizer.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

// (the 2D counterpart of the paper's sliver elimination, Section 3.4: run once at the end; it
// maximises the smallest quality locally and is not an energy descent)
template <typename Geometry>
double Triangle_optimizer<Geometry>::star_min_quality(int a, const Point& p, const Tensor& Mp) const
{
  const Mesh& m = m_mesh;
  double q = 1.;
  const Vec<3> n0 = star_normal(m_star);
  for(int t : m_star) {
    const int i = m.index_in(t, a);
    const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
    const Local_triangle L = local(p, Mp, b, c);
    if(!(signed_volume<2>(L.P) > m_area_floor)) return -1.;
    if(!m_geom.fold_free(p, m.point[b], m.point[c], n0)) return -1.;
    q = std::min(q, triangle_quality(L.P, L.H));
  }
  return q;
}

template <typename Geometry>
bool Triangle_optimizer<Geometry>::improve_vertex_quality(int a)
{
  Mesh& m = m_mesh;
  if(m.kind[a] == CORNER_VERTEX) return false;
  m.star(a, m_star);
  const Point p0 = m.point[a];
  double best = star_min_quality(a, p0, m.tensor[a]);
  Point best_p = p0;
  Tensor best_M = m.tensor[a];
  double h = 0.;
  for(int t : m_star) h += std::sqrt(std::abs(m.area(t)));
  h /= double(std::max<std::size_t>(1, m_star.size()));
  bool improved = false;
  for(double step : {0.3, 0.1, 0.03, 0.01}) {
    for(int k = 0; k < 8; ++k) {
      const Vec<2> d(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
      Point p;
      if(m.kind[a] == SEGMENT_VERTEX) {
        if(k >= 2) break;
        const auto& sg = m.segments[m.seg[a]];
        const Point u = sg.tangent(best_p);
        p = sg.project(Point(best_p + (k == 0 ? 1. : -1.) * step * h * u));
      } else {
        p = m_geom.displaced(m, a, best_p, Vec<2>(step * h * d));
      }
      const Tensor Mp = m_geom.metric_unchecked(p);
      if(!m_geom.metric_ok(Mp)) continue;
      const double q = star_min_quality(a, p, Mp);
      if(q > best + 1e-9) { best = q; best_p = p; best_M = Mp; improved = true; }
    }
  }
  if(improved) { m.point[a] = best_p; m.tensor[a] = best_M; }
  return improved;
}

/// flips raising the smaller quality of the two triangles
template <typename Geometry>
bool Triangle_optimizer<Geometry>::quality_flip(int t, int i)
{
  Mesh& m = m_mesh;
  const int t2 = m.n[t][i];
  if(t2 < 0 || m.eseg[t][i] >= 0) return false;
  const int i2 = m.neighbor_index(t2, t);
  const int a = m.v[t][i], b = m.v[t][next3(i)], c = m.v[t][prev3(i)], d = m.v[t2][i2];
  const Local_triangle L1 = local(a, b, d), L2 = local(d, c, a);
  if(!(signed_volume<2>(L1.P) > m_area_floor) || !(signed_volume<2>(L2.P) > m_area_floor)) return false;
  const double q_old = std::min(quality(t), quality(t2));
  const double q_new = std::min(triangle_quality(L1.P, L1.H), triangle_quality(L2.P, L2.H));
  if(!(q_new > q_old + 1e-9)) return false;
  const Vec<3> n0 = normal(t) + normal(t2);
  if(!m_geom.fold_free(m.point[a], m.point[b], m.point[d], n0) || !m_geom.fold_free(m.point[d], m.point[c], m.point[a], n0))
    return false;
  if(!m.flip_is_topologically_valid(t, i)) return false;
  m.flip(t, i);
  return true;
}

template <typename Geometry>
std::size_t Triangle_optimizer<Geometry>::worst_element_pass(double q_target, int rounds)
{
  Mesh& m = m_mesh;
  std::size_t changes = 0;
  for(int r = 0; r < rounds; ++r) {
    std::vector<int> bad;
    for(int t = 0; t < int(m.v.size()); ++t)
      if(m.alive[t] && quality(t) < q_target) bad.push_back(t);
    if(bad.empty()) break;
    std::size_t c0 = changes;
    for(int t : bad) {
      if(time_is_up()) return changes; // the time limit (see Alternating_driver::run())
      if(!m.alive[t] || quality(t) >= q_target) continue;
      bool done = false;
      for(int i = 0; i < 3 && !done; ++i) done = quality_flip(t, i);
      // collapses of its edges that raise the worst triangle they change: what neither a flip
      // nor a move can repair, such as an interior vertex with three triangles (each of its
      // quadrilaterals is concave at it) or two adjacent vertices of valence 4 across an
      // anisotropic front (Example II at scales 2.678 and 2.724: xi 0.487 and 0.588, issue 15).
      // Not in a pure relaxation, which keeps the vertex count
      for(int k = 0; k < 3 && !done && m_opt.refine; ++k) {
        const int a = m.v[t][next3(k)], b = m.v[t][prev3(k)];
        done = collapse_edge(a, b, true);
      }
      if(done) { ++changes; continue; }
      for(int k = 0; k < 3; ++k) if(improve_vertex_quality(m.v[t][k])) ++changes;
    }
    if(changes == c0) break;
  }
  return changes;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_WORST_ELEMENT_H
