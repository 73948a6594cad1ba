// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_ALTERNATING_DRIVER_H
#define CGAL_LCT_INTERNAL_ALTERNATING_DRIVER_H

// The alternating driver of Sections 3.3-3.4, written once for the triangle optimizer (planar
// domains and surfaces) and the tetrahedral optimizer: the outer loop (edge-length
// regularisation, then relaxation and flips until convergence), its stop rules, the inner
// relax-and-flip loop, the relaxation sweep with vertex freezing and wake-up, the split and
// collapse passes over the metric edge-length candidates, the visitor, and the vertex-count
// targeting. The mesh optimizers plug in through CRTP; the plug-in points are documented in the
// manual (Concepts/LCTDriverPlugin) and listed in the class comment below.

#include <CGAL/LCT/internal/defaults.h>
#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/Parallel.h>
#include <CGAL/LCT/internal/Remaining_time_estimate.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// Progress report passed to the visitor after each outer iteration
struct Iteration_info
{
  int iteration = 0;
  std::size_t vertices = 0, triangles = 0; // triangles: the number of cells (tetrahedra in volumes)
  std::size_t splits = 0, collapses = 0, flips = 0, moves = 0;
  double energy = 0.;
  double seconds = 0.;
  /// an estimate of the seconds the outer loop still takes (Remaining_time_estimate; the
  /// post-passes come after it); negative when there is none (the first iteration, and while the
  /// refinement still changes 5% of the vertices or more per iteration)
  double seconds_left = -1.;
};

struct Optimizer_options
{
  double time_limit = defaults::maximum_running_time;    // seconds, 0 = none
  int max_iterations = defaults::number_of_iterations;    // outer iterations, 0 = automatic cap
  double convergence = defaults::convergence_ratio;       // mean of the largest 1/500 metric moves
  double freeze_bound = defaults::vertex_freeze_bound;    // metric move below which a vertex freezes
  bool do_freeze = defaults::freeze;
  double target_edge_length = defaults::target_edge_length; // L
  double edge_length_ratio = defaults::edge_length_ratio;   // beta (the paper: 1.5; 1.3 measures better, see the manual)
  bool refine = true;                                        // false: pure relaxation, vertex count kept
  double quality_guard = defaults::quality_guard;            // see quality_guard_rejects(); 0 disables the guard
  double flip_area_floor = defaults::flip_area_floor;        // relative to the bounding-box area
  int max_inner_iterations = defaults::max_inner_iterations; // relaxation+flip sweeps per outer iteration (final phase)
  double worst_element_target = defaults::min_quality_target; // post-pass on triangles with xi below it; 0 disables
  double valence_tolerance = defaults::valence_flip_tolerance; // valence flips may raise the pair energy by this fraction; < 0 disables
  bool protect_constraints = false; // constrained edges are never split or collapsed
  bool freeze_border = false;       // border edges are never split (patch remeshing: shared with the rest)
  int max_regularisation_iterations = defaults::max_regularisation_iterations; // outer iterations with split/collapse
  std::size_t max_vertices = defaults::maximum_number_of_vertices; // the split pass stops at this count; 0 = no bound
  int threads = defaults::number_of_threads; // 1: the sequential schedule; >= 2 (0: every hardware thread): the parallel one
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
  bool vertex_bound_reached = false; // the split pass stopped at Optimizer_options::max_vertices
  Optimizer_statistics& operator+=(const Optimizer_statistics& b)
  {
    vertex_updates += b.vertex_updates; accepted_moves += b.accepted_moves; flips += b.flips;
    splits += b.splits; collapses += b.collapses; outer_iterations += b.outer_iterations;
    relaxation_sweeps += b.relaxation_sweeps; seconds += b.seconds; relaxation_seconds += b.relaxation_seconds;
    vertex_bound_reached = vertex_bound_reached || b.vertex_bound_reached;
    return *this;
  }
};

/// The quality guard (a departure from the paper, see the manual): a vertex move, flip or
/// collapse may not lower the smallest quality of the simplices it changes below
/// min(their current smallest quality q_old, bound); bound <= 0 disables the guard. Pure energy
/// minimisation otherwise collapses simplices along under-resolved fronts (Example II), which are
/// genuine energy minima. quality_guard_floor is that threshold (0 when disabled).
inline double quality_guard_floor(double q_old, double bound) { return bound > 0 ? std::min(q_old, bound) : 0.; }
inline bool quality_guard_rejects(double q_new, double q_old, double bound)
{
  return bound > 0 && q_new < std::min(q_old, bound);
}

