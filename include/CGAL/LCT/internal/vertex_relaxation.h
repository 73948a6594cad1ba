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

/// One relaxation sweep of a driver (the triangle and the tetrahedral optimizers share it): the
/// active vertices among 0 .. n-1 (`movable(v)` and, with freezing, a previous metric move of at
/// least `freeze_bound`) in decreasing order of their previous move (by octaves with
/// `by_octaves`), each updated by `relax(v)`,
/// which returns its metric move, then shown to `moved(v, move)`; with freezing, the neighbours
/// (`neighbors(v)`, a vector of vertices) of the vertices that moved at least `freeze_bound`
/// become active again. `order` receives the active vertices, `last` keeps the moves (`keys` and
/// `sorted` are buffers). Returns the convergence measure: the mean of the largest 1/500 moves.
/// `stop()`, asked every 64 updates, ends the sweep early (the time limit).
template <typename Movable, typename Relax, typename Moved, typename Neighbors, typename Stop>
double relaxation_sweep(std::size_t n, bool do_freeze, double freeze_bound, std::vector<double>& last, std::vector<int>& order,
                        std::vector<double>& moves, bool by_octaves, std::vector<int>& keys, std::vector<int>& sorted, Movable movable,
                        Relax relax, Moved moved, Neighbors neighbors, Stop stop)
{
  if(last.size() < n) last.resize(n, std::numeric_limits<double>::max());
  order.clear();
  for(int v = 0; v < int(n); ++v)
    if(movable(v) && (!do_freeze || last[v] >= freeze_bound)) order.push_back(v);
  // decreasing previous move, by octaves: within a factor of 2 the vertices go in index order,
  // which after the spatial renumbering (Triangle_mesh::renumber_spatially) is memory order; an
  // exact sort visits a large mesh at random (issue 15). A counting sort: O(n) per sweep.
  // Without `by_octaves` (the tetrahedral optimizer), the exact order.
  if(!by_octaves)
    std::sort(order.begin(), order.end(), [&](int x, int y) { return last[x] > last[y]; });
  else {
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
  if(moves.empty()) return 0.;
  const std::size_t k = std::max<std::size_t>(1, moves.size() / 500);
  std::nth_element(moves.begin(), moves.begin() + (k - 1), moves.end(), std::greater<double>());
  double s = 0.;
  for(std::size_t i = 0; i < k; ++i) s += moves[i];
  return s / double(k);
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_VERTEX_RELAXATION_H
