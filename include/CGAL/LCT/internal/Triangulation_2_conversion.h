// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGULATION_2_CONVERSION_H
#define CGAL_LCT_INTERNAL_TRIANGULATION_2_CONVERSION_H

// Import of a CGAL 2D triangulation (Triangulation_2, Delaunay_triangulation_2,
// Constrained_triangulation_2, Constrained_Delaunay_triangulation_2 and classes derived from them)
// into the arrays of the planar driver, and export of the optimised arrays into a triangulation
// whose class has no invariant that the result could break (Triangulation_2,
// Constrained_triangulation_2; never a Delaunay one: the LCT result is not Delaunay).

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <array>
#include <map>
#include <set>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

// class tests by derivation (Constrained_triangulation_plus_2<CDT> is a CDT, Delaunay_mesher's
// triangulations are CDTs, ...)
template <typename T>
struct Is_triangulation_2
{
  template <typename Gt, typename Tds>
  static std::true_type test(const Triangulation_2<Gt, Tds>*);
  static std::false_type test(...);
  static constexpr bool value = decltype(test(std::declval<const T*>()))::value;
};
template <typename T>
struct Is_constrained_triangulation_2
{
  template <typename Gt, typename Tds, typename Itag>
  static std::true_type test(const Constrained_triangulation_2<Gt, Tds, Itag>*);
  static std::false_type test(...);
  static constexpr bool value = decltype(test(std::declval<const T*>()))::value;
};
// the classes whose invariant (Delaunay, constrained Delaunay, regular) the result breaks
template <typename T>
struct Has_delaunay_invariant_2
{
  template <typename Gt, typename Tds, typename Itag>
  static std::true_type test(const Constrained_Delaunay_triangulation_2<Gt, Tds, Itag>*);
  template <typename Gt, typename Tds>
  static std::true_type test(const Delaunay_triangulation_2<Gt, Tds>*);
  template <typename Gt, typename Tds>
  static std::true_type test(const Regular_triangulation_2<Gt, Tds>*);
  static std::false_type test(...);
  static constexpr bool value = decltype(test(std::declval<const T*>()))::value;
};

// Constrained_triangulation_plus_2 keeps a constraint hierarchy that the rebuild cannot keep in step
template <typename T>
struct Is_constrained_triangulation_plus_2
{
  template <typename Tr>
  static std::true_type test(const Constrained_triangulation_plus_2<Tr>*);
  static std::false_type test(...);
  static constexpr bool value = decltype(test(std::declval<const T*>()))::value;
};

template <typename F, typename = void> struct Has_in_domain : std::false_type {};
template <typename F>
struct Has_in_domain<F, decltype(void(std::declval<F&>().is_in_domain()))> : std::true_type {};

template <typename FH>
bool face_in_domain(FH f, std::true_type) { return f->is_in_domain(); }
template <typename FH>
bool face_in_domain(FH, std::false_type) { return true; }
template <typename FH>
void set_face_in_domain(FH f, bool b, std::true_type) { f->set_in_domain(b); }
template <typename FH>
void set_face_in_domain(FH, bool, std::false_type) {}

/// The faces of `tr` in the domain (those with `is_in_domain()` true when the face type has it,
/// else all finite faces) as arrays, with the constrained edges among their edges (constrained
/// triangulations only). Unconstrained triangulations: the border of the faces (the convex hull)
/// is the domain's border, kept by the driver.
template <typename Tr>
void triangulation_2_to_arrays(const Tr& tr, std::vector<Eigen::Vector2d>& pts, std::vector<std::array<int, 3>>& tris,
                               std::vector<std::array<int, 2>>& constrained)
{
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef Has_in_domain<typename Tr::Face> Tag;
  if(tr.dimension() != 2) throw Invalid_input_error("lct_optimize_mesh_2: the triangulation has no face (dimension < 2)");
  std::map<Vertex_handle, int> id;
  pts.clear(); tris.clear(); constrained.clear();
  auto index = [&](Vertex_handle v) {
    auto it = id.find(v);
    if(it != id.end()) return it->second;
    const int i = int(pts.size());
    id.emplace(v, i);
    pts.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()));
    return i;
  };
  for(auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    if(!face_in_domain(f, Tag())) continue;
    tris.push_back({{index(f->vertex(0)), index(f->vertex(1)), index(f->vertex(2))}});
    if constexpr(Is_constrained_triangulation_2<Tr>::value) {
      for(int i = 0; i < 3; ++i)
        if(tr.is_constrained(std::make_pair(f, i)))
          constrained.push_back({{index(f->vertex(tr.ccw(i))), index(f->vertex(tr.cw(i)))}});
    }
  }
  if(tris.empty()) throw Invalid_input_error("lct_optimize_mesh_2: empty domain (no face in the domain)");
}

