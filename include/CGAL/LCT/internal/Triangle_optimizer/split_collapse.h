// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_SPLIT_COLLAPSE_H
#define CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_SPLIT_COLLAPSE_H

// Triangle_optimizer: the metric split and collapse of the edge-length regularisation (Section 3.4): one
// split or collapse at a time, called by the driver's passes (Alternating_driver.h).
// Included by Triangle_optimizer.h.

#include <CGAL/LCT/internal/Triangle_optimizer.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// find a triangle t and index i such that the edge opposite v[t][i] is (a, b)
template <typename Geometry>
bool Triangle_optimizer<Geometry>::find_edge(int a, int b, int& t_out, int& i_out)
{
  if(!m_mesh.vertex_alive(a) || !m_mesh.vertex_alive(b)) return false;
  m_mesh.star(a, m_star);
  for(int t : m_star) {
    const int ia = m_mesh.index_in(t, a);
    if(m_mesh.v[t][next3(ia)] == b) { t_out = t; i_out = prev3(ia); return true; }
    if(m_mesh.v[t][prev3(ia)] == b) { t_out = t; i_out = next3(ia); return true; }
  }
  return false;
}

/// one split of the split pass: edge (a, b) at its midpoint, projected onto its constraint or
/// the domain, unless protected (constraints, a frozen border) or invalid
template <typename Geometry>
bool Triangle_optimizer<Geometry>::split_edge(int a, int b)
{
  Mesh& m = m_mesh;
  int t, i;
  if(!find_edge(a, b, t, i)) return false;
  if(m_opt.protect_constraints && m.eseg[t][i] >= 0) return false;
  if(m_opt.freeze_border && m.n[t][i] < 0) return false;
  Point p = 0.5 * (m.point[a] + m.point[b]);
  if(m.eseg[t][i] >= 0) p = m.segments[m.eseg[t][i]].project(p);
  else p = m_geom.project_free(p);
  const Tensor Mp = metric_at(p);
  if constexpr(Geometry::checks_splits)
    if(!split_is_valid(t, i, p, Mp)) return false;
  const int nv = m.split_edge(t, i, p, Mp);
  if(nv < int(m_error_vertex.size())) m_error_vertex[nv] = 0; // a reused slot
  this->wake(nv); this->wake(a); this->wake(b);
  m_moved.push_back(nv); // its star holds every changed triangle
  return true;
}

/// For a collapse of `removed` into `kept` at `target` (tensor Mt): checks the triangles of the
/// star of `v` (removed or kept) that do not contain the other end point, as they will be with
/// v at target: orientation above the area floor, no new edge longer than beta L (which also
/// prevents split/collapse cycles); lowers q_new to their smallest quality.
template <typename Geometry>
bool Triangle_optimizer<Geometry>::collapsed_star_is_valid(int v, int other, const Point& target, const Tensor& Mt,
                                                               double& q_new, const Vec<3>& n0)
{
  Mesh& m = m_mesh;
  const double Lmax = m_opt.edge_length_ratio * m_opt.target_edge_length;
  m.star(v, m_star2);
  for(int t : m_star2) {
    if(m.index_in(t, other) >= 0) continue;
    const int iv = m.index_in(t, v);
    const int x = m.v[t][next3(iv)], y = m.v[t][prev3(iv)];
    const Local_triangle L = local(target, Mt, x, y);
    if(!(signed_volume<2>(L.P) > m_area_floor)) return false;
    q_new = std::min(q_new, triangle_quality(L.P, L.H));
    if(metric_length<N>(target, m.point[x], Mt, m.tensor[x]) > Lmax ||
       metric_length<N>(target, m.point[y], Mt, m.tensor[y]) > Lmax) return false;
    if(!m_geom.fold_free(target, m.point[x], m.point[y], n0)) return false;
    if(!m_geom.collapse_keeps_error(target, m.point[x], m.point[y])) return false;
  }
  return true;
}

