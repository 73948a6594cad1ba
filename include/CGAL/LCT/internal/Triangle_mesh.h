// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_MESH_H
#define CGAL_LCT_INTERNAL_TRIANGLE_MESH_H

// Index-based triangle mesh with neighbour links: the working mesh of the 2D adapter (N = 2,
// planar domain) and of the surface adapter (N = 3, a triangulated surface).
// Triangle t has vertices v[t][0..2] (counter-clockwise; on a surface: consistently oriented) and neighbours n[t][i] across the edge
// opposite v[t][i] (-1 on the domain boundary). Edges can be constrained (boundary of the domain
// or an interior constraint); constrained edges carry the index of the input segment they lie on,
// so that vertices on them slide along that segment and splits stay on it.
// Deleted elements are tombstoned and recycled; indices of live elements change only in
// renumber_spatially(), which the driver calls between outer iterations of a refining run (memory
// locality); `origin` follows the vertices through it.

#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/Hilbert_sort_2.h>
#include <CGAL/Hilbert_sort_3.h>
#include <CGAL/property_map.h>

#include <array>
#include <vector>
#include <algorithm>
#include <string>
#include <limits>
#include <type_traits>

namespace CGAL {
namespace LCT {
namespace internal {

/// a reference point farther than the tolerance from a mesh (error control): the mesh triangle
/// `t` closest to it, and the side `edge` of t (the index of the opposite vertex) when the
/// closest point is on that side, else -1
template <typename Point>
struct Uncovered_point { double squared_distance; int t; int edge; Point point; };

inline int next3(int i) { return i == 2 ? 0 : i + 1; }
inline int prev3(int i) { return i == 0 ? 2 : i - 1; }

/// a straight piece of a 2D boundary (or an interior constraint): vertices on it slide on its line
struct Segment_2
{
  Vec<2> a, b;
  Vec<2> project(const Vec<2>& p) const
  {
    const Vec<2> d = b - a;
    const double l2 = d.squaredNorm();
    double t = l2 > 0 ? (p - a).dot(d) / l2 : 0.;
    return a + t * d;
  }
  Vec<2> tangent(const Vec<2>&) const { return (b - a).normalized(); }
};

/// a feature curve of a surface (or a border of an open surface): a polyline of the reference;
/// vertices on it slide along it (closest point on the polyline)
struct Polyline_curve_3
{
  std::vector<Vec<3>> pts;
  /// closest point; `piece` receives the index of the closest piece
  Vec<3> project(const Vec<3>& p, int* piece = nullptr) const
  {
    double best = std::numeric_limits<double>::max();
    Vec<3> r = pts.empty() ? p : pts[0];
    for(std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec<3> d = pts[i + 1] - pts[i];
      const double l2 = d.squaredNorm();
      double t = l2 > 0 ? (p - pts[i]).dot(d) / l2 : 0.;
      t = std::max(0., std::min(1., t));
      const Vec<3> x = pts[i] + t * d;
      const double e = (x - p).squaredNorm();
      if(e < best) { best = e; r = x; if(piece) *piece = int(i); }
    }
    return r;
  }
  Vec<3> tangent(const Vec<3>& p) const
  {
    int i = 0;
    project(p, &i);
    if(pts.size() < 2) return Vec<3>::UnitX();
    return (pts[i + 1] - pts[i]).normalized();
  }
};

template <int N> struct Curve_type;
template <> struct Curve_type<2> { typedef Segment_2 type; };
template <> struct Curve_type<3> { typedef Polyline_curve_3 type; };

enum Vertex_kind { FREE_VERTEX = 0, SEGMENT_VERTEX = 1, CORNER_VERTEX = 2 };

template <int N>
class Triangle_mesh
{
public:
  typedef Vec<N> Point;
  typedef Mat<N> Tensor;
  typedef typename Curve_type<N>::type Curve;
  // vertices
  std::vector<Point> point;
  std::vector<Tensor> tensor;     // cached metric tensor at the vertex
  std::vector<int> kind;          // Vertex_kind
  std::vector<int> seg;           // for SEGMENT_VERTEX: index in segments
  std::vector<int> vtri;          // one incident live triangle, -1 if dead
  // triangles
  std::vector<std::array<int, 3>> v;
  std::vector<std::array<int, 3>> n;
  std::vector<std::array<int, 3>> eseg; // segment index of the edge opposite v[t][i], -1 if unconstrained
  std::vector<int> ref;
  std::vector<char> alive;
  std::vector<Curve> segments;   // constraint curves (2D: straight segments)
  // optional (empty: not tracked): per vertex, the index it had when `origin` was filled, -1 for
  // a vertex inserted since; renumber_spatially() keeps it with its vertex
  std::vector<int> origin;
  // per triangle slot: its rank in the order of creation (a slot reused by add_triangle counts as
  // new). renumber_spatially() keeps it with its triangle and re-ranks it densely; triangles_by_age()
  // reads it. Slots pushed without add_triangle get theirs, in slot order, on first use.
  std::vector<unsigned> birth;
  unsigned next_birth = 0;

