// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_DOMAIN_COMPLEMENT_3_H
#define CGAL_LCT_INTERNAL_DOMAIN_COMPLEMENT_3_H

// The cells outside a tetrahedral domain, for the write-back into a CGAL Triangulation_3
// (issue 12, item 6). A CGAL 3D triangulation is a triangulation of the 3-sphere: its finite
// cells and the infinite cells on its convex hull. The domain's own cells closed by infinite
// cells on the domain's boundary make one only when that boundary is a single sphere; a torus,
// a ball with a cavity or two disjoint balls do not (Triangulation_data_structure_3::is_valid()
// fails on its Euler test). For those, the region between the domain's boundary and a box around
// it is tetrahedralised (TetGen, the domain's boundary faces kept as they are: switch Y, the
// domain's components as holes), and these cells, outside the complex, join the domain's.

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/tetgen_interface.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// the faces of the tetrahedra `tets` that belong to one of them only, oriented outwards
inline std::vector<std::array<int, 3>> domain_boundary_faces(const std::vector<std::array<int, 4>>& tets)
{
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces; // sorted -> count, oriented
  for(const auto& T : tets)
    for(int k = 0; k < 4; ++k) {
      // face opposite T[k], oriented outwards for a positively oriented T
      const std::array<int, 3> f = (k % 2 == 0) ? std::array<int, 3>{{T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]}}
                                                : std::array<int, 3>{{T[(k + 1) % 4], T[(k + 3) % 4], T[(k + 2) % 4]}};
      std::array<int, 3> key = f;
      std::sort(key.begin(), key.end());
      auto& e = faces[key];
      ++e.first;
      e.second = f;
    }
  std::vector<std::array<int, 3>> r;
  for(const auto& kv : faces)
    if(kv.second.first == 1) r.push_back(kv.second.second);
  return r;
}

/// Is the boundary surface one sphere: every edge on two faces, the faces connected through their
/// edges, and V - E + F = 2? (A pinched vertex lowers V - E + F below that of the surface it
/// pinches, and a connected closed surface has at most 2: so this also rules pinches out.)
inline bool boundary_is_one_sphere(const std::vector<std::array<int, 3>>& faces)
{
  if(faces.empty()) return false;
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  std::vector<int> verts;
  for(std::size_t t = 0; t < faces.size(); ++t)
    for(int k = 0; k < 3; ++k) {
      const int a = faces[t][k], b = faces[t][(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(int(t));
      verts.push_back(a);
    }
  std::sort(verts.begin(), verts.end());
  const long nv = long(std::unique(verts.begin(), verts.end()) - verts.begin());
  std::vector<int> parent(faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  for(const auto& kv : edge_faces) {
    if(kv.second.size() != 2) return false;
    parent[find(kv.second[0])] = find(kv.second[1]);
  }
  for(std::size_t t = 0; t < faces.size(); ++t)
    if(find(int(t)) != find(0)) return false;
  return nv - long(edge_faces.size()) + long(faces.size()) == 2;
}

/// The cells outside the domain `tets` (on `points`) when its boundary is not one sphere (else
/// nothing): the region between its boundary and a box 10% larger than its bounding box,
/// tetrahedralised with the domain's boundary faces kept. New points (the box's corners, Steiner
/// points) are appended to `points`; the cells, positively oriented, are returned.
/// \throws Invalid_input_error when TetGen fails
inline std::vector<std::array<int, 4>> cells_outside_domain(std::vector<Vec<3>>& points,
                                                             const std::vector<std::array<int, 4>>& tets)
{
  const std::vector<std::array<int, 3>> bfaces = domain_boundary_faces(tets);
  if(tets.empty() || boundary_is_one_sphere(bfaces)) return {};
  // the PLC: the boundary vertices, then the box's corners
  std::vector<int> local(points.size(), -1), global;
  std::vector<Vec<3>> plc_points;
  std::vector<std::vector<int>> facets;
  for(const auto& f : bfaces) {
    std::vector<int> g;
    for(int v : f) {
      if(local[v] < 0) { local[v] = int(global.size()); global.push_back(v); plc_points.push_back(points[v]); }
      g.push_back(local[v]);
    }
    facets.push_back(g);
  }
  Vec<3> lo = plc_points[0], hi = plc_points[0];
  for(const auto& x : plc_points) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  const Vec<3> margin = Vec<3>::Constant(0.1 * (hi - lo).norm());
  lo -= margin;
  hi += margin;
  const int c0 = int(plc_points.size());
  for(int i = 0; i < 8; ++i) plc_points.push_back(Vec<3>(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]));
  const int box[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(const auto& q : box) facets.push_back({c0 + q[0], c0 + q[1], c0 + q[2], c0 + q[3]});
  // one hole point per connected component of the domain (tetrahedra joined through their faces)
  std::vector<int> parent(tets.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  std::map<std::array<int, 3>, int> face_tet;
  for(std::size_t t = 0; t < tets.size(); ++t)
    for(int k = 0; k < 4; ++k) {
      std::array<int, 3> key = {{tets[t][(k + 1) % 4], tets[t][(k + 2) % 4], tets[t][(k + 3) % 4]}};
      std::sort(key.begin(), key.end());
      const auto it = face_tet.emplace(key, int(t));
      if(!it.second) parent[find(int(t))] = find(it.first->second);
    }
  std::vector<Vec<3>> holes;
  for(std::size_t t = 0; t < tets.size(); ++t)
    if(find(int(t)) == int(t))
      holes.push_back((points[tets[t][0]] + points[tets[t][1]] + points[tets[t][2]] + points[tets[t][3]]) / 4.);
  std::vector<Vec<3>> out_points;
  std::vector<std::array<int, 4>> out_tets;
  tetgen_tetrahedralize_plc(plc_points, facets, holes, "pYQ", out_points, out_tets);
  // back to the domain's numbering; the box corners and the Steiner points that a cell uses are
  // appended (TetGen may keep unused Steiner points of the holes)
  std::vector<int> id(out_points.size(), -1);
  for(std::size_t i = 0; i < global.size(); ++i) id[i] = global[i];
  std::vector<std::array<int, 4>> r;
  r.reserve(out_tets.size());
  for(const auto& T : out_tets) {
    std::array<int, 4> c;
    for(int k = 0; k < 4; ++k) {
      if(id[T[k]] < 0) { id[T[k]] = int(points.size()); points.push_back(out_points[T[k]]); }
      c[k] = id[T[k]];
    }
    r.push_back(c);
  }
  return r;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_DOMAIN_COMPLEMENT_3_H
