// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_SURFACE_DOMAIN_H
#define CGAL_LCT_INTERNAL_SURFACE_DOMAIN_H

// Surface working mesh from arrays: validation (indices, degenerate faces, non-manifold edges and
// vertices, orientation), sharp-edge detection, feature curves (chains of feature edges between
// corners; border edges of an open surface are features too) and export.

#include <CGAL/LCT/internal/Triangle_mesh.h>
#include <CGAL/LCT/internal/defaults.h>
#include <CGAL/LCT/Exceptions.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

typedef std::pair<int, int> Edge_key;
inline Edge_key edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

/// validation of a triangle soup meant as a surface; throws Invalid_input_error naming the problem
inline void validate_surface(const std::vector<Vec<3>>& p, const std::vector<std::array<int, 3>>& f)
{
  if(p.empty() || f.empty()) throw Invalid_input_error("empty surface: no vertex or no triangle");
  for(std::size_t i = 0; i < p.size(); ++i)
    if(!p[i].allFinite()) throw Invalid_input_error("vertex " + std::to_string(i) + " has a non-finite coordinate");
  Vec<3> lo = p[0], hi = p[0];
  for(const auto& x : p) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  const double diag = (hi - lo).norm();
  for(std::size_t t = 0; t < f.size(); ++t) {
    for(int k = 0; k < 3; ++k)
      if(f[t][k] < 0 || f[t][k] >= int(p.size()))
        throw Invalid_input_error("face " + std::to_string(t) + " has a vertex index out of range");
    if(f[t][0] == f[t][1] || f[t][1] == f[t][2] || f[t][0] == f[t][2])
      throw Invalid_input_error("face " + std::to_string(t) + " repeats a vertex");
    const double a = (p[f[t][1]] - p[f[t][0]]).cross(p[f[t][2]] - p[f[t][0]]).norm();
    if(!(a > 1e-14 * diag * diag)) throw Invalid_input_error("face " + std::to_string(t) + " is degenerate (zero area)");
  }
}

/// the other ends of each vertex's feature edges
inline std::map<int, std::vector<int>> feature_adjacency(const std::set<Edge_key>& features)
{
  std::map<int, std::vector<int>> adj;
  for(const auto& e : features) { adj[e.first].push_back(e.second); adj[e.second].push_back(e.first); }
  return adj;
}

/// removes, repeatedly, the chains of sharp edges that hang free (an end point with no other
/// feature edge) and have fewer than `min_edges` edges: on scanned or noisy surfaces these are
/// estimation noise, and their fixed end points would pin badly shaped triangles. Border edges
/// (`keep`) are never removed.
inline void prune_dangling_feature_chains(std::set<Edge_key>& features, const std::set<Edge_key>& keep, int min_edges)
{
  if(min_edges <= 1) return;
  for(bool changed = true; changed;) {
    changed = false;
    std::map<int, std::vector<int>> adj = feature_adjacency(features);
    for(const auto& kv : adj) {
      if(kv.second.size() != 1) continue;
      // walk from the free end to the next vertex with another degree than 2
      std::vector<Edge_key> chain;
      int prev = kv.first, cur = kv.second[0];
      chain.push_back(edge_key(prev, cur));
      while(adj[cur].size() == 2 && int(chain.size()) < min_edges) {
        const int nx = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
        prev = cur;
        cur = nx;
        chain.push_back(edge_key(prev, cur));
      }
      if(int(chain.size()) >= min_edges) continue;
      bool border = false;
      for(const auto& e : chain) border = border || keep.count(e);
      if(border) continue;
      for(const auto& e : chain) features.erase(e);
      changed = true;
      break; // adjacency changed
    }
  }
}

/// Hysteresis on the feature chains (as Canny's edge tracing): from each free end of a chain, the
/// chain goes on through the edge, among those `weak` lists at that vertex (detect_feature_edges
/// lists the edges bent by less than the feature angle but by at least a share of it), that turns
/// least from the chain's last edge, if the turn's cosine is above `max_turn_cos` and the edge does
/// not meet another chain's edge at its far end at a wedge whose cosine is above `min_wedge_cos`;
/// repeated until no end goes on. A crease whose dihedral angle
/// varies along it around the feature angle (a scanned or coarsely tessellated rim: the hand's
/// wrist, 41-57 degrees where the feature angle is 60) is then one chain instead of a few pieces
/// that prune_dangling_feature_chains drops; weak edges never start a chain.
inline void extend_feature_chains(const std::vector<Vec<3>>& p, const std::map<int, std::vector<int>>& weak,
                                  std::set<Edge_key>& features, double max_turn_cos, double min_wedge_cos)
{
  for(bool added = true; added;) {
    added = false;
    const std::map<int, std::vector<int>> adj = feature_adjacency(features);
    for(const auto& kv : adj) {
      if(kv.second.size() != 1) continue;
      const int v = kv.first;
      const auto w_it = weak.find(v);
      if(w_it == weak.end()) continue;
      const Vec<3> d = (p[v] - p[kv.second[0]]).normalized();
      int best = -1;
      double best_cos = max_turn_cos;
      for(int w : w_it->second) {
        if(features.count(edge_key(v, w))) continue;
        const double c = d.dot((p[w] - p[v]).normalized());
        if(!(c > best_cos)) continue;
        bool narrow = false;
        const auto a_it = adj.find(w);
        if(a_it != adj.end())
          for(int x : a_it->second) narrow = narrow || (p[v] - p[w]).normalized().dot((p[x] - p[w]).normalized()) > min_wedge_cos;
        if(narrow) continue;
        best_cos = c;
        best = w;
      }
      if(best >= 0) { features.insert(edge_key(v, best)); added = true; }
    }
  }
}

