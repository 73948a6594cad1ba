// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_REMAINING_TIME_ESTIMATE_H
#define CGAL_LCT_INTERNAL_REMAINING_TIME_ESTIMATE_H

// The estimate of the time left that the alternating driver's progress lines carry
// (Iteration_info::seconds_left).

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace LCT {
namespace internal {

/// The estimate of the progress lines (issue 15, item 5): the seconds the outer loop still takes
/// (the post-passes come after it; their time depends on how many bad elements the loop leaves,
/// from 4% of the run (Fig. 15) to 33% (Fig. 16), and is not guessed). None while the mesh is
/// still growing or shrinking fast (by 5% of its vertices or more in the last iteration: the
/// refinement's end cannot be told from the trend). After that, the iterations left are those the
/// regularisation needs to fall to its quiet count (split and collapse counts falling by the
/// ratio of the last two iterations, one half when they did not fall) and those the relaxation
/// needs to reach the convergence bound (its measure falling likewise), whichever is more, plus
/// one; each iteration left is shorter than the one before by the ratio of the last two
/// durations (at most 1). A guess from the trend, not a bound.
struct Remaining_time_estimate
{
  double last_end = 0., last_duration = 0., last_conv = -1.;
  double last_changes = -1.;

  /// `now`: the seconds since the run started; `changes`: splits + collapses of this iteration;
  /// `vertices`: the vertex count; `few`: the regularisation's quiet count; `refining`: the
  /// regularisation goes on, for at most `regularisation_left` more iterations; `conv` /
  /// `conv_bound`: the convergence measure and its bound
  double update(double now, double changes, double vertices, double few, bool refining, int regularisation_left,
                double conv, double conv_bound)
  {
    auto clamp = [](double x, double lo, double hi) { return std::max(lo, std::min(hi, x)); };
    const double duration = now - last_end;
    double left = -1.;
    if(last_duration > 0. && !(refining && changes >= 0.05 * vertices)) {
      double n_reg = 0., n_conv = 0.;
      if(refining && changes > few) {
        const double r = last_changes > 0. && changes < last_changes ? clamp(changes / last_changes, 0.1, 0.9) : 0.5;
        n_reg = std::min(double(std::max(regularisation_left, 0)), std::log(few / changes) / std::log(r));
      }
      if(conv > conv_bound) {
        const double r = last_conv > 0. && conv < last_conv ? clamp(conv / last_conv, 0.1, 0.9) : 0.5;
        n_conv = std::log(conv_bound / conv) / std::log(r);
      }
      const double n = std::max(n_reg, n_conv) + 1.;
      const double rt = clamp(duration / last_duration, 0.3, 1.);
      left = rt < 1. ? duration * rt * (1. - std::pow(rt, n)) / (1. - rt) : duration * n;
    }
    last_end = now;
    last_duration = duration;
    last_conv = conv;
    last_changes = changes;
    return left;
  }
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_REMAINING_TIME_ESTIMATE_H
