// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_VERTEX_RELAXATION_H
#define CGAL_LCT_INTERNAL_VERTEX_RELAXATION_H

// One LCT vertex update (Section 3.3), dimension-generic and mesh-free: Newton step on the star
// energy with the vertex constrained to span(B) (free: B = I; boundary curve: its tangent; surface:
// its tangent plane), then the backtracking line search with the metric re-evaluated at every
// trial position and every trial checked for orientation and the quality guard. Every adapter
// (2D triangulation, surface, volume) gathers its star into Star_simplex records and calls this.

#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/line_search.h>
#include <CGAL/LCT/internal/metric_tensors.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// A simplex of the star of the moving vertex p: its D other vertices, ordered so that
/// (p, q[0], ..., q[D-1]) is positively oriented, and the sum of their D tensors.
template <int D>
struct Star_simplex
{
  std::array<Vec<D>, D> q;
  Mat<D> tensor_sum;
  Simplex_points<D> points(const Vec<D>& p) const
  {
    Simplex_points<D> P;
    P[0] = p;
    for(int i = 0; i < D; ++i) P[i + 1] = q[i];
    return P;
  }
  Mat<D> tensor(const Mat<D>& Mp) const { return (Mp + tensor_sum) / double(D + 1); }
};

template <int D>
struct Vertex_update
{
  bool moved = false;
  Vec<D> p;
  Mat<D> M;
  double metric_move = 0.; // sqrt(d^T M_old d)
};

/// Star energy at p with vertex tensor Mp. Returns false if a simplex is not positively oriented
/// or (when guard > 0) if a simplex quality drops below guard.
/// `eval(P, H, double* q)` returns E_tau and, when q is not null, the guard's quality measure
/// (for triangles: triangle_energy_quality).
template <int D, typename Eval>
bool star_energy(const Vec<D>& p, const Mat<D>& Mp, const std::vector<Star_simplex<D>>& star,
                 const Eval& eval, double guard, double& e, bool check_orientation = true)
{
  if(check_orientation)
    for(const auto& s : star)
      if(!(signed_volume<D>(s.points(p)) > 0.)) return false;
  e = 0.;
  for(const auto& s : star) {
    double q = 1.;
    e += eval(s.points(p), s.tensor(Mp), guard > 0 ? &q : nullptr);
    if(guard > 0 && q < guard) return false;
  }
  return true;
}

/// The vertex update. `metric(p)` evaluates the metric, `project(p)` maps a trial position back
/// onto the constraint (identity for a free vertex), `eval` as in star_energy().
/// guard_bound = 0 disables the guard; otherwise trials may not lower the smallest quality of the
/// star below min(its current value, guard_bound).
template <int D, int K, typename Metric, typename Project, typename Eval>
Vertex_update<D> relax_vertex(const Vec<D>& p0, const Mat<D>& M0, const std::vector<Star_simplex<D>>& star,
                              const Eigen::Matrix<double, D, K>& B, const Metric& metric, const Project& project,
                              const Eval& eval, double guard_bound,
                              const Line_search_parameters& ls = Line_search_parameters())
{
  Vertex_update<D> r;
  r.p = p0;
  r.M = M0;
  if(star.empty()) return r;
  Vec<D> g = Vec<D>::Zero();
  Mat<D> h = Mat<D>::Zero();
  double e0 = 0., q0 = 1.;
  for(const auto& s : star) {
    const Simplex_points<D> P = s.points(p0);
    const Mat<D> H = s.tensor(M0);
    double q = 1.;
    e0 += eval(P, H, guard_bound > 0 ? &q : nullptr);
    simplex_vertex_derivatives<D>(P, H, 0, g, h);
    q0 = std::min(q0, q);
  }
  const Vec<D> step = constrained_newton_step<D, K>(g, h, B);
  if(!step.allFinite() || step.squaredNorm() == 0.) return r;
  const double guard = guard_bound > 0 ? std::min(q0, guard_bound) : 0.;
  auto try_position = [&](double alpha, double& e) -> bool {
    const Vec<D> p = project(Vec<D>(p0 + alpha * step));
    for(const auto& s : star)
      if(!(signed_volume<D>(s.points(p)) > 0.)) return false;
    const Mat<D> Mp = metric(p);
    if(!is_spd<D>(Mp)) check_spd<D>(Mp, p, "metric field");
    if(!star_energy<D>(p, Mp, star, eval, guard, e, false)) return false;
    r.p = p;
    r.M = Mp;
    return true;
  };
  if(backtracking_line_search(e0, try_position, ls) == 0.) {
    r.p = p0;
    r.M = M0;
    return r;
  }
  r.moved = true;
  const Vec<D> d = r.p - p0;
  r.metric_move = std::sqrt(std::max(0., d.dot(M0 * d)));
  return r;
}