/// Candidate edges of the regularisation, as (metric length, (a, b)), longest first (longer) or
/// shortest first
typedef std::vector<std::pair<double, std::pair<int, int>>> Edge_candidates;

/// The alternating driver. `Derived` (the triangle or tetrahedral optimizer) provides:
///   std::size_t number_of_vertex_slots() const   vertex indices are 0 .. slots - 1
///   std::size_t number_of_vertices() const, number_of_cells() const
///   bool vertex_movable(int v) const             alive and not a corner
///   double relax_vertex(int v)                    the core vertex update; returns the metric move
///   void vertex_relaxed(int v, double move)       after each update of a sweep
///   const std::vector<int>& vertex_neighbors(int v)
///   void vertex_woken(int v)                      wake(v) was called
///   double metric_edge_length(int a, int b) const
///   template <class F> void for_each_edge(F f) const  f(a, b) once per edge, in a fixed order
///   bool split_edge(int a, int b)                 one split of the split pass (all checks)
///   bool edge_exists(int a, int b)
///   bool collapse_edge(int a, int b)              one collapse of the collapse pass (all checks)
///   void initialise()                             tensors and the first flip pass
///   std::size_t extra_splits()                    after the split pass (surfaces: error control)
///   void after_regularisation()                   (triangles: valence flips)
///   void before_relaxation(bool topology_changed) (tetrahedra: a full flip pass)
///   void begin_sweep()
///   std::size_t flip_after_sweep()                energy flips around the vertices moved
///   std::size_t rescan_when_settled()             splits of a last error scan (0: none)
///   void post_passes()                            worst-element / sliver passes
///   double post_pass_share() const                the share of time_limit kept for post_passes()
///   double total_energy() const
///   std::vector<int> renumber_mesh()             memory order: per old vertex slot its new index
///                                                (-1: dead); empty when the mesh is not renumbered
///   bool sweeps_by_octaves() const                the sweeps go by octaves of the previous move
///   static constexpr bool concurrent_relaxation   relax_vertex_concurrently may run on several
///                                                threads at once, on vertices with no edge between them
///   and, when concurrent_relaxation:
///   void reserve_relaxation_slots(int k)          scratch for k threads
///   template <class F> void for_each_cell(F f) const  f(const int* vertices, int count) per cell
///   template <class F> bool for_each_changed_cell(F f)  the same on the cells changed since the
///                                                last call (false: not known, every cell may have)
///   Relaxed_vertex relax_vertex_concurrently(int v, int slot)  relax_vertex with the scratch of `slot`
///   const std::vector<int>& vertex_neighbors_concurrently(int v, int slot)  the same for vertex_neighbors
///   std::size_t flip_after_sweep()                in the parallel schedule (parallel_schedule()),
///                                                flip rounds instead of a flip stack
template <typename Derived>
class Alternating_driver
{
public:
  explicit Alternating_driver(const Optimizer_options& o)
    : m_opt(o), m_pool(o.threads) {}

  /// number_of_threads != 1, where the mesh optimizer has one (Derived::concurrent_relaxation):
  /// the parallel schedule (block sweeps, flip rounds), the same mesh on any number of threads;
  /// otherwise the sequential one
  bool parallel_schedule() const
  {
    if constexpr(Derived::concurrent_relaxation) return m_opt.threads != 1;
    else return false;
  }
  const Thread_pool& thread_pool() const { return m_pool; }

  /// the current deadline has passed: during the outer loop, time_limit less the share kept for
  /// the post-passes; during the post-passes, time_limit
  bool time_is_up() const { return m_deadline > 0 && m_timer.time() >= m_deadline; }
  const Optimizer_statistics& statistics() const { return m_stats; }

