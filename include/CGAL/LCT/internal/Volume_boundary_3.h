// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_VOLUME_BOUNDARY_3_H
#define CGAL_LCT_INTERNAL_VOLUME_BOUNDARY_3_H

// The boundary of a volume domain (Section 3.3, "Boundary handling"): a copy of the input closed
// triangle surface split into patches by its feature curves, one CGAL AABB tree per patch
// (Reference_surface) for the projection of surface vertices, and the feature curves as input
// polylines (the same Polyline_curve_3 and feature detection as the surface remesher).

#include <CGAL/LCT/internal/Surface_domain.h>
#include <CGAL/LCT/internal/Surface_geometry.h>
#include <CGAL/LCT/internal/Tet_mesh_3.h>

#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

struct Volume_boundary_3
{
  std::vector<Vec<3>> points;
  std::vector<std::array<int, 3>> faces;
  std::vector<int> face_patch;
  std::vector<std::shared_ptr<Reference_surface>> patches;
  std::vector<Polyline_curve_3> curves;
  std::vector<char> kind; // per input vertex: Tet_vertex_kind
  std::vector<int> ref;   // patch or curve
  std::map<Edge_key, int> edge_curve;
  Vec<3> lo, hi;

  double diagonal() const { return (hi - lo).norm(); }
  double bbox_volume() const { return (hi - lo).prod(); }

  Vec<3> project(int k, int r, const Vec<3>& p) const
  {
    if(k == TET_SURFACE) return patches[r]->project(p);
    if(k == TET_CURVE) return curves[r].project(p);
    return p;
  }
  double distance(int k, int r, const Vec<3>& p) const { return (project(k, r, p) - p).norm(); }
};

/// Builds the boundary from a closed, consistently oriented triangle surface. Sharp edges (normal
/// angle above `feature_angle_deg`) and `extra_features` are feature curves; `fixed` vertices are
/// corners.
/// \throws Invalid_input_error on an empty, open, non-manifold or degenerate surface
inline Volume_boundary_3 build_volume_boundary(const std::vector<Vec<3>>& p, const std::vector<std::array<int, 3>>& f,
                                               double feature_angle_deg, const std::set<Edge_key>& extra_features = {},
                                               const std::vector<char>& fixed = {})
{
  validate_surface(p, f);
  {
    std::map<Edge_key, int> count;
    for(const auto& t : f)
      for(int k = 0; k < 3; ++k) count[edge_key(t[k], t[(k + 1) % 3])]++;
    for(const auto& kv : count)
      if(kv.second == 1)
        throw Invalid_input_error("the boundary surface is open: edge (" + std::to_string(kv.first.first + 1) + ", " +
                                  std::to_string(kv.first.second + 1) + ") has only one triangle; a volume needs a closed surface");
  }
  Volume_boundary_3 b;
  b.points = p;
  b.faces = f;
  std::set<Edge_key> features = detect_feature_edges(p, f, feature_angle_deg);
  features.insert(extra_features.begin(), extra_features.end());
  Triangle_mesh<3> m;
  build_surface_mesh(p, f, features, fixed, m); // throws on non-manifold / inconsistent orientation
  b.curves = m.segments;
  // patches: faces connected across non-feature edges
  const int nf = int(f.size());
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  for(int t = 0; t < nf; ++t)
    for(int i = 0; i < 3; ++i)
      if(m.n[t][i] >= 0 && m.eseg[t][i] < 0) parent[find(t)] = find(m.n[t][i]);
  std::map<int, int> patch_id;
  b.face_patch.resize(nf);
  for(int t = 0; t < nf; ++t) {
    const int r = find(t);
    if(!patch_id.count(r)) patch_id[r] = int(patch_id.size());
    b.face_patch[t] = patch_id[r];
  }
  std::vector<std::vector<std::array<int, 3>>> pf(patch_id.size());
  for(int t = 0; t < nf; ++t) pf[b.face_patch[t]].push_back(f[t]);
  for(auto& faces : pf) b.patches.push_back(std::make_shared<Reference_surface>(p, faces));
  // vertex classes
  const int nv = int(p.size());
  b.kind.assign(nv, TET_SURFACE);
  b.ref.assign(nv, -1);
  for(int t = 0; t < nf; ++t)
    for(int k = 0; k < 3; ++k) b.ref[f[t][k]] = b.face_patch[t];
  for(int v = 0; v < nv; ++v) {
    if(m.kind[v] == SEGMENT_VERTEX) { b.kind[v] = TET_CURVE; b.ref[v] = m.seg[v]; }
    else if(m.kind[v] == CORNER_VERTEX) { b.kind[v] = TET_CORNER; b.ref[v] = -1; }
    else if(b.ref[v] < 0) { b.kind[v] = TET_INTERIOR; } // isolated vertex (not on the surface)
  }
  for(int t = 0; t < nf; ++t)
    for(int i = 0; i < 3; ++i)
      if(m.eseg[t][i] >= 0) b.edge_curve[edge_key(f[t][(i + 1) % 3], f[t][(i + 2) % 3])] = m.eseg[t][i];
  b.lo = b.hi = p[0];
  for(const auto& x : p) { b.lo = b.lo.cwiseMin(x); b.hi = b.hi.cwiseMax(x); }
  return b;
}

/// The surface of the box [lo, hi] as triangles, `n` segments per box edge (outward orientation)
inline void box_surface(const Vec<3>& lo, const Vec<3>& hi, int n, std::vector<Vec<3>>& pts,
                        std::vector<std::array<int, 3>>& tris)
{
  if(!(lo.array() < hi.array()).all() || !lo.allFinite() || !hi.allFinite())
    throw Invalid_input_error("empty box: every lower bound must be below its upper bound");
  pts.clear();
  tris.clear();
  std::map<std::array<long, 3>, int> id;
  auto vertex = [&](int i, int j, int k) {
    const std::array<long, 3> key = {{i, j, k}};
    const auto it = id.find(key);
    if(it != id.end()) return it->second;
    const Vec<3> x(lo[0] + (hi[0] - lo[0]) * i / n, lo[1] + (hi[1] - lo[1]) * j / n, lo[2] + (hi[2] - lo[2]) * k / n);
    id[key] = int(pts.size());
    pts.push_back(x);
    return int(pts.size()) - 1;
  };
  // face with fixed axis `ax` at side s (0 or n); u, v the other axes in right-handed order
  for(int ax = 0; ax < 3; ++ax)
    for(int s = 0; s <= n; s += n) {
      const int u = (ax + 1) % 3, v = (ax + 2) % 3;
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j) {
          auto g = [&](int a, int c) {
            int idx[3];
            idx[ax] = s; idx[u] = a; idx[v] = c;
            return vertex(idx[0], idx[1], idx[2]);
          };
          const int p00 = g(i, j), p10 = g(i + 1, j), p11 = g(i + 1, j + 1), p01 = g(i, j + 1);
          // (u, v, ax) is right-handed: counter-clockwise in (u, v) faces +ax
          if(s == n) { tris.push_back({{p00, p10, p11}}); tris.push_back({{p00, p11, p01}}); }
          else { tris.push_back({{p00, p11, p10}}); tris.push_back({{p00, p01, p11}}); }
        }
    }
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_VOLUME_BOUNDARY_3_H
