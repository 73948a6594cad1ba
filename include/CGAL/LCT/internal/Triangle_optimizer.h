// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_H
#define CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_H

// The triangle optimizer (Sections 3.3-3.4 on a Triangle_mesh<N>), written once for planar
// domains and surfaces, on the alternating driver (Alternating_driver.h: outer loop, stop rules,
// relaxation sweep, split/collapse candidates, visitor). The Geometry policy is the adapter: it
// maps a triangle to 2D coordinates in its own plane with its 2x2 metric (identity for the plane,
// the triangle's plane and the tangent metric on a surface), evaluates and checks the metric,
// projects onto the domain, tests new triangles for folds (surfaces) and gathers a vertex star for
// the core vertex update. See Planar_geometry_2.h, Surface_geometry.h and the concept
// LCTTriangleGeometry in the manual.
//
// This file holds the class and the plug-in points of the driver; the operations are in
// Triangle_optimizer/: flips.h (energy and valence flips), split_collapse.h (metric split and
// collapse), error_control.h (the surfaces' geometric error control) and worst_element.h (the
// final worst-element pass).
//
// Departures from the paper (documented in the manual):
// - valence-regularising flips once per outer iteration (valence_tolerance);
// - a final worst-element pass (the 2D counterpart of the paper's sliver elimination): triangles
//   with xi below worst_element_target get quality-raising flips and vertex moves maximising the
//   smallest xi of the star (not an energy descent);
// - the quality guard (quality_guard_rejects in Alternating_driver.h) on moves, flips and
//   collapses.

#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/Alternating_driver.h>
#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/Triangle_mesh.h>
#include <CGAL/LCT/internal/Planar_geometry_2.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/Mesh_optimization_return_code.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

template <typename Geometry>
class Triangle_optimizer : public Alternating_driver<Triangle_optimizer<Geometry>>
{
  typedef Alternating_driver<Triangle_optimizer<Geometry>> Base;
  friend Base;

public:
  static constexpr int N = Geometry::N;
  typedef typename Geometry::Mesh Mesh;
  typedef typename Geometry::Point Point;
  typedef typename Geometry::Tensor Tensor;
  typedef Mat<2> M2;
  using Base::time_is_up;

  Triangle_optimizer(Mesh& m, const Geometry& g, const Optimizer_options& o)
    : Base(o), m_mesh(m), m_geom(g)
  {
    m_area_floor = o.flip_area_floor * g.area_scale(m);
  }

  Tensor metric_at(const Point& p) const { return m_geom.metric(p); }

  /// re-evaluate the cached tensors at every vertex
  void update_tensors()
  {
    for(int i = 0; i < int(m_mesh.point.size()); ++i)
      if(m_mesh.vertex_alive(i)) m_mesh.tensor[i] = metric_at(m_mesh.point[i]);
  }

  Local_triangle local(int a, int b, int c) const
  {
    const Mesh& m = m_mesh;
    return m_geom.local(m.point[a], m.point[b], m.point[c], (m.tensor[a] + m.tensor[b] + m.tensor[c]) / 3.);
  }
  Local_triangle local(int t) const { return local(m_mesh.v[t][0], m_mesh.v[t][1], m_mesh.v[t][2]); }
  /// a triangle with its first vertex replaced by (p, Mp)
  Local_triangle local(const Point& p, const Tensor& Mp, int b, int c) const
  {
    const Mesh& m = m_mesh;
    return m_geom.local(p, m.point[b], m.point[c], (Mp + m.tensor[b] + m.tensor[c]) / 3.);
  }

  double total_energy() const
  {
    if(this->parallel_schedule())
      return this->thread_pool().sum(m_mesh.v.size(), 4096, [this](std::size_t t) {
        if(!m_mesh.alive[t]) return 0.;
        const Local_triangle L = local(int(t));
        return simplex_energy<2>(L.P, L.H);
      });
    double e = 0.;
    for(int t = 0; t < int(m_mesh.v.size()); ++t)
      if(m_mesh.alive[t]) { const Local_triangle L = local(t); e += simplex_energy<2>(L.P, L.H); }
    return e;
  }

