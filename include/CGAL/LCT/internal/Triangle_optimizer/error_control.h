// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_ERROR_CONTROL_H
#define CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_ERROR_CONTROL_H

// Triangle_optimizer: the geometric error control of surfaces (Section 3.4): splits where the mesh is farther
// than the tolerance from the reference, in both directions.
// Included by Triangle_optimizer.h.

#include <CGAL/LCT/internal/Triangle_optimizer.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// geometric error control (Section 3.4, surfaces): splits every edge whose midpoint and every
/// triangle whose centre is farther than the tolerance from the reference, inserting the
/// projected point (kept only if no triangle degenerates or folds)
template <typename Geometry>
std::size_t Triangle_optimizer<Geometry>::error_split_pass()
{
  Mesh& m = m_mesh;
  if(!m_geom.has_error_control()) return 0;
  std::size_t ns = 0;
  std::vector<std::pair<int, int>> edges;
  const double tol2 = m_geom.absolute_tolerance() * m_geom.absolute_tolerance();
  // only the triangles with a vertex changed since the previous scan can have a new error
  m_changed.resize(m.point.size(), 1);
  std::vector<char> scan(m.v.size(), 0);
  for(int t = 0; t < int(m.v.size()); ++t)
    if(m.alive[t] && (m_changed[m.v[t][0]] || m_changed[m.v[t][1]] || m_changed[m.v[t][2]])) scan[t] = 1;
  std::fill(m_changed.begin(), m_changed.end(), 0);
  for(int t = 0; t < int(m.v.size()); ++t)
    if(scan[t])
      for(int i = 0; i < 3; ++i) {
        const int a = m.v[t][next3(i)], b = m.v[t][prev3(i)];
        if(m.n[t][i] >= 0 && a > b) continue;
        const Point mid = 0.5 * (m.point[a] + m.point[b]);
        if(m.eseg[t][i] >= 0) {
          // a feature edge: its chord must stay within the tolerance of its curve (otherwise
          // the centres of the triangles beside it are beyond the tolerance, and face splits
          // cannot bring them back)
          const Point q = m.segments[m.eseg[t][i]].project(mid);
          if((q - mid).squaredNorm() > tol2) edges.emplace_back(a, b);
        } else if(m_geom.beyond_tolerance(mid)) {
          edges.emplace_back(a, b);
        }
      }
  for(const auto& e : edges) {
    if(time_is_up()) break;
    int t, i;
    if(!find_edge(e.first, e.second, t, i)) continue;
    const Point mid = 0.5 * (m.point[e.first] + m.point[e.second]);
    const Point p = m.eseg[t][i] >= 0 ? Point(m.segments[m.eseg[t][i]].project(mid)) : m_geom.project_free(mid);
    if(!error_edge_split(t, i, p)) continue;
    this->wake(e.first); this->wake(e.second);
    ++ns;
  }
  const int nt = int(scan.size());
  for(int t = 0; t < nt; ++t) {
    if(!scan[t] || !m.alive[t] || time_is_up()) continue;
    const Point c = (m.point[m.v[t][0]] + m.point[m.v[t][1]] + m.point[m.v[t][2]]) / 3.;
    if(!m_geom.beyond_tolerance(c)) continue;
    if(error_face_split(t, m_geom.project_free(c))) ++ns;
  }
  // the other direction: reference vertices farther than the tolerance from the mesh are
  // inserted (into the closest triangle, or on its closest side), at most one per triangle
  const auto uncovered = m_geom.reference_points_beyond_tolerance(m);
  if(!uncovered.empty()) {
    std::vector<char> touched(m.v.size(), 0);
    for(const auto& u : uncovered) {
      if(time_is_up()) break;
      if(u.t >= int(touched.size()) || touched[u.t] || !m.alive[u.t]) continue;
      const int t = u.t;
      int t2 = -1;
      if(u.edge >= 0) {
        if(m.eseg[t][u.edge] >= 0) continue; // a feature edge: its own chord test above
        t2 = m.n[t][u.edge];
        if(t2 >= 0 && touched[t2]) continue;
        if(error_edge_split(t, u.edge, u.point)) {
          touched[t] = 1;
          if(t2 >= 0) touched[t2] = 1;
          ++ns;
        } else if(error_fallback_split(t, touched)) {
          touched[t] = 1;
          ++ns;
        }
      } else {
        touched[t] = 1;
        if(error_face_split(t, u.point) || error_fallback_split(t, touched)) ++ns;
      }
      // the changed triangles (the new vertex's star) are not split again in this pass
      touched.resize(m.v.size(), 1);
      if(!m_moved.empty() && m_moved.back() >= 0 && m.vertex_alive(m_moved.back())) {
        m.star(m_moved.back(), m_star);
        for(int x : m_star) touched[x] = 1;
      }
    }
  }
  m_stats.splits += ns;
  return ns;
}

/// When the reference point farthest from triangle t cannot be inserted (a new triangle would
/// fold: the point is at the bottom of a narrow dent the triangle bridges), t's longest side that
/// is not a feature edge is split at its midpoint projected onto the reference instead, so that
/// the next scans find smaller triangles there, into which the point fits. Without this a dent
/// narrower than the triangles could stay bridged (SurfaceRemeshing_.ErrorControlFindsADent...
/// ended 35 tolerances away from it with the mesh renumbered, issue 15).
template <typename Geometry>
bool Triangle_optimizer<Geometry>::error_fallback_split(int t, std::vector<char>& touched)
{
  Mesh& m = m_mesh;
  int best = -1;
  double longest = 0.;
  for(int i = 0; i < 3; ++i) {
    if(m.eseg[t][i] >= 0) continue;
    const int t2 = m.n[t][i];
    if(t2 >= 0 && t2 < int(touched.size()) && touched[t2]) continue;
    const double l = (m.point[m.v[t][next3(i)]] - m.point[m.v[t][prev3(i)]]).squaredNorm();
    if(l > longest) { longest = l; best = i; }
  }
  if(best < 0) return false;
  const int t2 = m.n[t][best];
  const Point mid = 0.5 * (m.point[m.v[t][next3(best)]] + m.point[m.v[t][prev3(best)]]);
  if(!error_edge_split(t, best, m_geom.project_free(mid))) return false;
  if(t2 >= 0 && t2 < int(touched.size())) touched[t2] = 1;
  return true;
}

/// inserts p (on the reference, or on the curve of a feature edge) into side i of triangle t
/// if the split is valid
template <typename Geometry>
bool Triangle_optimizer<Geometry>::error_edge_split(int t, int i, const Point& p)
{
  const Tensor Mp = metric_at(p);
  if(!split_is_valid(t, i, p, Mp)) return false;
  const int nv = m_mesh.split_edge(t, i, p, Mp);
  mark_error_vertex(nv);
  this->wake(nv);
  m_moved.push_back(nv);
  return true;
}

/// inserts p (on the reference) into triangle t if no new triangle degenerates or folds
template <typename Geometry>
bool Triangle_optimizer<Geometry>::error_face_split(int t, const Point& p)
{
  Mesh& m = m_mesh;
  const Tensor Mp = metric_at(p);
  for(int i = 0; i < 3; ++i) {
    const int x = m.v[t][i], y = m.v[t][next3(i)];
    const Local_triangle L = local(p, Mp, x, y);
    if(!(signed_volume<2>(L.P) > m_area_floor && m_geom.fold_free(p, m.point[x], m.point[y], normal(t)))) return false;
  }
  const int nv = m.split_face(t, p, Mp);
  mark_error_vertex(nv);
  this->wake(nv);
  m_moved.push_back(nv);
  return true;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_ERROR_CONTROL_H
