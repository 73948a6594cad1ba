// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_DOMAIN_2_H
#define CGAL_LCT_INTERNAL_DOMAIN_2_H

// Building the 2D working mesh: from a polygonal domain (outer boundary and holes, checked by
// Polygon_domain_2.h) through a CGAL constrained Delaunay triangulation of the boundary vertices
// (the paper's initial mesh), or from a given triangulation (points + triangles); and exporting
// it back to arrays.

#include <CGAL/LCT/internal/Triangle_mesh.h>
#include <CGAL/LCT/internal/Polygon_domain_2.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/defaults.h>
#include <CGAL/LCT/Exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// Split every boundary segment into pieces of metric length about `target` (at least one piece).
template <typename MetricField>
std::vector<std::vector<std::pair<Vec<2>, int>>>
discretise_boundary(const std::vector<Polygon_loop_2>& loops, const MetricField& metric, double target,
                    std::vector<Segment_2>& segments,
                    std::size_t max_vertices = defaults::maximum_number_of_vertices)
{
  std::vector<std::vector<std::pair<Vec<2>, int>>> out; // (point, segment index of the piece starting here)
  double total_pieces = 0.;
  for(const auto& l : loops) {
    out.emplace_back();
    for(std::size_t i = 0; i < l.size(); ++i) {
      const Vec<2> a = l[i], b = l[(i + 1) % l.size()];
      const int s = int(segments.size());
      segments.push_back({a, b});
      // metric length by the midpoint rule on 64 pieces
      const int nq = 64;
      std::vector<double> cum(nq + 1, 0.);
      for(int k = 0; k < nq; ++k) {
        const Vec<2> p = a + (b - a) * ((k + 0.5) / nq);
        const Mat<2> M = metric(p);
        check_spd<2>(M, p, "metric field");
        const Vec<2> e = (b - a) / nq;
        cum[k + 1] = cum[k] + std::sqrt(e.dot(M * e));
      }
      const double want_pieces = cum[nq] / target;
      total_pieces += std::isfinite(want_pieces) ? want_pieces : std::numeric_limits<double>::infinity();
      if(!(total_pieces <= double(max_vertices)))
        throw Invalid_input_error("the metric asks for more than " + std::to_string(max_vertices) +
                                  " vertices on the boundary (maximum_number_of_vertices)");
      const int pieces = std::max(1, int(std::lround(want_pieces)));
      out.back().push_back({a, s});
      int k = 0;
      for(int j = 1; j < pieces; ++j) {
        const double want = cum[nq] * j / pieces;
        while(k < nq && cum[k + 1] < want) ++k;
        const double f = (cum[k + 1] > cum[k]) ? (want - cum[k]) / (cum[k + 1] - cum[k]) : 0.;
        out.back().push_back({a + (b - a) * ((k + f) / nq), s});
      }
    }
  }
  return out;
}

/// the nesting level of every face of `cdt` in its face info (CGAL's polygon_triangulation
/// example): 0 outside, +1 across each constrained edge; the domain is the odd levels
template <typename CDT>
void mark_nesting_levels(CDT& cdt)
{
  typedef typename CDT::Face_handle Face_handle;
  typedef typename CDT::Edge Edge;
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::list<Edge> border;
  auto mark = [&](Face_handle start, int index) {
    if(start->info() != -1) return;
    std::list<Face_handle> queue;
    queue.push_back(start);
    while(!queue.empty()) {
      Face_handle fh = queue.front();
      queue.pop_front();
      if(fh->info() == -1) {
        fh->info() = index;
        for(int i = 0; i < 3; i++) {
          Edge e(fh, i);
          Face_handle n = fh->neighbor(i);
          if(n->info() == -1) {
            if(cdt.is_constrained(e)) border.push_back(e);
            else queue.push_back(n);
          }
        }
      }
    }
  };
  mark(cdt.infinite_face(), 0);
  while(!border.empty()) {
    Edge e = border.front();
    border.pop_front();
    Face_handle n = e.first->neighbor(e.second);
    if(n->info() == -1) mark(n, e.first->info() + 1);
  }
}

