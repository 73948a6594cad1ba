// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_H
#define CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_H

// The drivers of Sections 3.3-3.4 on a triangle working mesh (Triangle_mesh<N>), written once for
// planar domains and surfaces. The Geometry policy is the adapter: it maps a triangle to 2D
// coordinates in its own plane with its 2x2 metric (identity for the plane, the triangle's plane
// and the tangent metric on a surface), evaluates and checks the metric, projects onto the domain,
// tests new triangles for folds (surfaces) and gathers a vertex star for the core vertex update.
// See Planar_geometry_2 (below) and Surface_geometry (Surface_geometry.h).
//
// Passes: relaxation pass (Newton vertex updates
// with backtracking line search, vertices in order of their previous displacement), flip pass
// (energy-decreasing flips until none applies), edge-length regularisation (metric split and
// collapse, beta = 1.3 by default; the paper: 1.5), and the alternating outer loop.
//
// Departures from the paper (documented in the manual):
// - valence-regularising flips once per outer iteration (valence_tolerance);
// - a final worst-element pass (the 2D counterpart of the paper's sliver elimination): triangles
//   with xi below worst_element_target get quality-raising flips and vertex moves maximising the
//   smallest xi of the star (not an energy descent);
// - a quality guard. A vertex move, flip or
// collapse is rejected when it lowers the smallest metric quality xi of the affected triangles
// below min(its current value, quality_guard). Pure energy minimisation otherwise collapses
// triangles along under-resolved fronts (Example II), which are genuine energy minima.

#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/line_search.h>
#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/Triangle_mesh.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// Progress report passed to the visitor after each outer iteration
struct Iteration_info
{
  int iteration = 0;
  std::size_t vertices = 0, triangles = 0;
  std::size_t splits = 0, collapses = 0, flips = 0, moves = 0;
  double energy = 0.;
  double seconds = 0.;
};

struct Optimizer_options
{
  double time_limit = 0.;          // seconds, 0 = none
  int max_iterations = 0;          // outer iterations, 0 = automatic cap
  double convergence = 0.02;       // mean of the largest 1/500 metric moves
  double freeze_bound = 0.01;      // metric move below which a vertex freezes
  bool do_freeze = true;
  double target_edge_length = 1.;  // L
  double edge_length_ratio = 1.3;  // beta (the paper: 1.5; 1.3 measures better, see the manual)
  bool refine = true;              // false: pure relaxation, vertex count kept
  double quality_guard = 0.3;      // see above; 0 disables the guard
  double flip_area_floor = 1e-8;   // relative to the bounding-box area
  int max_inner_iterations = 100;  // relaxation+flip sweeps per outer iteration (final phase)
  double worst_element_target = 0.7; // post-pass on triangles with xi below it; 0 disables
  double valence_tolerance = 1.0;  // valence flips may raise the pair energy by this fraction; < 0 disables
  bool protect_constraints = false; // constrained edges are never split or collapsed
  bool freeze_border = false;      // border edges are never split (patch remeshing: shared with the rest)
  int max_regularisation_iterations = 200; // outer iterations with split/collapse
  std::function<void(const Iteration_info&)> visitor;
};

struct Optimizer_statistics
{
  std::size_t vertex_updates = 0, accepted_moves = 0, flips = 0, splits = 0, collapses = 0;
  int outer_iterations = 0, relaxation_sweeps = 0;
  double seconds = 0.;
  double relaxation_seconds = 0.; // time spent in relaxation sweeps (vertex updates) only
  int attempts = 1;                 // runs made by the vertex-count targeting
  double final_scale = 1.;          // metric scale the vertex-count targeting ended with
  Optimizer_statistics& operator+=(const Optimizer_statistics& b)
  {
    vertex_updates += b.vertex_updates; accepted_moves += b.accepted_moves; flips += b.flips;
    splits += b.splits; collapses += b.collapses; outer_iterations += b.outer_iterations;
    relaxation_sweeps += b.relaxation_sweeps; seconds += b.seconds; relaxation_seconds += b.relaxation_seconds;
    return *this;
  }
};

/// A triangle mapped into 2D coordinates of its own plane, with its 2x2 simplex metric
struct Local_triangle
{
  Simplex_points<2> P;
  Mat<2> H;
};

/// The planar adapter: triangles are their own local coordinates, the metric must be SPD
template <typename MetricField>
struct Planar_geometry_2
{
  static constexpr int N = 2;
  static constexpr bool checks_splits = false; // a midpoint split is always valid in the plane
  typedef Triangle_mesh<2> Mesh;
  typedef Vec<2> Point;
  typedef Mat<2> Tensor;

  explicit Planar_geometry_2(const MetricField& m) : metric_field(m) {}
  const MetricField& metric_field;

