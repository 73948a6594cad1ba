// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_FLIPS_H
#define CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_FLIPS_H

// Tet_optimizer_3: the 2-3 flips and the flip pass (energy flips of Section 3.3; the dihedral and
// radius-edge criteria of the post-passes).
// Included by Tet_optimizer_3.h.

#include <CGAL/LCT/internal/Tet_optimizer_3.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// may the tetrahedra `ot` be replaced by `nt` under criterion c?
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::better(const std::vector<Tet>& nt, const std::vector<Tet>& ot, Criterion c) const
{
  const Tet_mesh_3& m = m_mesh;
  if(c == ENERGY) {
    double eo = 0., en = 0., qo = 1., qn = 1.;
    for(const Tet& t : ot) eo += m.energy(t);
    for(const Tet& t : nt) en += m.energy(t);
    if(!(en < eo * (1. - 1e-12))) return false;
    if(m_opt.quality_guard <= 0) return true;
    for(const Tet& t : ot) qo = std::min(qo, m.mean_ratio(t));
    for(const Tet& t : nt) qn = std::min(qn, m.mean_ratio(t));
    return !quality_guard_rejects(qn, qo, m_opt.quality_guard);
  }
  double qo = 180., qn = 180.;
  for(const Tet& t : ot) qo = std::min(qo, criterion_quality(t, c));
  for(const Tet& t : nt) qn = std::min(qn, criterion_quality(t, c));
  return qn > qo + 1e-9;
}

template <typename MetricField>
bool Tet_optimizer_3<MetricField>::volumes_ok(const std::vector<Tet>& nt, double old_volume) const
{
  double s = 0.;
  for(const Tet& t : nt) {
    const double v = m_mesh.volume(t);
    if(!(v > m_floor)) return false;
    s += v;
  }
  return std::abs(s - old_volume) <= 1e-9 * old_volume;
}

/// 2-3 flip of the face of tet t opposite its vertex k
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::try_flip_23(int t, int k, Criterion c)
{
  Tet_mesh_3& m = m_mesh;
  const Tet T = m.tet[t];
  const int d = T[k];
  int a = T[(k + 1) % 4], b = T[(k + 2) % 4], cc = T[(k + 3) % 4];
  if(m.face_patch(a, b, cc) >= 0) return false;
  int u = -1;
  for(int x : m.inc[a])
    if(x != t && Tet_mesh_3::has(m.tet[x], b) && Tet_mesh_3::has(m.tet[x], cc)) { u = x; break; }
  if(u < 0) return false;
  int e = -1;
  for(int x : m.tet[u]) if(x != a && x != b && x != cc) e = x;
  if(m.edge_exists(d, e)) return false;
  if(m.volume({{a, b, cc, d}}) < 0) std::swap(b, cc);
  m_new = {{{a, b, e, d}}, {{b, cc, e, d}}, {{cc, a, e, d}}};
  m_old = {m.tet[t], m.tet[u]};
  if(!volumes_ok(m_new, m.volume(m_old[0]) + m.volume(m_old[1]))) return false;
  if(!better(m_new, m_old, c)) return false;
  m.replace({t, u}, m_new);
  ++m_tstats.flips_23;
  return true;
}

