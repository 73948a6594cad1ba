// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_FLIPS_3_H
#define CGAL_LCT_INTERNAL_TET_FLIPS_3_H

// Groundwork for the volume pipeline (issue #3): energy-decreasing 2-3 and 3-2 flips on a
// tetrahedral mesh given as arrays (Section 3.3, "Connectivity update"). A flip is done when the
// LCT energy of the new tetrahedra (H_tau = mean of the vertex tensors, Eq. 5) is below that of
// the old ones, every new tetrahedron is positively oriented with a volume above
// `volume_floor` times the bounding-box volume (the paper: 1e-8), and boundary faces are kept
// (a boundary face is never flipped), and, as in 2D, a quality guard (a departure from the
// paper). 4-4 and boundary 2-2 flips are still to come.

#include <CGAL/LCT/internal/core.h>

#include <algorithm>
#include <array>
#include <initializer_list>
#include <map>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

class Tet_flipper_3
{
public:
  typedef Vec<3> V3;
  typedef Mat<3> M3;

  /// quality_guard: a flip may not lower the smallest metric mean ratio of the tetrahedra it
  /// replaces below min(their current smallest, quality_guard); 0 = the paper's energy criterion
  Tet_flipper_3(const std::vector<V3>& points, const std::vector<M3>& tensors, std::vector<std::array<int, 4>>& tets,
                double volume_floor = 1e-8, double quality_guard = 0.3)
    : m_p(points), m_M(tensors), m_t(tets), m_guard(quality_guard)
  {
    V3 lo = points[0], hi = points[0];
    for(const auto& x : points) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
    m_floor = volume_floor * (hi - lo).prod();
  }

  double energy(const std::array<int, 4>& t) const
  {
    return simplex_energy<3>({{m_p[t[0]], m_p[t[1]], m_p[t[2]], m_p[t[3]]}},
                             (m_M[t[0]] + m_M[t[1]] + m_M[t[2]] + m_M[t[3]]) / 4.);
  }
  double quality(const std::array<int, 4>& t) const
  {
    return tetrahedron_mean_ratio({{m_p[t[0]], m_p[t[1]], m_p[t[2]], m_p[t[3]]}},
                                  (m_M[t[0]] + m_M[t[1]] + m_M[t[2]] + m_M[t[3]]) / 4.);
  }
  /// the quality guard for replacing `old_tets` by `new_tets`
  bool guard_ok(std::initializer_list<std::array<int, 4>> old_tets, std::initializer_list<std::array<int, 4>> new_tets) const
  {
    if(m_guard <= 0) return true;
    double q_old = 1., q_new = 1.;
    for(const auto& t : old_tets) q_old = std::min(q_old, quality(t));
    for(const auto& t : new_tets) q_new = std::min(q_new, quality(t));
    return q_new >= std::min(q_old, m_guard);
  }
  double volume(const std::array<int, 4>& t) const
  {
    return signed_volume<3>({{m_p[t[0]], m_p[t[1]], m_p[t[2]], m_p[t[3]]}});
  }
  double total_energy() const
  {
    double e = 0.;
    for(const auto& t : m_t) e += energy(t);
    return e;
  }

  /// flip passes until none applies (or `max_passes`); returns the number of flips
  std::size_t flip_all(int max_passes = 20)
  {
    std::size_t total = 0;
    for(int pass = 0; pass < max_passes; ++pass) {
      const std::size_t n = flip_pass();
      total += n;
      if(n == 0) break;
    }
    return total;
  }

  std::size_t flips_23() const { return m_n23; }
  std::size_t flips_32() const { return m_n32; }

private:
  static std::array<int, 3> sorted(int a, int b, int c)
  {
    std::array<int, 3> f = {{a, b, c}};
    std::sort(f.begin(), f.end());
    return f;
  }
  std::array<int, 4> oriented(int a, int b, int c, int d) const
  {
    std::array<int, 4> t = {{a, b, c, d}};
    if(volume(t) < 0) std::swap(t[2], t[3]);
    return t;
  }
  bool valid(const std::array<int, 4>& t) const { return volume(t) > m_floor; }

