// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_POLYGON_DOMAIN_2_H
#define CGAL_LCT_INTERNAL_POLYGON_DOMAIN_2_H

// A 2D polygonal domain (an outer loop and holes) and its checks before meshing: loops of at
// least three distinct finite points, no self-intersection, no fold or gap of zero width, holes
// inside the outer loop and not inside one another. Included by Domain_2.h.

#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/Exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <boost/variant/get.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

typedef std::vector<Vec<2>> Polygon_loop_2;

/// signed area of a closed loop (counter-clockwise positive)
inline double loop_area(const Polygon_loop_2& l)
{
  double a = 0;
  for(std::size_t i = 0; i < l.size(); ++i) {
    const Vec<2>& p = l[i];
    const Vec<2>& q = l[(i + 1) % l.size()];
    a += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * a;
}

typedef Exact_predicates_inexact_constructions_kernel Domain_kernel_2;

/// a boundary segment of a polygonal domain: segment `idx` of loop `loop` (of `n` segments)
struct Boundary_segment_2
{
  Domain_kernel_2::Segment_2 s;
  std::size_t loop, idx, n;
};

/// the segments of the loops, checked: >= 3 vertices per loop, finite coordinates, no two
/// consecutive vertices equal; `total` receives the sum of the loops' absolute areas
inline std::vector<Boundary_segment_2> polygon_domain_segments(const std::vector<Polygon_loop_2>& loops, double& total)
{
  typedef Domain_kernel_2 K;
  std::vector<Boundary_segment_2> segs;
  total = 0;
  for(std::size_t L = 0; L < loops.size(); ++L) {
    const auto& l = loops[L];
    if(l.size() < 3)
      throw Invalid_input_error("boundary loop " + std::to_string(L) + " has " + std::to_string(l.size()) +
                                " vertices; a closed polygon needs at least 3");
    for(std::size_t i = 0; i < l.size(); ++i) {
      if(!l[i].allFinite())
        throw Invalid_input_error("boundary loop " + std::to_string(L) + ": vertex " + std::to_string(i) +
                                  " has a non-finite coordinate");
      const Vec<2>& p = l[i];
      const Vec<2>& q = l[(i + 1) % l.size()];
      if(p == q)
        throw Invalid_input_error("boundary loop " + std::to_string(L) + ": vertices " + std::to_string(i) +
                                  " and " + std::to_string((i + 1) % l.size()) + " coincide");
      segs.push_back({K::Segment_2(K::Point_2(p[0], p[1]), K::Point_2(q[0], q[1])), L, i, l.size()});
    }
    total += std::abs(loop_area(l));
  }
  return segs;
}

inline std::string domain_g3(double x)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return std::string(buf);
}

/// no corner where the boundary folds back: its two edges at an angle below `fold_tolerance`
/// radians (a spike of zero width)
inline void check_boundary_folds(const std::vector<Polygon_loop_2>& loops, double fold_tolerance)
{
  for(std::size_t L = 0; L < loops.size(); ++L) {
    const auto& l = loops[L];
    for(std::size_t i = 0; i < l.size(); ++i) {
      const std::size_t ip = (i + l.size() - 1) % l.size(), in = (i + 1) % l.size();
      const Vec<2> a = l[ip] - l[i], b = l[in] - l[i];
      const double angle = std::atan2(std::abs(a[0] * b[1] - a[1] * b[0]), a.dot(b));
      if(angle < fold_tolerance)
        throw Invalid_input_error("degenerate boundary: loop " + std::to_string(L) + " folds back at vertex " +
                                  std::to_string(i) + " (its edges to vertices " + std::to_string(ip) + " and " +
                                  std::to_string(in) + " make an angle of " + domain_g3(angle) +
                                  " rad, a spike of zero width)");
    }
  }
}