/// The active vertices of a relaxation sweep, in `order`: the vertices among 0 .. n-1 that are
/// `movable(v)` and, with freezing, had a previous metric move (`last`) of at least
/// `freeze_bound`, in decreasing order of that move (by octaves with `by_octaves`; `keys` and
/// `sorted` are buffers).
template <typename Movable>
void sweep_order(std::size_t n, bool do_freeze, double freeze_bound, std::vector<double>& last, std::vector<int>& order,
                 bool by_octaves, std::vector<int>& keys, std::vector<int>& sorted, Movable movable)
{
  if(last.size() < n) last.resize(n, std::numeric_limits<double>::max());
  order.clear();
  for(int v = 0; v < int(n); ++v)
    if(movable(v) && (!do_freeze || last[v] >= freeze_bound)) order.push_back(v);
  // decreasing previous move, by octaves: within a factor of 2 the vertices go in index order,
  // which after the spatial renumbering (Triangle_mesh::renumber_spatially) is memory order; an
  // exact sort visits a large mesh at random (issue 15). A counting sort: O(n) per sweep.
  // Without `by_octaves` (the tetrahedral optimizer), the exact order.
  if(!by_octaves) {
    std::sort(order.begin(), order.end(), [&](int x, int y) { return last[x] > last[y]; });
    return;
  }
  constexpr int n_buckets = 130; // octaves 2^-64 .. 2^63 (clamped), then the never-moved vertices
  auto bucket = [&](int x) {
    const double m = last[x];
    if(m >= std::numeric_limits<double>::max()) return 0;
    const int e = m > 0 ? std::max(-64, std::min(63, int(std::ilogb(m)))) : -64;
    return 64 - e; // 1 .. 128: larger moves first
  };
  int start[n_buckets + 1] = {0};
  keys.resize(order.size());
  for(std::size_t k = 0; k < order.size(); ++k) { keys[k] = bucket(order[k]); ++start[keys[k] + 1]; }
  for(int b = 0; b < n_buckets; ++b) start[b + 1] += start[b];
  sorted.resize(order.size());
  for(std::size_t k = 0; k < order.size(); ++k) sorted[start[keys[k]]++] = order[k];
  order.swap(sorted);
}

/// The convergence measure of a sweep: the mean of the largest 1/500 `moves` (reordered)
inline double convergence_measure(std::vector<double>& moves)
{
  if(moves.empty()) return 0.;
  const std::size_t k = std::max<std::size_t>(1, moves.size() / 500);
  std::nth_element(moves.begin(), moves.begin() + (k - 1), moves.end(), std::greater<double>());
  double s = 0.;
  for(std::size_t i = 0; i < k; ++i) s += moves[i];
  return s / double(k);
}

/// One relaxation sweep of a driver (the triangle and the tetrahedral optimizers share it): the
/// active vertices (sweep_order), each updated by `relax(v)`, which returns its metric move,
/// then shown to `moved(v, move)`; with freezing, the neighbours (`neighbors(v)`, a vector of
/// vertices) of the vertices that moved at least `freeze_bound` become active again. `order`
/// receives the active vertices, `last` keeps the moves. Returns convergence_measure(). `stop()`,
/// asked every 64 updates, ends the sweep early (the time limit).
template <typename Movable, typename Relax, typename Moved, typename Neighbors, typename Stop>
double relaxation_sweep(std::size_t n, bool do_freeze, double freeze_bound, std::vector<double>& last, std::vector<int>& order,
                        std::vector<double>& moves, bool by_octaves, std::vector<int>& keys, std::vector<int>& sorted, Movable movable,
                        Relax relax, Moved moved, Neighbors neighbors, Stop stop)
{
  sweep_order(n, do_freeze, freeze_bound, last, order, by_octaves, keys, sorted, movable);
  moves.clear();
  std::vector<int> wake;
  std::size_t count = 0;
  for(int v : order) {
    if((++count & 63) == 0 && stop()) break;
    const double d = relax(v);
    last[v] = d;
    moves.push_back(d);
    moved(v, d);
    if(do_freeze && d >= freeze_bound) wake.push_back(v);
  }
  if(do_freeze)
    for(int v : wake)
      for(int x : neighbors(v))
        if(last[x] < freeze_bound) last[x] = freeze_bound;
  return convergence_measure(moves);
}

