// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_EDGE_REMOVAL_H
#define CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_EDGE_REMOVAL_H

// Tet_optimizer_3: edge removal (3-2, 4-4, 5-6, 6-8, 7-10 flips) and the boundary 2-2 flip.
// Included by Tet_optimizer_3.h.

#include <CGAL/LCT/internal/Tet_optimizer_3.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// the ring of edge (a, b) for an edge removal: 3 to max_ring tetrahedra around it, no constrained
/// face (an internal interface) inside; an open ring (a boundary edge) only for the 2-2 flip of
/// two boundary faces on one patch whose other diagonal is within the tolerance
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::edge_removal_ring(int a, int b, bool& closed)
{
  Tet_mesh_3& m = m_mesh;
  if(m.edge_curve(a, b) >= 0) return false;
  if(!m.edge_ring(a, b, m_ring, m_ring_tets, closed)) return false;
  const int n = int(m_ring.size());
  if(n < 3 || n > m_to.max_ring) return false;
  for(int i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i)
    if(m.face_patch(a, b, m_ring[i]) >= 0) return false;
  if(!closed) {
    if(n != 3) return false;
    const int p0 = m.face_patch(a, b, m_ring[0]), p1 = m.face_patch(a, b, m_ring[2]);
    if(p0 < 0 || p0 != p1) return false;
    // the two new boundary faces (a, r0, r2) and (b, r0, r2) within the tolerance of the patch
    for(int x : {a, b})
      if(face_deviation(p0, m.point[x], m.point[m_ring[0]], m.point[m_ring[2]]) > m_tol) return false;
  }
  return true;
}

/// the optimal retriangulation of the ring (Ring_triangulation_dp), each triangle (i, j, k) of
/// it giving the tetrahedra (i, j, k, b) and (i, k, j, a), at the cost of their energy sum
/// (ENERGY) or minus their smallest quality; a triangle is excluded when a chord of it is an
/// edge of the mesh already, when a tetrahedron is below the volume floor or, with `guard`
/// (always for DIHEDRAL and RADIUS_EDGE), below q_min. The costs are computed only for the
/// triangles the programme asks for; the chords are looked up once each
template <typename MetricField>
double Tet_optimizer_3<MetricField>::solve_edge_removal(int a, int b, bool closed, Criterion c, bool guard,
                                                        double q_min, double bound, Ring_triangulation_dp& dp) const
{
  const Tet_mesh_3& m = m_mesh;
  const int n = dp.n;
  // chord[i][j] (i < j): 1 allowed, 0 an edge of the mesh already, -1 not looked up yet
  signed char chord[Ring_triangulation_dp::max_size][Ring_triangulation_dp::max_size];
  for(int i = 0; i < n; ++i)
    for(int j = i + 1; j < n; ++j)
      chord[i][j] = (j == i + 1 || (closed && i == 0 && j == n - 1)) ? 1 : -1;
  auto allowed = [&](int i, int j) {
    if(chord[i][j] < 0) chord[i][j] = m.edge_exists(m_ring[i], m_ring[j]) ? 0 : 1;
    return chord[i][j] == 1;
  };
  auto cost = [&](int i, int j, int k) {
    if(!allowed(i, j) || !allowed(j, k) || !allowed(i, k)) return Ring_triangulation_dp::INF;
    const Tet t1 = {{m_ring[i], m_ring[j], m_ring[k], b}}, t2 = {{m_ring[i], m_ring[k], m_ring[j], a}};
    const double v1 = m.volume(t1);
    if(!(v1 > m_floor)) return Ring_triangulation_dp::INF;
    const double v2 = m.volume(t2);
    if(!(v2 > m_floor)) return Ring_triangulation_dp::INF;
    double q1 = 1., q2 = 1.;
    if(c != ENERGY || guard) {
      auto fails = [&](double q) { return c == ENERGY ? q < q_min : q <= q_min + 1e-9; };
      q1 = criterion_quality(t1, c);
      if(fails(q1)) return Ring_triangulation_dp::INF;
      q2 = criterion_quality(t2, c);
      if(fails(q2)) return Ring_triangulation_dp::INF;
    }
    return c == ENERGY ? m.energy(t1, v1) + m.energy(t2, v2) : -std::min(q1, q2);
  };
  return dp.solve(cost, bound);
}

