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
// When the true surface is known (a Mesh_3 domain, internal/Mesh_domain_projection_3.h), the
// projectors `surface_projector` / `curve_projector` replace the projection onto these copies.

#include <CGAL/LCT/internal/Surface_domain.h>
#include <CGAL/LCT/internal/Surface_geometry.h>
#include <CGAL/LCT/internal/Tet_mesh_3.h>

#include <functional>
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
  /// when set: the projection onto the true surface of patch r / curve r (overrides the copies)
  std::function<Vec<3>(int, const Vec<3>&)> surface_projector, curve_projector;

  double diagonal() const { return (hi - lo).norm(); }
  double bbox_volume() const { return (hi - lo).prod(); }

  Vec<3> project_surface(int r, const Vec<3>& p) const { return surface_projector ? surface_projector(r, p) : patches[r]->project(p); }
  Vec<3> project_curve(int r, const Vec<3>& p) const { return curve_projector ? curve_projector(r, p) : curves[r].project(p); }
  Vec<3> project(int k, int r, const Vec<3>& p) const
  {
    if(k == TET_SURFACE) return project_surface(r, p);
    if(k == TET_CURVE) return project_curve(r, p);
    return p;
  }
  double distance(int k, int r, const Vec<3>& p) const { return (project(k, r, p) - p).norm(); }
};

/// the classes of `nf` faces joined by the pairs `joins` (union-find), numbered 0, 1, ... in the
/// order of their first face; returns their number
inline int face_classes(int nf, const std::vector<std::pair<int, int>>& joins, std::vector<int>& face_class)
{
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  for(const auto& j : joins) parent[find(j.first)] = find(j.second);
  std::map<int, int> id;
  face_class.resize(nf);
  for(int t = 0; t < nf; ++t) {
    const int r = find(t);
    if(!id.count(r)) id[r] = int(id.size());
    face_class[t] = id[r];
  }
  return int(id.size());
}

/// the bounding box, the AABB tree of every patch (b.faces, b.face_patch set)
inline void finish_volume_boundary(Volume_boundary_3& b, int n_patches)
{
  std::vector<std::vector<std::array<int, 3>>> pf(n_patches);
  for(std::size_t t = 0; t < b.faces.size(); ++t) pf[b.face_patch[t]].push_back(b.faces[t]);
  for(auto& faces : pf) b.patches.push_back(std::make_shared<Reference_surface>(b.points, faces));
  b.lo = b.hi = b.points[0];
  for(const auto& x : b.points) { b.lo = b.lo.cwiseMin(x); b.hi = b.hi.cwiseMax(x); }
}