/// A vertex update of a parallel sweep: its metric move, whether the update ran (the vertex has a
/// star) and whether it moved the vertex
struct Relaxed_vertex
{
  double move = 0.;
  bool updated = false, accepted = false;
};

/// The block schedule of a parallel sweep (a block multicolour Gauss-Seidel sweep). The vertex
/// slots are cut into blocks of `block_size` consecutive indices (after the spatial renumbering,
/// compact pieces of the domain); two blocks are adjacent when a cell has vertices in both
/// (`for_each_cell(f)` calls f(const int* vertices, int count) once per cell); the blocks take
/// balanced greedy colours in index order, so that two blocks of one colour are never adjacent. `order`
/// (the active vertices) is then sorted stably by the colour of its block, then by block: the
/// blocks of colour c are blocks[colour_start[c] .. colour_start[c + 1]), block k holds
/// order[block_start[k] .. block_start[k + 1]). Nothing depends on the thread count.
struct Block_schedule
{
  std::vector<int> colour_start, block_start; // per colour: its first rank; per block rank: its first vertex in order
  std::vector<int> colour, rank, sorted;      // per block: its colour, its rank by (colour, index); a buffer
  int n_blocks = -1;                          // of the current colouring (-1: none)

  /// schedules `order`: the colouring of the last call is kept when the block count is the same
  /// and `for_each_changed_cell(f)` (f as for_each_cell, on the cells changed since the last
  /// call) returns true (false: unknown changes) with no changed cell joining two blocks of one
  /// colour; otherwise the blocks are coloured anew from `for_each_cell`
  template <typename ForEachCell, typename ForEachChangedCell>
  void schedule(std::vector<int>& order, std::size_t n, int block_size, ForEachCell for_each_cell,
                ForEachChangedCell for_each_changed_cell)
  {
    const int nb = int((n + std::size_t(block_size) - 1) / std::size_t(block_size));
    bool conflict = false;
    const bool known = for_each_changed_cell([&](const int* v, int k) {
      for(int i = 0; i < k && !conflict; ++i)
        for(int j = i + 1; j < k; ++j) {
          const int a = v[i] / block_size, b = v[j] / block_size;
          if(a != b && (a >= n_blocks || b >= n_blocks || colour[a] == colour[b])) { conflict = true; break; }
        }
    });
    if(!known || conflict || nb != n_blocks) colour_blocks(nb, block_size, for_each_cell);
    block_start.assign(std::size_t(nb) + 1, 0);
    for(int v : order) ++block_start[rank[v / block_size] + 1];
    for(int r = 0; r < nb; ++r) block_start[r + 1] += block_start[r];
    sorted.resize(order.size());
    std::vector<int> pos(block_start.begin(), block_start.end() - 1);
    for(int v : order) sorted[pos[rank[v / block_size]]++] = v;
    order.swap(sorted);
  }

  template <typename ForEachCell>
  void colour_blocks(int nb, int block_size, ForEachCell for_each_cell)
  {
    n_blocks = nb;
    std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(nb));
    std::vector<long long> pairs;
    for_each_cell([&](const int* v, int k) {
      for(int i = 0; i < k; ++i)
        for(int j = i + 1; j < k; ++j) {
          const int a = v[i] / block_size, b = v[j] / block_size;
          if(a != b) pairs.push_back((long long)std::min(a, b) * nb + std::max(a, b));
        }
    });
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for(long long p : pairs) {
      const int a = int(p / nb), b = int(p % nb);
      adjacent[a].push_back(b);
      adjacent[b].push_back(a);
    }
    // balanced greedy colours, blocks in index order: each block takes, of the colours none of
    // its neighbours has, the one with the fewest blocks (a new colour when there is none), so
    // that no colour is left with a handful of blocks for the threads to share
    colour.assign(std::size_t(nb), -1);
    int n_colours = 0;
    std::vector<char> used;
    std::vector<int> size;
    for(int b = 0; b < nb; ++b) {
      used.assign(std::size_t(n_colours) + 1, 0);
      for(int x : adjacent[b]) if(colour[x] >= 0) used[colour[x]] = 1;
      int c = -1;
      for(int k = 0; k < n_colours; ++k)
        if(!used[k] && (c < 0 || size[k] < size[c])) c = k;
      if(c < 0) { c = n_colours++; size.push_back(0); }
      colour[b] = c;
      ++size[c];
    }
    // the blocks ranked by (colour, index)
    colour_start.assign(std::size_t(n_colours) + 1, 0);
    for(int b = 0; b < nb; ++b) ++colour_start[colour[b] + 1];
    for(int c = 0; c < n_colours; ++c) colour_start[c + 1] += colour_start[c];
    rank.resize(std::size_t(nb));
    std::vector<int> pos(colour_start.begin(), colour_start.end() - 1);
    for(int b = 0; b < nb; ++b) rank[b] = pos[colour[b]]++;
  }
  int colours() const { return int(colour_start.size()) - 1; }
};

