// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_FLIPS_H
#define CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_FLIPS_H

// Triangle_optimizer: the energy flips (Section 3.3: flip an edge when the energy of its two triangles decreases,
// until none applies) and the valence-regularising flips (a departure, see the manual).
// Included by Triangle_optimizer.h.

#include <CGAL/LCT/internal/Triangle_optimizer.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// flips until none applies; returns the number of flips. With only_moved, the candidates are
/// the edges of the triangles around the vertices moved, split in or kept by a collapse since
/// the previous flip pass (the only edges whose flip test can have changed); the list is reset.
template <typename Geometry>
std::size_t Triangle_optimizer<Geometry>::flip_pass(bool only_moved)
{
  Mesh& m = m_mesh;
  std::vector<std::pair<int, int>>& stack = m_flip_stack;
  stack.clear();
  if(!only_moved) {
    for(int t = 0; t < int(m.v.size()); ++t)
      if(m.alive[t])
        for(int i = 0; i < 3; ++i)
          if(m.n[t][i] > t && m.eseg[t][i] < 0) stack.emplace_back(t, i);
  } else if(this->parallel_schedule()) {
    collect_moved_edges();
  } else {
    m_tri_stamp.resize(m.v.size(), 0);
    ++m_stamp;
    std::vector<int>& tris = m_star2;
    tris.clear();
    for(int a : m_moved) {
      if(!m.vertex_alive(a)) continue;
      m.star(a, m_star);
      for(int t : m_star) {
        if(t >= int(m_tri_stamp.size())) m_tri_stamp.resize(m.v.size(), 0);
        if(m_tri_stamp[t] == m_stamp) continue;
        m_tri_stamp[t] = m_stamp;
        tris.push_back(t);
      }
    }
    // each edge once: an edge between two collected triangles from its smaller-index side
    for(int t : tris)
      for(int i = 0; i < 3; ++i) {
        const int t2 = m.n[t][i];
        if(t2 >= 0 && m.eseg[t][i] < 0 && (t2 > t || m_tri_stamp[t2] != m_stamp)) stack.emplace_back(t, i);
      }
  }
  m_moved.clear();
  if(this->parallel_schedule()) return flip_rounds();
  std::size_t nf = 0;
  const std::size_t cap = 50 * m.number_of_triangles() + 1000;
  std::size_t visited = 0;
  while(!stack.empty() && nf < cap) {
    if((++visited & 255) == 0 && time_is_up()) break; // the time limit (a valid mesh at any point)
    auto [t, i] = stack.back();
    stack.pop_back();
    if(!m.alive[t] || m.n[t][i] < 0 || m.eseg[t][i] >= 0) continue;
    if(!flip_improves(t, i)) continue;
    const int t2 = m.n[t][i];
    if(!m.flip_is_topologically_valid(t, i)) continue;
    m.flip(t, i);
    ++nf;
    for(int k = 0; k < 3; ++k) {
      if(m.n[t][k] >= 0 && m.n[t][k] != t2 && m.eseg[t][k] < 0) stack.emplace_back(t, k);
      if(m.n[t2][k] >= 0 && m.n[t2][k] != t && m.eseg[t2][k] < 0) stack.emplace_back(t2, k);
    }
    for(int k = 0; k < 3; ++k) { this->wake(m.v[t][k]); this->wake(m.v[t2][k]); }
  }
  m_stats.flips += nf;
  return nf;
}