  /// area-weighted normal of live triangle t (surfaces; (0, 0, 1) in the plane): sums of them
  /// are dominated by the large triangles, so a sliver's unreliable normal does not block its repair
  Vec<3> normal(int t) const
  {
    return m_geom.area_normal(m_mesh.point[m_mesh.v[t][0]], m_mesh.point[m_mesh.v[t][1]], m_mesh.point[m_mesh.v[t][2]]);
  }
  Vec<3> star_normal(const std::vector<int>& star) const
  {
    Vec<3> n = Vec<3>::Zero();
    for(int t : star) n += normal(t);
    return n;
  }

  double quality(int t) const { const Local_triangle L = local(t); return triangle_quality(L.P, L.H); }

  double metric_edge_length(int a, int b) const
  {
    return metric_length<N>(m_mesh.point[a], m_mesh.point[b], m_mesh.tensor[a], m_mesh.tensor[b]);
  }

  // ------------------------------------------------------------------ vertex relaxation
  /// One Newton update with line search of vertex a (the generic core update of
  /// vertex_relaxation.h on the vertex's star, gathered by the geometry). Returns the metric
  /// length of the move.
  double relax_vertex(int a)
  {
    const Relaxed_vertex r = relax_vertex_with(a, m_star, m_star_simplices);
    m_stats.vertex_updates += r.updated;
    m_stats.accepted_moves += r.accepted;
    return r.move;
  }
  /// the same update with the scratch buffers given: it writes only vertex a, so the parallel
  /// sweep runs it at once on vertices with no edge between them (when the geometry allows it)
  Relaxed_vertex relax_vertex_with(int a, std::vector<int>& star, std::vector<Star_simplex<2>>& buf)
  {
    Relaxed_vertex r;
    Mesh& m = m_mesh;
    if(m.kind[a] == CORNER_VERTEX) return r;
    m.star(a, star);
    if(star.empty()) return r;
    auto quality = [](const Simplex_points<2>& P, const M2& H, double* q) { return triangle_energy_quality(P, H, q); };
    r.updated = true;
    const auto u = m_geom.relax(m, a, star, buf, quality, m_opt.quality_guard);
    if(!u.moved) return r;
    r.accepted = true;
    m.point[a] = u.p;
    m.tensor[a] = u.M;
    r.move = u.metric_move;
    return r;
  }
  /// the parallel sweep's plug-in points (Alternating_driver::relaxation_sweep)
  static constexpr bool concurrent_relaxation = Geometry::concurrent_relaxation;
  void reserve_relaxation_slots(int k) { if(int(m_relax_slots.size()) < k) m_relax_slots.resize(k); }
  Relaxed_vertex relax_vertex_concurrently(int a, int slot)
  {
    return relax_vertex_with(a, m_relax_slots[slot].star, m_relax_slots[slot].simplices);
  }
  const std::vector<int>& vertex_neighbors_concurrently(int a, int slot)
  {
    Relax_scratch& s = m_relax_slots[slot];
    m_mesh.neighbors(a, s.star, s.neighbors);
    return s.neighbors;
  }

  /// the vertex or its star changed since the last error scan
  void mark_changed(int a)
  {
    if(a >= int(m_changed.size())) m_changed.resize(m_mesh.point.size(), 1);
    m_changed[a] = 1;
  }

