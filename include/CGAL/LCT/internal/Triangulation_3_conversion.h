// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGULATION_3_CONVERSION_H
#define CGAL_LCT_INTERNAL_TRIANGULATION_3_CONVERSION_H

// The conversions between CGAL's 3D triangulations and the arrays / working mesh of the volume
// pipeline: the domain cells of a Triangulation_3 as arrays and the triangulation rebuilt from
// arrays (lct_optimize_mesh_3(tr, ...)); the import of a Mesh_complex_3_in_triangulation_3 into the working tetrahedral mesh and its
// boundary (cells, boundary and interface facets with their patches, the complex's curves and
// corners), and the write-back of the result into the complex (triangulation rebuilt with
// CGAL::build_triangulation(), subdomain, patch, curve and corner indices, vertex dimensions,
// the protecting-ball weights c3t3.is_valid() asks for). Used by lct_optimize_mesh_3(c3t3, ...).

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/Tetrahedral_mesh_3.h>
#include <CGAL/LCT/internal/Domain_complement_3.h>
#include <CGAL/LCT/internal/Tet_domain_3.h>
#include <CGAL/LCT/internal/Tet_mesh_3.h>
#include <CGAL/LCT/internal/Volume_boundary_3.h>
#include <CGAL/Mesh_3/tet_soup_to_c3t3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

// what the cell and vertex bases of a triangulation offer
template <typename T, typename = void> struct is_c3t3 : std::false_type {};
template <typename T> struct is_c3t3<T, std::void_t<typename T::Cells_in_complex_iterator>> : std::true_type {};
template <typename C, typename = void> struct has_subdomain_index : std::false_type {};
template <typename C>
struct has_subdomain_index<C, std::void_t<decltype(std::declval<C&>().set_subdomain_index(std::declval<const C&>().subdomain_index()))>>
  : std::true_type {};
template <typename V, typename = void> struct has_set_dimension : std::false_type {};
template <typename V> struct has_set_dimension<V, std::void_t<decltype(std::declval<V&>().set_dimension(0))>> : std::true_type {};

/// The subdomains of a triangulation's cells: with a subdomain index in the cell base, the cells
/// of index `Subdomain_index()` are outside and the others get keys 1, 2, ... by index; without,
/// every finite cell is inside with key 1
template <typename Cell, bool = has_subdomain_index<Cell>::value>
struct Cell_subdomains
{
  bool in_domain(const Cell&) const { return true; }
  int key(const Cell&) { return 1; }
  void set(Cell&, int) const {}
};
template <typename Cell>
struct Cell_subdomains<Cell, true>
{
  typedef std::decay_t<decltype(std::declval<Cell&>().subdomain_index())> Subdomain_index;
  std::vector<Subdomain_index> index; // by key - 1
  bool in_domain(const Cell& c) const { return !(c.subdomain_index() == Subdomain_index()); }
  int key(const Cell& c)
  {
    for(std::size_t k = 0; k < index.size(); ++k) if(index[k] == c.subdomain_index()) return int(k) + 1;
    index.push_back(c.subdomain_index());
    return int(index.size());
  }
  void set(Cell& c, int key) const { c.set_subdomain_index(key == 0 ? Subdomain_index() : index.at(std::size_t(key - 1))); }
};

/// the domain cells of a triangulation (see Cell_subdomains) as arrays, positively oriented
template <typename Tr, typename Subdomains>
void domain_cells_to_arrays(const Tr& tr, Subdomains& subdomains, Tetrahedral_mesh_3& mesh)
{
  std::map<typename Tr::Vertex_handle, int> id;
  mesh = Tetrahedral_mesh_3();
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    if(!subdomains.in_domain(*c)) continue;
    std::array<int, 4> t;
    for(int k = 0; k < 4; ++k) {
      const auto v = c->vertex(k);
      auto it = id.find(v);
      if(it == id.end()) {
        const auto& p = tr.point(v);
        mesh.points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
        it = id.emplace(v, int(mesh.points.size()) - 1).first;
      }
      t[k] = it->second;
    }
    if(signed_volume<3>({{mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]}}) < 0) std::swap(t[2], t[3]);
    mesh.tetrahedra.push_back(t);
    mesh.subdomains.push_back(subdomains.key(*c));
  }
}