/// The parallel schedule's candidates of flip_pass(true), in m_flip_stack: the same edges (those
/// of the triangles with a vertex in m_moved, each once) in (triangle, index) order, from a scan
/// of the triangles on the thread pool when many vertices moved, from the stars otherwise
template <typename Geometry>
void Triangle_optimizer<Geometry>::collect_moved_edges()
{
  Mesh& m = m_mesh;
  std::vector<std::pair<int, int>>& out = m_flip_stack;
  m_vertex_flag.resize(m.point.size(), 0);
  for(int a : m_moved) if(m.vertex_alive(a)) m_vertex_flag[a] = 1;
  auto collected = [&](int t) {
    return m.alive[t] && (m_vertex_flag[m.v[t][0]] | m_vertex_flag[m.v[t][1]] | m_vertex_flag[m.v[t][2]]);
  };
  auto edges_of = [&](int t, std::vector<std::pair<int, int>>& o) {
    for(int i = 0; i < 3; ++i) {
      const int t2 = m.n[t][i];
      if(t2 >= 0 && m.eseg[t][i] < 0 && (t2 > t || !collected(t2))) o.emplace_back(t, i);
    }
  };
  out.clear();
  if(16 * m_moved.size() > m.number_of_triangles()) {
    // chunks of triangles, each chunk's edges in slot order, the chunks put together in order
    std::vector<std::vector<std::pair<int, int>>> parts((m.v.size() + 4095) / 4096);
    this->thread_pool().for_each_chunk(m.v.size(), 4096, [&](std::size_t c, std::size_t b, std::size_t e) {
      for(std::size_t t = b; t < e; ++t)
        if(collected(int(t))) edges_of(int(t), parts[c]);
    });
    for(const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  } else {
    std::vector<int>& tris = m_star2;
    tris.clear();
    for(int a : m_moved) {
      if(!m.vertex_alive(a)) continue;
      m.star(a, m_star);
      tris.insert(tris.end(), m_star.begin(), m_star.end());
    }
    std::sort(tris.begin(), tris.end());
    tris.erase(std::unique(tris.begin(), tris.end()), tris.end());
    for(int t : tris) edges_of(t, out);
  }
  for(int a : m_moved) m_vertex_flag[a] = 0;
}

/// The parallel schedule's flips (number_of_threads >= 2): rounds over the candidate edges in
/// m_flip_stack. The flip tests of a round run on the thread pool (a test reads the two
/// triangles of its edge and writes nothing); then, in the candidates' order, each accepted flip
/// is made unless an earlier flip of the round changed one of its two triangles, in which case
/// the edge is tested again in the next round, with the outer edges of the flipped quadrilaterals.
/// The flips made depend on the candidates' order only, not on the threads.
template <typename Geometry>
std::size_t Triangle_optimizer<Geometry>::flip_rounds()
{
  Mesh& m = m_mesh;
  std::vector<std::pair<int, int>>& cand = m_flip_stack;
  std::vector<std::pair<int, int>>& next = m_flip_next;
  std::size_t nf = 0;
  const std::size_t cap = 50 * m.number_of_triangles() + 1000;
  auto open_edge = [&m](int t, int i) { return m.alive[t] && m.n[t][i] >= 0 && m.eseg[t][i] < 0; };
  while(!cand.empty() && nf < cap) {
    if(time_is_up()) break; // the time limit (a valid mesh at any point)
    m_flip_ok.assign(cand.size(), 0);
    this->thread_pool().for_each_range(cand.size(), 512, [&](std::size_t b, std::size_t e, int) {
      for(std::size_t k = b; k < e; ++k) {
        const int t = cand[k].first, i = cand[k].second;
        m_flip_ok[k] = open_edge(t, i) && flip_improves(t, i);
      }
    });
    ++m_round;
    m_flip_round.resize(m.v.size(), 0);
    next.clear();
    // each edge once in the next round: from the side of its smaller triangle
    auto push = [&](int t, int i) {
      if(!open_edge(t, i)) return;
      const int t2 = m.n[t][i];
      if(t2 < t) { i = m.neighbor_index(t2, t); t = t2; }
      next.emplace_back(t, i);
    };
    for(std::size_t k = 0; k < cand.size() && nf < cap; ++k) {
      if(!m_flip_ok[k]) continue;
      const int t = cand[k].first, i = cand[k].second;
      if(!open_edge(t, i)) continue;
      const int t2 = m.n[t][i];
      if(m_flip_round[t] == m_round || m_flip_round[t2] == m_round) { push(t, i); continue; } // changed: test again
      if(!m.flip_is_topologically_valid(t, i)) continue;
      m.flip(t, i);
      ++nf;
      m_flip_round[t] = m_flip_round[t2] = m_round;
      for(int j = 0; j < 3; ++j) {
        if(m.n[t][j] != t2) push(t, j);
        if(m.n[t2][j] != t) push(t2, j);
      }
      for(int j = 0; j < 3; ++j) { this->wake(m.v[t][j]); this->wake(m.v[t2][j]); }
    }
    // duplicates out, in a fixed order
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    cand.swap(next);
  }
  m_stats.flips += nf;
  return nf;
}

/// flip test: new triangles valid, E_new < (1 + tol) E_old, quality guard
template <typename Geometry>
bool Triangle_optimizer<Geometry>::flip_acceptable(int t, int i, double tol) const
{
  const Mesh& m = m_mesh;
  const int t2 = m.n[t][i];
  const int i2 = m.neighbor_index(t2, t);
  const int a = m.v[t][i], b = m.v[t][next3(i)], c = m.v[t][prev3(i)], d = m.v[t2][i2];
  const Local_triangle L1 = local(a, b, d), L2 = local(d, c, a);
  // new triangles must be positively oriented and not degenerate
  if(!(signed_volume<2>(L1.P) > m_area_floor) || !(signed_volume<2>(L2.P) > m_area_floor)) return false;
  const Local_triangle L0 = local(t), L3 = local(t2);
  const double e_old = triangle_energy_quality(L0.P, L0.H, nullptr) + triangle_energy_quality(L3.P, L3.H, nullptr);
  const double e_new = triangle_energy_quality(L1.P, L1.H, nullptr) + triangle_energy_quality(L2.P, L2.H, nullptr);
  if(!(e_new < e_old * (1. + tol))) return false;
  // the qualities only for the flips the energy accepts (most tests end above)
  if(m_opt.quality_guard > 0) {
    double q[4];
    triangle_energy_quality(L0.P, L0.H, &q[0]);
    triangle_energy_quality(L3.P, L3.H, &q[1]);
    triangle_energy_quality(L1.P, L1.H, &q[2]);
    triangle_energy_quality(L2.P, L2.H, &q[3]);
    if(quality_guard_rejects(std::min(q[2], q[3]), std::min(q[0], q[1]), m_opt.quality_guard)) return false;
  }
  const Vec<3> n0 = normal(t) + normal(t2);
  return m_geom.fold_free(m.point[a], m.point[b], m.point[d], n0) && m_geom.fold_free(m.point[d], m.point[c], m.point[a], n0);
}

template <typename Geometry>
void Triangle_optimizer<Geometry>::compute_valences()
{
  Mesh& m = m_mesh;
  m_valence.assign(m.point.size(), 0);
  m_open.assign(m.point.size(), 0);
  for(int t = 0; t < int(m.v.size()); ++t)
    if(m.alive[t])
      for(int i = 0; i < 3; ++i) {
        if(m.n[t][i] < 0) m_open[m.v[t][next3(i)]] = m_open[m.v[t][prev3(i)]] = 1;
        // count each edge once: interior edges from the smaller-index triangle, boundary edges always
        if(m.n[t][i] >= 0 && m.n[t][i] < t) continue;
        m_valence[m.v[t][next3(i)]]++;
        m_valence[m.v[t][prev3(i)]]++;
      }
}

/// flips that make the valences more regular (target 6 inside, 4 on the boundary) at a bounded
/// energy cost: E_new <= (1 + valence_tolerance) E_old, with the quality guard
template <typename Geometry>
std::size_t Triangle_optimizer<Geometry>::valence_flip_pass()
{
  Mesh& m = m_mesh;
  if(m_opt.valence_tolerance < 0) return 0;
  compute_valences();
  // flipping edge (t, i) of the quadrilateral a b d c takes an edge from b and c, gives one to a
  // and d: the decrease of the valence cost (<= 0: no flip)
  auto gain = [&](int t, int i) {
    const int t2 = m.n[t][i];
    if(t2 < 0 || m.eseg[t][i] >= 0) return 0;
    const int a = m.v[t][i], b = m.v[t][next3(i)], c = m.v[t][prev3(i)], d = m.v[t2][m.neighbor_index(t2, t)];
    if(m_valence[b] <= 3 || m_valence[c] <= 3) return 0;
    const int before = valence_cost(a, m_valence[a]) + valence_cost(d, m_valence[d]) +
                       valence_cost(b, m_valence[b]) + valence_cost(c, m_valence[c]);
    const int after = valence_cost(a, m_valence[a] + 1) + valence_cost(d, m_valence[d] + 1) +
                      valence_cost(b, m_valence[b] - 1) + valence_cost(c, m_valence[c] - 1);
    return before - after;
  };
  // The pass is greedy, and its order matters: the triangles go oldest first. In creation order
  // (the slot order of a mesh that is not renumbered) Example III's r6 is 0.83, in memory
  // (Hilbert) order or in a random order 0.795 (issue 15; the manual, "Memory order"). Only the
  // triangles with a flip that lowers the cost when the pass starts are visited: an age-ordered
  // walk over all of them reads the mesh at random.
  std::vector<int>& order = m_age_order;
  auto has_gain = [&](int t) { return m.alive[t] && (gain(t, 0) > 0 || gain(t, 1) > 0 || gain(t, 2) > 0); };
  if(this->parallel_schedule()) {
    // the same triangles, tested on the threads
    m_flip_ok.assign(m.v.size(), 0);
    this->thread_pool().for_each_range(m.v.size(), 4096, [&](std::size_t lo, std::size_t hi, int) {
      for(std::size_t t = lo; t < hi; ++t) m_flip_ok[t] = has_gain(int(t));
    });
    m.triangles_by_age(order, m_age_buffer, [&](int t) { return m_flip_ok[t] != 0; });
  } else
    m.triangles_by_age(order, m_age_buffer, has_gain);
  std::size_t nf = 0;
  for(std::size_t k = 0; k < order.size(); ++k) {
    const int t = order[k];
    if((k & 255) == 0 && time_is_up()) break; // the time limit
    for(int i = 0; i < 3; ++i) {
      if(gain(t, i) <= 0) continue;
      if(!flip_acceptable(t, i, m_opt.valence_tolerance)) continue;
      if(!m.flip_is_topologically_valid(t, i)) continue;
      const int t2 = m.n[t][i];
      const int a = m.v[t][i], b = m.v[t][next3(i)], c = m.v[t][prev3(i)], d = m.v[t2][m.neighbor_index(t2, t)];
      m.flip(t, i);
      m_valence[a]++; m_valence[d]++; m_valence[b]--; m_valence[c]--;
      for(int j = 0; j < 3; ++j) { this->wake(m.v[t][j]); this->wake(m.v[t2][j]); }
      m_moved.push_back(a);
      ++nf;
      break; // t changed
    }
  }
  m_stats.flips += nf;
  return nf;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_FLIPS_H