/// no two segments intersecting except consecutive ones at their shared end, and no two
/// non-consecutive ones closer than `gap_tolerance` (bounding-box filtered all-pairs test)
inline void check_boundary_segment_pairs(const std::vector<Boundary_segment_2>& segs, double gap_tolerance)
{
  typedef Domain_kernel_2 K;
  auto point_segment_distance = [](const Vec<2>& p, const Vec<2>& a, const Vec<2>& b) {
    const Vec<2> e = b - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0., 1.);
    return (p - (a + t * e)).norm();
  };
  auto as_vec = [](const K::Point_2& p) { return Vec<2>(p.x(), p.y()); };
  std::vector<std::size_t> order(segs.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return segs[x].s.bbox().xmin() < segs[y].s.bbox().xmin();
  });
  for(std::size_t oi = 0; oi < order.size(); ++oi) {
    const Boundary_segment_2& A = segs[order[oi]];
    const Bbox_2 sa = A.s.bbox();
    const Bbox_2 ba(sa.xmin() - gap_tolerance, sa.ymin() - gap_tolerance, sa.xmax() + gap_tolerance,
                    sa.ymax() + gap_tolerance);
    for(std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const Boundary_segment_2& B = segs[order[oj]];
      const Bbox_2 bb = B.s.bbox();
      if(bb.xmin() > ba.xmax()) break;
      if(!do_overlap(ba, bb)) continue;
      const bool adjacent = A.loop == B.loop &&
                            ((A.idx + 1) % A.n == B.idx || (B.idx + 1) % B.n == A.idx);
      if(adjacent) {
        // consecutive segments may only share their common end point: check overlap (collinear fold)
        const auto res = CGAL::intersection(A.s, B.s);
        if(res && boost::get<K::Segment_2>(&*res))
          throw Invalid_input_error("self-intersecting boundary: segments " + std::to_string(A.idx) + " and " +
                                    std::to_string(B.idx) + " of loop " + std::to_string(A.loop) + " overlap");
        continue;
      }
      if(CGAL::do_intersect(A.s, B.s))
        throw Invalid_input_error("self-intersecting boundary: segment " + std::to_string(A.idx) + " of loop " +
                                  std::to_string(A.loop) + " intersects segment " + std::to_string(B.idx) +
                                  " of loop " + std::to_string(B.loop));
      const Vec<2> a0 = as_vec(A.s.source()), a1 = as_vec(A.s.target());
      const Vec<2> b0 = as_vec(B.s.source()), b1 = as_vec(B.s.target());
      const double gap = std::min(std::min(point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1)),
                                  std::min(point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)));
      if(gap < gap_tolerance)
        throw Invalid_input_error("degenerate boundary: segment " + std::to_string(A.idx) + " of loop " +
                                  std::to_string(A.loop) + " and segment " + std::to_string(B.idx) + " of loop " +
                                  std::to_string(B.loop) + " are " + domain_g3(gap) +
                                  " apart, a gap of zero width (below 1e-9 of the domain's size)");
    }
  }
}

/// loops 1.. are holes of loop 0: inside it, and not inside one another (the loops do not
/// intersect, so testing one vertex of each loop is enough)
inline void check_loop_nesting(const std::vector<Polygon_loop_2>& loops)
{
  auto inside = [](const Vec<2>& p, const Polygon_loop_2& l) {
    bool in = false;
    for(std::size_t i = 0, j = l.size() - 1; i < l.size(); j = i++)
      if(((l[i][1] > p[1]) != (l[j][1] > p[1])) &&
         (p[0] < (l[j][0] - l[i][0]) * (p[1] - l[i][1]) / (l[j][1] - l[i][1]) + l[i][0]))
        in = !in;
    return in;
  };
  for(std::size_t L = 1; L < loops.size(); ++L) {
    if(!inside(loops[L][0], loops[0]))
      throw Invalid_input_error("boundary loop " + std::to_string(L) +
                                " is a hole but lies outside the outer boundary (loop 0)");
    for(std::size_t K = 1; K < loops.size(); ++K)
      if(K != L && inside(loops[L][0], loops[K]))
        throw Invalid_input_error("boundary loop " + std::to_string(L) + " lies inside the hole " + std::to_string(K) +
                                  " (islands inside holes are not supported)");
  }
}

/// Check a polygonal domain: at least one loop, loops of >= 3 distinct points, finite coordinates,
/// no two segments intersecting except consecutive ones at their shared end, non-zero area.
inline void validate_polygon_domain(const std::vector<Polygon_loop_2>& loops)
{
  if(loops.empty()) throw Invalid_input_error("empty domain: no boundary loop given");
  double total = 0;
  const std::vector<Boundary_segment_2> segs = polygon_domain_segments(loops, total);
  // Near-degenerate boundaries, which the exact predicates below accept: a corner where the
  // boundary folds back (a spike of zero width: its two edges nearly parallel and pointing the
  // same way), or a corner within a hair of a non-adjacent segment (a gap of zero width). Their
  // corners are kept, so the mesh would need a triangle of zero area in doubles there. "Nearly":
  // an angle below `fold_tolerance` radians, a distance below `fold_tolerance` times the
  // bounding-box diagonal (found by fuzzing: three corners on one ray of a star polygon).
  const double fold_tolerance = 1e-9;
  Vec<2> lo = loops[0][0], hi = loops[0][0];
  for(const auto& l : loops)
    for(const auto& p : l) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double diag = (hi - lo).norm();
  check_boundary_folds(loops, fold_tolerance);
  check_boundary_segment_pairs(segs, fold_tolerance * diag);
  if(!(total > 0)) throw Invalid_input_error("zero-area domain");
  check_loop_nesting(loops);
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_POLYGON_DOMAIN_2_H