/// The parallel sweep (number_of_threads >= 2): the active vertices of sweep_order() on the
/// block schedule (Block_schedule::schedule, blocks of `block_size` slots); the blocks of one colour share
/// no cell, so the updates of one block read nothing another block of its colour writes, and
/// `pool` runs the blocks of a colour at once, each block's vertices in the sweep order, with
/// `relax(v, slot)` (a Relaxed_vertex; `slot` names the thread's scratch). The mesh is the one
/// the colours and blocks give one after the other on one thread, whatever the thread count.
/// Then, in the schedule's order, `moved(v, move)` and `counted(r)`, and the wake-up and the
/// convergence measure of relaxation_sweep() (`neighbors(v, slot)` as vertex_neighbors on the
/// scratch of `slot`). `stop()` is asked before each colour.
template <typename Pool, typename Movable, typename Relax, typename Moved, typename Counted, typename Neighbors,
          typename ForEachCell, typename ForEachChangedCell, typename Stop>
double block_relaxation_sweep(Pool& pool, std::size_t n, int block_size, bool do_freeze, double freeze_bound,
                              std::vector<double>& last, std::vector<int>& order, std::vector<double>& moves, bool by_octaves,
                              std::vector<int>& keys, std::vector<int>& sorted, Block_schedule& schedule,
                              std::vector<Relaxed_vertex>& results, Movable movable, Relax relax, Moved moved,
                              Counted counted, Neighbors neighbors, ForEachCell for_each_cell,
                              ForEachChangedCell for_each_changed_cell, Stop stop)
{
  sweep_order(n, do_freeze, freeze_bound, last, order, by_octaves, keys, sorted, movable);
  schedule.schedule(order, n, block_size, for_each_cell, for_each_changed_cell);
  results.assign(order.size(), Relaxed_vertex());
  std::size_t done = 0;
  for(int c = 0; c < schedule.colours(); ++c) {
    if(stop()) break;
    const int r0 = schedule.colour_start[c], r1 = schedule.colour_start[c + 1];
    pool.for_each_range(std::size_t(r1 - r0), 1, [&](std::size_t lo, std::size_t hi, int slot) {
      for(std::size_t r = std::size_t(r0) + lo; r < std::size_t(r0) + hi; ++r)
        for(int k = schedule.block_start[r]; k < schedule.block_start[r + 1]; ++k) {
          const int v = order[k];
          results[k] = relax(v, slot);
          last[v] = results[k].move;
        }
    });
    done = std::size_t(schedule.block_start[r1]);
  }
  moves.resize(done);
  std::vector<int> wake;
  for(std::size_t k = 0; k < done; ++k) {
    const int v = order[k];
    const double d = results[k].move;
    counted(results[k]);
    moves[k] = d;
    moved(v, d);
    if(do_freeze && d >= freeze_bound) wake.push_back(v);
  }
  // the wake-up of relaxation_sweep(): the neighbours gathered on the threads (`neighbors(v, slot)`),
  // then raised in one thread (the same value whatever the order)
  if(do_freeze && !wake.empty()) {
    std::vector<std::vector<int>> woken(std::size_t(pool.slots()));
    pool.for_each_range(wake.size(), 256, [&](std::size_t lo, std::size_t hi, int slot) {
      for(std::size_t k = lo; k < hi; ++k)
        for(int x : neighbors(wake[k], slot))
          if(last[x] < freeze_bound) woken[slot].push_back(x);
    });
    for(const auto& w : woken)
      for(int x : w) last[x] = freeze_bound;
  }
  return convergence_measure(moves);
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_VERTEX_RELAXATION_H