  Tensor metric(const Point& p) const
  {
    Tensor M = metric_field(p);
    check_spd<2>(M, p, "metric field");
    return M;
  }
  Tensor metric_unchecked(const Point& p) const { return metric_field(p); }
  bool metric_ok(const Tensor& M) const { return is_spd<2>(M); }
  Local_triangle local(const Point& a, const Point& b, const Point& c, const Tensor& H) const
  {
    return {{{a, b, c}}, H};
  }
  bool fold_free(const Point&, const Point&, const Point&, const Vec<3>&) const { return true; }
  Vec<3> area_normal(const Point&, const Point&, const Point&) const { return Vec<3>::UnitZ(); }
  Point project_free(const Point& p) const { return p; }
  bool collapse_keeps_error(const Point&, const Point&, const Point&) const { return true; }
  bool has_error_control() const { return false; }
  template <typename Fan> bool covered_by(const Point&, const Fan&) const { return true; }
  bool beyond_tolerance(const Point&) const { return false; }
  double absolute_tolerance() const { return 0.; }
  std::vector<Uncovered_point<Point>> reference_points_beyond_tolerance(const Mesh&) const { return {}; }
  /// the domain's measure scale for the area floor: the bounding-box area
  double area_scale(const Mesh& m) const
  {
    Point lo = Point::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for(int i = 0; i < int(m.point.size()); ++i)
      if(m.vertex_alive(i)) { lo = lo.cwiseMin(m.point[i]); hi = hi.cwiseMax(m.point[i]); }
    return (hi - lo).prod();
  }
  /// the point at offset d (2D, in the vertex's tangent plane) from `base`, for free vertex a
  Point displaced(const Mesh&, int, const Point& base, const Vec<2>& d) const { return base + d; }

  /// the core vertex update on the star (triangles `star`) of vertex a
  template <typename Eval>
  Vertex_update<2> relax(const Mesh& m, int a, const std::vector<int>& star, std::vector<Star_simplex<2>>& buf,
                         const Eval& eval, double guard) const
  {
    buf.resize(star.size());
    for(std::size_t k = 0; k < star.size(); ++k) {
      const int t = star[k];
      const int i = m.index_in(t, a);
      const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
      buf[k].q = {{m.point[b], m.point[c]}};
      buf[k].tensor_sum = m.tensor[b] + m.tensor[c];
    }
    if(m.kind[a] == SEGMENT_VERTEX) {
      const Segment_2& s = m.segments[m.seg[a]];
      const Eigen::Matrix<double, 2, 1> B = (s.b - s.a).normalized();
      return internal::relax_vertex<2, 1>(m.point[a], m.tensor[a], buf, B, metric_field,
                                          [&s](const Point& p) { return s.project(p); }, eval, guard);
    }
    return internal::relax_vertex<2, 2>(m.point[a], m.tensor[a], buf, Tensor::Identity(), metric_field,
                                        [](const Point& p) { return p; }, eval, guard);
  }
};

template <typename Geometry>
class Triangle_optimizer
{
public:
  static constexpr int N = Geometry::N;
  typedef typename Geometry::Mesh Mesh;
  typedef typename Geometry::Point Point;
  typedef typename Geometry::Tensor Tensor;
  typedef Mat<2> M2;

  Triangle_optimizer(Mesh& m, const Geometry& g, const Optimizer_options& o)
    : m_mesh(m), m_geom(g), m_opt(o)
  {
    m_area_floor = o.flip_area_floor * g.area_scale(m);
    m_last_move.assign(m.point.size(), std::numeric_limits<double>::max());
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
    Mesh& m = m_mesh;
    if(m.kind[a] == CORNER_VERTEX) return 0.;
    m.star(a, m_star);
    if(m_star.empty()) return 0.;
    auto quality = [](const Simplex_points<2>& P, const M2& H, double* q) { return triangle_energy_quality(P, H, q); };
    ++m_stats.vertex_updates;
    const auto u = m_geom.relax(m, a, m_star, m_star_simplices, quality, m_opt.quality_guard);
    if(!u.moved) return 0.;
    ++m_stats.accepted_moves;
    m.point[a] = u.p;
    m.tensor[a] = u.M;
    return u.metric_move;
  }

  /// One sweep over the active vertices in decreasing order of their previous displacement.
  /// Returns the convergence measure: mean of the largest 1/500 metric moves.
  double relaxation_sweep()
  {
    Mesh& m = m_mesh;
    ++m_stats.relaxation_sweeps;
    return internal::relaxation_sweep(
      m.point.size(), m_opt.do_freeze, m_opt.freeze_bound, m_last_move, m_order, m_moves,
      [&](int a) { return m.vertex_alive(a) && m.kind[a] != CORNER_VERTEX; }, [&](int a) { return relax_vertex(a); },
      [&](int a, double d) { if(d > 0) { m_moved.push_back(a); mark_changed(a); } },
      [&](int a) -> const std::vector<int>& { m.neighbors(a, m_star, m_nbrs); return m_nbrs; });
  }

  void wake_vertex(int a)
  {
    if(a >= int(m_last_move.size())) m_last_move.resize(a + 1, std::numeric_limits<double>::max());
    m_last_move[a] = std::numeric_limits<double>::max();
    mark_changed(a);
  }
  /// the vertex or its star changed since the last error scan
  void mark_changed(int a)
  {
    if(a >= int(m_changed.size())) m_changed.resize(m_mesh.point.size(), 1);
    m_changed[a] = 1;
  }

  // ------------------------------------------------------------------ flips
  /// energy-decreasing flip test of the edge opposite v[t][i]
  bool flip_improves(int t, int i) const { return flip_acceptable(t, i, -1e-12); }

