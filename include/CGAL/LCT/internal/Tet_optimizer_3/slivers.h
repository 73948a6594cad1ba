// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_SLIVERS_H
#define CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_SLIVERS_H

// Tet_optimizer_3: the sliver elimination of Section 3.4 (flips, collapses, boundary sliver removal,
// perturbations), the worst-element and radius-edge post-passes.
// Included by Tet_optimizer_3.h.

#include <CGAL/LCT/internal/Tet_optimizer_3.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

template <typename MetricField>
std::vector<int> Tet_optimizer_3<MetricField>::slivers(double bound) const
{
  std::vector<std::pair<double, int>> s;
  for(int t = 0; t < int(m_mesh.tet.size()); ++t)
    if(m_mesh.alive[t]) {
      const double q = tet_min_dihedral(m_mesh.tet[t]);
      if(q <= bound) s.push_back({q, t});
    }
  std::sort(s.begin(), s.end()); // worst first
  std::vector<int> r;
  for(const auto& x : s) r.push_back(x.second);
  return r;
}

template <typename MetricField>
double Tet_optimizer_3<MetricField>::star_min_dihedral(int v, const Point& p, const Tensor& Mp, Criterion c, double stop_at) const
{
  // the tetrahedron that was the worst last time first: a rejected trial usually stops there
  double q = 180.;
  const auto& inc = m_mesh.inc[v];
  const std::size_t n = inc.size(), first = m_star_worst < n ? m_star_worst : 0;
  for(std::size_t j = 0; j < n; ++j) {
    const std::size_t i = j == 0 ? first : (j <= first ? j - 1 : j);
    const Tet& T = m_mesh.tet[inc[i]];
    Simplex_points<3> P = m_mesh.points(T);
    Tensor H = Tensor::Zero();
    for(int k = 0; k < 4; ++k) {
      if(T[k] == v) { P[k] = p; H += Mp; } else H += m_mesh.tensor[T[k]];
    }
    if(!(signed_volume<3>(P) > m_floor)) { m_star_worst = i; return -std::numeric_limits<double>::infinity(); }
    const double qt = shape_quality(P, H / 4., c);
    if(qt < q) { q = qt; m_star_worst = i; }
    if(q <= stop_at) return q; // the caller rejects anything at or below stop_at
  }
  return q;
}

/// the largest deviation from their patch (face_deviation) of the boundary faces around v, with v
/// at p; the midpoint of an edge shared by two of these faces on one patch is measured once
template <typename MetricField>
double Tet_optimizer_3<MetricField>::boundary_faces_deviation(int v, const Point& p, Midpoint_distances* rims) const
{
  const Tet_mesh_3& m = m_mesh;
  double d = 0.;
  m_spokes.clear();
  for(int t : m.inc[v]) {
    const Tet& T = m.tet[t];
    for(int k = 0; k < 4; ++k) {
      if(T[k] == v) continue; // the face opposite v does not contain it
      const int f[3] = {T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]};
      const int patch = m.face_patch(f[0], f[1], f[2]);
      if(patch < 0) continue;
      auto at = [&](int x) -> const Point& { return x == v ? p : m.point[x]; };
      // as face_deviation: the three edge midpoints and the centre
      for(int e = 0; e < 3; ++e) {
        const int x = f[e], y = f[(e + 1) % 3];
        const bool spoke = x == v || y == v;
        Midpoint_distances* memo = spoke ? &m_spokes : rims;
        const int kx = spoke ? (x == v ? y : x) : std::min(x, y), ky = spoke ? -1 : std::max(x, y);
        const double* known = memo ? memo->find(kx, ky, patch) : nullptr;
        double de;
        if(known) de = *known;
        else {
          de = m_b.distance(TET_SURFACE, patch, Point(0.5 * (at(x) + at(y))));
          if(memo) memo->add(kx, ky, patch, de);
        }
        d = std::max(d, de);
      }
      d = std::max(d, m_b.distance(TET_SURFACE, patch, Point((at(f[0]) + at(f[1]) + at(f[2])) / 3.)));
    }
  }
  return d;
}

/// may v move to p? Its boundary faces stay within the boundary tolerance, or at least get no
/// farther than they are (a face beyond it is the error control's to split). Piecewise-linear
/// boundaries only, as error_split_pass().
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::boundary_faces_within_tolerance(int v, const Point& p, double* current, double* at_p,
                                                                    Midpoint_distances* rims) const
{
  if(m_b.surface_projector) return true; // as the error control: piecewise-linear boundaries only
  const double d = boundary_faces_deviation(v, p, rims);
  if(at_p) *at_p = d;
  if(d <= m_tol) return true;
  if(current && *current >= 0.) return d <= *current;
  const double c = boundary_faces_deviation(v, m_mesh.point[v], rims);
  if(current) *current = c;
  return d <= c;
}