/// Replaces the cells of `tr` by the tetrahedra `tets` (positively oriented) on the vertices
/// `pts`, and the cells outside them when their boundary is not one sphere (their new vertices
/// after pts: vh.size() > pts.size()); the infinite cells close the boundary, as
/// CGAL::build_triangulation() does, for any triangulation (no Mesh_3 cell base needed). `vh[i]`
/// is the handle of `pts[i]`; the first tets.size() finite cells created are those of `tets`.
template <typename Tr>
void rebuild_triangulation_3(Tr& tr, const std::vector<Eigen::Vector3d>& pts0, const std::vector<std::array<int, 4>>& tets0,
                             std::vector<typename Tr::Vertex_handle>& vh)
{
  std::vector<Eigen::Vector3d> pts(pts0);
  std::vector<std::array<int, 4>> tets(tets0);
  const std::vector<std::array<int, 4>> outside = cells_outside_domain(pts, tets0);
  tets.insert(tets.end(), outside.begin(), outside.end());
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Cell_handle Cell_handle;
  typedef typename Tr::Geom_traits::Point_3 Bare_point;
  tr.tds().clear();
  const Vertex_handle inf = tr.tds().create_vertex();
  tr.set_infinite_vertex(inf);
  vh.clear();
  for(const auto& x : pts) {
    const Vertex_handle v = tr.tds().create_vertex();
    v->set_point(typename Tr::Point(Bare_point(x[0], x[1], x[2])));
    vh.push_back(v);
  }
  std::map<std::array<Vertex_handle, 3>, std::vector<std::pair<Cell_handle, int>>> facets;
  auto add = [&](Cell_handle c, int i) {
    std::array<Vertex_handle, 3> f = {{c->vertex((i + 1) % 4), c->vertex((i + 2) % 4), c->vertex((i + 3) % 4)}};
    std::sort(f.begin(), f.end());
    auto& l = facets[f];
    if(l.size() >= 2) throw std::runtime_error("rebuild_triangulation_3: a facet of more than two cells");
    l.emplace_back(c, i);
  };
  for(const auto& t : tets) {
    const Cell_handle c = tr.tds().create_cell(vh[t[0]], vh[t[1]], vh[t[2]], vh[t[3]]);
    for(int j = 0; j < 4; ++j) {
      if(vh[t[j]]->cell() == Cell_handle()) vh[t[j]]->set_cell(c);
      add(c, j);
    }
  }
  std::vector<std::pair<Cell_handle, int>> open;
  for(const auto& kv : facets)
    if(kv.second.size() == 1) open.push_back(kv.second[0]);
  for(const auto& ci : open) {
    const Cell_handle c = ci.first;
    const int i = ci.second;
    // the orientation of CGAL::build_infinite_cells()
    const Cell_handle o = (i == 0 || i == 2)
                            ? tr.tds().create_cell(inf, c->vertex((i + 2) % 4), c->vertex((i + 1) % 4), c->vertex((i + 3) % 4))
                            : tr.tds().create_cell(inf, c->vertex((i + 3) % 4), c->vertex((i + 1) % 4), c->vertex((i + 2) % 4));
    if(inf->cell() == Cell_handle()) inf->set_cell(o);
    for(int j = 0; j < 4; ++j) add(o, j);
  }
  tr.tds().set_dimension(3);
  for(const auto& kv : facets) {
    if(kv.second.size() != 2) throw std::runtime_error("rebuild_triangulation_3: the boundary is not closed");
    tr.tds().set_adjacency(kv.second[0].first, kv.second[0].second, kv.second[1].first, kv.second[1].second);
  }
}


/// what the import of a complex keeps for the write-back
template <typename C3T3>
struct C3t3_import
{
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename C3T3::Surface_patch_index Surface_patch_index;
  typedef typename C3T3::Subdomain_index Subdomain_index;
  typedef typename C3T3::Curve_index Curve_index;
  typedef typename C3T3::Corner_index Corner_index;

  std::map<Vertex_handle, int> id;      // complex vertex -> mesh vertex
  std::vector<Eigen::Vector3d> pts;     // mesh vertices
  std::vector<std::array<int, 4>> tets; // positively oriented
  std::vector<int> subdomain;           // per tetrahedron: key 1, 2, ...
  std::map<int, Subdomain_index> subdomain_of; // key -> the complex's index
  std::vector<int> compact, bmap;       // mesh vertex <-> boundary vertex
  std::vector<Eigen::Vector3d> bp;      // boundary vertices
  std::vector<std::array<int, 3>> bf;   // boundary facets (outwards), boundary vertex indices
  std::vector<Surface_patch_index> bf_patch;
  std::set<Edge_key> features;          // boundary vertex indices
  std::map<Edge_key, Curve_index> complex_curve;
  std::vector<char> fixed;              // per boundary vertex: a corner of the complex
  std::map<int, Corner_index> corner_of;
  std::map<int, Surface_patch_index> patch_of; // our patch -> the complex's
  std::map<int, Curve_index> curve_of;         // our curve -> the complex's (if it is one)

