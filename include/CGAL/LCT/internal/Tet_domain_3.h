// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_DOMAIN_3_H
#define CGAL_LCT_INTERNAL_TET_DOMAIN_3_H

// Building the working tetrahedral mesh: from a tetrahedron soup (its boundary faces become the
// reference surface), or from a closed surface through TetGen's constrained tetrahedralisation of
// the boundary vertices only (the paper's initial mesh, Section 4).

#include <CGAL/LCT/internal/Volume_boundary_3.h>

#include <map>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// Validates the tetrahedra (indices, finite points, orientation, manifold faces) and orients
/// nothing: an inverted or degenerate input tetrahedron is an error.
inline void validate_tetrahedra(const std::vector<Vec<3>>& pts, const std::vector<std::array<int, 4>>& tets)
{
  if(tets.empty()) throw Invalid_input_error("empty domain: the mesh has no tetrahedron");
  for(std::size_t i = 0; i < pts.size(); ++i)
    if(!pts[i].allFinite()) throw Invalid_input_error("vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
  for(std::size_t t = 0; t < tets.size(); ++t) {
    for(int k = 0; k < 4; ++k)
      if(tets[t][k] < 0 || tets[t][k] >= int(pts.size()))
        throw Invalid_input_error("tetrahedron " + std::to_string(t + 1) + " has a vertex index out of range");
    const double v = signed_volume<3>({{pts[tets[t][0]], pts[tets[t][1]], pts[tets[t][2]], pts[tets[t][3]]}});
    if(!(v > 0))
      throw Invalid_input_error("tetrahedron " + std::to_string(t + 1) +
                                (v < 0 ? " is inverted (negative orientation)" : " is degenerate (zero volume)"));
  }
}

/// The boundary faces of a tetrahedron soup (faces of exactly one tetrahedron), oriented outwards.
/// \throws Invalid_input_error on a face shared by more than two tetrahedra
inline std::vector<std::array<int, 3>> boundary_faces_of(const std::vector<Vec<3>>& pts,
                                                         const std::vector<std::array<int, 4>>& tets)
{
  std::unordered_map<Tet_face_key, std::pair<int, int>, Tet_face_hash> count; // -> (count, tet*4+k)
  for(int t = 0; t < int(tets.size()); ++t)
    for(int k = 0; k < 4; ++k) {
      auto& c = count[Tet_face_key(tets[t][(k + 1) % 4], tets[t][(k + 2) % 4], tets[t][(k + 3) % 4])];
      c.first++;
      c.second = 4 * t + k;
      if(c.first > 2) throw Invalid_input_error("non-manifold mesh: a face is shared by more than two tetrahedra");
    }
  std::vector<std::array<int, 3>> out;
  for(const auto& kv : count) {
    if(kv.second.first != 1) continue;
    const int t = kv.second.second / 4, k = kv.second.second % 4;
    std::array<int, 3> f = {{tets[t][(k + 1) % 4], tets[t][(k + 2) % 4], tets[t][(k + 3) % 4]}};
    if(signed_volume<3>({{pts[f[0]], pts[f[1]], pts[f[2]], pts[tets[t][k]]}}) > 0) std::swap(f[1], f[2]);
    out.push_back(f);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The faces between two tetrahedra of different subdomains, each once, oriented outwards from
/// the tetrahedron of the smaller subdomain index (so that an interface between the same two
/// subdomains is consistently oriented)
inline std::vector<std::array<int, 3>> interface_faces_of(const std::vector<Vec<3>>& pts, const std::vector<std::array<int, 4>>& tets,
                                                          const std::vector<int>& tet_subdomain)
{
  std::vector<std::array<int, 3>> out;
  if(tet_subdomain.empty()) return out;
  std::unordered_map<Tet_face_key, int, Tet_face_hash> first; // -> 4 t + k
  for(int t = 0; t < int(tets.size()); ++t)
    for(int k = 0; k < 4; ++k) {
      const auto r = first.emplace(Tet_face_key(tets[t][(k + 1) % 4], tets[t][(k + 2) % 4], tets[t][(k + 3) % 4]), 4 * t + k);
      if(r.second) continue;
      int u = r.first->second / 4, j = r.first->second % 4;
      if(tet_subdomain[u] == tet_subdomain[t]) continue;
      if(tet_subdomain[t] < tet_subdomain[u]) { u = t; j = k; }
      std::array<int, 3> f = {{tets[u][(j + 1) % 4], tets[u][(j + 2) % 4], tets[u][(j + 3) % 4]}};
      if(signed_volume<3>({{pts[f[0]], pts[f[1]], pts[f[2]], pts[tets[u][j]]}}) > 0) std::swap(f[1], f[2]);
      out.push_back(f);
    }
  std::sort(out.begin(), out.end());
  return out;
}

/// The working mesh over points/tets whose boundary is `b`, where b.points[i] is mesh vertex
/// `bmap[i]`. Vertices not on the boundary are interior. Tensors are left zero. A face of `b`
/// is a face of one tetrahedron (the outer boundary) or of two (an internal interface, or any
/// constrained internal face); every face between two subdomains must be a face of `b`.
inline Tet_mesh_3 make_tet_mesh(const std::vector<Vec<3>>& pts, const std::vector<std::array<int, 4>>& tets,
                                const std::vector<int>& tet_subdomain, const Volume_boundary_3& b,
                                const std::vector<int>& bmap)
{
  validate_tetrahedra(pts, tets);
  Tet_mesh_3 m;
  for(const auto& p : pts) m.add_vertex(p, Mat<3>::Zero(), TET_INTERIOR, -1);
  for(std::size_t i = 0; i < bmap.size(); ++i) {
    m.kind[bmap[i]] = b.kind[i];
    m.ref[bmap[i]] = b.ref[i];
  }
  for(std::size_t t = 0; t < tets.size(); ++t) m.add_tet(tets[t], tet_subdomain.empty() ? 1 : tet_subdomain[t]);
  for(std::size_t f = 0; f < b.faces.size(); ++f) {
    const auto& F = b.faces[f];
    const int x = bmap[F[0]], y = bmap[F[1]], z = bmap[F[2]];
    int n = 0;
    for(int t : m.inc[x]) if(Tet_mesh_3::has(m.tet[t], y) && Tet_mesh_3::has(m.tet[t], z)) ++n;
    if(n == 0) throw Invalid_input_error("boundary triangle " + std::to_string(f + 1) + " is not a face of the tetrahedral mesh");
    if(!m.boundary_face.emplace(Tet_face_key(x, y, z), b.face_patch[f]).second)
      throw Invalid_input_error("boundary triangle " + std::to_string(f + 1) + " is given twice");
  }
  for(const auto& e : b.edge_curve) m.feature_edge[tet_edge_key(bmap[e.first.first], bmap[e.first.second])] = e.second;
  // every face of one tetrahedron must be a boundary face
  for(const auto& F : boundary_faces_of(pts, tets))
    if(m.face_patch(F[0], F[1], F[2]) < 0)
      throw Invalid_input_error("the tetrahedral mesh has a boundary face that is not on the boundary surface");
  // and every face between two subdomains (the flips and collapses would smear the interface)
  for(const auto& F : interface_faces_of(pts, tets, tet_subdomain))
    if(m.face_patch(F[0], F[1], F[2]) < 0)
      throw Invalid_input_error("the tetrahedral mesh has a face between two subdomains that is not on the boundary surface");
  return m;
}

/// From a tetrahedron soup: the boundary surface is its boundary faces and the faces between two
/// subdomains (internal interfaces)
inline Tet_mesh_3 tet_mesh_from_tetrahedra(const std::vector<Vec<3>>& pts, const std::vector<std::array<int, 4>>& tets,
                                           const std::vector<int>& tet_subdomain, double feature_angle_deg,
                                           Volume_boundary_3& b)
{
  validate_tetrahedra(pts, tets);
  if(!tet_subdomain.empty() && tet_subdomain.size() != tets.size())
    throw Invalid_input_error(std::to_string(tet_subdomain.size()) + " subdomain indices for " + std::to_string(tets.size()) +
                              " tetrahedra");
  // the outer boundary, then the interfaces between subdomains
  auto faces = boundary_faces_of(pts, tets);
  const auto interfaces = interface_faces_of(pts, tets, tet_subdomain);
  faces.insert(faces.end(), interfaces.begin(), interfaces.end());
  std::vector<int> compact(pts.size(), -1), bmap;
  std::vector<Vec<3>> bp;
  std::vector<std::array<int, 3>> bf;
  for(const auto& F : faces) {
    std::array<int, 3> g;
    for(int k = 0; k < 3; ++k) {
      if(compact[F[k]] < 0) { compact[F[k]] = int(bp.size()); bp.push_back(pts[F[k]]); bmap.push_back(F[k]); }
      g[k] = compact[F[k]];
    }
    bf.push_back(g);
  }
  b = build_volume_boundary(bp, bf, feature_angle_deg, {}, {}, true);
  return make_tet_mesh(pts, tets, tet_subdomain, b, bmap);
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_DOMAIN_3_H