  std::vector<int> free_vertices, free_triangles;
  std::size_t n_live_vertices = 0, n_live_triangles = 0;
  // the log of the triangles changed since the parallel sweep last read it (its block schedule,
  // Block_schedule in vertex_relaxation.h): a flip adds its two triangles; every other change of
  // the triangles (and a log longer than the mesh) sets cells_reset instead
  std::vector<int> changed_cells;
  bool cells_reset = true;
  void log_flip(int t, int t2)
  {
    if(cells_reset) return;
    if(changed_cells.size() > v.size()) { cells_reset = true; changed_cells.clear(); return; }
    changed_cells.push_back(t);
    changed_cells.push_back(t2);
  }

  std::size_t number_of_vertices() const { return n_live_vertices; }
  std::size_t number_of_triangles() const { return n_live_triangles; }
  bool vertex_alive(int i) const { return vtri[i] >= 0; }

  int index_in(int t, int vert) const
  {
    for(int i = 0; i < 3; ++i) if(v[t][i] == vert) return i;
    return -1;
  }
  int neighbor_index(int t, int t2) const
  {
    for(int i = 0; i < 3; ++i) if(n[t][i] == t2) return i;
    return -1;
  }
  bool is_constrained(int t, int i) const { return eseg[t][i] >= 0; }

  std::array<Point, 3> triangle_points(int t) const
  {
    return {{point[v[t][0]], point[v[t][1]], point[v[t][2]]}};
  }
  Tensor triangle_tensor(int t) const
  {
    return (tensor[v[t][0]] + tensor[v[t][1]] + tensor[v[t][2]]) / 3.;
  }
  /// signed area (2D), area (3D)
  double area(int t) const
  {
    if constexpr(N == 2) return signed_volume<2>(triangle_points(t));
    else return 0.5 * (point[v[t][1]] - point[v[t][0]]).cross(point[v[t][2]] - point[v[t][0]]).norm();
  }

  int add_vertex(const Point& p, const Tensor& M, int k, int s)
  {
    int i;
    if(!free_vertices.empty()) {
      i = free_vertices.back(); free_vertices.pop_back();
      point[i] = p; tensor[i] = M; kind[i] = k; seg[i] = s; vtri[i] = -1;
      if(!origin.empty()) origin[i] = -1;
    } else {
      i = int(point.size());
      point.push_back(p); tensor.push_back(M); kind.push_back(k); seg.push_back(s); vtri.push_back(-1);
      if(!origin.empty()) origin.push_back(-1);
    }
    ++n_live_vertices;
    return i;
  }
  int add_triangle(int a, int b, int c, int r)
  {
    int t;
    cells_reset = true;
    ensure_births();
    if(!free_triangles.empty()) {
      t = free_triangles.back(); free_triangles.pop_back();
      v[t] = {{a, b, c}}; n[t] = {{-1, -1, -1}}; eseg[t] = {{-1, -1, -1}}; ref[t] = r; alive[t] = 1;
      birth[t] = next_birth++;
    } else {
      t = int(v.size());
      v.push_back({{a, b, c}}); n.push_back({{-1, -1, -1}}); eseg.push_back({{-1, -1, -1}});
      ref.push_back(r); alive.push_back(1);
      birth.push_back(next_birth++);
    }
    vtri[a] = vtri[b] = vtri[c] = t;
    ++n_live_triangles;
    return t;
  }
  /// `birth` for every slot (those pushed without add_triangle: in slot order)
  void ensure_births()
  {
    while(birth.size() < v.size()) birth.push_back(next_birth++);
  }