  /// the outer loop and its stop rules
  Mesh_optimization_return_code run()
  {
    Derived& d = derived();
    m_timer.start();
    // a run stopped by time_limit still ends with its quality passes (slivers, worst elements):
    // the outer loop stops early enough to leave them their share of the time
    m_deadline = m_opt.time_limit > 0 ? m_opt.time_limit * (1. - d.post_pass_share()) : 0.;
    d.initialise();
    const int max_outer = m_opt.max_iterations > 0 ? m_opt.max_iterations : defaults::automatic_iteration_cap;
    Mesh_optimization_return_code rc = MAX_ITERATION_NUMBER_REACHED;
    bool refine = m_opt.refine;
    int quiet_iterations = 0, late_rescans = 0;
    std::vector<std::size_t> counts;
    std::array<std::size_t, 5> last_state{}; // see repeats_itself()
    for(int it = 1; it <= max_outer; ++it) {
      std::size_t ns = 0, nc = 0;
      if(refine) {
        regularise(it, ns, nc, refine, quiet_iterations, counts);
        renumber_if_due(it == 1, ns);
      }
      d.after_regularisation();
      const bool topo_changed = ns + nc > 0;
      // relax + flip; while the regularisation still changes a lot, a few sweeps are enough
      const int inner = (topo_changed && ns + nc > d.number_of_vertices() / 50) ? 3 : m_opt.max_inner_iterations;
      const std::size_t flips0 = m_stats.flips, moves0 = m_stats.accepted_moves;
      d.before_relaxation(topo_changed);
      double conv = 0.;
      bool frozen = false;
      relax_and_flip(inner, conv, frozen);
      ++m_stats.outer_iterations;
      report(it, ns, nc, flips0, moves0, conv, refine);
      if(time_is_up()) { rc = TIME_LIMIT_REACHED; break; }
      if(refine && repeats_itself(ns, nc, m_stats.accepted_moves - moves0, last_state)) refine = false;
      const bool still = conv < m_opt.convergence || frozen;
      // the relaxation may have moved simplices beyond the geometric tolerance after this
      // iteration's error scan: a settled run scans once more, and goes on if that splits (the
      // quiet-iteration rule still bounds this). After the regularisation has stopped, the
      // relaxation alone can move simplices off the tolerance too (a vertex inserted at the
      // bottom of a narrow dent slides up its side): up to 10 such late scans
      if((!topo_changed || !refine) && still && m_opt.refine && (refine || late_rescans < 10) && it < max_outer &&
         d.rescan_when_settled() > 0) {
        if(!refine) ++late_rescans;
        continue;
      }
      if((!topo_changed || !refine) && still) {
        rc = frozen ? ALL_VERTICES_FROZEN : CONVERGENCE_REACHED;
        break;
      }
    }
    m_deadline = m_opt.time_limit > 0 ? m_opt.time_limit : 0.;
    d.post_passes();
    m_stats.seconds = m_timer.time();
    return rc;
  }

  Derived& derived() { return static_cast<Derived&>(*this); }
  const Derived& derived() const { return static_cast<const Derived&>(*this); }

  /// split, then collapse, and the rules that end the regularisation
  void regularise(int it, std::size_t& ns, std::size_t& nc, bool& refine, int& quiet_iterations,
                  std::vector<std::size_t>& counts)
  {
    Derived& d = derived();
    ns = split_pass();
    ns += d.extra_splits();
    nc = collapse_pass();
    // split/collapse limit cycles (an edge split here, a nearby one collapsed back, forever):
    // once the regularisation only touches a handful of edges for several iterations in a row,
    // it is considered settled and stops
    const std::size_t few = 2 + d.number_of_vertices() / 1000;
    quiet_iterations = (ns + nc <= few) ? quiet_iterations + 1 : 0;
    if(quiet_iterations >= 5) { refine = false; ns = nc = 0; }
    // a hard cap on the regularisation (limit cycles the quiet rule does not catch); the
    // remaining iterations are pure relaxation
    if(it >= m_opt.max_regularisation_iterations) refine = false;
    // ... and cycles with more churn: the vertex count has stayed within a narrow band for ten
    // iterations
    counts.push_back(d.number_of_vertices());
    if(counts.size() >= 10) {
      const auto lo_hi = std::minmax_element(counts.end() - 10, counts.end());
      if(double(*lo_hi.second - *lo_hi.first) <= 2. + double(d.number_of_vertices()) / 200.) refine = false;
    }
  }

  /// A split/collapse cycle of period one: this iteration's splits and collapses undid each
  /// other (the vertex and cell counts and both counts are those of the iteration before) and
  /// the relaxation moved no vertex, in this iteration and the one before. Every further
  /// iteration would give the same mesh again (Fig. 16 repeated one state for five iterations
  /// until the band rule of regularise() stopped it), so the regularisation stops here.
  /// `last_state` holds the previous iteration's state and is updated
  bool repeats_itself(std::size_t ns, std::size_t nc, std::size_t moves, std::array<std::size_t, 5>& last_state) const
  {
    const std::array<std::size_t, 5> state{derived().number_of_vertices(), derived().number_of_cells(), ns, nc, moves};
    const bool same = moves == 0 && ns == nc && state == last_state;
    last_state = state;
    return same;
  }

