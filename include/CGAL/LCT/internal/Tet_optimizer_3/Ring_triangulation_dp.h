// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_RING_TRIANGULATION_DP_H
#define CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_RING_TRIANGULATION_DP_H

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// The dynamic programme of edge removal (Shewchuk 2002, "Two discrete optimization algorithms
/// for the topological improvement of tetrahedral meshes") over a ring polygon of n <= 8 vertices
/// 0 .. n-1: the triangulation of the polygon that minimises the sum (sum_costs) or the largest
/// (otherwise) of its triangles' costs.
///
/// The costs are computed lazily: triangle (i, k, j) (i < k < j) belongs to the sub-polygon
/// (i, j) only, and its cost is asked for only when the two smaller sub-polygons it joins cost
/// less together than the best candidate of (i, j) found so far and than `bound`. This is exact
/// when the costs are non-negative (sums: energies; or any costs with the maximum): the
/// candidate it skips could not be strictly better. Solutions of cost `bound` or more are not
/// wanted (the caller rejects them) and may be reported as INF.
struct Ring_triangulation_dp
{
  static constexpr int max_size = 8;
  static constexpr double INF = std::numeric_limits<double>::infinity();
  int n = 0;
  bool sum_costs = true;
  double C[max_size][max_size];
  int K[max_size][max_size];
  std::size_t costs_asked = 0; ///< statistics: the triangle costs computed

  /// the optimal cost (INF: no triangulation, or none below `bound`); cost(i, k, j) is the cost
  /// of triangle (i, k, j), i < k < j, INF to exclude it
  template <typename Cost>
  double solve(Cost cost, double bound = INF)
  {
    for(int len = 1; len < n; ++len)
      for(int i = 0; i + len < n; ++i) {
        const int j = i + len;
        C[i][j] = len == 1 ? (sum_costs ? 0. : -INF) : INF;
        K[i][j] = -1;
        for(int k = i + 1; k < j; ++k) {
          if(C[i][k] == INF || C[k][j] == INF) continue;
          const double part = sum_costs ? C[i][k] + C[k][j] : std::max(C[i][k], C[k][j]);
          if(!(part < C[i][j]) || !(part < bound)) continue;
          const double ck = cost(i, k, j);
          ++costs_asked;
          if(ck == INF) continue;
          const double v = sum_costs ? part + ck : std::max(part, ck);
          if(v < C[i][j] && v < bound) { C[i][j] = v; K[i][j] = k; }
        }
      }
    return C[0][n - 1];
  }

  /// f(i, k, j) for the triangles of the optimum found by solve(), in the order of the recursion
  template <typename F>
  void for_each_triangle(F f) const
  {
    std::vector<std::pair<int, int>> todo = {{0, n - 1}};
    while(!todo.empty()) {
      const auto ij = todo.back();
      todo.pop_back();
      if(ij.second - ij.first < 2) continue;
      const int k = K[ij.first][ij.second];
      f(ij.first, k, ij.second);
      todo.push_back({ij.first, k});
      todo.push_back({k, ij.second});
    }
  }
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_RING_TRIANGULATION_DP_H