  /// the live triangles t with keep(t), oldest first (by `birth`); O(triangle slots + births
  /// since the last renumbering), `keep` asked in slot order
  template <typename Keep>
  void triangles_by_age(std::vector<int>& out, std::vector<int>& buffer, Keep keep)
  {
    ensure_births();
    buffer.assign(next_birth, -1);
    for(int t = 0; t < int(v.size()); ++t)
      if(alive[t] && keep(t)) buffer[birth[t]] = t;
    out.clear();
    for(int t : buffer)
      if(t >= 0) out.push_back(t);
  }

  void kill_triangle(int t) { alive[t] = 0; free_triangles.push_back(t); --n_live_triangles; }
  void kill_vertex(int i) { vtri[i] = -1; free_vertices.push_back(i); --n_live_vertices; }

  void link(int t, int i, int t2, int i2)
  {
    if(t >= 0) n[t][i] = t2;
    if(t2 >= 0) n[t2][i2] = t;
  }

  /// triangles around vertex `a`, as one fan of consecutive triangles (each shares an edge with the
  /// next; clockwise order, starting, on the boundary, from the most counter-clockwise one).
  /// Returns true if the star is closed (a is interior).
  bool star(int a, std::vector<int>& out) const
  {
    out.clear();
    const int t0 = vtri[a];
    if(t0 < 0) return false;
    // rotate clockwise until the boundary or back to t0
    int t = t0;
    for(;;) {
      const int i = index_in(t, a);
      const int tc = n[t][next3(i)]; // clockwise neighbour: across edge (a, v[prev])
      if(tc < 0) break;
      if(tc == t0) { t = t0; goto closed; }
      t = tc;
    }
    // t is the most clockwise triangle; walk counter-clockwise
    for(;;) {
      out.push_back(t);
      const int i = index_in(t, a);
      const int tn = n[t][prev3(i)];
      if(tn < 0) return false;
      t = tn;
      if(out.size() > 10000) return false; // corrupted
    }
  closed:
    for(;;) {
      out.push_back(t);
      const int i = index_in(t, a);
      t = n[t][prev3(i)];
      if(t == t0 || t < 0) break;
      if(out.size() > 10000) break;
    }
    return true;
  }