/// random perturbations of v (in its constraint space, projected back), kept when the smallest
/// dihedral angle of its star increases (Tournois et al. 2009, in metric space)
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::perturb(int v, Criterion c)
{
  Tet_mesh_3& m = m_mesh;
  if(m.kind[v] == TET_CORNER) return false;
  m_star_worst = 0;
  const double q0 = star_min_dihedral(v, m.point[v], m.tensor[v], c);
  double lmin = std::numeric_limits<double>::max();
  m.neighbors(v, m_nbrs);
  for(int x : m_nbrs) lmin = std::min(lmin, (m.point[x] - m.point[v]).norm());
  std::normal_distribution<double> g(0., 1.);
  bool improved = false;
  double q = q0;
  const int trials = c == RADIUS_EDGE ? 8 : 24;
  // the deviation of v's boundary faces where v is (computed once) and at the trial point
  double d_current = -1., d_trial = -1.;
  Midpoint_distances rims; // v's rim edges do not move during the trials
  for(int trial = 0; trial < trials; ++trial) {
    const double r = lmin * (trial < trials / 2 ? 0.1 : 0.03);
    // the three draws in a fixed order (the order of evaluation of function arguments is
    // unspecified: gcc and clang gave different meshes); the one gcc used before
    const double dz = g(m_rng), dy = g(m_rng), dx = g(m_rng);
    Point d(dx, dy, dz);
    d = r * d.normalized();
    Point p = m.point[v] + d;
    if(m.kind[v] == TET_SURFACE || m.kind[v] == TET_CURVE) {
      p = m_b.project(m.kind[v], m.ref[v], p);
      if(!boundary_faces_within_tolerance(v, p, &d_current, &d_trial, &rims)) continue;
    }
    const Tensor Mp = metric_at(p);
    const double qn = star_min_dihedral(v, p, Mp, c, q + 1e-9);
    if(qn > q + 1e-9) { m.point[v] = p; m.tensor[v] = Mp; q = qn; improved = true; d_current = d_trial; }
  }
  if(improved) m.stamp_star(v);
  return improved;
}

/// removes a flat boundary sliver: two of its faces on one patch, the other two become boundary
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::remove_boundary_sliver(int t)
{
  Tet_mesh_3& m = m_mesh;
  const Tet T = m.tet[t];
  int bf[4], nb = 0, patch = -1;
  for(int k = 0; k < 4; ++k) {
    const int p = m.face_patch(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]);
    if(p >= 0) {
      if(m.opposite_tet(t, k) >= 0) return false; // an internal interface face
      bf[nb++] = k;
      if(patch >= 0 && p != patch) return false;
      patch = p;
    }
    if(m.kind[T[k]] == TET_INTERIOR) return false;
  }
  if(nb != 2) return false;
  // the two boundary faces are opposite vertices T[bf0], T[bf1]; they share the edge of the
  // other two vertices; the new boundary faces share the edge (T[bf0], T[bf1])
  const int x = T[bf[0]], y = T[bf[1]];
  if(m.edge_patch(x, y) >= 0 || m.edge_curve(x, y) >= 0) return false; // would be non-manifold
  int o[2], n = 0;
  for(int k = 0; k < 4; ++k) if(k != bf[0] && k != bf[1]) o[n++] = T[k];
  if(m.edge_curve(o[0], o[1]) >= 0) return false;
  // the new faces (x, y, o_i) must be within the tolerance of the patch
  for(int i = 0; i < 2; ++i)
    if(face_deviation(patch, m.point[x], m.point[y], m.point[o[i]]) > m_tol) return false;
  // the faces (x, y, o_i) become boundary faces; the edge (o_0, o_1) leaves the boundary
  m.boundary_face.erase(Tet_face_key(T[(bf[0] + 1) % 4], T[(bf[0] + 2) % 4], T[(bf[0] + 3) % 4]));
  m.boundary_face.erase(Tet_face_key(T[(bf[1] + 1) % 4], T[(bf[1] + 2) % 4], T[(bf[1] + 3) % 4]));
  m.boundary_face[Tet_face_key(x, y, o[0])] = patch;
  m.boundary_face[Tet_face_key(x, y, o[1])] = patch;
  m.remove_tet(t);
  return true;
}