  // ------------------------------------------------------------------ plug-in points of the driver
  std::size_t number_of_vertex_slots() const { return m_mesh.point.size(); }
  std::size_t number_of_vertices() const { return m_mesh.number_of_vertices(); }
  std::size_t number_of_cells() const { return m_mesh.number_of_triangles(); }
  bool vertex_movable(int a) const { return m_mesh.vertex_alive(a) && m_mesh.kind[a] != CORNER_VERTEX; }
  void vertex_relaxed(int a, double d) { if(d > 0) { m_moved.push_back(a); mark_changed(a); } }
  const std::vector<int>& vertex_neighbors(int a) { m_mesh.neighbors(a, m_star, m_nbrs); return m_nbrs; }
  void vertex_woken(int a) { mark_changed(a); }
  /// f(vertices, 3) once per live triangle, in slot order
  template <typename F> void for_each_cell(F f) const
  {
    for(int t = 0; t < int(m_mesh.v.size()); ++t)
      if(m_mesh.alive[t]) f(m_mesh.v[t].data(), 3);
  }
  /// f(vertices, 3) once per live triangle flipped since the last call (Triangle_mesh's log);
  /// false when the triangles changed otherwise (splits, collapses, renumbering)
  template <typename F> bool for_each_changed_cell(F f)
  {
    Mesh& m = m_mesh;
    const bool known = !m.cells_reset;
    if(known)
      for(int t : m.changed_cells)
        if(m.alive[t]) f(m.v[t].data(), 3);
    m.changed_cells.clear();
    m.cells_reset = false;
    return known;
  }
  /// f(a, b) once per edge: the triangles in order, interior edges from their a < b side
  template <typename F> void for_each_edge(F f) const
  {
    const Mesh& m = m_mesh;
    for(int t = 0; t < int(m.v.size()); ++t)
      if(m.alive[t])
        for(int i = 0; i < 3; ++i) {
          const int a = m.v[t][next3(i)], b = m.v[t][prev3(i)];
          if(m.n[t][i] >= 0 && a > b) continue; // each edge once
          f(a, b);
        }
  }
  bool edge_exists(int a, int b) { int t, i; return find_edge(a, b, t, i); }
  void initialise()
  {
    update_tensors();
    flip_pass(); // the input mesh: every edge
    m_moved.clear();
  }
  std::size_t extra_splits() { return error_split_pass(); }
  void after_regularisation() { valence_flip_pass(); }
  void before_relaxation(bool) {}
  void begin_sweep() {}
  std::size_t flip_after_sweep() { return flip_pass(true); }
  std::size_t rescan_when_settled() { return m_geom.has_error_control() ? error_split_pass() : 0; }
  double post_pass_share() const { return defaults::post_pass_share; }
  bool sweeps_by_octaves() const { return true; }
  std::vector<int> renumber_mesh()
  {
    // surfaces are not renumbered yet: renumbered, the cube of
    // SurfaceRemeshing_.CubeKeepsItsFeaturesAndCorners ended with xi avg 0.899 instead of over 0.9
    // (its sweeps still go by octaves, in creation order)
    if constexpr(N != 2) return {};
    const std::vector<int> new_index = m_mesh.renumber_spatially();
    Base::permute_vertex_data(m_valence, new_index, 0);
    Base::permute_vertex_data(m_open, new_index, char(0));
    Base::permute_vertex_data(m_changed, new_index, char(1));
    Base::permute_vertex_data(m_error_vertex, new_index, char(0));
    std::vector<int> moved;
    for(int a : m_moved)
      if(a < int(new_index.size()) && new_index[a] >= 0) moved.push_back(new_index[a]);
    m_moved.swap(moved);
    m_tri_stamp.assign(m_mesh.v.size(), 0);
    return new_index;
  }
  void post_passes()
  {
    if(m_opt.worst_element_target > 0 && !time_is_up()) worst_element_pass(m_opt.worst_element_target);
  }

  // ------------------------------------------------------------------ flips (Triangle_optimizer/flips.h)
  /// energy-decreasing flip test of the edge opposite v[t][i]
  bool flip_improves(int t, int i) const { return flip_acceptable(t, i, -1e-12); }
  /// flip test: new triangles valid, E_new < (1 + tol) E_old, quality guard
  bool flip_acceptable(int t, int i, double tol) const;
  /// flips until none applies (with only_moved: around the vertices moved since the last pass)
  std::size_t flip_pass(bool only_moved = false);
  /// the parallel schedule's flips of the candidates in m_flip_stack (see flip_pass)
  std::size_t flip_rounds();
  void collect_moved_edges();
  void compute_valences();
  int valence_target(int a) const
  {
    // regular valence: 6 for a closed star (inside, or on an interior constraint / feature
    // curve), 4 on the border; corners have none
    return m_mesh.kind[a] == CORNER_VERTEX ? -1 : (m_open[a] ? 4 : 6);
  }
  int valence_cost(int a, int val) const
  {
    const int tg = valence_target(a);
    return tg < 0 ? 0 : (val - tg) * (val - tg);
  }

  /// flips that make the valences more regular (target 6 inside, 4 on the boundary) at a bounded
  /// flips that make the valences more regular at a bounded energy cost
  std::size_t valence_flip_pass();