  /// Memory order (issue 15): the splits append vertices in the split pass's order (longest
  /// first, all over the domain), so the arrays of a refined mesh are read at random. A refining
  /// run renumbers the mesh spatially at its first iteration and whenever the vertices inserted
  /// since the last renumbering exceed an eighth of the mesh. Pure relaxation (refine off, or
  /// once the regularisation has stopped) never renumbers: its vertices keep their indices.
  void renumber_if_due(bool first, std::size_t inserted)
  {
    m_inserted_since_renumbering += inserted;
    if(!first && 8 * m_inserted_since_renumbering <= derived().number_of_vertices()) return;
    m_inserted_since_renumbering = 0;
    const std::vector<int> new_index = derived().renumber_mesh();
    if(new_index.empty()) return;
    permute_vertex_data(m_last_move, new_index, std::numeric_limits<double>::max());
  }

  /// `data` (per vertex slot) after a renumbering: data[new_index[i]] = old data[i]; slots
  /// past the old data's size get `fill`
  template <typename T>
  static void permute_vertex_data(std::vector<T>& data, const std::vector<int>& new_index, const T& fill)
  {
    int size = 0;
    for(int x : new_index) size = std::max(size, x + 1);
    std::vector<T> out(size, fill);
    for(int i = 0; i < int(new_index.size()) && i < int(data.size()); ++i)
      if(new_index[i] >= 0) out[new_index[i]] = data[i];
    data.swap(out);
  }

  /// up to `inner` relaxation sweeps, each followed by the energy flips around the moved vertices
  void relax_and_flip(int inner, double& conv, bool& frozen)
  {
    Derived& d = derived();
    for(int k = 0; k < inner; ++k) {
      if(time_is_up()) break;
      const double ts = m_timer.time();
      d.begin_sweep();
      conv = relaxation_sweep();
      m_stats.relaxation_seconds += m_timer.time() - ts;
      const std::size_t nf = d.flip_after_sweep();
      if(m_order.empty() && nf == 0) { frozen = true; break; }
      if(conv < m_opt.convergence && nf == 0) break;
    }
  }

  void report(int it, std::size_t ns, std::size_t nc, std::size_t flips0, std::size_t moves0, double conv, bool refining)
  {
    if(!m_opt.visitor) return;
    const Derived& d = derived();
    Iteration_info info;
    info.seconds_left = m_eta.update(m_timer.time(), double(ns + nc), double(d.number_of_vertices()),
                                     2. + double(d.number_of_vertices()) / 1000., refining,
                                     m_opt.max_regularisation_iterations - it, conv, m_opt.convergence);
    info.iteration = it;
    info.vertices = d.number_of_vertices();
    info.triangles = d.number_of_cells();
    info.splits = ns;
    info.collapses = nc;
    info.flips = m_stats.flips - flips0;
    info.moves = m_stats.accepted_moves - moves0;
    info.seconds = m_timer.time();
    info.energy = d.total_energy();
    m_opt.visitor(info);
  }

  /// One sweep over the active vertices in decreasing order of their previous metric move
  /// (internal::relaxation_sweep). Returns the convergence measure.
  double relaxation_sweep()
  {
    Derived& d = derived();
    ++m_stats.relaxation_sweeps;
    if constexpr(Derived::concurrent_relaxation) {
      if(parallel_schedule()) {
        d.reserve_relaxation_slots(m_pool.slots());
        return internal::block_relaxation_sweep(
          m_pool, d.number_of_vertex_slots(), defaults::parallel_block_size, m_opt.do_freeze, m_opt.freeze_bound,
          m_last_move, m_order, m_moves, d.sweeps_by_octaves(), m_sweep_keys, m_sweep_sorted, m_schedule, m_relaxed,
          [&d](int v) { return d.vertex_movable(v); }, [&d](int v, int slot) { return d.relax_vertex_concurrently(v, slot); },
          [&d](int v, double move) { d.vertex_relaxed(v, move); },
          [this](const Relaxed_vertex& r) { m_stats.vertex_updates += r.updated; m_stats.accepted_moves += r.accepted; },
          [&d](int v, int slot) -> const std::vector<int>& { return d.vertex_neighbors_concurrently(v, slot); },
          [&d](auto f) { d.for_each_cell(f); }, [&d](auto f) { return d.for_each_changed_cell(f); },
          [this] { return time_is_up(); });
      }
    }
    return internal::relaxation_sweep(
      d.number_of_vertex_slots(), m_opt.do_freeze, m_opt.freeze_bound, m_last_move, m_order, m_moves, d.sweeps_by_octaves(), m_sweep_keys, m_sweep_sorted,
      [&d](int v) { return d.vertex_movable(v); }, [&d](int v) { return d.relax_vertex(v); },
      [&d](int v, double move) { d.vertex_relaxed(v, move); },
      [&d](int v) -> const std::vector<int>& { return d.vertex_neighbors(v); }, [this] { return time_is_up(); });
  }