/// try to collapse vertex `a` into vertex `b` (b kept at `target`); checks everything
template <typename Geometry>
bool Triangle_optimizer<Geometry>::try_collapse(int a, int b, const Point& target, bool raise_min)
{
  Mesh& m = m_mesh;
  if(!m.collapse_is_topologically_valid(a, b, m_star, m_nbrs, m_nbrs2)) return false;
  const Tensor Mt = metric_at(target);
  double q_old = 1., q_new = 1., q_changed = 1.;
  Vec<3> n0 = Vec<3>::Zero();
  for(int v : {a, b}) {
    m.star(v, m_star);
    const bool changes = v == a || target != m.point[b];
    for(int t : m_star) {
      const double q = quality(t);
      q_old = std::min(q_old, q);
      if(changes) q_changed = std::min(q_changed, q);
    }
    n0 += star_normal(m_star);
  }
  if(!collapsed_star_is_valid(a, b, target, Mt, q_new, n0)) return false;
  if(target != m.point[b] && !collapsed_star_is_valid(b, a, target, Mt, q_new, n0)) return false;
  if(quality_guard_rejects(q_new, q_old, m_opt.quality_guard)) return false;
  if(raise_min && !(q_new > q_changed + 1e-9)) return false;
  if(m_geom.has_error_control()) {
    // the removed point(s) must stay within the tolerance of the new fan (otherwise the collapse
    // undoes an error split, and the two passes cycle)
    std::vector<std::array<Point, 3>> fan;
    for(int v : {a, b}) {
      const int other = v == a ? b : a;
      m.star(v, m_star2);
      for(int t : m_star2) {
        if(m.index_in(t, other) >= 0) continue;
        const int iv = m.index_in(t, v);
        fan.push_back({{target, m.point[m.v[t][next3(iv)]], m.point[m.v[t][prev3(iv)]]}});
      }
    }
    if(!m_geom.covered_by(m.point[a], fan)) return false;
    if(target != m.point[b] && !m_geom.covered_by(m.point[b], fan)) return false;
  }
  m.collapse(a, b, target, Mt);
  this->wake(b);
  m_moved.push_back(b); // its star holds every changed triangle
  m.neighbors(b, m_star, m_nbrs);
  for(int x : m_nbrs) this->wake(x);
  return true;
}

/// one collapse of the collapse pass (edge (a, b) exists and is shorter than L / beta): the
/// candidate (removed, kept, position) triples in turn, the midpoint first for two free vertices
template <typename Geometry>
bool Triangle_optimizer<Geometry>::collapse_edge(int a, int b, bool raise_min)
{
  Mesh& m = m_mesh;
  int t, i;
  if(!find_edge(a, b, t, i)) return false;
  const bool constrained = m.eseg[t][i] >= 0;
  if(constrained && m_opt.protect_constraints) return false;
  auto allowed = [&](int r) {
    if(m.kind[r] == CORNER_VERTEX || is_error_vertex(r)) return false;
    if(m.kind[r] == SEGMENT_VERTEX) return constrained && m.eseg[t][i] == m.seg[r];
    return true; // free vertex (interior)
  };
  bool done = false;
  if(m.kind[a] == FREE_VERTEX && m.kind[b] == FREE_VERTEX && !is_error_vertex(a) && !is_error_vertex(b))
    done = try_collapse(a, b, m_geom.project_free(Point(0.5 * (m.point[a] + m.point[b]))), raise_min);
  if(!done && allowed(a)) done = try_collapse(a, b, m.point[b], raise_min);
  if(!done && allowed(b)) done = try_collapse(b, a, m.point[a], raise_min);
  return done;
}

/// a split of edge (t, i) at p (projected on the domain) keeps every new triangle valid
template <typename Geometry>
bool Triangle_optimizer<Geometry>::split_is_valid(int t, int i, const Point& p, const Tensor& Mp) const
{
  const Mesh& m = m_mesh;
  const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
  auto ok = [&](int x, int y, int parent) {
    const Local_triangle L = local(p, Mp, x, y);
    return signed_volume<2>(L.P) > m_area_floor && m_geom.fold_free(p, m.point[x], m.point[y], normal(parent));
  };
  if(!ok(m.v[t][i], b, t) || !ok(c, m.v[t][i], t)) return false;
  const int t2 = m.n[t][i];
  if(t2 >= 0) {
    const int d = m.v[t2][m.neighbor_index(t2, t)];
    if(!ok(d, c, t2) || !ok(b, d, t2)) return false;
  }
  return true;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_SPLIT_COLLAPSE_H
