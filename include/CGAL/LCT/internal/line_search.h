// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_LINE_SEARCH_H
#define CGAL_LCT_INTERNAL_LINE_SEARCH_H

// Backtracking line search of Section 3.3, dimension-generic: alpha starts at 1 and is multiplied
// by `shrink` (the paper: 0.2, i.e. "reduce by 80%") until the trial position is accepted.
// `try_position(alpha, energy_out)` returns false when the trial position is invalid (an inverted
// or degenerate simplex, a violated quality guard) and otherwise reports the true energy of the
// vertex star at that position (with the metric re-evaluated there). A trial is accepted when it
// is valid and its energy is strictly below `e0`. Returns the accepted alpha, or 0 (no move).

namespace CGAL {
namespace LCT {
namespace internal {

struct Line_search_parameters
{
  double shrink = 0.2;
  int max_trials = 8; // alpha down to 0.2^7 ~ 1.3e-5
};

template <typename TryPosition>
double backtracking_line_search(double e0, TryPosition&& try_position,
                                const Line_search_parameters& ls = Line_search_parameters())
{
  double alpha = 1.;
  for(int k = 0; k < ls.max_trials; ++k, alpha *= ls.shrink) {
    double e;
    if(try_position(alpha, e) && e < e0) return alpha;
  }
  return 0.;
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_LINE_SEARCH_H