  /// vertices adjacent to a (unordered)
  void neighbors(int a, std::vector<int>& star_buf, std::vector<int>& out) const
  {
    out.clear();
    star(a, star_buf);
    for(int t : star_buf) {
      const int i = index_in(t, a);
      const int b = v[t][next3(i)], c = v[t][prev3(i)];
      if(std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
      if(std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    }
  }

  /// Build neighbour links from the triangle list (after filling v). Throws on non-manifold input.
  void build_adjacency()
  {
    struct He { int a, b, t, i; };
    std::vector<He> hes;
    hes.reserve(3 * v.size());
    for(int t = 0; t < int(v.size()); ++t) {
      if(!alive[t]) continue;
      for(int i = 0; i < 3; ++i) {
        int a = v[t][next3(i)], b = v[t][prev3(i)];
        hes.push_back({std::min(a, b), std::max(a, b), t, i});
      }
    }
    std::sort(hes.begin(), hes.end(), [](const He& x, const He& y) {
      return x.a != y.a ? x.a < y.a : x.b < y.b;
    });
    for(std::size_t k = 0; k < hes.size();) {
      std::size_t e = k + 1;
      while(e < hes.size() && hes[e].a == hes[k].a && hes[e].b == hes[k].b) ++e;
      if(e - k > 2)
        throw Invalid_input_error("non-manifold edge (" + std::to_string(hes[k].a) + ", " +
                                  std::to_string(hes[k].b) + ") shared by more than two triangles");
      if(e - k == 2) {
        const He& x = hes[k]; const He& y = hes[k + 1];
        // consistent orientation: edge must be traversed in opposite directions
        if(v[x.t][next3(x.i)] == v[y.t][next3(y.i)])
          throw Invalid_input_error("inconsistently oriented triangles " + std::to_string(x.t) +
                                    " and " + std::to_string(y.t));
        n[x.t][x.i] = y.t; n[y.t][y.i] = x.t;
      }
      k = e;
    }
    for(int t = 0; t < int(v.size()); ++t)
      if(alive[t]) for(int i = 0; i < 3; ++i) vtri[v[t][i]] = t;
  }

  // ---------------------------------------------------------------- local operations
  /// can edge (t, i) be flipped: interior, unconstrained, convex quadrilateral
  bool flip_is_topologically_valid(int t, int i) const;
  mutable std::vector<int> m_scratch;

  /// Flip the edge opposite v[t][i]. After the flip, t = (a, b, d), t2 = (d, c, a) where the old
  /// triangles were t = (a, b, c), t2 = (d, c, b).
  void flip(int t, int i);

  /// Split the edge (b, c) opposite a = v[t][i] at point p; returns the new vertex m.
  /// t = (a, b, c) becomes (a, b, m) plus (a, m, c); the neighbour t2 = (d, c, b) becomes
  /// (d, c, m) plus (d, m, b). The two halves inherit the edge's constraint.
  int split_edge(int t, int i, const Point& p, const Tensor& M);

  /// Split triangle t = (a, b, c) at its interior point p into (a, b, m), (b, c, m), (c, a, m);
  /// returns the new vertex m (free)
  int split_face(int t, const Point& p, const Tensor& M);

  /// Link condition for collapsing edge (a, b): the common neighbours of a and b are exactly the
  /// apexes of the triangles incident to the edge, and no other degeneracy appears.
  bool collapse_is_topologically_valid(int a, int b, std::vector<int>& sbuf,
                                       std::vector<int>& na, std::vector<int>& nb) const;

private:
  void fix_back_link(int nb, int old_t, int new_t);

public:
  /// Collapse edge (a, b): vertex a is removed and its triangles are attached to b, which is
  /// moved to `target`. The caller has checked the validity (link condition, orientation).
  void collapse(int a, int b, const Point& target, const Tensor& M);

  /// fills `origin` with the current indices (the identity on the live vertices)
  void track_origin()
  {
    origin.resize(point.size());
    for(int i = 0; i < int(point.size()); ++i) origin[i] = vertex_alive(i) ? i : -1;
  }

  /// Renumbers the mesh for memory locality: the live vertices in the Hilbert order of their
  /// points (CGAL::hilbert_sort, median policy: graded meshes are far from uniform), the live
  /// triangles by their smallest new vertex index (so a star is a few neighbouring slots); dead
  /// slots are dropped. Deterministic. Returns, per old vertex slot, its new index (-1: dead).
  /// The splits of a refinement append vertices in the order of the split pass (longest edges
  /// first: all over the domain), so without this the arrays of a large mesh are accessed at
  /// random (issue 15: 2D vertex updates 5x slower at 200k vertices than at 2k).
  std::vector<int> renumber_spatially()
  {
    cells_reset = true;
    typedef CGAL::Simple_cartesian<double> K;
    typedef std::conditional_t<N == 2, K::Point_2, K::Point_3> KP;
    std::vector<KP> kp(point.size());
    std::vector<int> order;
    order.reserve(n_live_vertices);
    for(int i = 0; i < int(point.size()); ++i)
      if(vertex_alive(i)) {
        if constexpr(N == 2) kp[i] = KP(point[i][0], point[i][1]);
        else kp[i] = KP(point[i][0], point[i][1], point[i][2]);
        order.push_back(i);
      }
    typedef decltype(CGAL::make_property_map(kp)) Map;
    typedef std::conditional_t<N == 2, CGAL::Spatial_sort_traits_adapter_2<K, Map>,
                               CGAL::Spatial_sort_traits_adapter_3<K, Map>> Traits;
    typedef std::conditional_t<N == 2, CGAL::Hilbert_sort_2<Traits, CGAL::Hilbert_sort_median_policy>,
                               CGAL::Hilbert_sort_3<Traits, CGAL::Hilbert_sort_median_policy>> Sort;
    Sort(Traits(CGAL::make_property_map(kp)))(order.begin(), order.end());
    std::vector<int> new_v(point.size(), -1);
    for(int k = 0; k < int(order.size()); ++k) new_v[order[k]] = k;
    // triangles: by smallest new vertex index, ties by old index (stable)
    std::vector<std::pair<int, int>> tk;
    tk.reserve(n_live_triangles);
    for(int t = 0; t < int(v.size()); ++t)
      if(alive[t]) tk.emplace_back(std::min({new_v[v[t][0]], new_v[v[t][1]], new_v[v[t][2]]}), t);
    std::sort(tk.begin(), tk.end());
    std::vector<int> new_t(v.size(), -1);
    for(int k = 0; k < int(tk.size()); ++k) new_t[tk[k].second] = k;
    auto permute = [](auto& a, const std::vector<int>& old_of_new) {
      std::remove_reference_t<decltype(a)> b;
      b.reserve(std::max(a.capacity(), old_of_new.size())); // the capacity is kept: the next splits do not reallocate
      for(int o : old_of_new) b.push_back(a[o]);
      a.swap(b);
    };
    std::vector<int> old_t(tk.size());
    for(int k = 0; k < int(tk.size()); ++k) old_t[k] = tk[k].second;
    permute(point, order); permute(tensor, order); permute(kind, order); permute(seg, order); permute(vtri, order);
    if(!origin.empty()) permute(origin, order);
    // the ages: re-ranked 0 .. live triangles - 1, then kept with their triangles
    {
      std::vector<int> by_age, buffer;
      triangles_by_age(by_age, buffer, [](int) { return true; });
      for(unsigned rank = 0; rank < by_age.size(); ++rank) birth[by_age[rank]] = rank;
      next_birth = unsigned(by_age.size());
    }
    permute(birth, old_t);
    permute(v, old_t); permute(n, old_t); permute(eseg, old_t); permute(ref, old_t); permute(alive, old_t);
    for(int& t : vtri) t = new_t[t];
    for(auto& tv : v) for(int& x : tv) x = new_v[x];
    for(auto& tn : n) for(int& x : tn) if(x >= 0) x = new_t[x];
    free_vertices.clear();
    free_triangles.clear();
    return new_v;
  }

  /// number of distinct segments incident to a vertex via constrained edges (for classification)
  void incident_constrained_edges(int a, std::vector<int>& star_buf, std::vector<std::pair<int, int>>& out) const
  {
    out.clear();
    const bool closed = star(a, star_buf);
    (void)closed;
    for(int t : star_buf) {
      const int i = index_in(t, a);
      // edges (a, v[next]) opposite prev, and (a, v[prev]) opposite next
      const int jn = next3(i), jp = prev3(i);
      if(eseg[t][jp] >= 0) add_unique(out, v[t][jn], eseg[t][jp]);
      if(eseg[t][jn] >= 0) add_unique(out, v[t][jp], eseg[t][jn]);
    }
  }

  /// classify every vertex: FREE (no constrained edge), SEGMENT (exactly two constrained edges on
  /// one segment), CORNER otherwise. Boundary edges must be constrained (call after assigning eseg).
  void classify_vertices()
  {
    std::vector<int> sb;
    std::vector<std::pair<int, int>> ce;
    for(int a = 0; a < int(point.size()); ++a) {
      if(!vertex_alive(a)) continue;
      incident_constrained_edges(a, sb, ce);
      if(ce.empty()) { kind[a] = FREE_VERTEX; seg[a] = -1; }
      else if(ce.size() == 2 && ce[0].second == ce[1].second) { kind[a] = SEGMENT_VERTEX; seg[a] = ce[0].second; }
      else { kind[a] = CORNER_VERTEX; seg[a] = -1; }
    }
  }

private:
  static void add_unique(std::vector<std::pair<int, int>>& out, int w, int s)
  {
    for(auto& e : out) if(e.first == w) return;
    out.emplace_back(w, s);
  }
};

typedef Triangle_mesh<2> Triangle_mesh_2;
typedef Triangle_mesh<3> Triangle_mesh_3;

} // namespace internal
} // namespace LCT
} // namespace CGAL

#include <CGAL/LCT/internal/Triangle_mesh/operations.h>

#endif // CGAL_LCT_INTERNAL_TRIANGLE_MESH_H