/// flips until none applies, starting from the tetrahedra in `stack` (all when empty); an edge
/// or face that was tried is tried again only once a flip changed a tetrahedron around it
template <typename MetricField>
std::size_t Tet_optimizer_3<MetricField>::flip_pass(Criterion c, std::vector<int> stack)
{
  Tet_mesh_3& m = m_mesh;
  const bool full = stack.empty();
  if(full)
    for(int t = 0; t < int(m.tet.size()); ++t) if(m.alive[t]) stack.push_back(t);
  if(m_in_stack.size() < m.tet.size()) m_in_stack.resize(m.tet.size(), 0);
  std::vector<int> uniq;
  for(int t : stack) if(!m_in_stack[t]) { m_in_stack[t] = 1; uniq.push_back(t); }
  stack.swap(uniq);
  // failures are remembered across the passes of one criterion. Within a pass, an edge or face
  // that failed is tried again only once a flip made a tetrahedron with it. Across the energy
  // passes (relaxation in between), one is skipped only while nothing it depends on has changed
  // (Tet_mesh_3's stamps, which the relaxation sets too): it would fail again, so skipping it
  // changes no result. The quality passes (no relaxation in between) skip what failed while its
  // own vertices are unchanged
  // (the memory of the energy passes is the largest: freed; and forgotten before the stamps
  // run past what the memory can hold)
  if(m_tried_criterion != int(c) || m_tried_floor != m_to.rho_pass_min_dihedral ||
     m.stamp_counter - m_tried_edges.base() > m_tried_edges.max_offset() / 2) {
    m_tried_edges.release(m.stamp_counter);
    m_tried_faces.release(m.stamp_counter);
    m_tried_criterion = int(c);
    m_tried_floor = m_to.rho_pass_min_dihedral;
  }
  const std::uint64_t pass_start = m.stamp_counter + 1; // later stamps: failures of this pass
  // a pass over the whole mesh first forgets the edges and faces that are gone (the memory
  // would otherwise keep every edge and face that ever failed), and so does any pass once the
  // memory holds more faces than the mesh has
  if(full || m_tried_faces.used() > 3 * m.number_of_tetrahedra()) {
    m_tried_edges.retain([&m](std::uint64_t k) {
      const int a = int(k >> 32), b = int(k & 0xffffffffu);
      return m.vertex_alive[a] && m.vertex_alive[b] && m.edge_exists(a, b);
    });
    m_tried_faces.retain([&m](const Tet_face_key& f) {
      return m.vertex_alive[f.v[0]] && m.vertex_alive[f.v[1]] && m.vertex_alive[f.v[2]] && m.face_exists(f);
    });
  }
  ++m_tstats.flip_passes;
  std::size_t n = 0;
  const std::size_t cap = 50 * (m.number_of_tetrahedra() + 10);
  const auto& E = tetrahedron_edges;
  std::size_t visited = 0;
  while(!stack.empty() && n < cap) {
    // the time limit (a valid mesh at any point): every 256 candidates
    if((++visited & 255) == 0 && time_is_up()) {
      for(int x : stack) if(x < int(m_in_stack.size())) m_in_stack[x] = 0;
      break;
    }
    const int t = stack.back();
    stack.pop_back();
    if(t < int(m_in_stack.size())) m_in_stack[t] = 0;
    if(!m.alive[t]) continue;
    ++m_tstats.flip_candidates;
    const Tet T = m.tet[t];
    bool done = false;
    for(int k = 0; k < 4 && !done; ++k) {
      const int a = T[(k + 1) % 4], b = T[(k + 2) % 4], cc = T[(k + 3) % 4];
      const Tet_face_key f(a, b, cc);
      std::uint64_t tried;
      // the flip of face (a, b, cc) depends on its two tetrahedra and on whether the edge between
      // their apexes exists: a change stamps a, b or cc, or the apex T[k]
      if(m_tried_faces.find(f, tried) &&
         (c == ENERGY ? tried >= pass_start || !m.changed_since({{a, b, cc, T[k]}}, tried)
                      : !m.changed_since({{a, b, cc, a}}, tried)))
        continue;
      done = try_flip_23(t, k, c);
      if(!done) m_tried_faces.set(f, ++m.stamp_counter);
    }
    for(int e = 0; e < 6 && !done; ++e) {
      const int a = T[E[e][0]], b = T[E[e][1]];
      const std::uint64_t key = tet_edge_key(a, b);
      std::uint64_t tried;
      // the removal of edge (a, b) depends on its ring of tetrahedra and on the chords between
      // its ring vertices elsewhere: a change stamps a, b or a ring vertex
      if(m_tried_edges.find(key, tried) &&
         (c == ENERGY ? tried >= pass_start || !m.edge_star_changed_since(a, b, tried)
                      : !m.changed_since({{a, b, a, b}}, tried)))
        continue;
      done = try_edge_removal(a, b, c);
      if(!done) m_tried_edges.set(key, ++m.stamp_counter);
    }
    if(!done) continue;
    ++n;
    // every edge and face whose neighbourhood changed is an edge or face of a new tetrahedron
    // (and, across passes, has a vertex stamped since it failed)
    if(m_in_stack.size() < m.tet.size()) m_in_stack.resize(m.tet.size(), 0);
    for(int x : m.last_added) {
      const Tet& X = m.tet[x];
      for(int e = 0; e < 6; ++e) m_tried_edges.erase(tet_edge_key(X[E[e][0]], X[E[e][1]]));
      for(int k = 0; k < 4; ++k) m_tried_faces.erase(Tet_face_key(X[(k + 1) % 4], X[(k + 2) % 4], X[(k + 3) % 4]));
      if(!m_in_stack[x]) { m_in_stack[x] = 1; stack.push_back(x); }
    }
  }
  for(int t : stack) if(t < int(m_in_stack.size())) m_in_stack[t] = 0;
  m_stats.flips += n;
  return n;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_FLIPS_H