  // one pass: first 3-2 flips over edges of degree 3, then 2-3 flips over interior faces;
  // the adjacency is rebuilt at the start of the pass, and every tetrahedron changes at most once
  std::size_t flip_pass()
  {
    std::map<std::array<int, 3>, std::vector<int>> faces;
    std::map<std::pair<int, int>, std::vector<int>> edges;
    for(int t = 0; t < int(m_t.size()); ++t) {
      const auto& T = m_t[t];
      for(int k = 0; k < 4; ++k) faces[sorted(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4])].push_back(t);
      for(int i = 0; i < 4; ++i)
        for(int j = i + 1; j < 4; ++j) edges[{std::min(T[i], T[j]), std::max(T[i], T[j])}].push_back(t);
    }
    std::vector<char> touched(m_t.size(), 0);
    std::vector<std::array<int, 4>> added;
    std::vector<int> removed;
    std::size_t n = 0;
    // 3-2: edge (a, b) in exactly three tetrahedra, none on the boundary around it
    for(const auto& kv : edges) {
      if(kv.second.size() != 3) continue;
      const int a = kv.first.first, b = kv.first.second;
      bool skip = false;
      for(int t : kv.second) skip = skip || touched[t];
      if(skip) continue;
      // the three other vertices (the link of the edge)
      std::vector<int> ring;
      for(int t : kv.second)
        for(int v : m_t[t])
          if(v != a && v != b && std::find(ring.begin(), ring.end(), v) == ring.end()) ring.push_back(v);
      if(ring.size() != 3) continue;
      // the edge must be interior: every face (a, b, x) shared by two of the three tetrahedra
      bool interior = true;
      for(int x : ring) interior = interior && faces[sorted(a, b, x)].size() == 2;
      if(!interior) continue;
      const auto t1 = oriented(ring[0], ring[1], ring[2], a), t2 = oriented(ring[0], ring[1], ring[2], b);
      if(!valid(t1) || !valid(t2)) continue;
      // the two new tetrahedra must fill exactly the old three (the edge crosses the ring)
      double e_old = 0., v_old = 0.;
      for(int t : kv.second) { e_old += energy(m_t[t]); v_old += std::abs(volume(m_t[t])); }
      if(std::abs(volume(t1) + volume(t2) - v_old) > 1e-9 * v_old) continue;
      if(!(energy(t1) + energy(t2) < e_old * (1. - 1e-12))) continue;
      if(!guard_ok({m_t[kv.second[0]], m_t[kv.second[1]], m_t[kv.second[2]]}, {t1, t2})) continue;
      for(int t : kv.second) { touched[t] = 1; removed.push_back(t); }
      added.push_back(t1);
      added.push_back(t2);
      ++n; ++m_n32;
    }
    // 2-3: interior face (a, b, c) between apexes d and e; the segment de must cross the face
    for(const auto& kv : faces) {
      if(kv.second.size() != 2) continue;
      const int s = kv.second[0], u = kv.second[1];
      if(touched[s] || touched[u]) continue;
      const auto& F = kv.first;
      int d = -1, e = -1;
      for(int v : m_t[s]) if(v != F[0] && v != F[1] && v != F[2]) d = v;
      for(int v : m_t[u]) if(v != F[0] && v != F[1] && v != F[2]) e = v;
      if(d < 0 || e < 0 || d == e) continue;
      if(edges.count({std::min(d, e), std::max(d, e)})) continue; // edge de already exists
      const auto n1 = oriented(d, e, F[0], F[1]), n2 = oriented(d, e, F[1], F[2]), n3 = oriented(d, e, F[2], F[0]);
      if(!valid(n1) || !valid(n2) || !valid(n3)) continue;
      // the three new tetrahedra must fill exactly the old pair (convexity): equal total volume
      const double v_old = std::abs(volume(m_t[s])) + std::abs(volume(m_t[u]));
      const double v_new = volume(n1) + volume(n2) + volume(n3);
      if(std::abs(v_new - v_old) > 1e-9 * v_old) continue;
      if(!(energy(n1) + energy(n2) + energy(n3) < (energy(m_t[s]) + energy(m_t[u])) * (1. - 1e-12))) continue;
      if(!guard_ok({m_t[s], m_t[u]}, {n1, n2, n3})) continue;
      touched[s] = touched[u] = 1;
      removed.push_back(s);
      removed.push_back(u);
      added.push_back(n1);
      added.push_back(n2);
      added.push_back(n3);
      ++n; ++m_n23;
    }
    if(n == 0) return 0;
    std::vector<std::array<int, 4>> next;
    next.reserve(m_t.size() + added.size());
    for(int t = 0; t < int(m_t.size()); ++t) if(!touched[t]) next.push_back(m_t[t]);
    next.insert(next.end(), added.begin(), added.end());
    m_t.swap(next);
    return n;
  }

  const std::vector<V3>& m_p;
  const std::vector<M3>& m_M;
  std::vector<std::array<int, 4>>& m_t;
  double m_floor = 0.;
  double m_guard = 0.3;
  std::size_t m_n23 = 0, m_n32 = 0;
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_FLIPS_3_H