  int vertex_id(const Tr& tr, Vertex_handle v)
  {
    const auto it = id.find(v);
    if(it != id.end()) return it->second;
    const auto& p = tr.point(v);
    pts.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    id[v] = int(pts.size()) - 1;
    return int(pts.size()) - 1;
  }
};

/// the cells in the complex, positively oriented, with subdomain keys 1, 2, ... by index
template <typename C3T3>
void import_c3t3_cells(const C3T3& c3t3, C3t3_import<C3T3>& in)
{
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<int, 4> t;
    for(int k = 0; k < 4; ++k) t[k] = in.vertex_id(c3t3.triangulation(), c->vertex(k));
    if(signed_volume<3>({{in.pts[t[0]], in.pts[t[1]], in.pts[t[2]], in.pts[t[3]]}}) < 0) std::swap(t[2], t[3]);
    in.tets.push_back(t);
    const auto si = c3t3.subdomain_index(c);
    int key = 0;
    for(const auto& kv : in.subdomain_of) if(kv.second == si) { key = kv.first; break; }
    if(key == 0) { key = int(in.subdomain_of.size()) + 1; in.subdomain_of[key] = si; }
    in.subdomain.push_back(key);
  }
}

/// the facets in the complex bounding a cell of it (outer boundary and internal interfaces), with
/// their patches; every boundary face of the cells must be one; oriented outwards (a facet
/// between two cells outwards from the cell of the smaller subdomain key)
template <typename C3T3>
void import_c3t3_facets(const C3T3& c3t3, C3t3_import<C3T3>& in)
{
  in.compact.assign(in.pts.size(), -1);
  std::size_t outer_facets = 0;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const auto c = f->first;
    const int i = f->second;
    const bool in0 = c3t3.is_in_complex(c), in1 = c3t3.is_in_complex(c->neighbor(i));
    if(!in0 && !in1) continue; // a facet of the complex not bounding any cell of it
    if(!in0 || !in1) ++outer_facets; // else an internal interface
    std::array<int, 3> g;
    for(int k = 0; k < 3; ++k) {
      const int v = in.vertex_id(c3t3.triangulation(), c->vertex((i + 1 + k) % 4));
      if(v >= int(in.compact.size())) in.compact.resize(v + 1, -1);
      if(in.compact[v] < 0) { in.compact[v] = int(in.bp.size()); in.bp.push_back(in.pts[v]); in.bmap.push_back(v); }
      g[k] = in.compact[v];
    }
    in.bf.push_back(g);
    in.bf_patch.push_back(c3t3.surface_patch_index(*f));
  }
  const auto faces = boundary_faces_of(in.pts, in.tets);
  if(faces.size() != outer_facets)
    throw Invalid_input_error("lct_optimize_mesh_3: " + std::to_string(faces.size()) +
                              " boundary faces of the cells in complex, but " + std::to_string(outer_facets) +
                              " boundary facets in the complex");
  std::unordered_map<Tet_face_key, int, Tet_face_hash> of;
  for(std::size_t t = 0; t < in.tets.size(); ++t)
    for(int k = 0; k < 4; ++k) {
      const auto& T = in.tets[t];
      const auto r = of.emplace(Tet_face_key(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]), int(4 * t + k));
      if(!r.second && in.subdomain[t] < in.subdomain[r.first->second / 4]) r.first->second = int(4 * t + k);
    }
  for(auto& g : in.bf) {
    const int x = in.bmap[g[0]], y = in.bmap[g[1]], z = in.bmap[g[2]];
    const int tk = of.at(Tet_face_key(x, y, z));
    const auto& T = in.tets[tk / 4];
    if(signed_volume<3>({{in.pts[x], in.pts[y], in.pts[z], in.pts[T[tk % 4]]}}) > 0) std::swap(g[1], g[2]);
  }
}