/// The boundary of a complex with internal interfaces: the outer faces and the interface faces
/// between subdomains, a surface with non-manifold edges (three or more triangles: where an
/// interface meets the outer boundary or another interface), which are feature edges. Interface
/// faces may have either orientation: the sharp-edge test compares the normals of two triangles
/// as seen from their common edge. A vertex on two patches without a feature edge is a corner.
inline Volume_boundary_3 build_volume_complex_boundary(const std::vector<Vec<3>>& p, const std::vector<std::array<int, 3>>& f,
                                                       const std::map<Edge_key, std::vector<int>>& edge_faces,
                                                       double feature_angle_deg, const std::set<Edge_key>& extra_features,
                                                       const std::vector<char>& fixed)
{
  Volume_boundary_3 b;
  b.points = p;
  b.faces = f;
  const int nf = int(f.size()), nv = int(p.size());
  auto normal = [&](int t) { return Vec<3>((p[f[t][1]] - p[f[t][0]]).cross(p[f[t][2]] - p[f[t][0]]).normalized()); };
  // does face t run along edge (a, b) from a to b?
  auto forward = [&](int t, int a, int c) {
    for(int k = 0; k < 3; ++k) if(f[t][k] == a && f[t][(k + 1) % 3] == c) return true;
    return false;
  };
  const double cos_bound = std::cos(feature_angle_deg * M_PI / 180.);
  std::set<Edge_key> features, non_manifold;
  for(const auto& kv : edge_faces) {
    if(kv.second.size() > 2) { non_manifold.insert(kv.first); continue; }
    if(!(feature_angle_deg > 0 && feature_angle_deg < 180)) continue;
    const int t0 = kv.second[0], t1 = kv.second[1];
    // consistently oriented across the edge: the two triangles run along it in opposite directions
    const bool same = forward(t0, kv.first.first, kv.first.second) != forward(t1, kv.first.first, kv.first.second);
    if((same ? 1. : -1.) * normal(t0).dot(normal(t1)) <= cos_bound) features.insert(kv.first);
  }
  prune_dangling_feature_chains(features, non_manifold, 5);
  features.insert(non_manifold.begin(), non_manifold.end());
  features.insert(extra_features.begin(), extra_features.end());
  std::map<Edge_key, int> curve_of;
  std::vector<char> corner;
  chain_feature_curves(p, features, fixed, b.curves, curve_of, corner);
  // patches: faces connected across the edges of two triangles that are not features
  std::vector<std::pair<int, int>> joins;
  for(const auto& kv : edge_faces)
    if(kv.second.size() == 2 && !curve_of.count(kv.first)) joins.emplace_back(kv.second[0], kv.second[1]);
  const int n_patches = face_classes(nf, joins, b.face_patch);
  // vertex classes: on one curve (two feature edges of it), a corner, or on one patch
  std::vector<std::vector<int>> curves_at(nv), patches_at(nv);
  for(const auto& e : curve_of) {
    curves_at[e.first.first].push_back(e.second);
    curves_at[e.first.second].push_back(e.second);
  }
  for(int t = 0; t < nf; ++t)
    for(int k = 0; k < 3; ++k) {
      auto& l = patches_at[f[t][k]];
      if(std::find(l.begin(), l.end(), b.face_patch[t]) == l.end()) l.push_back(b.face_patch[t]);
    }
  b.kind.assign(nv, TET_INTERIOR);
  b.ref.assign(nv, -1);
  for(int v = 0; v < nv; ++v) {
    const bool is_fixed = v < int(fixed.size()) && fixed[v];
    if(!curves_at[v].empty()) {
      if(!is_fixed && curves_at[v].size() == 2 && curves_at[v][0] == curves_at[v][1]) { b.kind[v] = TET_CURVE; b.ref[v] = curves_at[v][0]; }
      else b.kind[v] = TET_CORNER;
    } else if(patches_at[v].size() > 1 || (is_fixed && !patches_at[v].empty())) {
      b.kind[v] = TET_CORNER;
    } else if(patches_at[v].size() == 1) {
      b.kind[v] = TET_SURFACE;
      b.ref[v] = patches_at[v][0];
    }
  }
  b.edge_curve = curve_of;
  finish_volume_boundary(b, n_patches);
  return b;
}

/// Builds the boundary from a closed, consistently oriented triangle surface. Sharp edges (normal
/// angle above `feature_angle_deg`) and `extra_features` are feature curves; `fixed` vertices are
/// corners. With `internal_interfaces`, edges of three or more triangles are accepted (the outer
/// boundary and the interfaces of a multi-domain complex, see build_volume_complex_boundary()).
/// \throws Invalid_input_error on an empty, open, non-manifold or degenerate surface
inline Volume_boundary_3 build_volume_boundary(const std::vector<Vec<3>>& p, const std::vector<std::array<int, 3>>& f,
                                               double feature_angle_deg, const std::set<Edge_key>& extra_features = {},
                                               const std::vector<char>& fixed = {}, bool internal_interfaces = false)
{
  validate_surface(p, f);
  {
    std::map<Edge_key, std::vector<int>> edge_faces;
    for(int t = 0; t < int(f.size()); ++t)
      for(int k = 0; k < 3; ++k) edge_faces[edge_key(f[t][k], f[t][(k + 1) % 3])].push_back(t);
    bool non_manifold = false;
    for(const auto& kv : edge_faces) {
      if(kv.second.size() == 1)
        throw Invalid_input_error("the boundary surface is open: edge (" + std::to_string(kv.first.first + 1) + ", " +
                                  std::to_string(kv.first.second + 1) + ") has only one triangle; a volume needs a closed surface");
      non_manifold = non_manifold || kv.second.size() > 2;
    }
    if(non_manifold && internal_interfaces)
      return build_volume_complex_boundary(p, f, edge_faces, feature_angle_deg, extra_features, fixed);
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
  std::vector<std::pair<int, int>> joins;
  for(int t = 0; t < nf; ++t)
    for(int i = 0; i < 3; ++i)
      if(m.n[t][i] >= 0 && m.eseg[t][i] < 0) joins.emplace_back(t, m.n[t][i]);
  const int n_patches = face_classes(nf, joins, b.face_patch);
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
  finish_volume_boundary(b, n_patches);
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