/// edges whose two face normals make an angle of at least `angle_deg` (CGAL's detect_sharp_edges
/// convention), plus border edges; the chains are continued through the weaker creases that carry
/// them on (extend_feature_chains, with the defaults feature_chain_*); free-hanging chains of fewer
/// than `min_dangling_chain` edges are dropped (see prune_dangling_feature_chains)
inline std::set<Edge_key> detect_feature_edges(const std::vector<Vec<3>>& p, const std::vector<std::array<int, 3>>& f,
                                               double angle_deg, int min_dangling_chain = 5)
{
  std::map<Edge_key, std::vector<int>> ef;
  for(int t = 0; t < int(f.size()); ++t)
    for(int k = 0; k < 3; ++k) ef[edge_key(f[t][k], f[t][(k + 1) % 3])].push_back(t);
  auto normal = [&](int t) { return Vec<3>((p[f[t][1]] - p[f[t][0]]).cross(p[f[t][2]] - p[f[t][0]]).normalized()); };
  const double c = std::cos(angle_deg * M_PI / 180.);
  const double c_weak = std::cos(defaults::feature_chain_weak_share * angle_deg * M_PI / 180.);
  std::set<Edge_key> out, border;
  std::map<int, std::vector<int>> weak;
  for(const auto& kv : ef) {
    if(kv.second.size() == 1) { out.insert(kv.first); border.insert(kv.first); continue; }
    if(kv.second.size() != 2 || !(angle_deg > 0 && angle_deg < 180)) continue;
    const double nn = normal(kv.second[0]).dot(normal(kv.second[1]));
    if(nn <= c) {
      out.insert(kv.first);
    } else if(nn <= c_weak) {
      weak[kv.first.first].push_back(kv.first.second);
      weak[kv.first.second].push_back(kv.first.first);
    }
  }
  extend_feature_chains(p, weak, out, std::cos(defaults::feature_chain_turn * M_PI / 180.),
                        std::cos(defaults::feature_chain_wedge * M_PI / 180.));
  prune_dangling_feature_chains(out, border, min_dangling_chain);
  return out;
}

/// Chains feature edges into polylines (`curves`) between corners: vertices with other than two
/// feature edges, or `fixed`; closed loops without a corner become one closed polyline each.
/// `curve_of` receives the curve of every feature edge, `corner` the corner flags per vertex.
inline void chain_feature_curves(const std::vector<Vec<3>>& p, const std::set<Edge_key>& features,
                                 const std::vector<char>& fixed, std::vector<Polyline_curve_3>& curves,
                                 std::map<Edge_key, int>& curve_of, std::vector<char>& corner)
{
  const int nv = int(p.size());
  std::vector<std::vector<int>> fadj(nv);
  for(const auto& e : features) {
    if(e.first < 0 || e.second >= nv) throw Invalid_input_error("constrained edge with a vertex index out of range");
    fadj[e.first].push_back(e.second);
    fadj[e.second].push_back(e.first);
  }
  corner.assign(nv, 0);
  for(int a = 0; a < nv; ++a)
    if(!fadj[a].empty() && (fadj[a].size() != 2 || (a < int(fixed.size()) && fixed[a]))) corner[a] = 1;
  curve_of.clear();
  auto walk = [&](int start, int next) {
    const int id = int(curves.size());
    Polyline_curve_3 c;
    c.pts.push_back(p[start]);
    int prev = start, cur = next;
    curve_of[edge_key(prev, cur)] = id;
    c.pts.push_back(p[cur]);
    while(!corner[cur] && cur != start) {
      const int nx = fadj[cur][0] == prev ? fadj[cur][1] : fadj[cur][0];
      prev = cur;
      cur = nx;
      if(curve_of.count(edge_key(prev, cur))) break;
      curve_of[edge_key(prev, cur)] = id;
      c.pts.push_back(p[cur]);
    }
    curves.push_back(c);
  };
  for(int a = 0; a < nv; ++a)
    if(corner[a])
      for(int b : fadj[a])
        if(!curve_of.count(edge_key(a, b))) walk(a, b);
  for(int a = 0; a < nv; ++a) // closed loops without a corner
    for(int b : fadj[a])
      if(!curve_of.count(edge_key(a, b))) walk(a, b);
}