/// features: the edges between two patches and the complex's curves; corners: the complex's
template <typename C3T3>
void import_c3t3_features(const C3T3& c3t3, C3t3_import<C3T3>& in)
{
  typedef typename C3t3_import<C3T3>::Vertex_handle Vertex_handle;
  std::map<Edge_key, std::vector<int>> ef;
  for(int f = 0; f < int(in.bf.size()); ++f)
    for(int k = 0; k < 3; ++k) ef[edge_key(in.bf[f][k], in.bf[f][(k + 1) % 3])].push_back(f);
  for(const auto& kv : ef)
    if(kv.second.size() == 2 && !(in.bf_patch[kv.second[0]] == in.bf_patch[kv.second[1]])) in.features.insert(kv.first);
  auto boundary_id = [&](Vertex_handle v) {
    const auto it = in.id.find(v);
    return it == in.id.end() ? -1 : in.compact[it->second];
  };
  for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e) {
    const int a = boundary_id(e->first->vertex(e->second)), b = boundary_id(e->first->vertex(e->third));
    if(a < 0 || b < 0) continue;
    in.features.insert(edge_key(a, b));
    in.complex_curve[edge_key(a, b)] = c3t3.curve_index(*e);
  }
  in.fixed.assign(in.bp.size(), 0);
  for(auto vit = c3t3.vertices_in_complex_begin(); vit != c3t3.vertices_in_complex_end(); ++vit) {
    const int v = boundary_id(vit);
    if(v < 0) continue;
    in.fixed[v] = 1;
    in.corner_of[v] = c3t3.corner_index(vit);
  }
}

/// the whole import: the working boundary of the complex, with our patches and curves mapped to
/// the complex's (the working mesh is then make_tet_mesh(in.pts, in.tets, in.subdomain, b, in.bmap))
template <typename C3T3>
Volume_boundary_3 import_c3t3(const C3T3& c3t3, double feature_angle, C3t3_import<C3T3>& in)
{
  import_c3t3_cells(c3t3, in);
  import_c3t3_facets(c3t3, in);
  import_c3t3_features(c3t3, in);
  Volume_boundary_3 b = build_volume_boundary(in.bp, in.bf, feature_angle, in.features, in.fixed, true);
  for(std::size_t f = 0; f < in.bf.size(); ++f) in.patch_of[b.face_patch[f]] = in.bf_patch[f];
  for(const auto& e : b.edge_curve) {
    const auto it = in.complex_curve.find(e.first);
    if(it != in.complex_curve.end()) in.curve_of[e.second] = it->second;
  }
  return b;
}

/// the triangulation of the complex rebuilt from the working mesh (exported as P, T, S with
/// old_index), with the complex's subdomain indices and boundary patches, and the cells outside
/// the domain when its boundary is not one sphere; vh[i + 1] is the handle of P[i]
template <typename C3T3>
void rebuild_c3t3_cells(const Tet_mesh_3& m, const C3t3_import<C3T3>& in, const std::vector<Eigen::Vector3d>& P,
                        const std::vector<std::array<int, 4>>& T, const std::vector<int>& S,
                        const std::vector<int>& new_id, C3T3& c3t3,
                        std::vector<typename C3t3_import<C3T3>::Vertex_handle>& vh)
{
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Geom_traits::Point_3 Bare_point;
  Tr& tr = c3t3.triangulation();
  // the cells outside the domain when its boundary is not one sphere (Domain_complement_3.h):
  // their new vertices come after P, the cells get subdomain index 0 (outside the complex)
  std::vector<Eigen::Vector3d> all_points(P);
  const std::vector<std::array<int, 4>> outside = cells_outside_domain(all_points, T);
  std::vector<typename Tr::Point> points;
  for(const auto& x : all_points) points.push_back(typename Tr::Point(Bare_point(x[0], x[1], x[2])));
  std::vector<std::array<int, 5>> cells;
  for(std::size_t t = 0; t < T.size(); ++t) cells.push_back({{T[t][0], T[t][1], T[t][2], T[t][3], 0}});
  for(const auto& c : outside) cells.push_back({{c[0], c[1], c[2], c[3], 0}});
  std::map<std::array<int, 3>, typename C3T3::Surface_patch_index> border;
  for(const auto& kv : m.boundary_face) {
    std::array<int, 3> f = {{new_id[kv.first.v[0]], new_id[kv.first.v[1]], new_id[kv.first.v[2]]}};
    std::sort(f.begin(), f.end()); // the smallest first: a circular permutation of one orientation
    border[f] = in.patch_of.at(kv.second);
    border[{{f[0], f[2], f[1]}}] = in.patch_of.at(kv.second);
  }
  c3t3.clear();
  if(!CGAL::build_triangulation<Tr, true>(tr, points, cells, border, vh))
    throw std::runtime_error("lct_optimize_mesh_3: rebuilding the triangulation failed");
  for(std::size_t i = P.size(); i < all_points.size(); ++i) vh[i + 1]->set_dimension(-1); // outside the domain
  // subdomain indices (build_triangulation took the int field; set the complex's own)
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) c->set_subdomain_index(typename C3T3::Subdomain_index());
  std::map<std::array<Vertex_handle, 4>, int> cell_sub;
  for(std::size_t t = 0; t < T.size(); ++t) {
    std::array<Vertex_handle, 4> key = {{vh[T[t][0] + 1], vh[T[t][1] + 1], vh[T[t][2] + 1], vh[T[t][3] + 1]}};
    std::sort(key.begin(), key.end());
    cell_sub[key] = S[t];
  }
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    std::array<Vertex_handle, 4> key = {{c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)}};
    std::sort(key.begin(), key.end());
    const auto it = cell_sub.find(key);
    if(it != cell_sub.end()) c->set_subdomain_index(in.subdomain_of.at(it->second));
  }
  c3t3.rescan_after_load_of_triangulation();
}