  /// flip test: new triangles valid, E_new < (1 + tol) E_old, quality guard
  bool flip_acceptable(int t, int i, double tol) const
  {
    const Mesh& m = m_mesh;
    const int t2 = m.n[t][i];
    const int i2 = m.neighbor_index(t2, t);
    const int a = m.v[t][i], b = m.v[t][next3(i)], c = m.v[t][prev3(i)], d = m.v[t2][i2];
    const Local_triangle L1 = local(a, b, d), L2 = local(d, c, a);
    // new triangles must be positively oriented and not degenerate
    if(!(signed_volume<2>(L1.P) > m_area_floor) || !(signed_volume<2>(L2.P) > m_area_floor)) return false;
    const Local_triangle L0 = local(t), L3 = local(t2);
    const bool guard = m_opt.quality_guard > 0;
    double q[4] = {1., 1., 1., 1.};
    const double e_old = triangle_energy_quality(L0.P, L0.H, guard ? &q[0] : nullptr) +
                         triangle_energy_quality(L3.P, L3.H, guard ? &q[1] : nullptr);
    const double e_new = triangle_energy_quality(L1.P, L1.H, guard ? &q[2] : nullptr) +
                         triangle_energy_quality(L2.P, L2.H, guard ? &q[3] : nullptr);
    if(!(e_new < e_old * (1. + tol))) return false;
    if(guard && std::min(q[2], q[3]) < std::min(std::min(q[0], q[1]), m_opt.quality_guard)) return false;
    const Vec<3> n0 = normal(t) + normal(t2);
    return m_geom.fold_free(m.point[a], m.point[b], m.point[d], n0) && m_geom.fold_free(m.point[d], m.point[c], m.point[a], n0);
  }

  /// flips until none applies; returns the number of flips. With only_moved, the candidates are
  /// the edges of the triangles around the vertices moved, split in or kept by a collapse since
  /// the previous flip pass (the only edges whose flip test can have changed); the list is reset.
  std::size_t flip_pass(bool only_moved = false)
  {
    Mesh& m = m_mesh;
    std::vector<std::pair<int, int>>& stack = m_flip_stack;
    stack.clear();
    if(!only_moved) {
      for(int t = 0; t < int(m.v.size()); ++t)
        if(m.alive[t])
          for(int i = 0; i < 3; ++i)
            if(m.n[t][i] > t && m.eseg[t][i] < 0) stack.emplace_back(t, i);
    } else {
      m_tri_stamp.resize(m.v.size(), 0);
      ++m_stamp;
      for(int a : m_moved) {
        if(!m.vertex_alive(a)) continue;
        m.star(a, m_star);
        for(int t : m_star) {
          if(t >= int(m_tri_stamp.size())) m_tri_stamp.resize(m.v.size(), 0);
          if(m_tri_stamp[t] == m_stamp) continue;
          m_tri_stamp[t] = m_stamp;
          for(int i = 0; i < 3; ++i)
            if(m.n[t][i] >= 0 && m.eseg[t][i] < 0) stack.emplace_back(t, i);
        }
      }
    }
    m_moved.clear();
    std::size_t nf = 0;
    const std::size_t cap = 50 * m.number_of_triangles() + 1000;
    while(!stack.empty() && nf < cap) {
      auto [t, i] = stack.back();
      stack.pop_back();
      if(!m.alive[t] || m.n[t][i] < 0 || m.eseg[t][i] >= 0) continue;
      if(!flip_improves(t, i)) continue;
      const int t2 = m.n[t][i];
      if(!m.flip_is_topologically_valid(t, i)) continue;
      m.flip(t, i);
      ++nf;
      for(int k = 0; k < 3; ++k) {
        if(m.n[t][k] >= 0 && m.n[t][k] != t2 && m.eseg[t][k] < 0) stack.emplace_back(t, k);
        if(m.n[t2][k] >= 0 && m.n[t2][k] != t && m.eseg[t2][k] < 0) stack.emplace_back(t2, k);
      }
      for(int k = 0; k < 3; ++k) { wake_vertex(m.v[t][k]); wake_vertex(m.v[t2][k]); }
    }
    m_stats.flips += nf;
    return nf;
  }

  // ------------------------------------------------------------------ valence flips
  void compute_valences()
  {
    Mesh& m = m_mesh;
    m_valence.assign(m.point.size(), 0);
    m_open.assign(m.point.size(), 0);
    for(int t = 0; t < int(m.v.size()); ++t)
      if(m.alive[t])
        for(int i = 0; i < 3; ++i) {
          if(m.n[t][i] < 0) m_open[m.v[t][next3(i)]] = m_open[m.v[t][prev3(i)]] = 1;
          // count each edge once: interior edges from the smaller-index triangle, boundary edges always
          if(m.n[t][i] >= 0 && m.n[t][i] < t) continue;
          m_valence[m.v[t][next3(i)]]++;
          m_valence[m.v[t][prev3(i)]]++;
        }
  }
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
  /// energy cost: E_new <= (1 + valence_tolerance) E_old, with the quality guard
  std::size_t valence_flip_pass()
  {
    Mesh& m = m_mesh;
    if(m_opt.valence_tolerance < 0) return 0;
    compute_valences();
    std::size_t nf = 0;
    for(int t = 0; t < int(m.v.size()); ++t) {
      if(!m.alive[t]) continue;
      for(int i = 0; i < 3; ++i) {
        const int t2 = m.n[t][i];
        if(t2 < 0 || m.eseg[t][i] >= 0) continue;
        const int i2 = m.neighbor_index(t2, t);
        const int a = m.v[t][i], b = m.v[t][next3(i)], c = m.v[t][prev3(i)], d = m.v[t2][i2];
        const int before = valence_cost(a, m_valence[a]) + valence_cost(d, m_valence[d]) +
                           valence_cost(b, m_valence[b]) + valence_cost(c, m_valence[c]);
        const int after = valence_cost(a, m_valence[a] + 1) + valence_cost(d, m_valence[d] + 1) +
                          valence_cost(b, m_valence[b] - 1) + valence_cost(c, m_valence[c] - 1);
        if(after >= before) continue;
        if(m_valence[b] <= 3 || m_valence[c] <= 3) continue;
        if(!flip_acceptable(t, i, m_opt.valence_tolerance)) continue;
        if(!m.flip_is_topologically_valid(t, i)) continue;
        m.flip(t, i);
        m_valence[a]++; m_valence[d]++; m_valence[b]--; m_valence[c]--;
        for(int k = 0; k < 3; ++k) { wake_vertex(m.v[t][k]); wake_vertex(m.v[t2][k]); }
        m_moved.push_back(a);
        ++nf;
        break; // t changed
      }
    }
    m_stats.flips += nf;
    return nf;
  }