  // ------------------------------------------------------------------ worst-element pass (Triangle_optimizer/worst_element.h)
  double star_min_quality(int a, const Point& p, const Tensor& Mp) const;
  bool improve_vertex_quality(int a);
  bool quality_flip(int t, int i);
  std::size_t worst_element_pass(double q_target, int rounds = 4);

  // ------------------------------------------------------------------ split / collapse (Triangle_optimizer/split_collapse.h)
  bool find_edge(int a, int b, int& t_out, int& i_out);
  bool split_edge(int a, int b);
  bool split_is_valid(int t, int i, const Point& p, const Tensor& Mp) const;
  bool collapsed_star_is_valid(int v, int other, const Point& target, const Tensor& Mt, double& q_new, const Vec<3>& n0);
  /// with raise_min, only when the new triangles are all better than the worst triangle changed
  bool try_collapse(int a, int b, const Point& target, bool raise_min = false);
  bool collapse_edge(int a, int b, bool raise_min = false);

  // ------------------------------------------------------------------ error control (Triangle_optimizer/error_control.h)
  std::size_t error_split_pass();
  bool error_fallback_split(int t, std::vector<char>& touched);
  bool error_edge_split(int t, int i, const Point& p);
  bool error_face_split(int t, const Point& p);
  /// the vertices inserted by the error control are never removed by the metric collapses: a
  /// collapse there undoes the split, the relaxation moves the vertices around, and the two
  /// passes cycle (thousands of splits and collapses per iteration on a metric coarser than the
  /// tolerance allows)
  void mark_error_vertex(int v)
  {
    if(int(m_error_vertex.size()) <= v) m_error_vertex.resize(v + 1, 0);
    m_error_vertex[v] = 1;
  }
  bool is_error_vertex(int v) const { return v < int(m_error_vertex.size()) && m_error_vertex[v]; }

protected:
  using Base::m_opt;
  using Base::m_stats;
  Mesh& m_mesh;
  const Geometry& m_geom;
  double m_area_floor = 0.;
  std::vector<int> m_valence;
  std::vector<char> m_open;
  std::vector<char> m_changed; // per vertex, for the error scan
  std::vector<char> m_error_vertex; // per vertex: inserted by the error control
  std::vector<Star_simplex<2>> m_star_simplices;
  std::vector<int> m_moved, m_tri_stamp;
  int m_stamp = 0;
  std::vector<std::pair<int, int>> m_flip_stack;
  std::vector<int> m_star, m_star2, m_nbrs, m_nbrs2;
  std::vector<int> m_age_order, m_age_buffer; // the valence pass's triangles, oldest first
  struct Relax_scratch { std::vector<int> star, neighbors; std::vector<Star_simplex<2>> simplices; };
  std::vector<Relax_scratch> m_relax_slots; // per thread of the parallel sweep
  std::vector<char> m_flip_ok;              // the parallel flip rounds: per candidate, its test
  std::vector<int> m_flip_round;            // per triangle: the last round that flipped it
  std::vector<std::pair<int, int>> m_flip_next;
  std::vector<char> m_vertex_flag;          // collect_moved_edges: the vertices moved
  int m_round = 0;
};

/// the 2D driver: Triangle_optimizer over the planar adapter
template <typename MetricField>
struct Planar_geometry_holder
{
  explicit Planar_geometry_holder(const MetricField& m) : m_planar(m) {}
  Planar_geometry_2<MetricField> m_planar;
};

template <typename MetricField>
class Optimizer_2 : private Planar_geometry_holder<MetricField>,
                    public Triangle_optimizer<Planar_geometry_2<MetricField>>
{
  typedef Planar_geometry_holder<MetricField> Holder;
  typedef Triangle_optimizer<Planar_geometry_2<MetricField>> Base;
public:
  Optimizer_2(Triangle_mesh_2& m, const MetricField& metric, const Optimizer_options& o)
    : Holder(metric), Base(m, Holder::m_planar, o) {}
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#include <CGAL/LCT/internal/Triangle_optimizer/flips.h>
#include <CGAL/LCT/internal/Triangle_optimizer/split_collapse.h>
#include <CGAL/LCT/internal/Triangle_optimizer/error_control.h>
#include <CGAL/LCT/internal/Triangle_optimizer/worst_element.h>

#endif // CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_H