/// Mesh_3's protecting balls: c3t3.is_valid() asks the balls (weights) of the two ends of every
/// edge in the complex to intersect, i.e. the balls to cover the curves. One radius for all
/// feature vertices, 0.505 times the longest feature edge, does (the balls no longer keep other
/// vertices out, which only the regular triangulation, not kept anyway, would need).
template <typename C3T3>
void set_c3t3_feature_weights(C3T3& c3t3)
{
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Geom_traits::Point_3 Bare_point;
  Tr& tr = c3t3.triangulation();
  const auto cp = tr.geom_traits().construct_point_3_object();
  double longest = 0.;
  for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e)
    longest = (std::max)(longest, std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                    cp(tr.point(e->first, e->second)), cp(tr.point(e->first, e->third))))));
  const double w = 0.505 * longest * 0.505 * longest;
  for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e)
    for(const auto h : {e->first->vertex(e->second), e->first->vertex(e->third)}) {
      const Bare_point p = cp(tr.point(h));
      h->set_point(typename Tr::Point(p, w));
    }
}

/// the write-back: triangulation, subdomains, patches, feature edges with their curves, corners,
/// vertex dimensions and indices
template <typename C3T3>
void export_c3t3(const Tet_mesh_3& m, const C3t3_import<C3T3>& in, C3T3& c3t3)
{
  typedef typename C3t3_import<C3T3>::Vertex_handle Vertex_handle;
  typedef typename C3T3::Index Index;
  std::vector<Eigen::Vector3d> P;
  std::vector<std::array<int, 4>> T;
  std::vector<int> S, old_index;
  m.export_arrays(P, T, &S, nullptr, nullptr, nullptr, &old_index);
  std::vector<int> new_id(m.point.size(), -1);
  for(std::size_t i = 0; i < old_index.size(); ++i) new_id[old_index[i]] = int(i);
  std::vector<Vertex_handle> vh;
  rebuild_c3t3_cells(m, in, P, T, S, new_id, c3t3, vh);
  for(const auto& kv : m.feature_edge) {
    const int a = new_id[int(kv.first >> 32)], b = new_id[int(kv.first & 0xffffffffu)];
    const auto it = in.curve_of.find(kv.second);
    if(a < 0 || b < 0 || it == in.curve_of.end()) continue;
    c3t3.add_to_complex(vh[a + 1], vh[b + 1], it->second);
  }
  set_c3t3_feature_weights(c3t3);
  std::vector<int> original(m.point.size(), -1); // mesh vertex -> boundary vertex (corners)
  for(std::size_t i = 0; i < in.bmap.size(); ++i) original[in.bmap[i]] = int(i);
  for(std::size_t i = 0; i < old_index.size(); ++i) {
    const int v = old_index[i];
    const Vertex_handle h = vh[i + 1];
    switch(m.kind[v]) {
    case TET_CORNER: {
      const auto it = in.corner_of.find(original[v]);
      if(it != in.corner_of.end()) c3t3.add_to_complex(h, it->second);
      else c3t3.set_dimension(h, 1);
      break;
    }
    case TET_CURVE: {
      c3t3.set_dimension(h, 1);
      const auto it = in.curve_of.find(m.ref[v]);
      if(it != in.curve_of.end()) c3t3.set_index(h, Index(it->second));
      break;
    }
    case TET_SURFACE:
      c3t3.set_dimension(h, 2);
      c3t3.set_index(h, Index(in.patch_of.at(m.ref[v])));
      break;
    default: {
      c3t3.set_dimension(h, 3);
      const auto c = h->cell(); // the subdomain of one incident cell
      if(c3t3.is_in_complex(c)) c3t3.set_index(h, Index(c3t3.subdomain_index(c)));
      break;
    }
    }
  }
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TRIANGULATION_3_CONVERSION_H
