// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_SPLIT_COLLAPSE_H
#define CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_SPLIT_COLLAPSE_H

// Tet_optimizer_3: the metric split and collapse of the edge-length regularisation (Section 3.4):
// one split or collapse at a time, called by the driver's passes and the post-passes.
// Included by Tet_optimizer_3.h.

#include <CGAL/LCT/internal/Tet_optimizer_3.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// the class, constraint and position of the midpoint of edge (a, b)
template <typename MetricField>
void Tet_optimizer_3<MetricField>::midpoint_class(int a, int b, int& k, int& r, Point& p) const
{
  const Tet_mesh_3& m = m_mesh;
  p = 0.5 * (m.point[a] + m.point[b]);
  r = m.edge_curve(a, b);
  if(r >= 0) { k = TET_CURVE; p = m_b.project_curve(r, p); return; }
  r = m.edge_patch(a, b);
  if(r >= 0) { k = TET_SURFACE; p = m_b.project_surface(r, p); return; }
  k = TET_INTERIOR;
}

template <typename MetricField>
bool Tet_optimizer_3<MetricField>::split_edge(int a, int b)
{
  Tet_mesh_3& m = m_mesh;
  if(!m.edge_exists(a, b)) return false;
  int k, r;
  Point p;
  midpoint_class(a, b, k, r, p);
  if(m_opt.protect_constraints && k == TET_CURVE) return false;
  const Tensor Mp = metric_at(p);
  m.tets_of_edge(a, b, m_tmp);
  for(int t : m_tmp) {
    for(int side = 0; side < 2; ++side) {
      Simplex_points<3> P = m.points(m.tet[t]);
      for(int i = 0; i < 4; ++i) if(m.tet[t][i] == (side ? a : b)) P[i] = p;
      if(!(signed_volume<3>(P) > m_floor)) return false;
    }
  }
  const int v = m.split_edge(a, b, p, Mp, k, r);
  this->wake(v); this->wake(a); this->wake(b);
  return true;
}

/// how far the boundary face (p0, p1, p2) is from its patch: the largest distance of its centre
/// and its three edge midpoints (the patch is piecewise linear: a short edge across one of its
/// creases can sag more than the longest). `edge`: the edge to split, from p[k] to p[k + 1]: the
/// one with the farthest midpoint, or the longest when the centre is the farthest
template <typename MetricField>
double Tet_optimizer_3<MetricField>::face_deviation(int patch, const Point& p0, const Point& p1, const Point& p2,
                                                    int* edge) const
{
  const Point* p[3] = {&p0, &p1, &p2};
  int longest = 0, farthest = 0;
  double lmax = -1., dmax = -1.;
  for(int k = 0; k < 3; ++k) {
    const Point& x = *p[k];
    const Point& y = *p[(k + 1) % 3];
    const double l = (x - y).squaredNorm();
    if(l > lmax) { lmax = l; longest = k; }
    const double d = m_b.distance(TET_SURFACE, patch, Point(0.5 * (x + y)));
    if(d > dmax) { dmax = d; farthest = k; }
  }
  const double dc = m_b.distance(TET_SURFACE, patch, Point((p0 + p1 + p2) / 3.));
  if(edge) *edge = dmax >= dc ? farthest : longest;
  return std::max(dmax, dc);
}

/// geometric error control of the boundary (as the surfaces' error control, Section 3.4): every
/// boundary face whose centre or an edge's midpoint is farther than the boundary tolerance
/// from its patch gets an edge split (face_deviation's; the midpoint projected onto the patch),
/// farthest first.
/// Only the faces with a vertex moved or re-linked since the previous scan are measured.
/// Piecewise-linear boundaries only (not with a MeshDomain_3's projector).
template <typename MetricField>
std::size_t Tet_optimizer_3<MetricField>::error_split_pass()
{
  Tet_mesh_3& m = m_mesh;
  // piecewise-linear boundaries only: with a MeshDomain_3 (surface_projector) the boundary keeps
  // the resolution make_mesh_3 gave it (its facet_distance); refining it there left slivers at
  // the curves where a sphere meets an interface (test ComplexWithTwoSubdomainsKeepsItsInterface)
  if(!(m_tol > 0) || !m_opt.refine || m_b.surface_projector) return 0;
  m_error_changed.resize(m.point.size(), 1);
  std::vector<std::pair<double, std::pair<int, int>>> cand;
  for(const auto& f : m.boundary_face) {
    const int* v = f.first.v;
    if(!m_error_changed[v[0]] && !m_error_changed[v[1]] && !m_error_changed[v[2]]) continue;
    int e;
    const double d = face_deviation(f.second, m.point[v[0]], m.point[v[1]], m.point[v[2]], &e);
    const int a = v[e], b = v[(e + 1) % 3];
    if(d > m_tol) cand.push_back({-d, {std::min(a, b), std::max(a, b)}});
  }
  std::fill(m_error_changed.begin(), m_error_changed.end(), 0);
  std::sort(cand.begin(), cand.end());
  std::size_t n = 0;
  for(const auto& c : cand) {
    if(time_is_up()) break;
    if(split_edge(c.second.first, c.second.second)) ++n;
  }
  m_stats.splits += n;
  return n;
}