/// Writes the mesh (`pts`, counter-clockwise `tris`) into a `Constrained_triangulation_2`: every
/// vertex inserted, every mesh edge forced by a temporary constraint (so the mesh's triangles are
/// faces of `ct`; holes and concavities are triangulated too), then only `keep` stays constrained.
/// Faces of the mesh are in the domain, the others are not (when the face type tells).
template <typename CT>
void arrays_to_constrained_triangulation_2(const std::vector<Eigen::Vector2d>& pts, const std::vector<std::array<int, 3>>& tris,
                                           const std::vector<std::array<int, 2>>& keep_edges, CT& ct)
{
  typedef typename CT::Vertex_handle Vertex_handle;
  typedef typename CT::Geom_traits::Point_2 Point_2;
  typedef Has_in_domain<typename CT::Face> Tag;
  std::set<std::pair<int, int>> keep;
  for(const auto& e : keep_edges) keep.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  ct.clear();
  std::vector<Vertex_handle> vh(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) vh[i] = ct.insert(Point_2(pts[i][0], pts[i][1]));
  std::set<std::pair<int, int>> edges;
  for(const auto& t : tris)
    for(int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  for(const auto& e : edges) ct.insert_constraint(vh[e.first], vh[e.second]);
  std::set<std::array<int, 3>> tri_set;
  for(auto t : tris) { std::sort(t.begin(), t.end()); tri_set.insert(t); }
  std::map<Vertex_handle, int> nid;
  for(std::size_t i = 0; i < vh.size(); ++i) nid[vh[i]] = int(i);
  for(auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f) {
    std::array<int, 3> k = {{nid[f->vertex(0)], nid[f->vertex(1)], nid[f->vertex(2)]}};
    std::sort(k.begin(), k.end());
    set_face_in_domain(f, tri_set.count(k) > 0, Tag());
    for(int i = 0; i < 3; ++i) {
      const int a = nid[f->vertex(ct.ccw(i))], b = nid[f->vertex(ct.cw(i))];
      if(!keep.count({std::min(a, b), std::max(a, b)})) f->set_constraint(i, false);
    }
  }
  for(auto f = ct.all_faces_begin(); f != ct.all_faces_end(); ++f)
    if(ct.is_infinite(f)) set_face_in_domain(f, false, Tag());
}

/// The border of the mesh (`pts`, counter-clockwise `tris`) as a map from each border vertex to
/// the next one (the domain on the left). Throws `Invalid_input_error` unless the border is one
/// loop without a right turn: a mesh of a convex domain without holes, which an unconstrained
/// `Triangulation_2` can hold.
inline std::map<int, int> convex_border_loop(const std::vector<Eigen::Vector2d>& pts, const std::vector<std::array<int, 3>>& tris)
{
  // the border: directed edges without their opposite, and their chaining into one loop
  std::map<std::pair<int, int>, int> directed;
  for(std::size_t t = 0; t < tris.size(); ++t)
    for(int k = 0; k < 3; ++k) directed[{tris[t][k], tris[t][(k + 1) % 3]}] = int(t);
  std::map<int, int> border_next;
  for(const auto& d : directed)
    if(!directed.count({d.first.second, d.first.first})) {
      if(border_next.count(d.first.first))
        throw Invalid_input_error("lct_optimize_mesh_2: the mesh's border is not one loop (a Triangulation_2 cannot hold it; "
                                  "use a Constrained_triangulation_2)");
      border_next[d.first.first] = d.first.second;
    }
  if(border_next.size() < 3) throw Invalid_input_error("lct_optimize_mesh_2: the mesh has no border loop");
  {
    int v = border_next.begin()->first;
    std::size_t n = 0;
    do {
      const int w = border_next.at(v), x = border_next.at(w);
      const Eigen::Vector2d a = pts[w] - pts[v], b = pts[x] - pts[w];
      const double cross = a[0] * b[1] - a[1] * b[0];
      if(cross < -1e-12 * a.norm() * b.norm())
        throw Invalid_input_error("lct_optimize_mesh_2: the domain is not convex (a Triangulation_2 cannot hold it; "
                                  "use a Constrained_triangulation_2)");
      v = w;
      ++n;
    } while(v != border_next.begin()->first && n <= border_next.size());
    if(n != border_next.size())
      throw Invalid_input_error("lct_optimize_mesh_2: the mesh has several border loops (holes: a Triangulation_2 cannot hold it; "
                                "use a Constrained_triangulation_2)");
  }
  return border_next;
}

/// Writes the mesh (`pts`, counter-clockwise `tris`) into an unconstrained `Triangulation_2`,
/// through its data structure: the mesh's faces, one infinite face per border edge. The mesh must
/// cover the convex hull of its vertices (see `convex_border_loop()`).
template <typename Tr>
void arrays_to_triangulation_2(const std::vector<Eigen::Vector2d>& pts, const std::vector<std::array<int, 3>>& tris, Tr& tr)
{
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Face_handle Face_handle;
  typedef typename Tr::Geom_traits::Point_2 Point_2;
  typedef Has_in_domain<typename Tr::Face> Tag;
  const std::map<int, int> border_next = convex_border_loop(pts, tris);
  // The border vertices that slid along a hull edge, or were inserted on one, are on it up to
  // rounding, and CGAL's exact predicates see half of them a hair inside the hull, which a
  // Triangulation_2 does not allow. Those are pushed out by a few units in the last place, until
  // no border turn is a right turn.
  std::vector<Point_2> P;
  for(const auto& p : pts) P.emplace_back(p[0], p[1]);
  {
    const auto orientation = tr.geom_traits().orientation_2_object();
    std::map<int, int> border_prev;
    for(const auto& b : border_next) border_prev[b.second] = b.first;
    for(int pass = 0, changed = 1; changed; ++pass) {
      if(pass > 64) throw Invalid_input_error("lct_optimize_mesh_2: the border of the result cannot be made convex");
      changed = 0;
      for(const auto& b : border_next) {
        const int v = b.first, u = border_prev.at(v), w = b.second;
        if(orientation(P[u], P[v], P[w]) != RIGHT_TURN) continue;
        const double nx = CGAL::to_double(P[w].y() - P[u].y()), ny = CGAL::to_double(P[u].x() - P[w].x()); // outwards
        double x = CGAL::to_double(P[v].x()), y = CGAL::to_double(P[v].y());
        for(int k = 0; k < 8 && orientation(P[u], Point_2(x, y), P[w]) == RIGHT_TURN; ++k) {
          if(nx != 0) x = std::nextafter(x, nx > 0 ? HUGE_VAL : -HUGE_VAL);
          if(ny != 0) y = std::nextafter(y, ny > 0 ? HUGE_VAL : -HUGE_VAL);
        }
        P[v] = Point_2(x, y);
        changed = 1;
      }
    }
  }
  tr.clear();
  auto& tds = tr.tds();
  const Vertex_handle inf = tr.infinite_vertex();
  { // clear() leaves the face of the dimension -1 data structure: remove it
    std::vector<Face_handle> stray;
    for(auto f = tds.faces().begin(); f != tds.faces().end(); ++f) stray.push_back(f); // faces_begin() is empty below dimension 2
    for(const Face_handle& f : stray) tds.delete_face(f);
  }
  std::vector<Vertex_handle> vh(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) {
    vh[i] = tds.create_vertex();
    vh[i]->set_point(P[i]);
  }
  std::vector<Face_handle> faces;
  for(const auto& t : tris) {
    const Face_handle f = tds.create_face(vh[t[0]], vh[t[1]], vh[t[2]]);
    set_face_in_domain(f, true, Tag());
    faces.push_back(f);
  }
  for(const auto& b : border_next) { // the border edge (a, b) of a ccw face: the infinite face (b, a, inf) is ccw
    const Face_handle f = tds.create_face(vh[b.second], vh[b.first], inf);
    set_face_in_domain(f, false, Tag());
    faces.push_back(f);
  }
  // neighbours: each edge is shared by exactly two faces
  std::map<std::pair<Vertex_handle, Vertex_handle>, std::pair<Face_handle, int>> open;
  for(const Face_handle& f : faces)
    for(int i = 0; i < 3; ++i) {
      const Vertex_handle a = f->vertex(Tr::ccw(i)), b = f->vertex(Tr::cw(i));
      const auto it = open.find({b, a});
      if(it != open.end()) {
        f->set_neighbor(i, it->second.first);
        it->second.first->set_neighbor(it->second.second, f);
        open.erase(it);
      } else {
        open.emplace(std::make_pair(a, b), std::make_pair(f, i));
      }
      a->set_face(f);
    }
  CGAL_assertion(open.empty());
  tds.set_dimension(2);
  for(auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f)
    if(tr.orientation(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()) != LEFT_TURN)
      throw Invalid_input_error("lct_optimize_mesh_2: a triangle of the result is degenerate in the output triangulation");
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TRIANGULATION_2_CONVERSION_H
