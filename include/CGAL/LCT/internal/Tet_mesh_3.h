// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_MESH_3_H
#define CGAL_LCT_INTERNAL_TET_MESH_3_H

// The working tetrahedral mesh of the volume pipeline (issue #3): tetrahedra as index arrays with
// per-vertex incidence lists, the boundary faces with their surface patch, and the feature edges
// with their curve. Every vertex has a constraint class: interior (moves freely), surface (moves
// in the tangent plane of its patch, projected back onto it), curve (moves along its feature
// polyline) or corner (fixed). The local operations keep the mesh valid: edge split, edge
// collapse (with the link condition), 2-3 flip and edge removal (3-2, 4-4, 5-6 and, on the
// boundary, 2-2), each applied only after the caller has checked the new tetrahedra.

#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/Exceptions.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

enum Tet_vertex_kind { TET_INTERIOR = 0, TET_SURFACE = 1, TET_CURVE = 2, TET_CORNER = 3 };

inline std::uint64_t tet_edge_key(int a, int b)
{
  if(a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

struct Tet_face_key
{
  int v[3];
  Tet_face_key() : v{-1, -1, -1} {}
  Tet_face_key(int a, int b, int c)
  {
    v[0] = a; v[1] = b; v[2] = c;
    if(v[0] > v[1]) std::swap(v[0], v[1]);
    if(v[1] > v[2]) std::swap(v[1], v[2]);
    if(v[0] > v[1]) std::swap(v[0], v[1]);
  }
  bool operator==(const Tet_face_key& o) const { return v[0] == o.v[0] && v[1] == o.v[1] && v[2] == o.v[2]; }
  bool has(int x) const { return v[0] == x || v[1] == x || v[2] == x; }
};

struct Tet_face_hash
{
  std::size_t operator()(const Tet_face_key& k) const
  {
    std::uint64_t h = std::uint64_t(k.v[0]) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(k.v[1]) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= std::uint64_t(k.v[2]) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return std::size_t(h);
  }
};

class Tet_mesh_3
{
public:
  typedef Vec<3> Point;
  typedef Mat<3> Tensor;
  typedef std::array<int, 4> Tet;

  std::vector<Point> point;
  std::vector<Tensor> tensor;
  std::vector<char> kind;       // Tet_vertex_kind
  std::vector<int> ref;         // patch (surface vertex) or curve (curve vertex), -1 otherwise
  std::vector<char> vertex_alive;
  std::vector<Tet> tet;
  std::vector<char> alive;
  std::vector<int> subdomain;   // per tetrahedron
  std::vector<std::vector<int>> inc; // vertex -> live tetrahedra
  std::unordered_map<Tet_face_key, int, Tet_face_hash> boundary_face; // -> surface patch
  std::unordered_map<std::uint64_t, int> feature_edge;               // -> curve
  std::size_t n_tets = 0, n_vertices = 0;

  std::size_t number_of_vertices() const { return n_vertices; }
  std::size_t number_of_tetrahedra() const { return n_tets; }

  int add_vertex(const Point& p, const Tensor& M, int k, int r)
  {
    int v;
    if(!m_free_vertices.empty()) {
      v = m_free_vertices.back();
      m_free_vertices.pop_back();
      point[v] = p; tensor[v] = M; kind[v] = char(k); ref[v] = r; vertex_alive[v] = 1;
      inc[v].clear();
    } else {
      v = int(point.size());
      point.push_back(p); tensor.push_back(M); kind.push_back(char(k)); ref.push_back(r);
      vertex_alive.push_back(1); inc.emplace_back();
    }
    ++n_vertices;
    return v;
  }

  int add_tet(const Tet& t, int sub)
  {
    int id;
    if(!m_free_tets.empty()) {
      id = m_free_tets.back();
      m_free_tets.pop_back();
      tet[id] = t; alive[id] = 1; subdomain[id] = sub;
    } else {
      id = int(tet.size());
      tet.push_back(t); alive.push_back(1); subdomain.push_back(sub);
    }
    for(int v : t) { inc[v].push_back(id); stamp(v); }
    ++n_tets;
    return id;
  }

  /// change stamps: a vertex is stamped when a tetrahedron containing it is created or removed,
  /// or when it or a neighbour moves (stamp_star); the flips skip what failed and has not
  /// changed since
  std::vector<std::uint64_t> vertex_stamp;
  std::uint64_t stamp_counter = 0;
  std::uint64_t stamp(int v)
  {
    if(v >= int(vertex_stamp.size())) vertex_stamp.resize(point.size(), 0);
    return vertex_stamp[v] = ++stamp_counter;
  }
  /// v moved (its position or tensor): v and its neighbours
  void stamp_star(int v)
  {
    stamp(v);
    for(int t : inc[v]) for(int x : tet[t]) stamp(x);
  }
  /// has a vertex of t changed since stamp s?
  bool changed_since(const Tet& t, std::uint64_t s) const
  {
    for(int v : t) if(v >= int(vertex_stamp.size()) || vertex_stamp[v] >= s) return true;
    return false;
  }

  /// has a vertex of a tetrahedron around edge (a, b) changed since stamp s?
  bool edge_star_changed_since(int a, int b, std::uint64_t s) const
  {
    if(changed_since({{a, b, a, b}}, s)) return true;
    for(int t : inc[a])
      if(has(tet[t], b) && changed_since(tet[t], s)) return true;
    return false;
  }

  void remove_tet(int id)
  {
    for(int v : tet[id]) {
      stamp(v);
      auto& l = inc[v];
      const auto it = std::find(l.begin(), l.end(), id);
      if(it != l.end()) { *it = l.back(); l.pop_back(); }
    }
    alive[id] = 0;
    m_free_tets.push_back(id);
    --n_tets;
  }

  static bool has(const Tet& t, int v) { return t[0] == v || t[1] == v || t[2] == v || t[3] == v; }

  Simplex_points<3> points(const Tet& t) const { return {{point[t[0]], point[t[1]], point[t[2]], point[t[3]]}}; }
  double volume(const Tet& t) const { return signed_volume<3>(points(t)); }
  Tensor simplex_tensor(const Tet& t) const
  {
    return (tensor[t[0]] + tensor[t[1]] + tensor[t[2]] + tensor[t[3]]) / 4.;
  }
  double energy(const Tet& t) const { return simplex_energy<3>(points(t), simplex_tensor(t)); }
  /// the same, given volume(t)
  double energy(const Tet& t, double signed_vol) const
  {
    return std::abs(signed_vol) * edge_form<3>(points(t), simplex_tensor(t)) / 20.;
  }
  double mean_ratio(const Tet& t) const { return tetrahedron_mean_ratio(points(t), simplex_tensor(t)); }

  void tets_of_edge(int a, int b, std::vector<int>& out) const
  {
    out.clear();
    for(int t : inc[a]) if(has(tet[t], b)) out.push_back(t);
  }
  bool edge_exists(int a, int b) const
  {
    const auto& l = inc[a].size() < inc[b].size() ? inc[a] : inc[b];
    const int o = inc[a].size() < inc[b].size() ? b : a;
    for(int t : l) if(has(tet[t], o)) return true;
    return false;
  }
  bool face_exists(const Tet_face_key& f) const
  {
    for(int t : inc[f.v[0]])
      if(has(tet[t], f.v[1]) && has(tet[t], f.v[2])) return true;
    return false;
  }
  /// live neighbours of v (the vertices of its star)
  void neighbors(int v, std::vector<int>& out) const
  {
    out.clear();
    for(int t : inc[v])
      for(int x : tet[t])
        if(x != v && std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
  }
  bool is_boundary_vertex(int v) const { return kind[v] != TET_INTERIOR; }
  int face_patch(int a, int b, int c) const
  {
    // the vertices of a constrained face are constrained: most faces are answered without a lookup
    if(kind[a] == TET_INTERIOR || kind[b] == TET_INTERIOR || kind[c] == TET_INTERIOR) return -1;
    const auto it = boundary_face.find(Tet_face_key(a, b, c));
    return it == boundary_face.end() ? -1 : it->second;
  }
  int edge_curve(int a, int b) const
  {
    const auto it = feature_edge.find(tet_edge_key(a, b));
    return it == feature_edge.end() ? -1 : it->second;
  }
  /// the tetrahedron other than t across its face opposite T[k] (-1 on the outer boundary)
  int opposite_tet(int t, int k) const
  {
    const Tet& T = tet[t];
    const int a = T[(k + 1) % 4], b = T[(k + 2) % 4], c = T[(k + 3) % 4];
    for(int u : inc[a]) if(u != t && has(tet[u], b) && has(tet[u], c)) return u;
    return -1;
  }

  /// The tetrahedra around edge (a, b) and the ring of their other vertices, ordered so that
  /// (a, b, ring[i], ring[i+1]) is the i-th tetrahedron, positively oriented. closed = false for a
  /// boundary edge: the ring then runs from one boundary face (a, b, ring.front()) to the other.
  /// Returns false if the edge does not exist or its star is not a simple fan.
  bool edge_ring(int a, int b, std::vector<int>& ring, std::vector<int>& tets, bool& closed) const
  {
    tets_of_edge(a, b, m_tmp);
    ring.clear();
    tets.clear();
    if(m_tmp.empty()) return false;
    // for each tet: the pair (c, d) with (a, b, c, d) positive
    m_pairs.clear();
    for(int t : m_tmp) {
      int o[2], m = 0;
      for(int x : tet[t]) if(x != a && x != b) o[m++] = x;
      if(m != 2) return false;
      Tet q = {{a, b, o[0], o[1]}};
      if(volume(q) < 0) std::swap(o[0], o[1]);
      m_pairs.push_back({o[0], o[1], t});
    }
    // start: a c that is nobody's d (open ring), else any
    int start = 0;
    closed = true;
    for(std::size_t i = 0; i < m_pairs.size(); ++i) {
      bool is_d = false;
      for(const auto& q : m_pairs) if(q[1] == m_pairs[i][0]) { is_d = true; break; }
      if(!is_d) { start = int(i); closed = false; break; }
    }
    std::size_t cur = std::size_t(start);
    for(std::size_t n = 0; n < m_pairs.size(); ++n) {
      ring.push_back(m_pairs[cur][0]);
      tets.push_back(m_pairs[cur][2]);
      const int d = m_pairs[cur][1];
      std::size_t next = m_pairs.size();
      for(std::size_t i = 0; i < m_pairs.size(); ++i) if(m_pairs[i][0] == d) { next = i; break; }
      if(next == m_pairs.size()) {
        if(n + 1 != m_pairs.size() || closed) return false;
        ring.push_back(d);
        return true;
      }
      cur = next;
    }
    return closed && m_pairs[cur][0] == ring.front();
  }

  /// patch of a boundary edge (a, b) (-1 if the edge is interior)
  int edge_patch(int a, int b) const
  {
    tets_of_edge(a, b, m_tmp);
    for(int t : m_tmp)
      for(int x : tet[t])
        if(x != a && x != b) {
          const int p = face_patch(a, b, x);
          if(p >= 0) return p;
        }
    return -1;
  }

  /// Splits edge (a, b) at p (tensor M, class k / r); returns the new vertex.
  int split_edge(int a, int b, const Point& p, const Tensor& M, int k, int r)
  {
    std::vector<int> ts;
    tets_of_edge(a, b, ts);
    const int m = add_vertex(p, M, k, r);
    // boundary faces and feature edge first (their keys need the old tets only by vertex ids)
    std::vector<std::pair<int, int>> bf; // (third vertex, patch)
    for(int t : ts)
      for(int x : tet[t])
        if(x != a && x != b) {
          const auto it = boundary_face.find(Tet_face_key(a, b, x));
          if(it != boundary_face.end()) { bf.push_back({x, it->second}); boundary_face.erase(it); }
        }
    for(const auto& f : bf) {
      boundary_face[Tet_face_key(a, m, f.first)] = f.second;
      boundary_face[Tet_face_key(m, b, f.first)] = f.second;
    }
    const auto fe = feature_edge.find(tet_edge_key(a, b));
    if(fe != feature_edge.end()) {
      const int c = fe->second;
      feature_edge.erase(fe);
      feature_edge[tet_edge_key(a, m)] = c;
      feature_edge[tet_edge_key(m, b)] = c;
    }
    for(int t : ts) {
      const Tet old = tet[t];
      const int sub = subdomain[t];
      remove_tet(t);
      Tet t1 = old, t2 = old;
      for(int i = 0; i < 4; ++i) { if(t1[i] == b) t1[i] = m; if(t2[i] == a) t2[i] = m; }
      add_tet(t1, sub);
      add_tet(t2, sub);
    }
    return m;
  }

  /// Link condition for collapsing edge (a, b), with a virtual vertex at infinity joined to every
  /// boundary face: the common neighbours of a and b (and the common boundary edges' far ends)
  /// must be exactly the vertices (edges) of the link of the edge. The same holds in the complex
  /// of the constrained faces (outer boundary and internal interfaces) and in that of the feature
  /// edges: the collapse may not pinch a surface or a curve.
  bool collapse_is_topologically_valid(int a, int b) const
  {
    std::vector<int> ring, ts;
    bool closed;
    if(!edge_ring(a, b, ring, ts, closed)) return false;
    // an edge between two constrained vertices that is not on a constrained face would pinch
    if(is_boundary_vertex(a) && is_boundary_vertex(b) && edge_patch(a, b) < 0) return false;
    std::vector<int> na, nb;
    neighbors(a, na);
    neighbors(b, nb);
    // common neighbours (vertices)
    for(int x : na) {
      if(x == b) continue;
      if(std::find(nb.begin(), nb.end(), x) == nb.end()) continue;
      if(std::find(ring.begin(), ring.end(), x) == ring.end()) return false;
    }
    // common link edges: x-y with faces (a, x, y) and (b, x, y) both existing must be a tet (a, b, x, y)
    for(int t : inc[a]) {
      if(has(tet[t], b)) continue;
      int o[3], m = 0;
      for(int x : tet[t]) if(x != a) o[m++] = x;
      for(int i = 0; i < 3; ++i) {
        const int x = o[i], y = o[(i + 1) % 3];
        // is (b, x, y) a face?
        bool bxy = false;
        for(int u : inc[b]) if(has(tet[u], x) && has(tet[u], y)) { bxy = true; break; }
        if(!bxy) continue;
        bool abxy = false;
        for(int u : ts) if(has(tet[u], x) && has(tet[u], y)) { abxy = true; break; }
        if(!abxy) return false;
      }
    }
    // edges to the infinite vertex (the link condition of the constrained faces): constrained
    // edges (a, x) and (b, x) with x common must come from a constrained face (a, b, x); feature
    // edges (a, x) and (b, x) may not merge
    if(is_boundary_vertex(a) && is_boundary_vertex(b)) {
      for(int x : na) {
        if(x == b || !is_boundary_vertex(x)) continue;
        if(std::find(nb.begin(), nb.end(), x) == nb.end()) continue;
        if(edge_curve(a, x) >= 0 && edge_curve(b, x) >= 0) return false;
        if(edge_patch(a, x) < 0 || edge_patch(b, x) < 0) continue;
        if(face_patch(a, b, x) < 0) return false;
      }
      // two constrained faces (a, x, y) and (b, x, y) of one tetrahedron would merge
      for(int t : ts) {
        int o[2], n = 0;
        for(int x : tet[t]) if(x != a && x != b) o[n++] = x;
        if(face_patch(a, o[0], o[1]) >= 0 && face_patch(b, o[0], o[1]) >= 0) return false;
      }
    }
    return true;
  }

  /// Collapses a into b, b moved to target (tensor Mt). The caller has checked validity.
  void collapse(int a, int b, const Point& target, const Tensor& Mt)
  {
    std::vector<int> ts(inc[a]);
    // boundary faces
    std::vector<std::pair<Tet_face_key, int>> bf;
    for(int t : ts)
      for(int k = 0; k < 4; ++k) {
        const Tet& T = tet[t];
        const Tet_face_key f(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]);
        if(!f.has(a)) continue;
        const auto it = boundary_face.find(f);
        if(it != boundary_face.end()) { bf.push_back(*it); boundary_face.erase(it); }
      }
    for(const auto& f : bf) {
      if(f.first.has(b)) continue;
      int v[3];
      for(int i = 0; i < 3; ++i) v[i] = f.first.v[i] == a ? b : f.first.v[i];
      boundary_face[Tet_face_key(v[0], v[1], v[2])] = f.second;
    }
    // feature edges
    std::vector<std::pair<int, int>> fe;
    for(int t : ts)
      for(int x : tet[t])
        if(x != a) {
          const auto it = feature_edge.find(tet_edge_key(a, x));
          if(it != feature_edge.end()) { fe.push_back({x, it->second}); feature_edge.erase(it); }
        }
    for(const auto& e : fe) if(e.first != b) feature_edge[tet_edge_key(b, e.first)] = e.second;
    for(int t : ts) {
      if(has(tet[t], b)) { remove_tet(t); continue; }
      for(int& x : tet[t]) if(x == a) x = b;
      inc[b].push_back(t);
    }
    inc[a].clear();
    vertex_alive[a] = 0;
    m_free_vertices.push_back(a);
    --n_vertices;
    point[b] = target;
    tensor[b] = Mt;
    stamp_star(b);
  }

  /// Replaces tetrahedra `old_tets` by `new_tets` (same subdomain as the first old one)
  void replace(const std::vector<int>& old_tets, const std::vector<Tet>& new_tets)
  {
    const int sub = subdomain[old_tets.front()];
    for(int t : old_tets) remove_tet(t);
    last_added.clear();
    for(const Tet& t : new_tets) last_added.push_back(add_tet(t, sub));
  }
  std::vector<int> last_added; ///< the tetrahedra created by the last replace()

  /// compacts into arrays (0-based); boundary faces oriented outwards, with their patch (faces of
  /// an internal interface once, oriented outwards from the smaller subdomain index)
  void export_arrays(std::vector<Point>& pts, std::vector<Tet>& tets, std::vector<int>* tet_sub = nullptr,
                     std::vector<std::array<int, 3>>* faces = nullptr, std::vector<int>* face_patch_out = nullptr,
                     std::vector<Tensor>* tensors = nullptr, std::vector<int>* old_index = nullptr) const
  {
    std::vector<int> id(point.size(), -1);
    pts.clear();
    tets.clear();
    if(tensors) tensors->clear();
    if(old_index) old_index->clear();
    for(int v = 0; v < int(point.size()); ++v)
      if(vertex_alive[v]) {
        id[v] = int(pts.size());
        pts.push_back(point[v]);
        if(tensors) tensors->push_back(tensor[v]);
        if(old_index) old_index->push_back(v);
      }
    if(tet_sub) tet_sub->clear();
    if(faces) faces->clear();
    if(face_patch_out) face_patch_out->clear();
    for(int t = 0; t < int(tet.size()); ++t) {
      if(!alive[t]) continue;
      const Tet& T = tet[t];
      tets.push_back({{id[T[0]], id[T[1]], id[T[2]], id[T[3]]}});
      if(tet_sub) tet_sub->push_back(subdomain[t]);
      if(faces)
        for(int k = 0; k < 4; ++k) {
          const int p = face_patch(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]);
          if(p < 0) continue;
          // an internal constrained face once: from the tetrahedron of the smaller subdomain
          // index (of the smaller id on a tie)
          const int u = opposite_tet(t, k);
          if(u >= 0 && (subdomain[u] < subdomain[t] || (subdomain[u] == subdomain[t] && u < t))) continue;
          // outward: (x, y, z) with the opposite vertex on the negative side
          std::array<int, 3> f = {{T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]}};
          if(signed_volume<3>({{point[f[0]], point[f[1]], point[f[2]], point[T[k]]}}) > 0) std::swap(f[1], f[2]);
          faces->push_back({{id[f[0]], id[f[1]], id[f[2]]}});
          if(face_patch_out) face_patch_out->push_back(p);
        }
    }
  }

private:
  std::vector<int> m_free_tets, m_free_vertices;
  mutable std::vector<int> m_tmp;
  mutable std::vector<std::array<int, 3>> m_pairs;
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_MESH_3_H