/// may vertex r be removed by collapsing it into k along edge (r, k)?
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::collapse_allowed(int r, int k) const
{
  const Tet_mesh_3& m = m_mesh;
  switch(m.kind[r]) {
  case TET_CORNER: return false;
  case TET_CURVE: return !m_opt.protect_constraints && m.edge_curve(r, k) == m.ref[r];
  case TET_SURFACE: return m.edge_patch(r, k) == m.ref[r];
  default: return true;
  }
}

/// checks the star of v (removed or kept) without the tets of edge (v, other), with v at
/// target; lowers q_new to their smallest quality (mean ratio or dihedral)
template <typename MetricField>
bool Tet_optimizer_3<MetricField>::collapsed_star_ok(int v, int other, const Point& target, const Tensor& Mt, Criterion c,
                                                  double& q_new, bool check_lengths) const
{
  const Tet_mesh_3& m = m_mesh;
  const double Lmax = m_opt.edge_length_ratio * m_opt.target_edge_length;
  for(int t : m.inc[v]) {
    const Tet& T = m.tet[t];
    if(Tet_mesh_3::has(T, other)) continue;
    Simplex_points<3> P = m.points(T);
    Tensor H = Tensor::Zero();
    for(int i = 0; i < 4; ++i) {
      if(T[i] == v) { P[i] = target; H += Mt; }
      else {
        H += m.tensor[T[i]];
        if(check_lengths && metric_length<3>(target, m.point[T[i]], Mt, m.tensor[T[i]]) > Lmax) return false;
      }
    }
    H /= 4.;
    if(!(signed_volume<3>(P) > m_floor)) return false;
    q_new = std::min(q_new, c == ENERGY ? tetrahedron_mean_ratio(P, H) : shape_quality(P, H, c));
    // a new boundary face must stay within the tolerance of its patch
    if(m.kind[v] != TET_INTERIOR)
      for(int k = 0; k < 4; ++k) {
        const Tet_face_key f(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]);
        if(!f.has(v)) continue;
        const int p = m.face_patch(f.v[0], f.v[1], f.v[2]);
        if(p < 0) continue;
        Point q[3];
        for(int i = 0; i < 3; ++i) q[i] = f.v[i] == v ? target : m.point[f.v[i]];
        if(face_deviation(p, q[0], q[1], q[2]) > m_tol) return false;
      }
  }
  return true;
}

template <typename MetricField>
bool Tet_optimizer_3<MetricField>::try_collapse(int a, int b, const Point& target, Criterion c)
{
  Tet_mesh_3& m = m_mesh;
  if(!m.collapse_is_topologically_valid(a, b)) return false;
  const Tensor Mt = metric_at(target);
  double q_old = c == ENERGY ? 1. : 180., q_new = q_old;
  for(int v : {a, b})
    for(int t : m.inc[v])
      q_old = std::min(q_old, criterion_quality(m.tet[t], c));
  if(!collapsed_star_ok(a, b, target, Mt, c, q_new, c == ENERGY)) return false;
  if(target != m.point[b] && !collapsed_star_ok(b, a, target, Mt, c, q_new, c == ENERGY)) return false;
  if(c == ENERGY) {
    if(quality_guard_rejects(q_new, q_old, m_opt.quality_guard)) return false;
  } else if(!(q_new > q_old + 1e-9)) return false;
  m.collapse(a, b, target, Mt);
  this->wake(b);
  m.neighbors(b, m_nbrs);
  for(int x : m_nbrs) this->wake(x);
  return true;
}

template <typename MetricField>
bool Tet_optimizer_3<MetricField>::collapse_edge(int a, int b, Criterion c)
{
  Tet_mesh_3& m = m_mesh;
  if(!m.vertex_alive[a] || !m.vertex_alive[b] || !m.edge_exists(a, b)) return false;
  if(m.kind[a] == TET_INTERIOR && m.kind[b] == TET_INTERIOR && try_collapse(a, b, 0.5 * (m.point[a] + m.point[b]), c))
    return true;
  if(collapse_allowed(a, b) && try_collapse(a, b, m.point[b], c)) return true;
  if(collapse_allowed(b, a) && try_collapse(b, a, m.point[a], c)) return true;
  return false;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_SPLIT_COLLAPSE_H