/// Builds the surface working mesh. `features`: edges that are feature curves (border edges are
/// added); `fixed`: vertices that may not move (corners). Feature edges are chained into curves
/// between corners (vertices with other than two feature edges); vertices inside a chain slide
/// along its polyline.
inline void build_surface_mesh(const std::vector<Vec<3>>& p, const std::vector<std::array<int, 3>>& f,
                               std::set<Edge_key> features, const std::vector<char>& fixed, Triangle_mesh<3>& m)
{
  validate_surface(p, f);
  m = Triangle_mesh<3>();
  const int nv = int(p.size());
  m.point = p;
  m.tensor.assign(nv, Mat<3>::Zero());
  m.kind.assign(nv, FREE_VERTEX);
  m.seg.assign(nv, -1);
  m.vtri.assign(nv, -1);
  for(const auto& t : f) {
    m.v.push_back(t);
    m.n.push_back({{-1, -1, -1}});
    m.eseg.push_back({{-1, -1, -1}});
    m.ref.push_back(0);
    m.alive.push_back(1);
  }
  m.n_live_triangles = f.size();
  m.build_adjacency(); // throws on non-manifold edges and inconsistent orientation
  std::vector<int> incident(nv, 0);
  for(const auto& t : f) for(int k = 0; k < 3; ++k) incident[t[k]]++;
  std::size_t live = 0;
  std::vector<int> star;
  for(int a = 0; a < nv; ++a) {
    if(incident[a] == 0) { m.vtri[a] = -1; m.free_vertices.push_back(a); continue; } // isolated: dropped
    ++live;
    m.star(a, star);
    if(int(star.size()) != incident[a])
      throw Invalid_input_error("non-manifold vertex " + std::to_string(a) + ": its triangles do not form one fan");
  }
  m.n_live_vertices = live;
  // border edges are features
  for(int t = 0; t < int(f.size()); ++t)
    for(int i = 0; i < 3; ++i)
      if(m.n[t][i] < 0) features.insert(edge_key(m.v[t][next3(i)], m.v[t][prev3(i)]));
  std::vector<char> corner;
  std::map<Edge_key, int> curve_of;
  chain_feature_curves(p, features, fixed, m.segments, curve_of, corner);
  for(int t = 0; t < int(f.size()); ++t)
    for(int i = 0; i < 3; ++i) {
      const auto it = curve_of.find(edge_key(m.v[t][next3(i)], m.v[t][prev3(i)]));
      if(it != curve_of.end()) m.eseg[t][i] = it->second;
    }
  m.classify_vertices();
  for(int a = 0; a < nv; ++a)
    if(a < int(fixed.size()) && fixed[a] && m.vertex_alive(a)) { m.kind[a] = CORNER_VERTEX; m.seg[a] = -1; }
}

/// the live mesh as compact arrays; feature edges as index pairs of the output
/// (`slots`: per output vertex, its index in the mesh the optimizer started from, -1 for a vertex
/// inserted since; tracked when `m.origin` was filled (Triangle_mesh::track_origin), else the
/// working-mesh slot)
inline void export_surface_mesh(const Triangle_mesh<3>& m, std::vector<Vec<3>>& pts, std::vector<std::array<int, 3>>& tris,
                                std::vector<Edge_key>* features = nullptr, std::vector<Mat<3>>* tensors = nullptr,
                                std::vector<int>* slots = nullptr)
{
  std::vector<int> id(m.point.size(), -1);
  pts.clear();
  tris.clear();
  if(tensors) tensors->clear();
  if(slots) slots->clear();
  for(int i = 0; i < int(m.point.size()); ++i)
    if(m.vertex_alive(i)) {
      id[i] = int(pts.size());
      pts.push_back(m.point[i]);
      if(tensors) tensors->push_back(m.tensor[i]);
      if(slots) slots->push_back(m.origin.empty() ? i : m.origin[i]);
    }
  for(int t = 0; t < int(m.v.size()); ++t)
    if(m.alive[t]) tris.push_back({{id[m.v[t][0]], id[m.v[t][1]], id[m.v[t][2]]}});
  if(features) {
    features->clear();
    for(int t = 0; t < int(m.v.size()); ++t)
      if(m.alive[t])
        for(int i = 0; i < 3; ++i)
          if(m.eseg[t][i] >= 0) {
            const int a = id[m.v[t][next3(i)]], b = id[m.v[t][prev3(i)]];
            if(m.n[t][i] < 0 || a < b) features->push_back(edge_key(a, b));
          }
  }
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_SURFACE_DOMAIN_H