/// Edge removal of (a, b) (Shewchuk 2002): the ring polygon is retriangulated, each triangle
/// (x, y, z) giving the tetrahedra (x, y, z, b) and (x, z, y, a); the best triangulation is found
/// by dynamic programming over the polygon (smallest energy sum under the quality guard, or
/// largest smallest dihedral angle). Closed rings of 3 to 7 vertices: 3-2, 4-4, 5-6, 6-8, 7-10
/// flips; open rings of 3 (a boundary edge between two coplanar boundary faces): the 2-2 flip.
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::try_edge_removal(int a, int b, Criterion c)
{
  Tet_mesh_3& m = m_mesh;
  bool closed;
  if(!edge_removal_ring(a, b, closed)) return false;
  double old_volume = 0., e_old = 0., q_old = c == ENERGY ? 1. : 180.;
  for(int t : m_ring_tets) {
    const Tet& T = m.tet[t];
    old_volume += m.volume(T);
    if(c == ENERGY) e_old += m.energy(T);
    if(c != ENERGY) q_old = std::min(q_old, criterion_quality(T, c));
  }
  // with ENERGY the guard is checked lazily: first the plain energy optimum, then, if a
  // tetrahedron of it violates the guard, again with the guard on every triangle
  double q_min = c == ENERGY ? -1. : q_old;
  Ring_triangulation_dp& dp = m_dp;
  dp.n = int(m_ring.size());
  dp.sum_costs = c == ENERGY;
  auto collect = [&]() {
    m_new.clear();
    dp.for_each_triangle([&](int i, int k, int j) {
      m_new.push_back({{m_ring[i], m_ring[k], m_ring[j], b}});
      m_new.push_back({{m_ring[i], m_ring[j], m_ring[k], a}});
    });
  };
  // ENERGY: only a retriangulation of lower energy is wanted (the programme may stop short of the others)
  const double bound = c == ENERGY ? e_old * (1. - 1e-12) : Ring_triangulation_dp::INF;
  double best = solve_edge_removal(a, b, closed, c, false, q_min, bound, dp);
  if(best == Ring_triangulation_dp::INF || !(best < bound)) return false;
  collect();
  if(c == ENERGY && m_opt.quality_guard > 0) {
    for(int t : m_ring_tets) q_old = std::min(q_old, m.mean_ratio(m.tet[t]));
    q_min = quality_guard_floor(q_old, m_opt.quality_guard);
    bool ok = true;
    for(const Tet& t : m_new) ok = ok && m.mean_ratio(t) >= q_min;
    if(!ok) {
      best = solve_edge_removal(a, b, closed, c, true, q_min, bound, dp);
      if(best == Ring_triangulation_dp::INF || !(best < bound)) return false;
      collect();
    }
  }
  if(c != ENERGY && !(-best > q_old + 1e-9)) return false;
  if(!volumes_ok(m_new, old_volume)) return false;
  if(!closed) {
    const int p = m.face_patch(a, b, m_ring[0]);
    m.boundary_face.erase(Tet_face_key(a, b, m_ring[0]));
    m.boundary_face.erase(Tet_face_key(a, b, m_ring[2]));
    m.boundary_face[Tet_face_key(a, m_ring[0], m_ring[2])] = p;
    m.boundary_face[Tet_face_key(b, m_ring[0], m_ring[2])] = p;
    for(int v : {a, b, m_ring[0], m_ring[2]}) mark_error_changed(v); // new boundary faces
    ++m_tstats.flips_22;
  } else {
    ++m_tstats.edge_removals;
  }
  m.replace(m_ring_tets, m_new);
  return true;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_EDGE_REMOVAL_H