/// Inserts the boundary points of `pieces` (discretise_boundary) into `cdt`, with a constrained
/// edge between consecutive points of each loop, and numbers the vertices (info) in boundary
/// order. Throws when the loops touch (a point twice, or crossing constraints).
template <typename CDT, typename Pieces>
void insert_boundary(const Pieces& pieces, CDT& cdt)
{
  typedef typename CDT::Geom_traits::Point_2 Point_2;
  typedef typename CDT::Vertex_handle Vertex_handle;
  std::size_t n_boundary = 0;
  for(const auto& l : pieces) n_boundary += l.size();
  const std::string touching = "boundary loops touch each other (a vertex is shared or lies on another loop)";
  if(n_boundary <= defaults::ordered_boundary_insertion) {
    // the boundary points in their order along the loops, each constrained edge after its loop
    for(const auto& loop : pieces) {
      std::vector<Vertex_handle> vh;
      for(const auto& pc : loop) vh.push_back(cdt.insert(Point_2(pc.first[0], pc.first[1])));
      for(std::size_t i = 0; i < vh.size(); ++i) cdt.insert_constraint(vh[i], vh[(i + 1) % vh.size()]);
    }
    int next_id = 0;
    for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) v->info() = next_id++;
  } else {
    // A long boundary: inserted one by one along a straight side, each point flips about as many
    // edges as there are points before it (a hostile metric's 41 641 points on a triangle took
    // 4.7 s, and minutes under the sanitizers; the fuzz target optimize_2 found it). CGAL's range
    // insertion sorts them spatially first (0.035 s); the vertices are then numbered in boundary
    // order, as the ordered insertion numbers them. Up to defaults::ordered_boundary_insertion
    // points the ordered insertion is kept: the start meshes, and so the results, of every
    // example are defined by its order of the triangles.
    std::vector<std::pair<Point_2, int>> pts;
    pts.reserve(n_boundary);
    for(const auto& loop : pieces)
      for(const auto& pc : loop) pts.push_back({Point_2(pc.first[0], pc.first[1]), int(pts.size())});
    cdt.insert(pts.begin(), pts.end());
    std::vector<Vertex_handle> vh(n_boundary);
    for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) vh[v->info()] = v;
    for(const auto& h : vh)
      if(h == Vertex_handle()) throw Invalid_input_error(touching); // a point inserted twice
    std::size_t first = 0;
    for(const auto& loop : pieces) {
      for(std::size_t i = 0; i < loop.size(); ++i) cdt.insert_constraint(vh[first + i], vh[first + (i + 1) % loop.size()]);
      first += loop.size();
    }
    for(std::size_t g = 0; g < n_boundary; ++g) vh[g]->info() = int(g);
  }
  if(cdt.number_of_vertices() != n_boundary) throw Invalid_input_error(touching);
}