  /// the vertex becomes active again in the next sweep
  void wake(int v)
  {
    if(v >= int(m_last_move.size())) m_last_move.resize(v + 1, std::numeric_limits<double>::max());
    m_last_move[v] = std::numeric_limits<double>::max();
    derived().vertex_woken(v);
  }

  /// m_cand: the edges longer (longer = true) or shorter than `bound` in metric length, longest
  /// or shortest first (the regularisation's priority order)
  void collect_candidates(double bound, bool longer)
  {
    const Derived& d = derived();
    m_cand.clear();
    auto keep = [&](double l, int a, int b) {
      if(longer ? l > bound : l < bound) m_cand.push_back({l, {a, b}});
    };
    if(parallel_schedule()) {
      // the same candidates: the edges gathered in order, measured on the threads
      m_edges.clear();
      d.for_each_edge([&](int a, int b) { m_edges.push_back({a, b}); });
      m_lengths.resize(m_edges.size());
      m_pool.for_each_range(m_edges.size(), 4096, [&](std::size_t lo, std::size_t hi, int) {
        for(std::size_t k = lo; k < hi; ++k) m_lengths[k] = d.metric_edge_length(m_edges[k].first, m_edges[k].second);
      });
      for(std::size_t k = 0; k < m_edges.size(); ++k) keep(m_lengths[k], m_edges[k].first, m_edges[k].second);
    } else
      d.for_each_edge([&](int a, int b) { keep(d.metric_edge_length(a, b), a, b); });
    std::sort(m_cand.begin(), m_cand.end(), [longer](const auto& x, const auto& y) {
      return longer ? x.first > y.first : x.first < y.first;
    });
  }

  /// the metric split pass: edges longer than beta L, longest first
  std::size_t split_pass()
  {
    collect_candidates(m_opt.edge_length_ratio * m_opt.target_edge_length, true);
    std::size_t n = 0;
    for(const auto& c : m_cand) {
      if(time_is_up()) break;
      if(m_opt.max_vertices > 0 && derived().number_of_vertices() >= m_opt.max_vertices) {
        m_stats.vertex_bound_reached = true;
        break;
      }
      if(derived().split_edge(c.second.first, c.second.second)) ++n;
    }
    m_stats.splits += n;
    return n;
  }

  /// the metric collapse pass: edges shorter than L / beta, shortest first (each re-measured:
  /// earlier collapses change the lengths)
  std::size_t collapse_pass()
  {
    Derived& d = derived();
    const double Lmin = m_opt.target_edge_length / m_opt.edge_length_ratio;
    collect_candidates(Lmin, false);
    std::size_t n = 0;
    for(const auto& c : m_cand) {
      if(time_is_up()) break;
      const int a = c.second.first, b = c.second.second;
      if(!d.edge_exists(a, b)) continue;
      if(d.metric_edge_length(a, b) >= Lmin) continue; // changed since
      if(d.collapse_edge(a, b)) ++n;
    }
    m_stats.collapses += n;
    return n;
  }

protected:
  Optimizer_options m_opt;
  Optimizer_statistics m_stats;
  Real_timer m_timer;
  Remaining_time_estimate m_eta; // the progress lines' estimate of the time left
  double m_deadline = 0.; // seconds, 0 = none (see time_is_up())
  std::vector<double> m_last_move, m_moves; // per vertex: the previous metric move
  std::vector<int> m_order;                 // the active vertices of the last sweep
  std::vector<int> m_sweep_keys, m_sweep_sorted; // buffers of the sweep's counting sort
  Thread_pool m_pool;
  Block_schedule m_schedule;                     // the parallel sweep's blocks and colours
  std::vector<Relaxed_vertex> m_relaxed;
  std::size_t m_inserted_since_renumbering = 0;
  Edge_candidates m_cand;
  std::vector<std::pair<int, int>> m_edges; // the parallel candidate scan's edges and lengths
  std::vector<double> m_lengths;
};

/// Vertex-count targeting shared by every domain: `run(mesh, scale, options, stats)` optimises
/// `mesh` for the metric scaled by `scale` (the vertex count grows like scale^(d/2) in dimension
/// d: `exponent` = 2/d corrects the scale). Starting from `scale0`, the scale is corrected from
/// the measured count until within 4% of `target_vertices` (at most three runs, each from the
/// initial mesh: the regularisation window has hysteresis; the closest result is kept). `stats`
/// is summed over the runs.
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

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_ALTERNATING_DRIVER_H