  // ------------------------------------------------------------------ worst-element post-pass
  // (the 2D counterpart of the paper's sliver elimination, Section 3.4: run once at the end; it
  // maximises the smallest quality locally and is not an energy descent)
  double star_min_quality(int a, const Point& p, const Tensor& Mp) const
  {
    const Mesh& m = m_mesh;
    double q = 1.;
    const Vec<3> n0 = star_normal(m_star);
    for(int t : m_star) {
      const int i = m.index_in(t, a);
      const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
      const Local_triangle L = local(p, Mp, b, c);
      if(!(signed_volume<2>(L.P) > m_area_floor)) return -1.;
      if(!m_geom.fold_free(p, m.point[b], m.point[c], n0)) return -1.;
      q = std::min(q, triangle_quality(L.P, L.H));
    }
    return q;
  }

  bool improve_vertex_quality(int a)
  {
    Mesh& m = m_mesh;
    if(m.kind[a] == CORNER_VERTEX) return false;
    m.star(a, m_star);
    const Point p0 = m.point[a];
    double best = star_min_quality(a, p0, m.tensor[a]);
    Point best_p = p0;
    Tensor best_M = m.tensor[a];
    double h = 0.;
    for(int t : m_star) h += std::sqrt(std::abs(m.area(t)));
    h /= double(std::max<std::size_t>(1, m_star.size()));
    bool improved = false;
    for(double step : {0.3, 0.1, 0.03, 0.01}) {
      for(int k = 0; k < 8; ++k) {
        const Vec<2> d(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
        Point p;
        if(m.kind[a] == SEGMENT_VERTEX) {
          if(k >= 2) break;
          const auto& sg = m.segments[m.seg[a]];
          const Point u = sg.tangent(best_p);
          p = sg.project(Point(best_p + (k == 0 ? 1. : -1.) * step * h * u));
        } else {
          p = m_geom.displaced(m, a, best_p, Vec<2>(step * h * d));
        }
        const Tensor Mp = m_geom.metric_unchecked(p);
        if(!m_geom.metric_ok(Mp)) continue;
        const double q = star_min_quality(a, p, Mp);
        if(q > best + 1e-9) { best = q; best_p = p; best_M = Mp; improved = true; }
      }
    }
    if(improved) { m.point[a] = best_p; m.tensor[a] = best_M; }
    return improved;
  }

  /// flips raising the smaller quality of the two triangles
  bool quality_flip(int t, int i)
  {
    Mesh& m = m_mesh;
    const int t2 = m.n[t][i];
    if(t2 < 0 || m.eseg[t][i] >= 0) return false;
    const int i2 = m.neighbor_index(t2, t);
    const int a = m.v[t][i], b = m.v[t][next3(i)], c = m.v[t][prev3(i)], d = m.v[t2][i2];
    const Local_triangle L1 = local(a, b, d), L2 = local(d, c, a);
    if(!(signed_volume<2>(L1.P) > m_area_floor) || !(signed_volume<2>(L2.P) > m_area_floor)) return false;
    const double q_old = std::min(quality(t), quality(t2));
    const double q_new = std::min(triangle_quality(L1.P, L1.H), triangle_quality(L2.P, L2.H));
    if(!(q_new > q_old + 1e-9)) return false;
    const Vec<3> n0 = normal(t) + normal(t2);
    if(!m_geom.fold_free(m.point[a], m.point[b], m.point[d], n0) || !m_geom.fold_free(m.point[d], m.point[c], m.point[a], n0))
      return false;
    if(!m.flip_is_topologically_valid(t, i)) return false;
    m.flip(t, i);
    return true;
  }

  std::size_t worst_element_pass(double q_target, int rounds = 4)
  {
    Mesh& m = m_mesh;
    std::size_t changes = 0;
    for(int r = 0; r < rounds; ++r) {
      std::vector<int> bad;
      for(int t = 0; t < int(m.v.size()); ++t)
        if(m.alive[t] && quality(t) < q_target) bad.push_back(t);
      if(bad.empty()) break;
      std::size_t c0 = changes;
      for(int t : bad) {
        if(!m.alive[t] || quality(t) >= q_target) continue;
        bool done = false;
        for(int i = 0; i < 3 && !done; ++i) done = quality_flip(t, i);
        if(done) { ++changes; continue; }
        for(int k = 0; k < 3; ++k) if(improve_vertex_quality(m.v[t][k])) ++changes;
      }
      if(changes == c0) break;
    }
    return changes;
  }

  // ------------------------------------------------------------------ regularisation
  /// find a triangle t and index i such that the edge opposite v[t][i] is (a, b)
  bool find_edge(int a, int b, int& t_out, int& i_out)
  {
    if(!m_mesh.vertex_alive(a) || !m_mesh.vertex_alive(b)) return false;
    m_mesh.star(a, m_star);
    for(int t : m_star) {
      const int ia = m_mesh.index_in(t, a);
      if(m_mesh.v[t][next3(ia)] == b) { t_out = t; i_out = prev3(ia); return true; }
      if(m_mesh.v[t][prev3(ia)] == b) { t_out = t; i_out = next3(ia); return true; }
    }
    return false;
  }

  /// the edges longer (longer = true) or shorter than `bound` in metric length, as
  /// (length, (a, b)), longest first or shortest first: the regularisation's priority order
  std::vector<std::pair<double, std::pair<int, int>>> edges_by_metric_length(double bound, bool longer) const
  {
    const Mesh& m = m_mesh;
    std::vector<std::pair<double, std::pair<int, int>>> cand;
    for(int t = 0; t < int(m.v.size()); ++t)
      if(m.alive[t])
        for(int i = 0; i < 3; ++i) {
          const int a = m.v[t][next3(i)], b = m.v[t][prev3(i)];
          if(m.n[t][i] >= 0 && a > b) continue; // each edge once
          const double l = metric_edge_length(a, b);
          if(longer ? l > bound : l < bound) cand.push_back({l, {a, b}});
        }
    std::sort(cand.begin(), cand.end(), [longer](const auto& x, const auto& y) {
      return longer ? x.first > y.first : x.first < y.first;
    });
    return cand;
  }

  std::size_t split_pass()
  {
    Mesh& m = m_mesh;
    const double Lmax = m_opt.edge_length_ratio * m_opt.target_edge_length;
    const auto cand = edges_by_metric_length(Lmax, true);
    std::size_t ns = 0;
    for(const auto& c : cand) {
      if(time_is_up()) break;
      int t, i;
      if(!find_edge(c.second.first, c.second.second, t, i)) continue;
      if(m_opt.protect_constraints && m.eseg[t][i] >= 0) continue;
      if(m_opt.freeze_border && m.n[t][i] < 0) continue;
      const int a = c.second.first, b = c.second.second;
      Point p = 0.5 * (m.point[a] + m.point[b]);
      if(m.eseg[t][i] >= 0) p = m.segments[m.eseg[t][i]].project(p);
      else p = m_geom.project_free(p);
      const Tensor Mp = metric_at(p);
      if constexpr(Geometry::checks_splits)
        if(!split_is_valid(t, i, p, Mp)) continue;
      const int nv = m.split_edge(t, i, p, Mp);
      if(nv < int(m_error_vertex.size())) m_error_vertex[nv] = 0; // a reused slot
      wake_vertex(nv); wake_vertex(a); wake_vertex(b);
      m_moved.push_back(nv); // its star holds every changed triangle
      ++ns;
    }
    m_stats.splits += ns;
    return ns;
  }

  /// geometric error control (Section 3.4, surfaces): splits every edge whose midpoint and every
  /// triangle whose centre is farther than the tolerance from the reference, inserting the
  /// projected point (kept only if no triangle degenerates or folds)
  std::size_t error_split_pass()
  {
    Mesh& m = m_mesh;
    if(!m_geom.has_error_control()) return 0;
    std::size_t ns = 0;
    std::vector<std::pair<int, int>> edges;
    const double tol2 = m_geom.absolute_tolerance() * m_geom.absolute_tolerance();
    // only the triangles with a vertex changed since the previous scan can have a new error
    m_changed.resize(m.point.size(), 1);
    std::vector<char> scan(m.v.size(), 0);
    for(int t = 0; t < int(m.v.size()); ++t)
      if(m.alive[t] && (m_changed[m.v[t][0]] || m_changed[m.v[t][1]] || m_changed[m.v[t][2]])) scan[t] = 1;
    std::fill(m_changed.begin(), m_changed.end(), 0);
    for(int t = 0; t < int(m.v.size()); ++t)
      if(scan[t])
        for(int i = 0; i < 3; ++i) {
          const int a = m.v[t][next3(i)], b = m.v[t][prev3(i)];
          if(m.n[t][i] >= 0 && a > b) continue;
          const Point mid = 0.5 * (m.point[a] + m.point[b]);
          if(m.eseg[t][i] >= 0) {
            // a feature edge: its chord must stay within the tolerance of its curve (otherwise
            // the centres of the triangles beside it are beyond the tolerance, and face splits
            // cannot bring them back)
            const Point q = m.segments[m.eseg[t][i]].project(mid);
            if((q - mid).squaredNorm() > tol2) edges.emplace_back(a, b);
          } else if(m_geom.beyond_tolerance(mid)) {
            edges.emplace_back(a, b);
          }
        }
    for(const auto& e : edges) {
      if(time_is_up()) break;
      int t, i;
      if(!find_edge(e.first, e.second, t, i)) continue;
      const Point mid = 0.5 * (m.point[e.first] + m.point[e.second]);
      const Point p = m.eseg[t][i] >= 0 ? Point(m.segments[m.eseg[t][i]].project(mid)) : m_geom.project_free(mid);
      if(!error_edge_split(t, i, p)) continue;
      wake_vertex(e.first); wake_vertex(e.second);
      ++ns;
    }
    const int nt = int(scan.size());
    for(int t = 0; t < nt; ++t) {
      if(!scan[t] || !m.alive[t] || time_is_up()) continue;
      const Point c = (m.point[m.v[t][0]] + m.point[m.v[t][1]] + m.point[m.v[t][2]]) / 3.;
      if(!m_geom.beyond_tolerance(c)) continue;
      if(error_face_split(t, m_geom.project_free(c))) ++ns;
    }
    // the other direction: reference vertices farther than the tolerance from the mesh are
    // inserted (into the closest triangle, or on its closest side), at most one per triangle
    const auto uncovered = m_geom.reference_points_beyond_tolerance(m);
    if(!uncovered.empty()) {
      std::vector<char> touched(m.v.size(), 0);
      for(const auto& u : uncovered) {
        if(time_is_up()) break;
        if(u.t >= int(touched.size()) || touched[u.t] || !m.alive[u.t]) continue;
        const int t = u.t;
        int t2 = -1;
        if(u.edge >= 0) {
          if(m.eseg[t][u.edge] >= 0) continue; // a feature edge: its own chord test above
          t2 = m.n[t][u.edge];
          if(t2 >= 0 && touched[t2]) continue;
          if(!error_edge_split(t, u.edge, u.point)) continue;
          touched[t] = 1;
          if(t2 >= 0) touched[t2] = 1;
          ++ns;
        } else {
          touched[t] = 1;
          if(error_face_split(t, u.point)) ++ns;
        }
        // the changed triangles (the new vertex's star) are not split again in this pass
        touched.resize(m.v.size(), 1);
        if(!m_moved.empty() && m_moved.back() >= 0 && m.vertex_alive(m_moved.back())) {
          m.star(m_moved.back(), m_star);
          for(int x : m_star) touched[x] = 1;
        }
      }
    }
    m_stats.splits += ns;
    return ns;
  }

  /// inserts p (on the reference, or on the curve of a feature edge) into side i of triangle t
  /// if the split is valid
  bool error_edge_split(int t, int i, const Point& p)
  {
    const Tensor Mp = metric_at(p);
    if(!split_is_valid(t, i, p, Mp)) return false;
    const int nv = m_mesh.split_edge(t, i, p, Mp);
    mark_error_vertex(nv);
    wake_vertex(nv);
    m_moved.push_back(nv);
    return true;
  }

  /// inserts p (on the reference) into triangle t if no new triangle degenerates or folds
  bool error_face_split(int t, const Point& p)
  {
    Mesh& m = m_mesh;
    const Tensor Mp = metric_at(p);
    for(int i = 0; i < 3; ++i) {
      const int x = m.v[t][i], y = m.v[t][next3(i)];
      const Local_triangle L = local(p, Mp, x, y);
      if(!(signed_volume<2>(L.P) > m_area_floor && m_geom.fold_free(p, m.point[x], m.point[y], normal(t)))) return false;
    }
    const int nv = m.split_face(t, p, Mp);
    mark_error_vertex(nv);
    wake_vertex(nv);
    m_moved.push_back(nv);
    return true;
  }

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

  /// For a collapse of `removed` into `kept` at `target` (tensor Mt): checks the triangles of the
  /// star of `v` (removed or kept) that do not contain the other end point, as they will be with
  /// v at target: orientation above the area floor, no new edge longer than beta L (which also
  /// prevents split/collapse cycles); lowers q_new to their smallest quality.
  bool collapsed_star_is_valid(int v, int other, const Point& target, const Tensor& Mt, double& q_new,
                               const Vec<3>& n0)
  {
    Mesh& m = m_mesh;
    const double Lmax = m_opt.edge_length_ratio * m_opt.target_edge_length;
    m.star(v, m_star2);
    for(int t : m_star2) {
      if(m.index_in(t, other) >= 0) continue;
      const int iv = m.index_in(t, v);
      const int x = m.v[t][next3(iv)], y = m.v[t][prev3(iv)];
      const Local_triangle L = local(target, Mt, x, y);
      if(!(signed_volume<2>(L.P) > m_area_floor)) return false;
      q_new = std::min(q_new, triangle_quality(L.P, L.H));
      if(metric_length<N>(target, m.point[x], Mt, m.tensor[x]) > Lmax ||
         metric_length<N>(target, m.point[y], Mt, m.tensor[y]) > Lmax) return false;
      if(!m_geom.fold_free(target, m.point[x], m.point[y], n0)) return false;
      if(!m_geom.collapse_keeps_error(target, m.point[x], m.point[y])) return false;
    }
    return true;
  }

  /// try to collapse vertex `a` into vertex `b` (b kept at `target`); checks everything
  bool try_collapse(int a, int b, const Point& target)
  {
    Mesh& m = m_mesh;
    if(!m.collapse_is_topologically_valid(a, b, m_star, m_nbrs, m_nbrs2)) return false;
    const Tensor Mt = metric_at(target);
    double q_old = 1., q_new = 1.;
    Vec<3> n0 = Vec<3>::Zero();
    for(int v : {a, b}) {
      m.star(v, m_star);
      for(int t : m_star) q_old = std::min(q_old, quality(t));
      n0 += star_normal(m_star);
    }
    if(!collapsed_star_is_valid(a, b, target, Mt, q_new, n0)) return false;
    if(target != m.point[b] && !collapsed_star_is_valid(b, a, target, Mt, q_new, n0)) return false;
    if(m_opt.quality_guard > 0 && q_new < std::min(q_old, m_opt.quality_guard)) return false;
    if(m_geom.has_error_control()) {
      // the removed point(s) must stay within the tolerance of the new fan (otherwise the collapse
      // undoes an error split, and the two passes cycle)
      std::vector<std::array<Point, 3>> fan;
      for(int v : {a, b}) {
        const int other = v == a ? b : a;
        m.star(v, m_star2);
        for(int t : m_star2) {
          if(m.index_in(t, other) >= 0) continue;
          const int iv = m.index_in(t, v);
          fan.push_back({{target, m.point[m.v[t][next3(iv)]], m.point[m.v[t][prev3(iv)]]}});
        }
      }
      if(!m_geom.covered_by(m.point[a], fan)) return false;
      if(target != m.point[b] && !m_geom.covered_by(m.point[b], fan)) return false;
    }
    m.collapse(a, b, target, Mt);
    wake_vertex(b);
    m_moved.push_back(b); // its star holds every changed triangle
    m.neighbors(b, m_star, m_nbrs);
    for(int x : m_nbrs) wake_vertex(x);
    return true;
  }

  std::size_t collapse_pass()
  {
    Mesh& m = m_mesh;
    const double Lmin = m_opt.target_edge_length / m_opt.edge_length_ratio;
    const auto cand = edges_by_metric_length(Lmin, false);
    std::size_t nc = 0;
    for(const auto& c : cand) {
      if(time_is_up()) break;
      const int a = c.second.first, b = c.second.second;
      int t, i;
      if(!find_edge(a, b, t, i)) continue;
      if(metric_edge_length(a, b) >= Lmin) continue; // changed since
      const bool constrained = m.eseg[t][i] >= 0;
      if(constrained && m_opt.protect_constraints) continue;
      // candidate (removed, kept, position) triples
      bool done = false;
      auto allowed = [&](int r, int k) {
        if(m.kind[r] == CORNER_VERTEX || is_error_vertex(r)) return false;
        if(m.kind[r] == SEGMENT_VERTEX) return constrained && m.eseg[t][i] == m.seg[r];
        return true; // free vertex (interior)
      };
      if(m.kind[a] == FREE_VERTEX && m.kind[b] == FREE_VERTEX && !is_error_vertex(a) && !is_error_vertex(b))
        done = try_collapse(a, b, m_geom.project_free(Point(0.5 * (m.point[a] + m.point[b]))));
      if(!done && allowed(a, b)) done = try_collapse(a, b, m.point[b]);
      if(!done && allowed(b, a)) done = try_collapse(b, a, m.point[a]);
      if(done) ++nc;
    }
    m_stats.collapses += nc;
    return nc;
  }

  // ------------------------------------------------------------------ outer loop
  bool time_is_up() const { return m_opt.time_limit > 0 && m_timer.time() >= m_opt.time_limit; }

  Mesh_optimization_return_code run()
  {
    m_timer.start();
    update_tensors();
    flip_pass(); // the input mesh: every edge
    m_moved.clear();
    const int max_outer = m_opt.max_iterations > 0 ? m_opt.max_iterations : 1000;
    Mesh_optimization_return_code rc = MAX_ITERATION_NUMBER_REACHED;
    bool converged = false;
    bool refine = m_opt.refine;
    int quiet_iterations = 0;
    std::vector<std::size_t> counts;
    for(int it = 1; it <= max_outer; ++it) {
      Iteration_info info;
      info.iteration = it;
      std::size_t ns = 0, nc = 0;
      if(refine) {
        ns = split_pass();
        ns += error_split_pass();
        nc = collapse_pass();
        // split/collapse limit cycles (an edge split here, a nearby one collapsed back, forever):
        // once the regularisation only touches a handful of edges for several iterations in a
        // row, it is considered settled and stops
        const std::size_t few = 2 + m_mesh.number_of_vertices() / 1000;
        quiet_iterations = (ns + nc <= few) ? quiet_iterations + 1 : 0;
        if(quiet_iterations >= 5) { refine = false; ns = nc = 0; }
        // a hard cap on the regularisation (limit cycles the quiet rule does not catch); the
        // remaining iterations are pure relaxation
        if(it >= m_opt.max_regularisation_iterations) refine = false;
        // ... and cycles with more churn: the vertex count has stayed within a narrow band for
        // ten iterations
        counts.push_back(m_mesh.number_of_vertices());
        if(counts.size() >= 10) {
          const auto lo_hi = std::minmax_element(counts.end() - 10, counts.end());
          if(double(*lo_hi.second - *lo_hi.first) <= 2. + double(m_mesh.number_of_vertices()) / 200.) refine = false;
        }
      }
      valence_flip_pass();
      const bool topo_changed = ns + nc > 0;
      // relax + flip; while the regularisation still changes a lot, a few sweeps are enough
      const int inner = (topo_changed && ns + nc > m_mesh.number_of_vertices() / 50)
                          ? 3 : m_opt.max_inner_iterations;
      const std::size_t flips0 = m_stats.flips, moves0 = m_stats.accepted_moves;
      double conv = 0.;
      bool frozen = false;
      for(int k = 0; k < inner; ++k) {
        if(time_is_up()) break;
        const double ts = m_timer.time();
        conv = relaxation_sweep();
        m_stats.relaxation_seconds += m_timer.time() - ts;
        const std::size_t nf = flip_pass(true);
        if(m_order.empty() && nf == 0) { frozen = true; break; }
        if(conv < m_opt.convergence && nf == 0) break;
      }
      ++m_stats.outer_iterations;
      info.vertices = m_mesh.number_of_vertices();
      info.triangles = m_mesh.number_of_triangles();
      info.splits = ns; info.collapses = nc;
      info.flips = m_stats.flips - flips0;
      info.moves = m_stats.accepted_moves - moves0;
      info.seconds = m_timer.time();
      if(m_opt.visitor) { info.energy = total_energy(); m_opt.visitor(info); }
      if(time_is_up()) { rc = TIME_LIMIT_REACHED; break; }
      // the relaxation may have moved triangles beyond the tolerance after this iteration's
      // error scan: a settled run scans once more, and goes on if that splits
      const bool settled = (!topo_changed || !refine) && (conv < m_opt.convergence || frozen);
      if(settled && refine && m_geom.has_error_control() && it < max_outer) {
        const std::size_t ne = error_split_pass();
        if(ne > 0) continue; // (the quiet-iteration rule still bounds this)
      }
      if(!topo_changed && (conv < m_opt.convergence || frozen)) {
        converged = true;
        rc = frozen ? ALL_VERTICES_FROZEN : CONVERGENCE_REACHED;
        break;
      }
      if(!refine && (conv < m_opt.convergence || frozen)) {
        converged = true;
        rc = frozen ? ALL_VERTICES_FROZEN : CONVERGENCE_REACHED;
        break;
      }
    }
    (void)converged;
    if(m_opt.worst_element_target > 0 && !time_is_up()) worst_element_pass(m_opt.worst_element_target);
    m_stats.seconds = m_timer.time();
    return rc;
  }

  const Optimizer_statistics& statistics() const { return m_stats; }

  /// a split of edge (t, i) at p (projected on the domain) keeps every new triangle valid
  bool split_is_valid(int t, int i, const Point& p, const Tensor& Mp) const
  {
    const Mesh& m = m_mesh;
    const int b = m.v[t][next3(i)], c = m.v[t][prev3(i)];
    auto ok = [&](int x, int y, int parent) {
      const Local_triangle L = local(p, Mp, x, y);
      return signed_volume<2>(L.P) > m_area_floor && m_geom.fold_free(p, m.point[x], m.point[y], normal(parent));
    };
    if(!ok(m.v[t][i], b, t) || !ok(c, m.v[t][i], t)) return false;
    const int t2 = m.n[t][i];
    if(t2 >= 0) {
      const int d = m.v[t2][m.neighbor_index(t2, t)];
      if(!ok(d, c, t2) || !ok(b, d, t2)) return false;
    }
    return true;
  }

protected:
  Mesh& m_mesh;
  const Geometry& m_geom;
  Optimizer_options m_opt;
  double m_area_floor = 0.;
  std::vector<double> m_last_move, m_moves;
  std::vector<int> m_valence;
  std::vector<char> m_open;
  std::vector<char> m_changed; // per vertex, for the error scan
  std::vector<char> m_error_vertex; // per vertex: inserted by the error control
  std::vector<Star_simplex<2>> m_star_simplices;
  std::vector<int> m_moved, m_tri_stamp;
  int m_stamp = 0;
  std::vector<std::pair<int, int>> m_flip_stack;
  std::vector<int> m_order, m_star, m_star2, m_nbrs, m_nbrs2;
  Optimizer_statistics m_stats;
  Real_timer m_timer;
};

/// Vertex-count targeting shared by every domain: `run(mesh, scale, options, stats)` optimises
/// `mesh` for the metric scaled by `scale` (the vertex count grows like scale^(d/2) in dimension
/// d: `exponent` = 2/d corrects the scale). Starting from `scale0`, the scale is corrected from the measured count until within 4%
/// of `target_vertices` (at most three runs, each from the initial mesh: the regularisation
/// window has hysteresis; the closest result is kept). `stats` is summed over the runs.
template <typename Mesh, typename Run>
Mesh_optimization_return_code run_with_vertex_target(Mesh& mesh, double scale0, const Optimizer_options& o,
                                                     std::size_t target_vertices, Optimizer_statistics* stats,
                                                     const Run& run, double exponent = 1.)
{
  Mesh_optimization_return_code rc = MESH_OPTIMIZATION_UNKNOWN_ERROR;
  Real_timer timer;
  timer.start();
  const Mesh initial = mesh;
  Mesh best;
  double best_err = std::numeric_limits<double>::max();
  double scale = scale0;
  for(int attempt = 0; attempt < 3; ++attempt) {
    Optimizer_options oa = o;
    if(o.time_limit > 0) {
      oa.time_limit = o.time_limit - timer.time();
      if(oa.time_limit <= 0) { rc = TIME_LIMIT_REACHED; break; }
    }
    if(attempt > 0) mesh = initial;
    Optimizer_statistics st;
    const Mesh_optimization_return_code rca = run(mesh, scale, oa, st);
    const double nv = double(mesh.number_of_vertices());
    const double err = (nv - double(target_vertices)) / double(target_vertices);
    if(stats) {
      if(attempt == 0) *stats = st; else *stats += st;
      stats->attempts = attempt + 1;
    }
    if(std::abs(err) < best_err) {
      best_err = std::abs(err);
      best = mesh;
      rc = rca;
      if(stats) stats->final_scale = scale;
    }
    if(std::abs(err) <= 0.04 || rca == TIME_LIMIT_REACHED) break;
    scale *= std::pow(double(target_vertices) / nv, exponent);
  }
  mesh = best;
  return rc;
}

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

#endif // CGAL_LCT_INTERNAL_TRIANGLE_OPTIMIZER_H