/// Constrained Delaunay triangulation of the boundary vertices, domain = odd nesting level.
template <typename MetricField>
void build_mesh_from_polygon(const std::vector<Polygon_loop_2>& loops, const MetricField& metric,
                             double boundary_edge_length, Triangle_mesh_2& mesh)
{
  validate_polygon_domain(loops);
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef Triangulation_vertex_base_with_info_2<int, K> Vb;
  typedef Constrained_triangulation_face_base_2<K> Cfb;
  typedef Triangulation_face_base_with_info_2<int, K, Cfb> Fb;
  typedef Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef Constrained_Delaunay_triangulation_2<K, Tds, Exact_predicates_tag> CDT;

  mesh = Triangle_mesh_2();
  std::vector<Segment_2>& segments = mesh.segments;
  auto pieces = discretise_boundary(loops, metric, boundary_edge_length, segments);
  CDT cdt;
  std::map<std::pair<int, int>, int> edge_seg;
  insert_boundary(pieces, cdt);
  std::map<std::pair<double, double>, int> id_of;
  for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    id_of[{v->point().x(), v->point().y()}] = v->info();
  for(const auto& loop : pieces)
    for(std::size_t i = 0; i < loop.size(); ++i) {
      const auto& p = loop[i].first;
      const auto& q = loop[(i + 1) % loop.size()].first;
      const int a = id_of.at({p[0], p[1]}), b = id_of.at({q[0], q[1]});
      edge_seg[{std::min(a, b), std::max(a, b)}] = loop[i].second;
    }
  mark_nesting_levels(cdt);
  // import
  std::vector<Vec<2>> pts(cdt.number_of_vertices());
  for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    pts[v->info()] = Vec<2>(v->point().x(), v->point().y());
  for(const auto& p : pts) mesh.add_vertex(p, Mat<2>::Identity(), FREE_VERTEX, -1);
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if(f->info() % 2 != 1) continue;
    mesh.add_triangle(f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info(), 0);
  }
  if(mesh.number_of_triangles() == 0) throw Invalid_input_error("empty domain: no triangle inside the boundary");
  mesh.build_adjacency();
  for(int t = 0; t < int(mesh.v.size()); ++t)
    for(int i = 0; i < 3; ++i) {
      const int a = mesh.v[t][next3(i)], b = mesh.v[t][prev3(i)];
      auto it = edge_seg.find({std::min(a, b), std::max(a, b)});
      if(it != edge_seg.end()) mesh.eseg[t][i] = it->second;
    }
  mesh.classify_vertices();
}

/// the vertices and the triangles of a triangulation into `mesh` (adjacency built), reoriented
/// counter-clockwise if most are clockwise; a non-finite vertex, an index out of range, a
/// degenerate triangle or a mix of orientations throws Invalid_input_error
inline void add_oriented_triangles(const std::vector<Vec<2>>& pts, const std::vector<std::array<int, 3>>& tris,
                                   Triangle_mesh_2& mesh)
{
  for(std::size_t i = 0; i < pts.size(); ++i) {
    if(!pts[i].allFinite()) throw Invalid_input_error("vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
    mesh.add_vertex(pts[i], Mat<2>::Identity(), FREE_VERTEX, -1);
  }
  int npos = 0, nneg = 0;
  for(std::size_t t = 0; t < tris.size(); ++t) {
    for(int k = 0; k < 3; ++k)
      if(tris[t][k] < 0 || tris[t][k] >= int(pts.size()))
        throw Invalid_input_error("triangle " + std::to_string(t + 1) + " has a vertex index out of range");
    const double a = signed_volume<2>({{pts[tris[t][0]], pts[tris[t][1]], pts[tris[t][2]]}});
    if(a > 0) ++npos; else if(a < 0) ++nneg;
    else throw Invalid_input_error("triangle " + std::to_string(t + 1) + " is degenerate (zero area)");
  }
  const bool flip = nneg > npos;
  if(npos > 0 && nneg > 0) {
    for(std::size_t t = 0; t < tris.size(); ++t) {
      const double a = signed_volume<2>({{pts[tris[t][0]], pts[tris[t][1]], pts[tris[t][2]]}});
      if((a < 0) != flip)
        throw Invalid_input_error("triangle " + std::to_string(t + 1) + " is inverted (orientation opposite to the rest of the mesh)");
    }
  }
  for(const auto& t : tris) {
    if(flip) mesh.add_triangle(t[0], t[2], t[1], 0);
    else mesh.add_triangle(t[0], t[1], t[2], 0);
  }
  mesh.build_adjacency();
}

/// every vertex used, in a single fan of triangles (manifold), and every `constrained` edge an
/// edge of the triangulation
inline void check_triangulation_input(const std::vector<Vec<2>>& pts, const std::vector<std::array<int, 3>>& tris,
                                      const std::vector<std::array<int, 2>>& constrained, const Triangle_mesh_2& mesh)
{
  for(std::size_t i = 0; i < pts.size(); ++i)
    if(mesh.vtri[i] < 0) throw Invalid_input_error("vertex " + std::to_string(i + 1) + " is not used by any triangle");
  {
    // manifold vertices: the fan found by walking the neighbours holds every incident triangle
    std::vector<int> incident(pts.size(), 0), fan;
    for(const auto& t : tris) for(int k = 0; k < 3; ++k) incident[t[k]]++;
    for(std::size_t i = 0; i < pts.size(); ++i) {
      mesh.star(int(i), fan);
      if(int(fan.size()) != incident[i])
        throw Invalid_input_error("non-manifold vertex " + std::to_string(i + 1) + ": its " + std::to_string(incident[i]) +
                                  " triangles do not form a single fan");
    }
  }
  std::map<std::pair<int, int>, int> mesh_edges;
  for(const auto& t : tris)
    for(int k = 0; k < 3; ++k) mesh_edges[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}] = 1;
  for(std::size_t k = 0; k < constrained.size(); ++k) {
    const auto& e = constrained[k];
    if(e[0] < 0 || e[1] < 0 || e[0] >= int(pts.size()) || e[1] >= int(pts.size()))
      throw Invalid_input_error("constrained edge " + std::to_string(k + 1) + " has a vertex index out of range");
    if(!mesh_edges.count({std::min(e[0], e[1]), std::max(e[0], e[1])}))
      throw Invalid_input_error("constrained edge " + std::to_string(k + 1) + " (" + std::to_string(e[0] + 1) + ", " +
                                std::to_string(e[1] + 1) + ") is not an edge of the triangulation");
  }
}