/// the sliver pass on the tetrahedra whose smallest metric dihedral angle is at most `bound`
template <typename MetricField>
void Tet_optimizer_3<MetricField>::sliver_pass(double bound, bool with_perturbation, int rounds)
{
  Tet_mesh_3& m = m_mesh;
  if(rounds < 0) rounds = m_to.sliver_rounds;
  for(int round = 0; round < rounds; ++round) {
    const std::vector<int> s = slivers(bound);
    if(s.empty()) break;
    std::size_t changed = 0;
    for(int t : s) {
      if(time_is_up()) return;
      if(!m.alive[t] || tet_min_dihedral(m.tet[t]) > bound) continue;
      const Tet T = m.tet[t];
      // 1. flips that raise the smallest dihedral angle (5-4 flips are among the edge removals
      //    of the sliver's edges and the 2-3 flips of its faces)
      if(flip_pass(DIHEDRAL, {t}) > 0) { ++m_tstats.sliver_flips; ++changed; continue; }
      // 2. collapse of one of its edges, when it raises the smallest dihedral angle around
      bool done = false;
      const auto& E = tetrahedron_edges;
      // (not under pure relaxation: the vertex count is kept)
      for(int e = 0; e < 6 && !done && m_opt.refine; ++e) done = collapse_edge(T[E[e][0]], T[E[e][1]], DIHEDRAL);
      if(done) { ++m_tstats.sliver_collapses; ++changed; continue; }
      // 3. flat boundary slivers
      if(remove_boundary_sliver(t)) { ++m_tstats.sliver_removals; ++changed; continue; }
      // 4. perturbation of its vertices, then flips around them
      if(!with_perturbation) continue;
      for(int v : T)
        if(m.vertex_alive[v] && perturb(v)) {
          done = true;
          std::vector<int> st(m.inc[v]);
          flip_pass(DIHEDRAL, st);
        }
      if(done) { ++m_tstats.sliver_perturbations; ++changed; }
    }
    if(changed == 0) break;
  }
}

/// flips and collapses that lower the largest radius-edge ratio around the tetrahedra above
/// `rho_bound` (a departure from the paper, after its sliver pass)
template <typename MetricField>
void Tet_optimizer_3<MetricField>::radius_edge_pass()
{
  Tet_mesh_3& m = m_mesh;
  // the pass may not create a tetrahedron below the mesh's current smallest dihedral angle
  // (nor below rho_pass_min_dihedral)
  const double floor0 = m_to.rho_pass_min_dihedral;
  double dmin = 180.;
  for(int t = 0; t < int(m.tet.size()); ++t)
    if(m.alive[t]) dmin = std::min(dmin, tet_min_dihedral(m.tet[t]));
  m_to.rho_pass_min_dihedral = std::max(floor0, dmin);
  const auto& E = tetrahedron_edges;
  for(int round = 0; round < 4; ++round) {
    std::vector<std::pair<double, int>> bad;
    for(int t = 0; t < int(m.tet.size()); ++t)
      if(m.alive[t]) {
        const double r = tet_rho(m.tet[t]);
        if(r > m_to.rho_bound) bad.push_back({-r, t});
      }
    if(bad.empty()) break;
    std::sort(bad.begin(), bad.end());
    std::size_t changed = 0;
    for(const auto& b : bad) {
      const int t = b.second;
      if(time_is_up()) { m_to.rho_pass_min_dihedral = floor0; return; }
      if(!m.alive[t] || tet_rho(m.tet[t]) <= m_to.rho_bound) continue;
      const Tet T = m.tet[t];
      if(flip_pass(RADIUS_EDGE, {t}) > 0) { ++changed; continue; }
      bool done = false;
      // shortest edges first
      std::array<std::pair<double, int>, 6> order;
      for(int e = 0; e < 6; ++e) order[e] = {metric_edge_length(T[E[e][0]], T[E[e][1]]), e};
      std::sort(order.begin(), order.end());
      for(int i = 0; i < 6 && !done && m_opt.refine; ++i)
        done = collapse_edge(T[E[order[i].second][0]], T[E[order[i].second][1]], RADIUS_EDGE);
      if(done) { ++changed; continue; }
      // perturbation of its vertices (lowering the star's largest ratio), for the worst ones; the
      // flips around them wait for the next round's flips of the tetrahedra still above the
      // bound (a flip pass over each perturbed star took 60% of the pass for no better result)
      if(-b.first <= m_to.rho_perturbation_bound) continue;
      for(int v : T)
        if(m.vertex_alive[v] && perturb(v, RADIUS_EDGE)) done = true;
      if(done) ++changed;
    }
    if(changed == 0) break;
  }
  m_to.rho_pass_min_dihedral = floor0;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_SLIVERS_H