/// The constrained edges (the border and `constrained`) grouped into maximal collinear chains,
/// broken at `corners`: one segment per chain, from its two extreme points, in `mesh.segments`,
/// and `mesh.eseg` of each constrained side
inline void assign_constrained_segments(const std::vector<Vec<2>>& pts, const std::vector<std::array<int, 2>>& constrained,
                                        const std::vector<int>& corners, Triangle_mesh_2& mesh)
{
  // constrained edges: boundary + listed
  std::map<std::pair<int, int>, int> cons;
  for(const auto& e : constrained) cons[{std::min(e[0], e[1]), std::max(e[0], e[1])}] = -1;
  for(int t = 0; t < int(mesh.v.size()); ++t)
    for(int i = 0; i < 3; ++i) {
      const int a = mesh.v[t][next3(i)], b = mesh.v[t][prev3(i)];
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      if(mesh.n[t][i] < 0 || cons.count(key)) cons[key] = -1;
    }
  // group into collinear chains: union-find over edges sharing a vertex of degree 2 with collinear directions
  std::map<int, std::vector<int>> inc; // vertex -> constrained edge ids
  std::vector<std::array<int, 2>> E;
  for(auto& kv : cons) E.push_back({{kv.first.first, kv.first.second}});
  for(int e = 0; e < int(E.size()); ++e) { inc[E[e][0]].push_back(e); inc[E[e][1]].push_back(e); }
  std::vector<int> parent(E.size());
  for(std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  std::vector<char> is_corner(pts.size(), 0);
  for(int c : corners) if(c >= 0 && c < int(pts.size())) is_corner[c] = 1;
  for(auto& kv : inc) {
    const int vtx = kv.first;
    if(kv.second.size() != 2 || is_corner[vtx]) continue;
    const auto& e1 = E[kv.second[0]];
    const auto& e2 = E[kv.second[1]];
    const Vec<2> d1 = pts[e1[0] == vtx ? e1[1] : e1[0]] - pts[vtx];
    const Vec<2> d2 = pts[e2[0] == vtx ? e2[1] : e2[0]] - pts[vtx];
    const double cr = d1[0] * d2[1] - d1[1] * d2[0];
    if(std::abs(cr) <= 1e-9 * d1.norm() * d2.norm() && d1.dot(d2) < 0)
      parent[find(kv.second[0])] = find(kv.second[1]);
  }
  // a segment per chain: from the two extreme points along the chain direction
  std::map<int, int> seg_of_root;
  std::vector<int> seg_of_edge(E.size());
  for(int e = 0; e < int(E.size()); ++e) {
    const int r = find(e);
    auto it = seg_of_root.find(r);
    if(it == seg_of_root.end()) {
      it = seg_of_root.emplace(r, int(mesh.segments.size())).first;
      mesh.segments.push_back({pts[E[e][0]], pts[E[e][1]]});
    }
    seg_of_edge[e] = it->second;
  }
  // extend segment end points to the chain extremes
  for(int e = 0; e < int(E.size()); ++e) {
    Segment_2& s = mesh.segments[seg_of_edge[e]];
    const Vec<2> d = s.b - s.a;
    for(int k = 0; k < 2; ++k) {
      const Vec<2>& p = pts[E[e][k]];
      const double t = (p - s.a).dot(d) / d.squaredNorm();
      if(t < 0) s.a = p;
      else if(t > 1) s.b = p;
    }
  }
  std::map<std::pair<int, int>, int> eid;
  for(int e = 0; e < int(E.size()); ++e) eid[{E[e][0], E[e][1]}] = seg_of_edge[e];
  for(int t = 0; t < int(mesh.v.size()); ++t)
    for(int i = 0; i < 3; ++i) {
      const int a = mesh.v[t][next3(i)], b = mesh.v[t][prev3(i)];
      auto it = eid.find({std::min(a, b), std::max(a, b)});
      if(it != eid.end()) mesh.eseg[t][i] = it->second;
    }
}

/// Build the working mesh from a triangulation. Boundary edges, and the listed `constrained`
/// edges, become constrained; maximal collinear chains of them form the segments along which
/// vertices slide. Triangles are reoriented counter-clockwise if all are clockwise; a mix of
/// orientations, a degenerate triangle or a non-manifold edge throws Invalid_input_error.
inline void build_mesh_from_triangles(const std::vector<Vec<2>>& pts, const std::vector<std::array<int, 3>>& tris,
                                      const std::vector<std::array<int, 2>>& constrained, Triangle_mesh_2& mesh,
                                      const std::vector<int>& corners = std::vector<int>())
{
  mesh = Triangle_mesh_2();
  if(tris.empty()) throw Invalid_input_error("empty domain: the mesh has no triangle");
  add_oriented_triangles(pts, tris, mesh);
  check_triangulation_input(pts, tris, constrained, mesh);
  assign_constrained_segments(pts, constrained, corners, mesh);
  mesh.classify_vertices();
  for(int c : corners) if(c >= 0 && c < int(pts.size())) { mesh.kind[c] = CORNER_VERTEX; mesh.seg[c] = -1; }
}

/// Compact export: live vertices renumbered 0..n-1, triangles counter-clockwise
inline void export_mesh(const Triangle_mesh_2& mesh, std::vector<Vec<2>>& pts, std::vector<std::array<int, 3>>& tris,
                        std::vector<std::array<int, 2>>* boundary_edges = nullptr,
                        std::vector<int>* boundary_edge_segment = nullptr,
                        std::vector<int>* vertex_kind = nullptr)
{
  std::vector<int> id(mesh.point.size(), -1);
  pts.clear(); tris.clear();
  if(vertex_kind) vertex_kind->clear();
  for(int i = 0; i < int(mesh.point.size()); ++i)
    if(mesh.vertex_alive(i)) {
      id[i] = int(pts.size());
      pts.push_back(mesh.point[i]);
      if(vertex_kind) vertex_kind->push_back(mesh.kind[i]);
    }
  if(boundary_edges) boundary_edges->clear();
  if(boundary_edge_segment) boundary_edge_segment->clear();
  for(int t = 0; t < int(mesh.v.size()); ++t) {
    if(!mesh.alive[t]) continue;
    tris.push_back({{id[mesh.v[t][0]], id[mesh.v[t][1]], id[mesh.v[t][2]]}});
    if(boundary_edges)
      for(int i = 0; i < 3; ++i)
        if(mesh.eseg[t][i] >= 0 && (mesh.n[t][i] < 0 || mesh.v[t][next3(i)] < mesh.v[t][prev3(i)])) {
          boundary_edges->push_back({{id[mesh.v[t][next3(i)]], id[mesh.v[t][prev3(i)]]}});
          if(boundary_edge_segment) boundary_edge_segment->push_back(mesh.eseg[t][i]);
        }
  }
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_DOMAIN_2_H
