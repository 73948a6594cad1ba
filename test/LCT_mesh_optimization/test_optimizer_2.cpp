// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors

// Property tests of the 2D working mesh (internal/Triangle_mesh.h, internal/Domain_2.h), of the
// drivers of Sections 3.3-3.4 (internal/Triangle_optimizer.h) and of the public entry points
// (lct_optimize_mesh_2.h): mesh consistency under random local operations, energy never
// increasing, no inverted triangle, boundary kept, edge-length regularisation, bad input, and
// every named parameter having an effect.

#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/internal/Domain_2.h>
#include <CGAL/LCT/internal/Triangle_optimizer.h>
#include <CGAL/LCT/internal/Triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_2.h>

#include <gtest/gtest.h>
#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif
#include "test_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <list>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace CGAL::LCT;
using namespace CGAL::LCT::internal;

// AddressSanitizer builds (gcc defines __SANITIZE_ADDRESS__, clang has __has_feature): the timing
// bounds of the time-limit tests are looser or not checked there
#if defined(__SANITIZE_ADDRESS__)
#  define LCT_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#  if __has_feature(address_sanitizer)
#    define LCT_TEST_UNDER_ASAN 1
#  endif
#endif
namespace lct = CGAL::LCT::parameters;

typedef Eigen::Vector2d P2;
typedef Eigen::Matrix2d M2;
typedef std::vector<std::vector<P2>> Loops;

const double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------ helpers
struct Grid
{
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  int n = 0;
  int id(int i, int j) const { return j * (n + 1) + i; }
};

/// n x n grid on [0,w] x [0,h], alternating diagonals, interior vertices jittered by `jitter`
/// cells (rows listed in `straight_rows` are not jittered vertically)
Grid make_grid(int n, double jitter, unsigned seed, double w = 1., double h = 1., int straight_row = -1)
{
  Grid g;
  g.n = n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> J(-jitter, jitter);
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      P2 p(w * i / n, h * j / n);
      if(i > 0 && i < n && j > 0 && j < n) {
        p[0] += w * J(rng) / n;
        if(j != straight_row) p[1] += h * J(rng) / n;
      }
      g.pts.push_back(p);
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      if((i + j) % 2) {
        g.tris.push_back({{g.id(i, j), g.id(i + 1, j), g.id(i + 1, j + 1)}});
        g.tris.push_back({{g.id(i, j), g.id(i + 1, j + 1), g.id(i, j + 1)}});
      } else {
        g.tris.push_back({{g.id(i, j), g.id(i + 1, j), g.id(i, j + 1)}});
        g.tris.push_back({{g.id(i + 1, j), g.id(i + 1, j + 1), g.id(i, j + 1)}});
      }
    }
  return g;
}

Loops unit_square() { return {{P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}}; }

bool on_unit_square_boundary(const P2& p, double tol = 1e-12)
{
  return std::abs(p[0]) <= tol || std::abs(p[0] - 1) <= tol || std::abs(p[1]) <= tol || std::abs(p[1] - 1) <= tol;
}

double distance_to_line(const P2& p, const Segment_2& s)
{
  const P2 d = (s.b - s.a).normalized();
  const P2 r = p - s.a;
  return std::abs(r[0] * d[1] - r[1] * d[0]);
}

/// Full consistency check of the working mesh. `euler` is V - E + F of the domain (1 for a disk).
::testing::AssertionResult mesh_is_consistent(const Triangle_mesh_2& m, int euler = 1)
{
  std::ostringstream err;
  const int nv = int(m.point.size()), nt = int(m.v.size());
  std::vector<int> incident(nv, 0);
  std::set<std::pair<int, int>> directed, undirected;
  std::size_t live_t = 0, live_v = 0;
  double scale = 0;
  for(int i = 0; i < nv; ++i)
    if(m.vertex_alive(i)) scale = std::max(scale, m.point[i].cwiseAbs().maxCoeff());
  scale = std::max(scale, 1.);
  for(int t = 0; t < nt; ++t) {
    if(!m.alive[t]) continue;
    ++live_t;
    for(int k = 0; k < 3; ++k) {
      const int a = m.v[t][k];
      if(a < 0 || a >= nv || !m.vertex_alive(a))
        return ::testing::AssertionFailure() << "triangle " << t << " uses dead/invalid vertex " << a;
      ++incident[a];
    }
    if(m.v[t][0] == m.v[t][1] || m.v[t][1] == m.v[t][2] || m.v[t][0] == m.v[t][2])
      return ::testing::AssertionFailure() << "triangle " << t << " repeats a vertex";
    if(!(m.area(t) > 0)) return ::testing::AssertionFailure() << "triangle " << t << " is not ccw: area " << m.area(t);
    for(int i = 0; i < 3; ++i) {
      const int a = m.v[t][next3(i)], b = m.v[t][prev3(i)];
      if(!directed.insert({a, b}).second)
        return ::testing::AssertionFailure() << "directed edge (" << a << "," << b << ") used twice (non-manifold)";
      undirected.insert({std::min(a, b), std::max(a, b)});
      const int nb = m.n[t][i];
      const int s = m.eseg[t][i];
      if(s >= int(m.segments.size())) return ::testing::AssertionFailure() << "bad segment index " << s;
      if(s >= 0) {
        const double da = distance_to_line(m.point[a], m.segments[s]), db = distance_to_line(m.point[b], m.segments[s]);
        if(da > 1e-9 * scale || db > 1e-9 * scale)
          return ::testing::AssertionFailure() << "constrained edge (" << a << "," << b << ") is off its segment " << s;
      }
      if(nb < 0) {
        if(s < 0) return ::testing::AssertionFailure() << "boundary edge (" << a << "," << b << ") is not constrained";
        continue;
      }
      if(nb >= nt || !m.alive[nb] || nb == t)
        return ::testing::AssertionFailure() << "triangle " << t << " has a dead/invalid neighbour " << nb;
      const int j = m.neighbor_index(nb, t);
      if(j < 0) return ::testing::AssertionFailure() << "neighbour link " << t << " -> " << nb << " not symmetric";
      if(m.v[nb][next3(j)] != b || m.v[nb][prev3(j)] != a)
        return ::testing::AssertionFailure() << "neighbours " << t << ", " << nb << " do not share edge (" << a << "," << b << ")";
      if(m.eseg[nb][j] != s)
        return ::testing::AssertionFailure() << "constraint flags of edge (" << a << "," << b << ") differ: " << s << " vs "
                                             << m.eseg[nb][j];
    }
  }
  std::vector<int> st;
  for(int a = 0; a < nv; ++a) {
    if(!m.vertex_alive(a)) continue;
    ++live_v;
    if(incident[a] == 0) return ::testing::AssertionFailure() << "live vertex " << a << " used by no triangle";
    const int t = m.vtri[a];
    if(t >= nt || !m.alive[t] || m.index_in(t, a) < 0)
      return ::testing::AssertionFailure() << "vtri of vertex " << a << " is wrong";
    m.star(a, st);
    if(int(st.size()) != incident[a])
      return ::testing::AssertionFailure() << "vertex " << a << ": star has " << st.size() << " triangles of "
                                           << incident[a] << " (non-manifold vertex)";
    if(m.kind[a] == SEGMENT_VERTEX) {
      if(m.seg[a] < 0 || m.seg[a] >= int(m.segments.size()))
        return ::testing::AssertionFailure() << "segment vertex " << a << " has no segment";
      if(distance_to_line(m.point[a], m.segments[m.seg[a]]) > 1e-9 * scale)
        return ::testing::AssertionFailure() << "segment vertex " << a << " is off its segment";
    }
  }
  if(live_v != m.number_of_vertices() || live_t != m.number_of_triangles())
    return ::testing::AssertionFailure() << "live counters wrong: " << live_v << "/" << m.number_of_vertices() << " vertices, "
                                         << live_t << "/" << m.number_of_triangles() << " triangles";
  const long chi = long(live_v) - long(undirected.size()) + long(live_t);
  if(chi != euler) return ::testing::AssertionFailure() << "Euler characteristic " << chi << ", expected " << euler;
  return ::testing::AssertionSuccess();
}

/// array meshes (exported): ccw, manifold (build_mesh_from_triangles accepts it), area
::testing::AssertionResult array_mesh_is_valid(const std::vector<P2>& pts, const std::vector<std::array<int, 3>>& tris,
                                               double expected_area, int euler)
{
  double area = 0;
  for(std::size_t t = 0; t < tris.size(); ++t) {
    for(int k = 0; k < 3; ++k)
      if(tris[t][k] < 0 || tris[t][k] >= int(pts.size())) return ::testing::AssertionFailure() << "bad index";
    const double a = signed_volume<2>({{pts[tris[t][0]], pts[tris[t][1]], pts[tris[t][2]]}});
    if(!(a > 0)) return ::testing::AssertionFailure() << "triangle " << t << " not ccw (area " << a << ")";
    area += a;
  }
  if(std::abs(area - expected_area) > 1e-9 * expected_area)
    return ::testing::AssertionFailure() << "total area " << area << ", expected " << expected_area;
  Triangle_mesh_2 m;
  try {
    build_mesh_from_triangles(pts, tris, {}, m);
  } catch(const std::exception& e) {
    return ::testing::AssertionFailure() << "re-import failed: " << e.what();
  }
  return mesh_is_consistent(m, euler);
}

bool has_vertex(const std::vector<P2>& pts, const P2& p, double tol = 1e-12)
{
  for(const auto& q : pts)
    if((q - p).norm() <= tol) return true;
  return false;
}

/// a rotating anisotropic tensor with random parameters (smooth)
struct Rotating_tensor
{
  double a = 0, b = 0, c = 0, ratio = 1, s = 1, w = 0;
  M2 operator()(const P2& x) const
  {
    const double th = a * x[0] + b * x[1] + c;
    const double l1 = s * (1. + 0.5 * std::sin(w * (x[0] + x[1])));
    const double l2 = l1 * ratio;
    M2 R;
    R << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
    return R * Eigen::Vector2d(l2, l1).asDiagonal() * R.transpose();
  }
};
typedef Functor_metric_field<2, Rotating_tensor> Rotating_metric;

Rotating_metric random_metric(std::mt19937& rng, double s)
{
  std::uniform_real_distribution<double> U(-3., 3.), R(2., 20.), W(0., 6.);
  Rotating_tensor t;
  t.a = U(rng);
  t.b = U(rng);
  t.c = U(rng);
  t.ratio = R(rng);
  t.s = s;
  t.w = W(rng);
  return Rotating_metric(t);
}

/// a metric without any check (to test the optimizer's own checks)
struct Raw_metric
{
  static constexpr int dimension = 2;
  typedef P2 Point;
  typedef M2 Tensor;
  std::function<M2(const P2&)> f;
  M2 operator()(const P2& p) const { return f(p); }
};

M2 anisotropic(double l1, double l2, double angle)
{
  M2 R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R * Eigen::Vector2d(l1, l2).asDiagonal() * R.transpose();
}

double min_quality(const Triangle_mesh_2& m)
{
  double q = 1;
  for(int t = 0; t < int(m.v.size()); ++t)
    if(m.alive[t]) q = std::min(q, triangle_quality(m.triangle_points(t), m.triangle_tensor(t)));
  return q;
}

double min_area(const Triangle_mesh_2& m)
{
  double a = std::numeric_limits<double>::max();
  for(int t = 0; t < int(m.v.size()); ++t)
    if(m.alive[t]) a = std::min(a, m.area(t));
  return a;
}

template <typename F>
void for_each_edge(const Triangle_mesh_2& m, F f)
{
  for(int t = 0; t < int(m.v.size()); ++t)
    if(m.alive[t])
      for(int i = 0; i < 3; ++i) {
        const int a = m.v[t][next3(i)], b = m.v[t][prev3(i)];
        if(m.n[t][i] >= 0 && a > b) continue;
        f(a, b, t, i);
      }
}

std::vector<double> metric_edge_lengths(const Triangle_mesh_2& m)
{
  std::vector<double> l;
  for_each_edge(m, [&](int a, int b, int, int) {
    l.push_back(metric_length<2>(m.point[a], m.point[b], m.tensor[a], m.tensor[b]));
  });
  return l;
}

std::set<std::pair<int, int>> constrained_edges(const Triangle_mesh_2& m)
{
  std::set<std::pair<int, int>> s;
  for_each_edge(m, [&](int a, int b, int t, int i) {
    if(m.eseg[t][i] >= 0) s.insert({std::min(a, b), std::max(a, b)});
  });
  return s;
}

// ------------------------------------------------------------------------------------------ 1. mesh operations
struct Op_counts { int flips = 0, splits = 0, collapses = 0; };

/// random flips / splits / collapses (geometrically valid ones), checking consistency after each
void random_operations(Triangle_mesh_2& m, std::mt19937& rng, int nops, int euler, Op_counts& c)
{
  std::uniform_int_distribution<int> I3(0, 2), OP(0, 2);
  std::vector<int> sbuf, na, nb;
  for(int op = 0; op < nops; ++op) {
    std::uniform_int_distribution<int> T(0, int(m.v.size()) - 1);
    int t;
    do t = T(rng); while(!m.alive[t]);
    const int i = I3(rng);
    const std::size_t V0 = m.number_of_vertices(), F0 = m.number_of_triangles();
    const int kind = OP(rng);
    if(kind == 0) { // flip
      if(m.n[t][i] < 0 || m.eseg[t][i] >= 0 || !m.flip_is_topologically_valid(t, i)) continue;
      const int t2 = m.n[t][i];
      const int a = m.v[t][i], b = m.v[t][next3(i)], c2 = m.v[t][prev3(i)], d = m.v[t2][m.neighbor_index(t2, t)];
      if(!(signed_volume<2>({{m.point[a], m.point[b], m.point[d]}}) > 1e-9) ||
         !(signed_volume<2>({{m.point[d], m.point[c2], m.point[a]}}) > 1e-9))
        continue;
      m.flip(t, i);
      ++c.flips;
      ASSERT_EQ(m.number_of_vertices(), V0);
      ASSERT_EQ(m.number_of_triangles(), F0);
      // the new diagonal exists
      ASSERT_TRUE(m.index_in(t, a) >= 0 && m.index_in(t, d) >= 0);
    } else if(kind == 1) { // split
      const int a = m.v[t][next3(i)], b = m.v[t][prev3(i)];
      const bool interior = m.n[t][i] >= 0;
      const int s = m.eseg[t][i];
      P2 p = 0.5 * (m.point[a] + m.point[b]);
      if(s >= 0) p = m.segments[s].project(p);
      const int nv = m.split_edge(t, i, p, M2::Identity());
      ++c.splits;
      ASSERT_EQ(m.number_of_vertices(), V0 + 1);
      ASSERT_EQ(m.number_of_triangles(), F0 + (interior ? 2 : 1));
      ASSERT_EQ(m.kind[nv], s >= 0 ? SEGMENT_VERTEX : FREE_VERTEX);
    } else { // collapse a into b
      int a = m.v[t][next3(i)], b = m.v[t][prev3(i)];
      if(I3(rng) == 0) std::swap(a, b);
      const bool interior = m.n[t][i] >= 0;
      if(m.kind[a] == CORNER_VERTEX) continue;
      if(m.kind[a] == SEGMENT_VERTEX && m.eseg[t][i] != m.seg[a]) continue; // slide along its own segment only
      if(!m.collapse_is_topologically_valid(a, b, sbuf, na, nb)) continue;
      m.star(a, sbuf);
      bool ok = true;
      for(int tt : sbuf) {
        if(m.index_in(tt, b) >= 0) continue;
        Simplex_points<2> P = m.triangle_points(tt);
        P[m.index_in(tt, a)] = m.point[b];
        if(!(signed_volume<2>(P) > 1e-9)) ok = false;
      }
      if(!ok) continue;
      m.collapse(a, b, m.point[b], m.tensor[b]);
      ++c.collapses;
      ASSERT_FALSE(m.vertex_alive(a));
      ASSERT_EQ(m.number_of_vertices(), V0 - 1);
      ASSERT_EQ(m.number_of_triangles(), F0 - (interior ? 2 : 1));
    }
    ASSERT_TRUE(mesh_is_consistent(m, euler)) << "after operation " << op << " (kind " << kind << ")";
  }
}

TEST(Optimizer2_Mesh, GridImportClassifiesVertices)
{
  const Grid g = make_grid(6, 0.3, 1);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  ASSERT_TRUE(mesh_is_consistent(m));
  EXPECT_EQ(m.number_of_vertices(), 49u);
  EXPECT_EQ(m.number_of_triangles(), 72u);
  EXPECT_EQ(m.segments.size(), 4u); // the four sides
  for(int j = 0; j <= 6; ++j)
    for(int i = 0; i <= 6; ++i) {
      const int a = g.id(i, j);
      const bool bi = i == 0 || i == 6, bj = j == 0 || j == 6;
      EXPECT_EQ(m.kind[a], bi && bj ? CORNER_VERTEX : (bi || bj ? SEGMENT_VERTEX : FREE_VERTEX)) << i << "," << j;
    }
  // clockwise input is reoriented
  std::vector<std::array<int, 3>> cw = g.tris;
  for(auto& t : cw) std::swap(t[1], t[2]);
  Triangle_mesh_2 m2;
  build_mesh_from_triangles(g.pts, cw, {}, m2);
  EXPECT_TRUE(mesh_is_consistent(m2));
}

TEST(Optimizer2_Mesh, StarIsAConsistentFan)
{
  const Grid g = make_grid(4, 0.2, 2);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  std::vector<int> s;
  for(int a = 0; a < int(m.point.size()); ++a) {
    const bool closed = m.star(a, s);
    EXPECT_EQ(closed, m.kind[a] == FREE_VERTEX) << a;
    // consecutive triangles share an edge through a, all in the same rotational direction
    int forward = 0, backward = 0;
    const std::size_t pairs = closed ? s.size() : s.size() - 1;
    for(std::size_t k = 0; k < pairs; ++k) {
      const int t = s[k], u = s[(k + 1) % s.size()];
      forward += m.v[t][prev3(m.index_in(t, a))] == m.v[u][next3(m.index_in(u, a))];
      backward += m.v[t][next3(m.index_in(t, a))] == m.v[u][prev3(m.index_in(u, a))];
    }
    EXPECT_TRUE(std::size_t(forward) == pairs || std::size_t(backward) == pairs) << "vertex " << a;
    if(!closed) {
      // an open fan starts and ends at the boundary
      const int t0 = s.front(), t1 = s.back();
      const int i0 = m.index_in(t0, a), i1 = m.index_in(t1, a);
      EXPECT_TRUE(m.n[t0][next3(i0)] < 0 || m.n[t0][prev3(i0)] < 0);
      EXPECT_TRUE(m.n[t1][next3(i1)] < 0 || m.n[t1][prev3(i1)] < 0);
    }
  }
}

// Regression test (found by this suite, fixed in the headers).
TEST(Optimizer2_Mesh, StarIsClockwiseAsDocumented)
{
  const Grid g = make_grid(4, 0.2, 2);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  std::vector<int> s;
  for(int a = 0; a < int(m.point.size()); ++a) {
    m.star(a, s);
    for(std::size_t k = 0; k + 1 < s.size(); ++k) {
      auto angle = [&](int t) {
        const P2 c = (m.point[m.v[t][0]] + m.point[m.v[t][1]] + m.point[m.v[t][2]]) / 3. - m.point[a];
        return std::atan2(c[1], c[0]);
      };
      double d = angle(s[k + 1]) - angle(s[k]);
      if(d < 0) d += 2 * kPi;
      EXPECT_GT(d, kPi) << "vertex " << a << ": star not clockwise";
    }
  }
}

TEST(Optimizer2_Mesh, RandomOperationsKeepGridConsistent)
{
  for(unsigned seed : {11u, 12u, 13u}) {
    SCOPED_TRACE(seed);
    const Grid g = make_grid(8, 0.3, seed);
    Triangle_mesh_2 m;
    build_mesh_from_triangles(g.pts, g.tris, {}, m);
    ASSERT_TRUE(mesh_is_consistent(m));
    std::mt19937 rng(seed);
    Op_counts c;
    random_operations(m, rng, 500, 1, c);
    EXPECT_GT(c.flips, 40);
    EXPECT_GT(c.splits, 100);
    EXPECT_GT(c.collapses, 30);
    // the four corners survive, boundary vertices stay on the boundary
    for(const P2& p : {P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}) {
      std::vector<P2> pts;
      for(int a = 0; a < int(m.point.size()); ++a) if(m.vertex_alive(a)) pts.push_back(m.point[a]);
      EXPECT_TRUE(has_vertex(pts, p, 0.));
    }
    for(int a = 0; a < int(m.point.size()); ++a)
      if(m.vertex_alive(a) && m.kind[a] != FREE_VERTEX) { EXPECT_TRUE(on_unit_square_boundary(m.point[a])) << a; }
  }
}

// Memory order (issue 15): renumber_spatially() after random operations (dead slots, free lists)
// keeps the mesh (the same triangles as point triples, consistent adjacency, the constrained
// edges), the ages (triangles_by_age in the same order, re-ranked 0..n-1; a new triangle is the
// youngest), the origins of the vertices, and puts the vertices in a spatially coherent order
TEST(Optimizer2_Mesh, RenumberSpatiallyKeepsTheMeshItsAgesAndOrigins)
{
  const Grid g = make_grid(16, 0.3, 21u);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  m.track_origin();
  std::mt19937 rng(21u);
  Op_counts c;
  random_operations(m, rng, 800, 1, c);
  // until the last operation was a collapse (splits reuse the slots collapses free)
  for(int k = 0; k < 500 && m.free_vertices.empty(); ++k) random_operations(m, rng, 1, 1, c);
  ASSERT_GT(c.collapses, 30);
  ASSERT_FALSE(m.free_vertices.empty() || m.free_triangles.empty()) << "the test needs dead slots";
  typedef std::array<std::array<double, 2>, 3> Key;
  auto key = [&](int t) {
    Key k;
    for(int j = 0; j < 3; ++j) k[j] = {{m.point[m.v[t][j]][0], m.point[m.v[t][j]][1]}};
    std::rotate(k.begin(), std::min_element(k.begin(), k.end()), k.end()); // same orientation, first vertex fixed
    return k;
  };
  std::vector<int> by_age, buf;
  auto ages = [&] {
    m.triangles_by_age(by_age, buf, [](int) { return true; });
    std::vector<Key> out;
    for(int t : by_age) out.push_back(key(t));
    return out;
  };
  const std::vector<Key> age_before = ages();
  std::map<std::array<double, 2>, int> origin_before;
  for(int a = 0; a < int(m.point.size()); ++a)
    if(m.vertex_alive(a)) origin_before[{{m.point[a][0], m.point[a][1]}}] = m.origin[a];
  const std::size_t nv = m.number_of_vertices(), nt = m.number_of_triangles();
  auto mean_step = [&] { // the mean distance between consecutive live vertices
    double sum = 0;
    int prev = -1, count = 0;
    for(int a = 0; a < int(m.point.size()); ++a)
      if(m.vertex_alive(a)) {
        if(prev >= 0) { sum += (m.point[a] - m.point[prev]).norm(); ++count; }
        prev = a;
      }
    return sum / count;
  };
  const double step_before = mean_step();
  const auto constrained_before = constrained_edges(m).size();
  const std::vector<int> new_index = m.renumber_spatially();
  ASSERT_TRUE(mesh_is_consistent(m));
  EXPECT_EQ(m.point.size(), nv) << "dead vertex slots dropped";
  EXPECT_EQ(m.v.size(), nt) << "dead triangle slots dropped";
  EXPECT_TRUE(m.free_vertices.empty() && m.free_triangles.empty());
  EXPECT_EQ(constrained_edges(m).size(), constrained_before);
  EXPECT_EQ(ages(), age_before) << "the same triangles, in the same order of age";
  for(int t = 0; t < int(m.v.size()); ++t) EXPECT_LT(m.birth[t], unsigned(nt)) << "ages re-ranked";
  for(int a = 0; a < int(m.point.size()); ++a) {
    const auto it = origin_before.find({{m.point[a][0], m.point[a][1]}});
    ASSERT_NE(it, origin_before.end());
    EXPECT_EQ(m.origin[a], it->second) << "origin follows its vertex";
  }
  int mapped = 0;
  for(int x : new_index) if(x >= 0) ++mapped;
  EXPECT_EQ(mapped, int(nv));
  // Hilbert order: consecutive vertices are neighbours, far closer than in the order of creation
  const double step = mean_step();
  EXPECT_LT(step, 0.1) << "grid spacing 1/16";
  EXPECT_LT(step, 0.5 * step_before);
  // a triangle made now is the youngest
  int t = 0;
  while(m.n[t][0] < 0 || m.eseg[t][0] >= 0) ++t;
  const int nv2 = m.split_edge(t, 0, 0.5 * (m.point[m.v[t][1]] + m.point[m.v[t][2]]), M2::Identity());
  m.triangles_by_age(by_age, buf, [](int) { return true; });
  EXPECT_GE(m.index_in(by_age.back(), nv2), 0);
}

TEST(Optimizer2_Mesh, RandomOperationsKeepHoledDomainConsistent)
{
  // square with a square hole from the polygon path: Euler characteristic 0
  const Loops loops = {{P2(0, 0), P2(3, 0), P2(3, 3), P2(0, 3)}, {P2(1, 1), P2(1, 2), P2(2, 2), P2(2, 1)}};
  Triangle_mesh_2 m;
  build_mesh_from_polygon(loops, Uniform_metric_field<2>(M2::Identity() * 9.), 1., m);
  ASSERT_TRUE(mesh_is_consistent(m, 0));
  EXPECT_EQ(m.segments.size(), 8u);
  std::mt19937 rng(14);
  Op_counts c;
  random_operations(m, rng, 500, 0, c);
  EXPECT_GT(c.splits, 100);
  EXPECT_GT(c.collapses, 10);
  for(int t = 0; t < int(m.v.size()); ++t) {
    if(!m.alive[t]) continue;
    const P2 ctr = (m.point[m.v[t][0]] + m.point[m.v[t][1]] + m.point[m.v[t][2]]) / 3.;
    EXPECT_FALSE(ctr[0] > 1 && ctr[0] < 2 && ctr[1] > 1 && ctr[1] < 2) << "triangle in the hole";
  }
}

TEST(Optimizer2_Mesh, LongBoundaryIsInsertedSpatiallySorted)
{
  // 9600 boundary points (perimeter 16 at metric length 1/600), above
  // defaults::ordered_boundary_insertion: the range insertion (spatially sorted), found by the
  // fuzz target optimize_2, where the ordered insertion of a long side took minutes
  const Loops loops = {{P2(0, 0), P2(3, 0), P2(3, 3), P2(0, 3)}, {P2(1, 1), P2(1, 2), P2(2, 2), P2(2, 1)}};
  Triangle_mesh_2 m;
  build_mesh_from_polygon(loops, Uniform_metric_field<2>(M2::Identity() * 360000.), 1., m);
  ASSERT_GT(9600u, defaults::ordered_boundary_insertion);
  ASSERT_EQ(m.number_of_vertices(), 9600u); // the boundary points, nothing else
  ASSERT_TRUE(mesh_is_consistent(m, 0));
  EXPECT_EQ(m.segments.size(), 8u);
  // numbered in boundary order, as the ordered insertion numbers them: vertex 0 is the first
  // corner, and consecutive vertices of a loop are 1/600 apart
  EXPECT_EQ(m.point[0], P2(0, 0));
  EXPECT_EQ(m.point[7200], P2(1, 1));
  for(int g = 0; g + 1 < 9600; ++g)
    if(g != 7199) ASSERT_NEAR((m.point[g + 1] - m.point[g]).norm(), 1. / 600., 1e-9) << g;
  for(int t = 0; t < int(m.v.size()); ++t) {
    if(!m.alive[t]) continue;
    const P2 a = m.point[m.v[t][0]], b = m.point[m.v[t][1]], c = m.point[m.v[t][2]];
    EXPECT_GT((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(), 0.);
    const P2 ctr = (a + b + c) / 3.;
    EXPECT_FALSE(ctr[0] > 1 && ctr[0] < 2 && ctr[1] > 1 && ctr[1] < 2) << "triangle in the hole";
  }
}

TEST(Optimizer2_Mesh, CollapseLinkCondition)
{
  const Grid g = make_grid(2, 0., 3);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  std::vector<int> sb, na, nb;
  const int centre = g.id(1, 1);
  // no edge between the two vertices
  EXPECT_FALSE(m.collapse_is_topologically_valid(g.id(0, 0), g.id(2, 2), sb, na, nb));
  EXPECT_FALSE(m.collapse_is_topologically_valid(g.id(1, 0), g.id(1, 2), sb, na, nb));
  // the centre into a side vertex: the edge exists and the link condition holds
  EXPECT_TRUE(m.collapse_is_topologically_valid(centre, g.id(1, 0), sb, na, nb));
  // a fan of 4 triangles: collapsing the centre into a corner is topologically fine
  std::vector<P2> pts = {P2(0, 0), P2(2, 0), P2(2, 2), P2(0, 2), P2(1, 1)};
  Triangle_mesh_2 f;
  build_mesh_from_triangles(pts, {{{0, 1, 4}}, {{1, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}}, {}, f);
  EXPECT_TRUE(f.collapse_is_topologically_valid(4, 0, sb, na, nb));
  // two interior vertices 3, 4 inside the triangle (0, 1, 2)
  std::vector<P2> p2 = {P2(0, 0), P2(6, 0), P2(3, 6), P2(2.5, 1.5), P2(3.5, 1.5)};
  Triangle_mesh_2 d;
  build_mesh_from_triangles(p2, {{{0, 1, 3}}, {{1, 4, 3}}, {{1, 2, 4}}, {{2, 3, 4}}, {{2, 0, 3}}}, {}, d);
  ASSERT_TRUE(mesh_is_consistent(d));
  // edge (3, 4): apexes 1, 2 = the common neighbours: valid
  EXPECT_TRUE(d.collapse_is_topologically_valid(4, 3, sb, na, nb));
  EXPECT_TRUE(d.collapse_is_topologically_valid(4, 1, sb, na, nb));
  // edge (3, 1): apexes 0, 4, but 3 and 1 also share 2 -> the collapse would duplicate edge (1, 2)
  EXPECT_FALSE(d.collapse_is_topologically_valid(3, 1, sb, na, nb));
  EXPECT_FALSE(d.collapse_is_topologically_valid(3, 2, sb, na, nb));
  // a triangle alone: nothing may collapse
  Triangle_mesh_2 one;
  build_mesh_from_triangles({P2(0, 0), P2(1, 0), P2(0, 1)}, {{{0, 1, 2}}}, {}, one);
  EXPECT_FALSE(one.collapse_is_topologically_valid(0, 1, sb, na, nb));
}

// Regression test (found by this suite, fixed in the headers).
TEST(Optimizer2_Mesh, CollapseLinkConditionRejectsPinchingCollapses)
{
  std::vector<int> sb, na, nb;
  Triangle_mesh_2 q;
  build_mesh_from_triangles({P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}, {{{0, 1, 2}}, {{0, 2, 3}}}, {}, q);
  EXPECT_FALSE(q.collapse_is_topologically_valid(0, 2, sb, na, nb)) << "would delete every triangle";
  Triangle_mesh_2 strip; // 2 x 1 strip, edge (1, 4) joins the bottom and the top side
  build_mesh_from_triangles({P2(0, 0), P2(1, 0), P2(2, 0), P2(0, 1), P2(1, 1), P2(2, 1)},
                            {{{0, 1, 4}}, {{0, 4, 3}}, {{1, 2, 4}}, {{2, 5, 4}}}, {}, strip);
  EXPECT_FALSE(strip.collapse_is_topologically_valid(1, 4, sb, na, nb)) << "would pinch the domain";
}

// ------------------------------------------------------------------------------------------ 2. flips
TEST(Optimizer2_Flip, FlipPassLowersEnergyAndKeepsConstraints)
{
  // grid with an interior straight constraint at y = 1/2 (row 5 of 10)
  const Grid g = make_grid(10, 0.3, 21, 1., 1., 5);
  std::vector<std::array<int, 2>> cons;
  for(int i = 0; i < 10; ++i) cons.push_back({{g.id(i, 5), g.id(i + 1, 5)}});
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, cons, m);
  ASSERT_TRUE(mesh_is_consistent(m));
  for(int i = 1; i < 10; ++i) EXPECT_EQ(m.kind[g.id(i, 5)], SEGMENT_VERTEX);
  EXPECT_EQ(m.kind[g.id(0, 5)], CORNER_VERTEX); // T-junction with the boundary
  for(double angle : {0.3, 1.2, 2.5}) {
    Triangle_mesh_2 mm = m;
    const Uniform_metric_field<2> metric(anisotropic(400., 4., angle));
    Optimizer_options o;
    o.refine = false;
    Optimizer_2<Uniform_metric_field<2>> opt(mm, metric, o);
    opt.update_tensors();
    const auto cons0 = constrained_edges(mm);
    const double e0 = opt.total_energy();
    const double q0 = min_quality(mm);
    const std::size_t nf = opt.flip_pass();
    EXPECT_GT(nf, 0u);
    EXPECT_LE(opt.total_energy(), e0);
    EXPECT_LT(opt.total_energy(), e0 * (1 - 1e-6));
    EXPECT_EQ(constrained_edges(mm), cons0) << "a constrained edge was flipped";
    EXPECT_GE(min_quality(mm), std::min(q0, o.quality_guard) - 1e-12);
    EXPECT_TRUE(mesh_is_consistent(mm));
    EXPECT_GT(min_area(mm), 0.);
    // a fixpoint: no improving valid flip remains
    for(int t = 0; t < int(mm.v.size()); ++t)
      for(int i = 0; i < 3; ++i)
        if(mm.alive[t] && mm.n[t][i] >= 0 && mm.eseg[t][i] < 0) {
          EXPECT_FALSE(opt.flip_improves(t, i) && mm.flip_is_topologically_valid(t, i)) << t << "," << i; }
  }
}

TEST(Optimizer2_Flip, EachAcceptedFlipLowersPairEnergy)
{
  const Grid g = make_grid(8, 0.35, 22);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  const Uniform_metric_field<2> metric(anisotropic(100., 1., 0.7));
  Optimizer_options o;
  o.quality_guard = 0; // the paper's plain rule
  Optimizer_2<Uniform_metric_field<2>> opt(m, metric, o);
  opt.update_tensors();
  int checked = 0;
  for(int t = 0; t < int(m.v.size()); ++t)
    for(int i = 0; i < 3; ++i) {
      if(!m.alive[t] || m.n[t][i] < 0 || m.eseg[t][i] >= 0) continue;
      if(!opt.flip_improves(t, i) || !m.flip_is_topologically_valid(t, i)) continue;
      const int t2 = m.n[t][i];
      const double before = simplex_energy<2>(m.triangle_points(t), m.triangle_tensor(t)) +
                            simplex_energy<2>(m.triangle_points(t2), m.triangle_tensor(t2));
      const double etot = opt.total_energy();
      m.flip(t, i);
      const double after = simplex_energy<2>(m.triangle_points(t), m.triangle_tensor(t)) +
                           simplex_energy<2>(m.triangle_points(t2), m.triangle_tensor(t2));
      EXPECT_LT(after, before);
      EXPECT_NEAR(opt.total_energy() - etot, after - before, 1e-12 * etot);
      EXPECT_GT(m.area(t), 0.);
      EXPECT_GT(m.area(t2), 0.);
      ++checked;
    }
  EXPECT_GT(checked, 5);
  EXPECT_TRUE(mesh_is_consistent(m));
}

// ------------------------------------------------------------------------------------------ 3. relaxation
void check_relaxation(unsigned seed, bool with_flips, double quality_guard = 0.5, double jitter = 0.3)
{
  std::mt19937 rng(seed);
  const Grid g = make_grid(12, jitter, seed, 1., 1., 6);
  std::vector<std::array<int, 2>> cons;
  for(int i = 0; i < 12; ++i) cons.push_back({{g.id(i, 6), g.id(i + 1, 6)}});
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, cons, m);
  const Rotating_metric metric = random_metric(rng, 144.);
  Optimizer_options o;
  o.refine = false;
  o.quality_guard = quality_guard;
  Optimizer_2<Rotating_metric> opt(m, metric, o);
  opt.update_tensors();
  const std::size_t V0 = m.number_of_vertices(), F0 = m.number_of_triangles();
  const std::vector<P2> p0 = m.point;
  const std::vector<int> kind0 = m.kind;
  const double e_start = opt.total_energy();
  double e = e_start;
  for(int sweep = 0; sweep < 12; ++sweep) {
    const double q_before = min_quality(m);
    opt.relaxation_sweep();
    if(with_flips) opt.flip_pass();
    const double e1 = opt.total_energy();
    EXPECT_LE(e1, e * (1 + 1e-14)) << "energy increased in sweep " << sweep;
    e = e1;
    // the quality guard: the smallest quality does not drop below min(previous, guard)
    EXPECT_GE(min_quality(m), std::min(q_before, o.quality_guard) - 1e-12) << sweep;
    ASSERT_GT(min_area(m), 0.) << "inverted triangle after sweep " << sweep;
    EXPECT_EQ(m.number_of_vertices(), V0);
    EXPECT_EQ(m.number_of_triangles(), F0);
    for(int a = 0; a < int(m.point.size()); ++a) {
      // cached tensors are the metric at the vertex: total_energy() is the true energy
      EXPECT_EQ(m.tensor[a], metric(m.point[a])) << a;
      const P2& q = m.point[a];
      const P2& q0 = p0[a];
      switch(kind0[a]) {
      case CORNER_VERTEX: EXPECT_EQ(q, q0) << "corner " << a << " moved"; break;
      case SEGMENT_VERTEX:
        // boundary vertices keep their coordinate exactly, the interior constraint too
        if(q0[0] == 0 || q0[0] == 1) { EXPECT_EQ(q[0], q0[0]) << a; }
        else if(q0[1] == 0 || q0[1] == 1 || q0[1] == 0.5) { EXPECT_EQ(q[1], q0[1]) << a; }
        else ADD_FAILURE() << "segment vertex off the segments";
        EXPECT_GE(q.minCoeff(), 0.);
        EXPECT_LE(q.maxCoeff(), 1.);
        break;
      default:
        EXPECT_TRUE(q.minCoeff() > 0 && q.maxCoeff() < 1) << "free vertex left the square " << a;
        EXPECT_FALSE(q[1] == 0.5) << a;
      }
    }
  }
  EXPECT_LT(e, 0.9 * e_start) << "relaxation did not lower the energy";
  if(with_flips) { EXPECT_TRUE(mesh_is_consistent(m)); }
}

TEST(Optimizer2_Relax, EnergyNeverIncreasesRandomMetrics)
{
  for(unsigned seed : {31u, 32u, 33u, 34u}) {
    SCOPED_TRACE(seed);
    check_relaxation(seed, false);
  }
}

TEST(Optimizer2_Relax, EnergyNeverIncreasesWithFlips)
{
  for(unsigned seed : {35u, 36u, 37u}) {
    SCOPED_TRACE(seed);
    check_relaxation(seed, true);
  }
}

TEST(Optimizer2_Relax, PaperModeNoGuardNeverInverts)
{
  // quality_guard 0 (the paper's plain descent): only the line search's orientation test
  // prevents inversions
  for(unsigned seed : {131u, 132u, 133u, 134u, 135u}) {
    SCOPED_TRACE(seed);
    check_relaxation(seed, seed % 2 == 0, 0., 0.33);
  }
}

TEST(Optimizer2_Relax, RelaxVertexLowersStarEnergy)
{
  const Grid g = make_grid(8, 0.35, 38);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  std::mt19937 rng(38);
  const Rotating_metric metric = random_metric(rng, 64.);
  Optimizer_options o;
  o.quality_guard = 0;
  Optimizer_2<Rotating_metric> opt(m, metric, o);
  opt.update_tensors();
  int moved = 0;
  for(int a = 0; a < int(m.point.size()); ++a) {
    const P2 p = m.point[a];
    const double e0 = opt.total_energy();
    const double d = opt.relax_vertex(a);
    const double e1 = opt.total_energy();
    if(m.kind[a] == CORNER_VERTEX) {
      EXPECT_EQ(d, 0.);
      EXPECT_EQ(m.point[a], p);
    }
    if(d > 0) {
      ++moved;
      EXPECT_LT(e1, e0);
      std::vector<int> st;
      m.star(a, st);
      for(int t : st) EXPECT_GT(m.area(t), 0.) << "vertex " << a << " inverted triangle " << t;
      EXPECT_NE(m.point[a], p);
    } else {
      EXPECT_EQ(m.point[a], p);
      EXPECT_EQ(e1, e0);
    }
  }
  EXPECT_GT(moved, 30);
}

TEST(Optimizer2_Relax, UniformMetricConvergesToCriticalPoint)
{
  // with a uniform metric the Newton step is exact: after relaxation the gradient of the star
  // energy at interior vertices is tiny compared to the initial one
  const Grid g = make_grid(6, 0.3, 39);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  const Uniform_metric_field<2> metric(anisotropic(30., 10., 0.4));
  Optimizer_options o;
  o.quality_guard = 0;
  o.do_freeze = false;
  Optimizer_2<Uniform_metric_field<2>> opt(m, metric, o);
  opt.update_tensors();
  auto grad_norm = [&]() {
    double s = 0;
    std::vector<int> st;
    for(int a = 0; a < int(m.point.size()); ++a) {
      if(m.kind[a] != FREE_VERTEX) continue;
      m.star(a, st);
      Vec<2> gr = Vec<2>::Zero();
      Mat<2> h = Mat<2>::Zero();
      for(int t : st) simplex_vertex_derivatives<2>(m.triangle_points(t), m.triangle_tensor(t), m.index_in(t, a), gr, h);
      s = std::max(s, gr.norm());
    }
    return s;
  };
  const double g0 = grad_norm();
  for(int k = 0; k < 60; ++k) opt.relaxation_sweep();
  EXPECT_LT(grad_norm(), 1e-3 * g0);
}

// ------------------------------------------------------------------------------------------ 4. split / collapse
TEST(Optimizer2_Regularise, SplitPassReducesLongestEdge)
{
  const Grid g = make_grid(6, 0.2, 41);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  const Uniform_metric_field<2> metric(M2::Identity() * 324.); // edges of metric length 3 .. 4.3
  Optimizer_options o;
  Optimizer_2<Uniform_metric_field<2>> opt(m, metric, o);
  opt.update_tensors();
  std::vector<double> l = metric_edge_lengths(m);
  double lmax = *std::max_element(l.begin(), l.end());
  const double beta_L = o.edge_length_ratio * o.target_edge_length;
  int passes = 0;
  while(lmax > beta_L && passes < 20) {
    const std::size_t V0 = m.number_of_vertices();
    const std::size_t long_edges = std::count_if(l.begin(), l.end(), [&](double x) { return x > beta_L; });
    const std::size_t ns = opt.split_pass();
    ++passes;
    EXPECT_EQ(ns, long_edges) << "each long edge is split once per pass";
    EXPECT_EQ(m.number_of_vertices(), V0 + ns);
    ASSERT_TRUE(mesh_is_consistent(m));
    for(int a = 0; a < int(m.point.size()); ++a)
      if(m.vertex_alive(a) && m.kind[a] != FREE_VERTEX) { EXPECT_TRUE(on_unit_square_boundary(m.point[a])) << a; }
    l = metric_edge_lengths(m);
    const double lmax1 = *std::max_element(l.begin(), l.end());
    EXPECT_LT(lmax1, lmax) << "pass " << passes;
    lmax = lmax1;
  }
  EXPECT_LE(lmax, beta_L);
  EXPECT_LE(passes, 6);
  EXPECT_EQ(opt.split_pass(), 0u);
}

void check_collapse(Triangle_mesh_2& m, const std::function<M2(const P2&)>& f, double quality_guard)
{
  Raw_metric metric{f};
  Optimizer_options o;
  o.quality_guard = quality_guard;
  Optimizer_2<Raw_metric> opt(m, metric, o);
  opt.update_tensors();
  std::vector<P2> corners;
  for(int a = 0; a < int(m.point.size()); ++a)
    if(m.vertex_alive(a) && m.kind[a] == CORNER_VERTEX) corners.push_back(m.point[a]);
  const double beta_L = o.edge_length_ratio * o.target_edge_length;
  for(int pass = 0; pass < 4; ++pass) {
    const std::size_t V0 = m.number_of_vertices();
    const double q0 = min_quality(m);
    std::vector<double> l0 = metric_edge_lengths(m);
    const double lmax0 = *std::max_element(l0.begin(), l0.end());
    const std::size_t nc = opt.collapse_pass();
    if(pass == 0) { EXPECT_GT(nc, 0u); }
    EXPECT_EQ(m.number_of_vertices(), V0 - nc);
    ASSERT_TRUE(mesh_is_consistent(m)) << "pass " << pass;
    ASSERT_GT(min_area(m), 0.);
    if(quality_guard > 0) { EXPECT_GE(min_quality(m), std::min(q0, quality_guard) - 1e-12); }
    std::vector<P2> pts;
    for(int a = 0; a < int(m.point.size()); ++a) {
      if(!m.vertex_alive(a)) continue;
      pts.push_back(m.point[a]);
      if(m.kind[a] != FREE_VERTEX) { EXPECT_TRUE(on_unit_square_boundary(m.point[a])) << a; }
      EXPECT_EQ(m.tensor[a], metric(m.point[a]));
    }
    for(const P2& c : corners) EXPECT_TRUE(has_vertex(pts, c, 0.)) << "corner removed: " << c.transpose();
    // a collapse never creates an edge longer than beta L
    std::vector<double> l = metric_edge_lengths(m);
    EXPECT_LE(*std::max_element(l.begin(), l.end()), std::max(beta_L, lmax0) + 1e-12);
  }
}

TEST(Optimizer2_Regularise, CollapsePassUniformMetric)
{
  const Grid g = make_grid(16, 0.3, 42);
  Triangle_mesh_2 m;
  build_mesh_from_triangles(g.pts, g.tris, {}, m);
  check_collapse(m, [](const P2&) { return M2(M2::Identity() * 23.); }, 0.5); // edges ~ 0.3
  EXPECT_LT(m.number_of_vertices(), 200u);
}

TEST(Optimizer2_Regularise, CollapsePassRandomMetrics)
{
  for(unsigned seed : {43u, 44u, 45u}) {
    SCOPED_TRACE(seed);
    const Grid g = make_grid(14, 0.35, seed);
    Triangle_mesh_2 m;
    build_mesh_from_triangles(g.pts, g.tris, {}, m);
    std::mt19937 rng(seed);
    const Rotating_metric metric = random_metric(rng, 10.);
    check_collapse(m, [metric](const P2& p) { return metric(p); }, seed == 45u ? 0. : 0.5);
  }
}

TEST(Optimizer2_Regularise, FullRunOnUniformMetricRegularisesEdges)
{
  Triangle_mesh_2 m;
  const Uniform_metric_field<2> metric(M2::Identity() * 200.);
  build_mesh_from_polygon(unit_square(), metric, 1., m);
  ASSERT_TRUE(mesh_is_consistent(m));
  Optimizer_options o;
  Optimizer_2<Uniform_metric_field<2>> opt(m, metric, o);
  const CGAL::Mesh_optimization_return_code rc = opt.run();
  EXPECT_TRUE(rc == CGAL::CONVERGENCE_REACHED || rc == CGAL::ALL_VERTICES_FROZEN) << rc;
  ASSERT_TRUE(mesh_is_consistent(m));
  const std::vector<double> l = metric_edge_lengths(m);
  const double beta = o.edge_length_ratio;
  const double in_range = double(std::count_if(l.begin(), l.end(), [&](double x) { return x >= 1. / beta && x <= beta; })) / l.size();
  EXPECT_GT(in_range, 0.95);
  // about 1.155 * 200 vertices for a unit mesh of area 200
  EXPECT_GT(m.number_of_vertices(), 150u);
  EXPECT_LT(m.number_of_vertices(), 320u);
  EXPECT_GT(opt.statistics().splits, 0u);
  EXPECT_GT(opt.statistics().outer_iterations, 0);
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  export_mesh(m, pts, tris);
  const Quality_report_2 r = compute_quality_report_2(pts, tris, metric);
  EXPECT_EQ(r.vertices, pts.size());
  EXPECT_EQ(r.triangles, tris.size());
  EXPECT_GT(r.xi.avg, 0.85);
  EXPECT_GT(r.xi.min, 0.4);
  EXPECT_GT(r.theta.min, 20.);
  EXPECT_NEAR(r.chi.avg, 1., 1e-12);
  EXPECT_NEAR(r.lct_energy, opt.total_energy(), 1e-9 * r.lct_energy);
}

// ------------------------------------------------------------------------------------------ 5. public API
TEST(Optimizer2_Api, OptimizeTriangleMeshRelaxationOnlyKeepsVertexCount)
{
  Grid g = make_grid(10, 0.3, 51);
  std::vector<P2> pts = g.pts;
  std::vector<std::array<int, 3>> tris = g.tris;
  std::mt19937 rng(51);
  const Rotating_metric metric = random_metric(rng, 100.);
  const auto rc = optimize_triangle_mesh_2(pts, tris, {}, metric, lct::relaxation_only(true).number_of_iterations(5));
  EXPECT_NE(rc, CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR);
  EXPECT_EQ(pts.size(), g.pts.size());
  EXPECT_EQ(tris.size(), g.tris.size());
  EXPECT_TRUE(array_mesh_is_valid(pts, tris, 1., 1));
  for(const P2& c : {P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}) EXPECT_TRUE(has_vertex(pts, c, 0.));
  int moved = 0;
  for(std::size_t i = 0; i < pts.size(); ++i) moved += (pts[i] - g.pts[i]).norm() > 1e-9;
  EXPECT_GT(moved, 20);
  // the default refines
  std::vector<P2> pts2 = g.pts;
  std::vector<std::array<int, 3>> tris2 = g.tris;
  optimize_triangle_mesh_2(pts2, tris2, {}, metric, lct::number_of_iterations(3));
  EXPECT_NE(pts2.size(), g.pts.size());
  EXPECT_TRUE(array_mesh_is_valid(pts2, tris2, 1., 1));
}

void check_polygon_mesh(const Loops& loops, double area, int euler, const std::function<bool(const P2&)>& inside)
{
  const Uniform_metric_field<2> metric(M2::Identity() * 40.);
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<int, 2>> bnd;
  const auto rc = mesh_polygon_2(loops, metric, pts, tris, lct::default_values(), &bnd);
  EXPECT_NE(rc, CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR);
  ASSERT_TRUE(array_mesh_is_valid(pts, tris, area, euler));
  for(const auto& t : tris) {
    const P2 c = (pts[t[0]] + pts[t[1]] + pts[t[2]]) / 3.;
    EXPECT_TRUE(inside(c)) << "triangle centroid outside the domain: " << c.transpose();
  }
  for(const auto& l : loops)
    for(const P2& c : l) EXPECT_TRUE(has_vertex(pts, c, 1e-12)) << "input corner missing: " << c.transpose();
  // boundary edges lie on the input loops
  ASSERT_FALSE(bnd.empty());
  for(const auto& e : bnd) {
    const P2 a = pts[e[0]], b = pts[e[1]];
    bool on = false;
    for(const auto& l : loops)
      for(std::size_t i = 0; i < l.size(); ++i) {
        const Segment_2 s{l[i], l[(i + 1) % l.size()]};
        const double len = (s.b - s.a).norm();
        auto within = [&](const P2& p) { return (p - s.a).dot(s.b - s.a) >= -1e-12 * len * len && (p - s.b).dot(s.a - s.b) >= -1e-12 * len * len; };
        if(distance_to_line(a, s) < 1e-12 && distance_to_line(b, s) < 1e-12 && within(a) && within(b)) on = true;
      }
    EXPECT_TRUE(on) << "boundary edge off the input boundary: " << a.transpose() << " - " << b.transpose();
  }
  EXPECT_GT(pts.size(), 50u);
}

TEST(Optimizer2_Api, MeshPolygonLShape)
{
  const Loops L = {{P2(0, 0), P2(2, 0), P2(2, 1), P2(1, 1), P2(1, 2), P2(0, 2)}};
  check_polygon_mesh(L, 3., 1, [](const P2& c) {
    return c.minCoeff() > 0 && c.maxCoeff() < 2 && !(c[0] > 1 && c[1] > 1);
  });
}

TEST(Optimizer2_Api, MeshPolygonSquareWithHole)
{
  auto inside = [](const P2& c) {
    return c.minCoeff() > 0 && c.maxCoeff() < 3 && !(c[0] > 1 && c[0] < 2 && c[1] > 1 && c[1] < 2);
  };
  // hole clockwise, and the same hole counter-clockwise (any orientation)
  check_polygon_mesh({{P2(0, 0), P2(3, 0), P2(3, 3), P2(0, 3)}, {P2(1, 1), P2(1, 2), P2(2, 2), P2(2, 1)}}, 8., 0, inside);
  check_polygon_mesh({{P2(0, 0), P2(0, 3), P2(3, 3), P2(3, 0)}, {P2(1, 1), P2(2, 1), P2(2, 2), P2(1, 2)}}, 8., 0, inside);
}

// --- CGAL constrained Delaunay triangulation
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Delaunay_mesh_vertex_base_2<K> Vb;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb;
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds> CDT;
typedef CGAL::Constrained_triangulation_2<K, Tds> CT; // no Delaunay invariant: holds the optimised mesh

/// in-domain = odd nesting level (CGAL 5.5.1 has no mark_domain_in_triangulation)
template <typename Tr>
void mark_domain(Tr& cdt)
{
  std::map<typename Tr::Face_handle, int> level;
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) level[f] = -1;
  std::list<typename Tr::Edge> border;
  auto flood = [&](typename Tr::Face_handle start, int index) {
    if(level[start] != -1) return;
    std::list<typename Tr::Face_handle> queue{start};
    while(!queue.empty()) {
      typename Tr::Face_handle fh = queue.front();
      queue.pop_front();
      if(level[fh] != -1) continue;
      level[fh] = index;
      for(int i = 0; i < 3; i++) {
        typename Tr::Face_handle n = fh->neighbor(i);
        if(level[n] != -1) continue;
        if(cdt.is_constrained(typename Tr::Edge(fh, i))) border.push_back(typename Tr::Edge(fh, i));
        else queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while(!border.empty()) {
    typename Tr::Edge e = border.front();
    border.pop_front();
    typename Tr::Face_handle n = e.first->neighbor(e.second);
    if(level[n] == -1) flood(n, level[e.first] + 1);
  }
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(level[f] % 2 == 1);
}

P2 to_p2(const K::Point_2& p) { return P2(p.x(), p.y()); }

bool in_holed_square(const P2& c) // [0,4]^2 minus [1.5,2.5]^2
{
  return c.minCoeff() > 0 && c.maxCoeff() < 4 && !(c[0] > 1.5 && c[0] < 2.5 && c[1] > 1.5 && c[1] < 2.5);
}

bool on_holed_square_border(const P2& p)
{
  const double t = 1e-12;
  auto on_square = [&](double lo, double hi) {
    const bool inx = p[0] >= lo - t && p[0] <= hi + t, iny = p[1] >= lo - t && p[1] <= hi + t;
    return ((std::abs(p[0] - lo) < t || std::abs(p[0] - hi) < t) && iny) ||
           ((std::abs(p[1] - lo) < t || std::abs(p[1] - hi) < t) && inx);
  };
  return on_square(0, 4) || on_square(1.5, 2.5);
}

template <typename Tr = CDT>
Tr make_holed_cdt(bool interior_points)
{
  Tr cdt;
  const std::vector<K::Point_2> outer = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const std::vector<K::Point_2> hole = {{1.5, 1.5}, {2.5, 1.5}, {2.5, 2.5}, {1.5, 2.5}};
  cdt.insert_constraint(outer.begin(), outer.end(), true);
  cdt.insert_constraint(hole.begin(), hole.end(), true);
  if(interior_points) {
    std::mt19937 rng(55);
    std::uniform_real_distribution<double> J(-0.1, 0.1);
    for(int i = 1; i < 8; ++i)
      for(int j = 1; j < 8; ++j) {
        const auto d = lct_test::random_vector<2>(J, rng);
        const P2 p(0.5 * i + d[0], 0.5 * j + d[1]);
        if(p[0] > 1.3 && p[0] < 2.7 && p[1] > 1.3 && p[1] < 2.7) continue;
        cdt.insert(K::Point_2(p[0], p[1]));
      }
  }
  mark_domain(cdt);
  return cdt;
}

template <typename Tr>
void check_cdt(const Tr& cdt)
{
  double area = 0;
  std::size_t in = 0;
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const P2 a = to_p2(f->vertex(0)->point()), b = to_p2(f->vertex(1)->point()), c = to_p2(f->vertex(2)->point());
    const P2 ctr = (a + b + c) / 3.;
    const double ar = signed_volume<2>({{a, b, c}});
    EXPECT_GT(ar, 0.);
    if(f->is_in_domain()) {
      ++in;
      area += ar;
      EXPECT_TRUE(in_holed_square(ctr)) << ctr.transpose();
      for(int i = 0; i < 3; ++i) {
        const auto n = f->neighbor(i);
        if(cdt.is_infinite(n) || !n->is_in_domain()) {
          EXPECT_TRUE(cdt.is_constrained(typename Tr::Edge(f, i))) << "domain border edge not constrained"; }
      }
    } else {
      EXPECT_FALSE(in_holed_square(ctr)) << "face in the domain not marked: " << ctr.transpose();
    }
    for(int i = 0; i < 3; ++i)
      if(cdt.is_constrained(typename Tr::Edge(f, i))) {
        EXPECT_TRUE(on_holed_square_border(to_p2(f->vertex(cdt.ccw(i))->point())));
        EXPECT_TRUE(on_holed_square_border(to_p2(f->vertex(cdt.cw(i))->point())));
      }
  }
  EXPECT_GT(in, 0u);
  EXPECT_NEAR(area, 15., 1e-9);
  EXPECT_TRUE(cdt.is_valid());
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    if(cdt.is_infinite(f)) { EXPECT_FALSE(f->is_in_domain()); }
}

TEST(Optimizer2_Api, LctOptimizeMesh2RefinesCdt)
{
  CDT cdt = make_holed_cdt(false);
  ASSERT_EQ(cdt.number_of_vertices(), 8u);
  check_cdt(cdt);
  const Uniform_metric_field<2> metric(M2::Identity() * 9.);
  CT ct; // the CDT cannot hold the (non-Delaunay) result: it goes into a constrained triangulation
  const auto rc = CGAL::lct_optimize_mesh_2(cdt, ct, metric);
  EXPECT_NE(rc, CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR);
  EXPECT_EQ(cdt.number_of_vertices(), 8u); // the input is untouched
  EXPECT_GT(ct.number_of_vertices(), 100u); // ~ 1.155 * 9 * 15
  check_cdt(ct);
  std::vector<P2> pts;
  for(auto v = ct.finite_vertices_begin(); v != ct.finite_vertices_end(); ++v) pts.push_back(to_p2(v->point()));
  for(const P2& c : {P2(0, 0), P2(4, 0), P2(4, 4), P2(0, 4), P2(1.5, 1.5), P2(2.5, 1.5), P2(2.5, 2.5), P2(1.5, 2.5)})
    EXPECT_TRUE(has_vertex(pts, c, 0.)) << c.transpose();
}

TEST(Optimizer2_Api, LctOptimizeMesh2RelaxationOnlyKeepsVertices)
{
  CT cdt = make_holed_cdt<CT>(true); // in place: a constrained triangulation has no Delaunay invariant
  const std::size_t nv = cdt.number_of_vertices();
  ASSERT_GT(nv, 40u);
  std::vector<P2> before;
  for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) before.push_back(to_p2(v->point()));
  std::mt19937 rng(56);
  const Rotating_metric metric = random_metric(rng, 20.);
  CGAL::lct_optimize_mesh_2(cdt, metric, lct::relaxation_only(true).number_of_iterations(5));
  EXPECT_EQ(cdt.number_of_vertices(), nv);
  check_cdt(cdt);
  std::vector<P2> after;
  for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) after.push_back(to_p2(v->point()));
  int kept = 0;
  for(const P2& p : before) kept += has_vertex(after, p, 1e-12);
  EXPECT_LT(kept, int(nv) - 10) << "relaxation moved (almost) nothing";
  EXPECT_GE(kept, 8); // the corners
}

TEST(Optimizer2_Api, LctOptimizeMesh2ThrowsOnEmptyTriangulation)
{
  CT cdt;
  EXPECT_THROW(CGAL::lct_optimize_mesh_2(cdt, Uniform_metric_field<2>()), Invalid_input_error);
  cdt.insert(K::Point_2(0, 0));
  cdt.insert(K::Point_2(1, 0));
  EXPECT_THROW(CGAL::lct_optimize_mesh_2(cdt, Uniform_metric_field<2>()), Invalid_input_error);
  // faces exist but none is in the domain
  cdt.insert(K::Point_2(0, 1));
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(false);
  EXPECT_THROW(CGAL::lct_optimize_mesh_2(cdt, Uniform_metric_field<2>()), Invalid_input_error);
}

// The flow of a CGAL user: refine a CDT with Mesh_2, optimise it for a metric, then keep using
// CGAL on both objects. The input CDT is untouched and can be refined again (before this design,
// refine_Delaunay_mesh_2 after an in-place optimisation never returned); the output is a valid
// constrained triangulation where insert() works; a CDT rebuilt from the output's vertices and
// constraints refines too.
TEST(Optimizer2_Api, CgalAlgorithmsStillWorkOnBothTriangulationsAfterwards)
{
  CDT cdt = make_holed_cdt(false);
  const std::vector<K::Point_2> hole_seed = {K::Point_2(2, 2)}; // the hole is not meshed
  CGAL::refine_Delaunay_mesh_2(cdt, hole_seed.begin(), hole_seed.end(), CGAL::Delaunay_mesh_size_criteria_2<CDT>(0.125, 0.3));
  ASSERT_TRUE(cdt.is_valid());
  const std::size_t n_in = cdt.number_of_vertices();
  std::mt19937 rng(57);
  const Rotating_metric metric = random_metric(rng, 20.);
  CT ct;
  CGAL::lct_optimize_mesh_2(cdt, ct, metric, lct::number_of_iterations(10));
  EXPECT_EQ(cdt.number_of_vertices(), n_in);
  EXPECT_TRUE(cdt.is_valid());
  check_cdt(ct); // includes ct.is_valid()
  // the input refines further
  CGAL::refine_Delaunay_mesh_2(cdt, hole_seed.begin(), hole_seed.end(), CGAL::Delaunay_mesh_size_criteria_2<CDT>(0.125, 0.15));
  EXPECT_GT(cdt.number_of_vertices(), n_in);
  EXPECT_TRUE(cdt.is_valid());
  // the output: a CDT of its vertices and constraints, refined
  CDT again;
  for(auto e = ct.finite_edges_begin(); e != ct.finite_edges_end(); ++e)
    if(ct.is_constrained(*e))
      again.insert_constraint(e->first->vertex(ct.ccw(e->second))->point(), e->first->vertex(ct.cw(e->second))->point());
  for(auto v = ct.finite_vertices_begin(); v != ct.finite_vertices_end(); ++v) again.insert(v->point());
  const std::size_t n_again = again.number_of_vertices();
  EXPECT_EQ(n_again, ct.number_of_vertices());
  CGAL::refine_Delaunay_mesh_2(again, hole_seed.begin(), hole_seed.end(), CGAL::Delaunay_mesh_size_criteria_2<CDT>(0.125, 0.1));
  EXPECT_GT(again.number_of_vertices(), n_again);
  EXPECT_TRUE(again.is_valid());
  // insertion into the output keeps it valid
  ct.insert(K::Point_2(0.7, 0.3));
  ct.insert_constraint(K::Point_2(0.2, 3.1), K::Point_2(1.1, 3.7));
  EXPECT_TRUE(ct.is_valid());
  EXPECT_THROW(CGAL::lct_optimize_mesh_2(ct, ct, metric), Invalid_input_error); // same object
}

// A plain Triangulation_2 and a Delaunay_triangulation_2 of a point set: the convex hull is the
// border, its corners stay, the other hull vertices stay on the hull.
TEST(Optimizer2_Api, TriangulationsOfAPointSet)
{
  typedef CGAL::Triangulation_2<K> T2;
  typedef CGAL::Delaunay_triangulation_2<K> DT;
  std::mt19937 rng(58);
  std::uniform_real_distribution<double> U(0.05, 0.95);
  std::vector<K::Point_2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0}, {1, 0.25}};
  for(int i = 0; i < 60; ++i) { const auto x = lct_test::random_vector<2>(U, rng); pts.emplace_back(x[0], x[1]); }
  const Uniform_metric_field<2> metric(M2(Eigen::Vector2d(400., 100.).asDiagonal()));
  auto on_hull = [](const K::Point_2& p) {
    return std::abs(p.x()) < 1e-12 || std::abs(p.x() - 1) < 1e-12 || std::abs(p.y()) < 1e-12 || std::abs(p.y() - 1) < 1e-12;
  };
  auto check = [&](const T2& t, std::size_t min_vertices) {
    EXPECT_TRUE(t.is_valid());
    EXPECT_GE(t.number_of_vertices(), min_vertices);
    double area = 0;
    std::vector<P2> vs;
    for(auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
      area += CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    EXPECT_NEAR(area, 1., 1e-9);
    for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) vs.push_back(to_p2(v->point()));
    for(const P2& c : {P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}) EXPECT_TRUE(has_vertex(vs, c, 0.)) << c.transpose();
    auto c = t.incident_vertices(t.infinite_vertex()), done = c;
    do { EXPECT_TRUE(on_hull(c->point())) << c->point(); } while(++c != done);
    std::vector<P2> q;
    std::vector<std::array<int, 3>> tri;
    std::map<T2::Vertex_handle, int> id;
    for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) { id[v] = int(q.size()); q.push_back(to_p2(v->point())); }
    for(auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f)
      tri.push_back({{id[f->vertex(0)], id[f->vertex(1)], id[f->vertex(2)]}});
    return CGAL::LCT::compute_quality_report_2(q, tri, metric);
  };
  // in place on a plain Triangulation_2 (CGAL's incremental triangulation: many thin triangles)
  T2 t2;
  t2.insert(pts.begin(), pts.end());
  CGAL::lct_optimize_mesh_2(t2, metric);
  const auto q1 = check(t2, 150); // about 1.155 * sqrt(det M) = 231 for a unit edge length
  EXPECT_GT(q1.xi.min, 0.5);
  // a Delaunay triangulation into a Triangulation_2, vertex count kept
  DT dt;
  dt.insert(pts.begin(), pts.end());
  T2 out;
  CGAL::lct_optimize_mesh_2(dt, out, metric, lct::relaxation_only(true));
  EXPECT_EQ(out.number_of_vertices(), pts.size());
  check(out, pts.size());
  EXPECT_TRUE(dt.is_valid());
  // a triangle with slanted sides: border vertices inserted and sliding on them are on the hull up
  // to rounding only, and the output must still be a valid Triangulation_2
  {
    std::vector<K::Point_2> tp = {{0, 0}, {1, 0}, {0.3, 0.9}};
    for(int i = 0; i < 30; ++i) {
      const double a = U(rng), b = U(rng) * (1 - a);
      tp.emplace_back(a * 1. + b * 0.3, b * 0.9);
    }
    DT tdt;
    tdt.insert(tp.begin(), tp.end());
    T2 tout;
    CGAL::lct_optimize_mesh_2(tdt, tout, metric);
    EXPECT_TRUE(tout.is_valid());
    EXPECT_GT(tout.number_of_vertices(), 50u);
    std::size_t on_slanted = 0;
    auto c = tout.incident_vertices(tout.infinite_vertex()), done = c;
    do {
      const K::Point_2& p = c->point();
      const double d1 = std::abs(0.9 * p.x() - 0.3 * p.y()) / std::hypot(0.9, 0.3);          // side (0,0)-(0.3,0.9)
      const double d2 = std::abs(0.9 * (p.x() - 1) + 0.7 * p.y()) / std::hypot(0.9, 0.7);    // side (1,0)-(0.3,0.9)
      EXPECT_LT(std::min({d1, d2, std::abs(p.y())}), 1e-12) << p;
      if(std::min(d1, d2) < 1e-12 && p.y() > 1e-9) ++on_slanted;
    } while(++c != done);
    EXPECT_GT(on_slanted, 4u);
  }
  // a mesh with a hole does not fit a Triangulation_2 (it needs constraints)
  const CDT holed = make_holed_cdt(false);
  EXPECT_THROW(CGAL::lct_optimize_mesh_2(holed, out, metric, lct::number_of_iterations(1)), Invalid_input_error);
}

// ------------------------------------------------------------------------------------------ 6. bad input
TEST(Optimizer2_BadInput, PolygonDomains)
{
  EXPECT_NO_THROW(validate_polygon_domain(unit_square()));
  EXPECT_NO_THROW(validate_polygon_domain({{P2(0, 0), P2(3, 0), P2(3, 3), P2(0, 3)}, {P2(1, 1), P2(1, 2), P2(2, 2), P2(2, 1)}}));
  // bow-tie
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(1, 1), P2(1, 0), P2(0, 1)}}), Invalid_input_error);
  // open / too few points, no loop
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(1, 0)}}), Invalid_input_error);
  EXPECT_THROW(validate_polygon_domain({{}}), Invalid_input_error);
  EXPECT_THROW(validate_polygon_domain({}), Invalid_input_error);
  // zero area (collinear)
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(1, 0), P2(2, 0)}}), Invalid_input_error);
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(1, 1), P2(2, 2), P2(3, 3)}}), Invalid_input_error);
  // duplicate points: consecutive, closing, and a vertex visited twice
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(1, 0), P2(1, 0), P2(0, 1)}}), Invalid_input_error);
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 0)}}), Invalid_input_error);
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(2, 0), P2(1, 1), P2(2, 2), P2(0, 2), P2(1, 1)}}), Invalid_input_error);
  // a spike folding back on itself (consecutive collinear overlapping segments)
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(2, 0), P2(1, 0), P2(1, 1)}}), Invalid_input_error);
  // non-finite coordinates
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(1, 0), P2(std::nan(""), 1)}}), Invalid_input_error);
  // a hole crossing the outer loop, a hole touching it, two crossing holes
  EXPECT_THROW(validate_polygon_domain({unit_square()[0], {P2(0.5, 0.2), P2(1.5, 0.2), P2(1.5, 0.8), P2(0.5, 0.8)}}),
               Invalid_input_error);
  EXPECT_THROW(validate_polygon_domain({unit_square()[0], {P2(0, 0.5), P2(0.5, 0.2), P2(0.5, 0.8)}}), Invalid_input_error);
  EXPECT_THROW(validate_polygon_domain({{P2(0, 0), P2(3, 0), P2(3, 3), P2(0, 3)},
                                        {P2(1, 1), P2(2, 1), P2(2, 2), P2(1, 2)},
                                        {P2(1.5, 1.5), P2(2.5, 1.5), P2(2.5, 2.5), P2(1.5, 2.5)}}),
               Invalid_input_error);
  // mesh_polygon_2 reports them too
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  EXPECT_THROW(mesh_polygon_2(Loops{{P2(0, 0), P2(1, 1), P2(1, 0), P2(0, 1)}}, Uniform_metric_field<2>(), pts, tris),
               Invalid_input_error);
}

TEST(Optimizer2_BadInput, TriangleMeshes)
{
  const Grid g = make_grid(3, 0., 61);
  Triangle_mesh_2 m;
  EXPECT_NO_THROW(build_mesh_from_triangles(g.pts, g.tris, {}, m));
  // an inverted triangle among counter-clockwise ones
  auto inv = g.tris;
  std::swap(inv[4][1], inv[4][2]);
  EXPECT_THROW(build_mesh_from_triangles(g.pts, inv, {}, m), Invalid_input_error);
  // a degenerate triangle
  std::vector<P2> p3 = {P2(0, 0), P2(1, 0), P2(2, 0)};
  EXPECT_THROW(build_mesh_from_triangles(p3, {{{0, 1, 2}}}, {}, m), Invalid_input_error);
  auto deg = g.tris;
  deg.push_back({{g.id(0, 0), g.id(1, 0), g.id(2, 0)}});
  EXPECT_THROW(build_mesh_from_triangles(g.pts, deg, {}, m), Invalid_input_error);
  // index out of range
  auto oor = g.tris;
  oor[0][1] = int(g.pts.size());
  EXPECT_THROW(build_mesh_from_triangles(g.pts, oor, {}, m), Invalid_input_error);
  oor = g.tris;
  oor[2][0] = -1;
  EXPECT_THROW(build_mesh_from_triangles(g.pts, oor, {}, m), Invalid_input_error);
  // non-manifold edge: three triangles on edge (0, 1)
  std::vector<P2> pn = {P2(0, 0), P2(1, 0), P2(0.5, 1), P2(0.5, -1), P2(0.5, 2)};
  EXPECT_THROW(build_mesh_from_triangles(pn, {{{0, 1, 2}}, {{1, 0, 3}}, {{0, 1, 4}}}, {}, m), Invalid_input_error);
  // empty
  EXPECT_THROW(build_mesh_from_triangles(g.pts, {}, {}, m), Invalid_input_error);
  EXPECT_THROW(build_mesh_from_triangles({}, {}, {}, m), Invalid_input_error);
  // unused vertex, non-finite vertex
  auto pu = g.pts;
  pu.push_back(P2(5, 5));
  EXPECT_THROW(build_mesh_from_triangles(pu, g.tris, {}, m), Invalid_input_error);
  auto pnan = g.pts;
  pnan[5][0] = std::nan("");
  EXPECT_THROW(build_mesh_from_triangles(pnan, g.tris, {}, m), Invalid_input_error);
  // the public function reports them too
  std::vector<P2> pts = g.pts;
  EXPECT_THROW(optimize_triangle_mesh_2(pts, inv, {}, Uniform_metric_field<2>()), Invalid_input_error);
}

// Regression test (found by this suite, fixed in the headers).
TEST(Optimizer2_BadInput, ConstrainedEdgesAreValidated)
{
  const Grid g = make_grid(3, 0., 64);
  Triangle_mesh_2 m;
  EXPECT_THROW(build_mesh_from_triangles(g.pts, g.tris, {{{g.id(1, 1), g.id(2, 2)}}}, m), Invalid_input_error)
    << "(5, 10) is not an edge of the mesh";
  EXPECT_THROW(build_mesh_from_triangles(g.pts, g.tris, {{{-1, 5}}}, m), Invalid_input_error);
  EXPECT_THROW(build_mesh_from_triangles(g.pts, g.tris, {{{0, int(g.pts.size()) + 1000000}}}, m), Invalid_input_error);
  std::vector<P2> pts = g.pts;
  std::vector<std::array<int, 3>> tris = g.tris;
  EXPECT_THROW(optimize_triangle_mesh_2(pts, tris, {{{0, int(g.pts.size()) + 1000000}}}, Uniform_metric_field<2>()),
               Invalid_input_error);
}

// Regression test (found by this suite, fixed in the headers).
TEST(Optimizer2_BadInput, HoleOutsideOuterLoopIsRejected)
{
  const Loops loops = {unit_square()[0], {P2(2, 0), P2(3, 0), P2(3, 1), P2(2, 1)}};
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  try {
    mesh_polygon_2(loops, Uniform_metric_field<2>(M2::Identity() * 16.), pts, tris, lct::relaxation_only(true));
    double area = 0;
    for(const auto& t : tris) area += signed_volume<2>({{pts[t[0]], pts[t[1]], pts[t[2]]}});
    EXPECT_NEAR(area, 1., 1e-9) << "the loop outside the outer boundary was meshed";
  } catch(const Invalid_input_error&) {
  }
}

// Regression test (found by this suite, fixed in the headers).
TEST(Optimizer2_BadInput, NonManifoldVertexIsRejected)
{
  const std::vector<P2> pts = {P2(0, 0), P2(1, 0), P2(0, 1), P2(-1, 0), P2(0, -1)};
  Triangle_mesh_2 m;
  EXPECT_THROW(build_mesh_from_triangles(pts, {{{0, 1, 2}}, {{0, 3, 4}}}, {}, m), Invalid_input_error);
}

template <typename F>
void expect_invalid_input_or_nothing(F f, const char* what)
{
  try {
    f();
  } catch(const Invalid_input_error&) {
  } catch(const std::exception& e) {
    ADD_FAILURE() << what << ": unexpected exception " << e.what();
  } catch(...) {
    ADD_FAILURE() << what << ": unexpected non-standard exception";
  }
}

TEST(Optimizer2_BadInput, NonSpdMetrics)
{
  const Grid g = make_grid(8, 0.3, 62);
  const Raw_metric nan_metric{[](const P2& p) {
    M2 M = M2::Identity() * 50.;
    if(p[0] > 0.5) M(0, 0) = std::nan("");
    return M;
  }};
  const Raw_metric indefinite{[](const P2& p) {
    M2 M = M2::Identity() * 50.;
    if(p[1] > 0.7) M(1, 1) = -3.;
    return M;
  }};
  const Raw_metric asym{[](const P2&) { M2 M; M << 50, 1, -1, 50; return M; }};
  for(const Raw_metric* metric : {&nan_metric, &indefinite, &asym}) {
    std::vector<P2> pts = g.pts;
    std::vector<std::array<int, 3>> tris = g.tris;
    EXPECT_THROW(optimize_triangle_mesh_2(pts, tris, {}, *metric), Invalid_input_error);
    pts = g.pts;
    tris = g.tris;
    EXPECT_THROW(optimize_triangle_mesh_2(pts, tris, {}, *metric, lct::relaxation_only(true)), Invalid_input_error);
    std::vector<P2> out;
    EXPECT_THROW(mesh_polygon_2(unit_square(), *metric, out, tris), Invalid_input_error);
    CDT cdt = make_holed_cdt(false);
    CT ct;
    EXPECT_THROW(CGAL::lct_optimize_mesh_2(cdt, ct, *metric), Invalid_input_error);
  }
  // NaN only in a thin band that vertices may or may not hit: an Invalid_input_error or nothing
  const Raw_metric band{[](const P2& p) {
    M2 M = M2::Identity() * 50.;
    if(p[0] > 0.501 && p[0] < 0.502) M(0, 1) = M(1, 0) = std::nan("");
    return M;
  }};
  std::vector<P2> pts = g.pts;
  std::vector<std::array<int, 3>> tris = g.tris;
  expect_invalid_input_or_nothing([&] { optimize_triangle_mesh_2(pts, tris, {}, band); }, "band metric");
  // a Functor_metric_field reports the point
  auto checked = make_functor_metric_field<2>([](const P2& p) { return M2(M2::Identity() * (p[0] > 0.5 ? -1. : 1.)); });
  pts = g.pts;
  tris = g.tris;
  EXPECT_THROW(optimize_triangle_mesh_2(pts, tris, {}, checked), Invalid_input_error);
}

TEST(Optimizer2_BadInput, NamedParametersOutOfRange)
{
  const Grid g = make_grid(4, 0.2, 63);
  const Uniform_metric_field<2> metric(M2::Identity() * 16.);
  auto run = [&](const auto& np) {
    std::vector<P2> pts = g.pts;
    std::vector<std::array<int, 3>> tris = g.tris;
    optimize_triangle_mesh_2(pts, tris, {}, metric, np);
  };
  EXPECT_THROW(run(lct::edge_length_ratio(0.5)), Invalid_input_error);
  EXPECT_THROW(run(lct::edge_length_ratio(1.0)), Invalid_input_error);
  EXPECT_THROW(run(lct::quality_guard(2.)), Invalid_input_error);
  EXPECT_THROW(run(lct::quality_guard(-0.1)), Invalid_input_error);
  EXPECT_THROW(run(lct::target_edge_length(0.)), Invalid_input_error);
  EXPECT_THROW(run(lct::target_edge_length(-1.)), Invalid_input_error);
  EXPECT_THROW(run(lct::target_edge_length(std::nan(""))), Invalid_input_error);
  EXPECT_THROW(run(lct::maximum_running_time(-1.)), Invalid_input_error);
  EXPECT_THROW(run(lct::convergence(-1.)), Invalid_input_error);
  EXPECT_THROW(run(lct::number_of_vertices(std::size_t(100)).relaxation_only(true)), Invalid_input_error);
  EXPECT_THROW(run(lct::min_quality_target(1.)), Invalid_input_error);
  EXPECT_THROW(run(lct::min_quality_target(-0.1)), Invalid_input_error);
  EXPECT_THROW(run(lct::number_of_threads(-1)), Invalid_input_error);
  EXPECT_NO_THROW(run(lct::min_quality_target(0.).valence_flip_tolerance(-1.).number_of_iterations(1)));
  EXPECT_NO_THROW(run(lct::edge_length_ratio(1.01).quality_guard(1.).number_of_iterations(1)));
  EXPECT_NO_THROW(run(lct::quality_guard(0.).number_of_iterations(1)));
  std::vector<P2> out;
  std::vector<std::array<int, 3>> tris;
  EXPECT_THROW(mesh_polygon_2(unit_square(), metric, out, tris, lct::edge_length_ratio(0.5)), Invalid_input_error);
  CT ct = make_holed_cdt<CT>(false);
  EXPECT_THROW(CGAL::lct_optimize_mesh_2(ct, metric, lct::quality_guard(2.)), Invalid_input_error);
}

// ------------------------------------------------------------------------------------------ 7. named parameters
struct Recording_visitor
{
  std::shared_ptr<std::vector<Iteration_info>> log = std::make_shared<std::vector<Iteration_info>>();
  void after_iteration(const Iteration_info& i) const { log->push_back(i); }
};

struct Polygon_result
{
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  CGAL::Mesh_optimization_return_code rc = CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR;
};

template <typename Metric, typename NP>
Polygon_result mesh_square(const Metric& metric, const NP& np)
{
  Polygon_result r;
  r.rc = mesh_polygon_2(unit_square(), metric, r.pts, r.tris, np);
  return r;
}

TEST(Optimizer2_Params, TargetEdgeLengthChangesVertexCount)
{
  const Uniform_metric_field<2> metric(M2::Identity() * 50.);
  const Polygon_result a = mesh_square(metric, lct::target_edge_length(1.));
  const Polygon_result b = mesh_square(metric, lct::target_edge_length(0.5));
  ASSERT_GT(a.pts.size(), 20u);
  const double ratio = double(b.pts.size()) / double(a.pts.size());
  EXPECT_GT(ratio, 2.5);
  EXPECT_LT(ratio, 6.);
  EXPECT_TRUE(array_mesh_is_valid(b.pts, b.tris, 1., 1));
}

TEST(Optimizer2_Params, EdgeLengthRatioChangesResult)
{
  const Uniform_metric_field<2> metric(M2::Identity() * 100.);
  const Polygon_result tight = mesh_square(metric, lct::edge_length_ratio(1.2));
  const Polygon_result loose = mesh_square(metric, lct::edge_length_ratio(3.));
  EXPECT_NE(tight.pts.size(), loose.pts.size());
  // the loose bound keeps edges in [L/3, 3L]; the tight one gives a narrower spread
  auto spread = [&](const Polygon_result& r, double beta, double& frac) {
    std::vector<double> l;
    for(const auto& t : r.tris)
      for(int k = 0; k < 3; ++k) l.push_back(std::sqrt(100.) * (r.pts[t[k]] - r.pts[t[(k + 1) % 3]]).norm());
    frac = double(std::count_if(l.begin(), l.end(), [&](double x) { return x >= 1 / beta && x <= beta; })) / l.size();
    std::sort(l.begin(), l.end());
    return l[l.size() * 95 / 100] / l[l.size() * 5 / 100];
  };
  double ft, fl;
  const double st = spread(tight, 1.2, ft), sl = spread(loose, 3., fl);
  EXPECT_GT(fl, 0.99);
  EXPECT_LT(st, sl);
}

TEST(Optimizer2_Params, RelaxationOnlyKeepsVertexCount)
{
  const Grid g = make_grid(6, 0.3, 71);
  const Uniform_metric_field<2> metric(M2::Identity() * 400.); // needs refinement
  std::vector<P2> pts = g.pts;
  std::vector<std::array<int, 3>> tris = g.tris;
  optimize_triangle_mesh_2(pts, tris, {}, metric, lct::relaxation_only(true));
  EXPECT_EQ(pts.size(), g.pts.size());
  pts = g.pts;
  tris = g.tris;
  optimize_triangle_mesh_2(pts, tris, {}, metric, lct::relaxation_only(false).number_of_iterations(2));
  EXPECT_GT(pts.size(), g.pts.size());
}

TEST(Optimizer2_Params, QualityGuardChangesResult)
{
  const Grid g = make_grid(10, 0.35, 72);
  std::mt19937 rng(72);
  const Rotating_metric metric = random_metric(rng, 100.);
  double q_initial = 1;
  for(const auto& t : g.tris) {
    const Simplex_points<2> P = {{g.pts[t[0]], g.pts[t[1]], g.pts[t[2]]}};
    q_initial = std::min(q_initial, triangle_quality(P, (metric(P[0]) + metric(P[1]) + metric(P[2])) / 3.));
  }
  std::vector<std::vector<P2>> results;
  for(double guard : {0., 1.}) {
    std::vector<P2> pts = g.pts;
    std::vector<std::array<int, 3>> tris = g.tris;
    optimize_triangle_mesh_2(pts, tris, {}, metric, lct::relaxation_only(true).quality_guard(guard));
    const Quality_report_2 r = compute_quality_report_2(pts, tris, metric);
    if(guard == 1.) { EXPECT_GE(r.xi.min, q_initial - 1e-12) << "guard 1: the worst quality never drops"; }
    results.push_back(pts);
  }
  double diff = 0;
  for(std::size_t i = 0; i < results[0].size(); ++i) diff = std::max(diff, (results[0][i] - results[1][i]).norm());
  EXPECT_GT(diff, 1e-6);
}

TEST(Optimizer2_Params, NumberOfVerticesLandsNearTarget)
{
  const Uniform_metric_field<2> uniform(M2::Identity());
  for(std::size_t target : {150u, 400u}) {
    const Polygon_result r = mesh_square(uniform, lct::number_of_vertices(target));
    EXPECT_NEAR(double(r.pts.size()), double(target), 0.05 * target) << "uniform, target " << target;
    EXPECT_TRUE(array_mesh_is_valid(r.pts, r.tris, 1., 1));
  }
  std::mt19937 rng(73);
  const Rotating_metric metric = random_metric(rng, 1.);
  const Polygon_result r = mesh_square(metric, lct::number_of_vertices(std::size_t(300)));
  EXPECT_NEAR(double(r.pts.size()), 300., 15.) << "anisotropic";
  // optimize_triangle_mesh_2 too
  const Grid g = make_grid(5, 0.2, 73);
  std::vector<P2> pts = g.pts;
  std::vector<std::array<int, 3>> tris = g.tris;
  optimize_triangle_mesh_2(pts, tris, {}, uniform, lct::number_of_vertices(std::size_t(250)));
  EXPECT_NEAR(double(pts.size()), 250., 12.5);
}

TEST(Optimizer2_Params, IterationAndTimeLimits)
{
  const Uniform_metric_field<2> metric(M2::Identity() * 300.);
  EXPECT_EQ(mesh_square(metric, lct::number_of_iterations(1)).rc, CGAL::MAX_ITERATION_NUMBER_REACHED);
  EXPECT_EQ(mesh_square(metric, lct::max_iteration_number(1)).rc, CGAL::MAX_ITERATION_NUMBER_REACHED);
  EXPECT_EQ(mesh_square(metric, lct::maximum_running_time(1e-6)).rc, CGAL::TIME_LIMIT_REACHED);
  EXPECT_EQ(mesh_square(metric, lct::time_limit(1e-6)).rc, CGAL::TIME_LIMIT_REACHED);
  const auto full = mesh_square(metric, lct::default_values()).rc;
  EXPECT_TRUE(full == CGAL::CONVERGENCE_REACHED || full == CGAL::ALL_VERTICES_FROZEN) << full;
  // freezing: a huge freeze bound freezes everything after one sweep
  const Grid g = make_grid(8, 0.3, 74);
  std::vector<P2> pts = g.pts;
  std::vector<std::array<int, 3>> tris = g.tris;
  const Uniform_metric_field<2> aniso(anisotropic(100., 10., 0.5));
  EXPECT_EQ(optimize_triangle_mesh_2(pts, tris, {}, aniso, lct::relaxation_only(true).freeze_bound(1e9)),
            CGAL::ALL_VERTICES_FROZEN);
  pts = g.pts;
  tris = g.tris;
  EXPECT_NE(optimize_triangle_mesh_2(pts, tris, {}, aniso, lct::relaxation_only(true).freeze_bound(1e9).do_freeze(false)),
            CGAL::ALL_VERTICES_FROZEN);
}

// the last iteration's counts against the output: the worst-element pass after the loop may
// collapse a few edges (each removes one vertex and one or two triangles), never split
template <typename Log>
void expect_counts_after_worst_element_pass(const Log& log, const Polygon_result& r)
{
  const std::size_t v = log.back().vertices, t = log.back().triangles;
  ASSERT_GE(v, r.pts.size());
  EXPECT_LE(v, r.pts.size() + 10);
  EXPECT_GE(t, r.tris.size() + (v - r.pts.size()));
  EXPECT_LE(t, r.tris.size() + 2 * (v - r.pts.size()));
}

TEST(Optimizer2_Params, VisitorCalledOncePerOuterIteration)
{
  const Uniform_metric_field<2> metric(M2::Identity() * 150.);
  {
    Recording_visitor vis;
    const Polygon_result r = mesh_square(metric, lct::number_of_iterations(3).visitor(vis));
    ASSERT_EQ(vis.log->size(), 3u);
    for(int k = 0; k < 3; ++k) EXPECT_EQ((*vis.log)[k].iteration, k + 1);
    expect_counts_after_worst_element_pass(*vis.log, r);
    EXPECT_GT((*vis.log)[0].splits, 0u);
    EXPECT_GT(vis.log->back().energy, 0.);
  }
  {
    Recording_visitor vis;
    const Polygon_result r = mesh_square(metric, lct::visitor(vis));
    ASSERT_FALSE(vis.log->empty());
    for(std::size_t k = 0; k < vis.log->size(); ++k) EXPECT_EQ((*vis.log)[k].iteration, int(k + 1));
    expect_counts_after_worst_element_pass(*vis.log, r);
    for(std::size_t k = 1; k < vis.log->size(); ++k) EXPECT_GE((*vis.log)[k].seconds, (*vis.log)[k - 1].seconds);
  }
  {
    // the count equals the optimizer's outer iterations
    Triangle_mesh_2 m;
    build_mesh_from_polygon(unit_square(), metric, 1., m);
    Optimizer_options o;
    int calls = 0;
    o.visitor = [&](const Iteration_info&) { ++calls; };
    Optimizer_statistics st;
    run_optimizer(m, metric, o, 0, &st);
    EXPECT_EQ(calls, st.outer_iterations);
    EXPECT_GT(calls, 1);
  }
}

TEST(Optimizer2_Params, ConvergenceAndFlipAreaFloorChangeBehaviour)
{
  const Grid g = make_grid(8, 0.35, 75);
  const Uniform_metric_field<2> metric(anisotropic(200., 20., 0.8));
  auto run = [&](const auto& np, std::vector<P2>& pts, std::shared_ptr<std::vector<Iteration_info>>& log) {
    Recording_visitor vis;
    log = vis.log;
    pts = g.pts;
    std::vector<std::array<int, 3>> tris = g.tris;
    return optimize_triangle_mesh_2(pts, tris, {}, metric, np.visitor(vis));
  };
  std::vector<P2> p_def, p_conv, p_floor;
  std::shared_ptr<std::vector<Iteration_info>> l_def, l_conv, l_floor;
  run(lct::relaxation_only(true), p_def, l_def);
  const auto rc_conv = run(lct::relaxation_only(true).convergence(1e9), p_conv, l_conv);
  run(lct::relaxation_only(true).flip_area_floor(1.), p_floor, l_floor);
  auto total = [](const std::vector<Iteration_info>& l, std::size_t Iteration_info::*f) {
    std::size_t s = 0;
    for(const auto& i : l) s += i.*f;
    return s;
  };
  // a huge convergence threshold stops after the first sweep
  EXPECT_EQ(rc_conv, CGAL::CONVERGENCE_REACHED);
  EXPECT_LT(total(*l_conv, &Iteration_info::moves), total(*l_def, &Iteration_info::moves));
  double diff = 0;
  for(std::size_t i = 0; i < p_def.size(); ++i) diff = std::max(diff, (p_def[i] - p_conv[i]).norm());
  EXPECT_GT(diff, 1e-9);
  // a flip floor of the whole bounding box forbids every flip
  EXPECT_GT(total(*l_def, &Iteration_info::flips), 0u);
  EXPECT_EQ(total(*l_floor, &Iteration_info::flips), 0u);
}

TEST(Optimizer2_Params, MinQualityTargetRaisesWorstQuality)
{
  std::mt19937 rng(76);
  const Rotating_metric metric = random_metric(rng, 150.);
  const Polygon_result off = mesh_square(metric, lct::min_quality_target(0.));
  const Polygon_result on = mesh_square(metric, lct::min_quality_target(0.95));
  const Quality_report_2 roff = compute_quality_report_2(off.pts, off.tris, metric);
  const Quality_report_2 ron = compute_quality_report_2(on.pts, on.tris, metric);
  // the post-pass moves vertices, flips and collapses (never splits): at most the vertex count,
  // worst quality not lower
  EXPECT_LE(on.pts.size(), off.pts.size());
  EXPECT_GE(on.pts.size() + 20, off.pts.size());
  EXPECT_GE(ron.xi.min, roff.xi.min - 1e-12);
  EXPECT_LT(roff.xi.min, 0.95);
  bool differ = off.tris != on.tris;
  for(std::size_t i = 0; i < std::min(off.pts.size(), on.pts.size()); ++i) differ = differ || off.pts[i] != on.pts[i];
  EXPECT_TRUE(differ) << "min_quality_target had no effect";
  EXPECT_TRUE(array_mesh_is_valid(on.pts, on.tris, 1., 1));
}

TEST(Optimizer2_Params, ValenceFlipToleranceChangesResult)
{
  const Grid g = make_grid(10, 0.35, 77);
  const Uniform_metric_field<2> metric(anisotropic(300., 30., 0.6));
  std::vector<std::vector<std::array<int, 3>>> results;
  for(double tol : {-1., 1.}) {
    std::vector<P2> pts = g.pts;
    std::vector<std::array<int, 3>> tris = g.tris;
    Recording_visitor vis;
    optimize_triangle_mesh_2(pts, tris, {}, metric,
                             lct::relaxation_only(true).valence_flip_tolerance(tol).min_quality_target(0.).visitor(vis));
    EXPECT_TRUE(array_mesh_is_valid(pts, tris, 1., 1));
    results.push_back(tris);
  }
  EXPECT_NE(results[0], results[1]);
}

// number_of_threads >= 2, the parallel schedule (issue 15, item 3): the same mesh on any thread
// count (here: the pool's threads, and the same schedule with TBB held to one thread), the same
// mesh twice, a valid mesh, and the quality of the sequential schedule
TEST(Optimizer2_Threads, ParallelScheduleGivesOneMeshOnAnyThreadCount)
{
  // a graded anisotropic metric (a front along a circle) on the unit square: some 6000 vertices,
  // so that the sweeps have blocks to share
  const auto metric = make_functor_metric_field<2>([](const P2& p) -> M2 {
    const double r = (p - P2(0.5, 0.5)).norm(), d = r - 0.3;
    const P2 n = r > 1e-12 ? P2((p - P2(0.5, 0.5)) / r) : P2(1, 0);
    const double h_n = 0.004 + 0.05 * std::abs(d), h_t = 0.03;
    return M2(n * n.transpose() / (h_n * h_n) + (M2::Identity() - n * n.transpose()) / (h_t * h_t));
  });
  auto run = [&](int threads) {
    Polygon_result r = mesh_square(metric, lct::number_of_threads(threads));
    return r;
  };
  const Polygon_result seq = run(1), a = run(2), b = run(2);
  ASSERT_GT(a.pts.size(), 3000u) << "the case is too small to share blocks between threads";
  EXPECT_EQ(a.pts, b.pts) << "two runs with 2 threads gave different meshes";
  EXPECT_EQ(a.tris, b.tris);
#ifdef CGAL_LINKED_WITH_TBB
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const Polygon_result c = run(2);
    EXPECT_EQ(a.pts, c.pts) << "the parallel schedule on one thread gave another mesh";
    EXPECT_EQ(a.tris, c.tris);
  }
#endif
  for(const auto& t : a.tris)
    EXPECT_GT(CGAL::LCT::internal::signed_volume<2>({{a.pts[t[0]], a.pts[t[1]], a.pts[t[2]]}}), 0.);
  const Quality_report_2 qs = compute_quality_report_2(seq.pts, seq.tris, metric);
  const Quality_report_2 qa = compute_quality_report_2(a.pts, a.tris, metric);
  EXPECT_NEAR(double(a.pts.size()), double(seq.pts.size()), 0.03 * double(seq.pts.size()));
  EXPECT_GE(qa.xi.avg, qs.xi.avg - 0.01);
  EXPECT_GE(qa.xi.min, std::min(0.5, qs.xi.min - 0.1));
  EXPECT_GE(qa.theta.min, std::min(25., qs.theta.min - 5.));
}

TEST(Optimizer2_Params, PaperModeRunNeverRaisesEnergy)
{
  // without the departures (valence flips, worst-element pass) run() is the paper's descent:
  // relaxation + energy flips, the energy can only go down
  for(unsigned seed : {78u, 79u}) {
    const Grid g = make_grid(10, 0.35, seed);
    std::mt19937 rng(seed);
    const Rotating_metric metric = random_metric(rng, 100.);
    const double e0 = compute_quality_report_2(g.pts, g.tris, metric).lct_energy;
    std::vector<P2> pts = g.pts;
    std::vector<std::array<int, 3>> tris = g.tris;
    Recording_visitor vis;
    optimize_triangle_mesh_2(pts, tris, {}, metric,
                             lct::relaxation_only(true).valence_flip_tolerance(-1.).min_quality_target(0.).visitor(vis));
    const double e1 = compute_quality_report_2(pts, tris, metric).lct_energy;
    EXPECT_LT(e1, e0);
    for(std::size_t k = 1; k < vis.log->size(); ++k)
      EXPECT_LE((*vis.log)[k].energy, (*vis.log)[k - 1].energy * (1 + 1e-14)) << "iteration " << k + 1;
    EXPECT_LE(e1, vis.log->back().energy * (1 + 1e-12));
  }
}

} // namespace

// the manual's table of defaults (NamedParameters.txt) states the values of internal/defaults.h
TEST(Defaults, ManualTableMatchesHeader)
{
  namespace d = CGAL::LCT::internal::defaults;
  const std::string path = std::string(LCT_DATA_DIR) + "/../doc/LCT_mesh_optimization/NamedParameters.txt";
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path;
  // parameter -> (2D and surfaces, volumes); NaN: blank in the table
  const double none = std::numeric_limits<double>::quiet_NaN();
  const std::map<std::string, std::pair<double, double>> expected = {
    {"convergence", {d::convergence_ratio, none}},
    {"freeze_bound", {d::vertex_freeze_bound, none}},
    {"target_edge_length", {d::target_edge_length, d::volume_target_edge_length}},
    {"edge_length_ratio", {d::edge_length_ratio, d::volume_edge_length_ratio}},
    {"quality_guard", {d::quality_guard, d::volume_quality_guard}},
    {"flip_area_floor", {d::flip_area_floor, none}},
    {"valence_flip_tolerance", {d::valence_flip_tolerance, none}},
    {"min_quality_target", {d::min_quality_target, none}},
    {"time_limit", {d::maximum_running_time, none}},
    {"max_iteration_number", {double(d::number_of_iterations), none}},
    {"geometric_tolerance", {d::surface_geometric_tolerance, d::volume_geometric_tolerance}},
    {"feature_angle", {d::feature_angle, d::feature_angle}},
    {"sliver_bound", {none, d::sliver_bound}},
    {"maximum_number_of_vertices", {double(d::maximum_number_of_vertices), double(d::volume_maximum_number_of_vertices)}},
    {"number_of_threads", {double(d::number_of_threads), none}},
  };
  auto cell = [](const std::string& s) {
    const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  auto same = [](const std::string& text, double v) {
    if(std::isnan(v)) return text.empty();
    return !text.empty() && std::abs(std::stod(text) - v) <= 1e-12 * std::max(1., std::abs(v));
  };
  std::set<std::string> seen;
  std::string line;
  while(std::getline(in, line)) {
    if(line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string c;
    while(std::getline(ss, c, '|')) cells.push_back(cell(c));
    if(cells.size() < 3) continue;
    const std::string name = cells[0].substr(1, cells[0].size() - 2);
    const auto it = expected.find(name);
    if(it == expected.end()) continue;
    seen.insert(name);
    EXPECT_TRUE(same(cells[1], it->second.first)) << name << ": manual says '" << cells[1] << "', defaults.h " << it->second.first;
    EXPECT_TRUE(same(cells[2], it->second.second)) << name << " (volumes): manual says '" << cells[2] << "', defaults.h "
                                                   << it->second.second;
  }
  EXPECT_EQ(seen.size(), expected.size()) << "rows missing from the manual's table of defaults";
  // the option structures use the same table
  const CGAL::LCT::internal::Optimizer_options o;
  EXPECT_EQ(o.edge_length_ratio, d::edge_length_ratio);
  EXPECT_EQ(o.quality_guard, d::quality_guard);
  const CGAL::LCT::internal::Optimizer_options onp = CGAL::LCT::internal::options_from_np(CGAL::parameters::default_values());
  EXPECT_EQ(onp.convergence, d::convergence_ratio);
  EXPECT_EQ(onp.worst_element_target, d::min_quality_target);
}

// ---------------------------------------------------------------------------------------------
// Hostile metrics (issue 16, item 6): a vertex count beyond maximum_number_of_vertices is refused
// before allocation, the split pass stops at the bound, and the time limit is honoured with the
// worst-element pass still run

namespace {
std::string thrown_by(const std::function<void()>& f)
{
  try {
    f();
  } catch(const CGAL::LCT::Invalid_input_error& e) {
    return e.what();
  }
  return "no error";
}
} // namespace

TEST(HostileMetric_2, VertexCountAboveTheBoundIsRefusedBeforeAllocation)
{
  const Loops square{{P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}};
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  CGAL::Real_timer timer;
  timer.start();
  // about 1e12 vertices: refused from the estimate on the triangulation of the corners, before the boundary is split
  std::string e = thrown_by([&] { mesh_polygon_2(square, Uniform_metric_field<2>(M2::Identity() * 1e12), pts, tris); });
  EXPECT_NE(e.find("the metric asks for about 1.15e+12 vertices over the domain, more than maximum_number_of_vertices (20000000)"),
            std::string::npos) << e;
  e = thrown_by([&] { mesh_polygon_2(square, Uniform_metric_field<2>(M2::Identity() * 1e150), pts, tris); });
  EXPECT_NE(e.find("the metric asks for about 1.15e+150 vertices"), std::string::npos) << e;
  // a metric the interior estimate misses, huge in a thin band along the boundary: the boundary
  // split is refused (it rounded 1e10 pieces to an int, undefined behaviour, before)
  const auto band = make_functor_metric_field<2>([](const P2& x) -> M2 { return M2::Identity() * (x.x() < 1e-9 ? 1e20 : 1.); });
  e = thrown_by([&] { mesh_polygon_2(square, band, pts, tris); });
  EXPECT_NE(e.find("vertices on the boundary (maximum_number_of_vertices)"), std::string::npos) << e;
  EXPECT_LT(timer.time(), 5.); // refused, not attempted
  // a user bound
  e = thrown_by([&] { mesh_polygon_2(square, Uniform_metric_field<2>(M2::Identity() * 1e4), pts, tris, lct::maximum_number_of_vertices(1000)); });
  EXPECT_NE(e.find("the metric asks for about 1.15e+04 vertices"), std::string::npos) << e;
  e = thrown_by([&] { mesh_polygon_2(square, Uniform_metric_field<2>(M2::Identity() * 1e2), pts, tris,
                                     lct::maximum_number_of_vertices(1000).number_of_vertices(5000)); });
  EXPECT_NE(e.find("number_of_vertices 5000 is above maximum_number_of_vertices 1000"), std::string::npos) << e;
  // below the bound: a mesh
  mesh_polygon_2(square, Uniform_metric_field<2>(M2::Identity() * 1e3), pts, tris, lct::maximum_number_of_vertices(2000));
  EXPECT_TRUE(array_mesh_is_valid(pts, tris, 1., 1));
}

TEST(HostileMetric_2, SplitPassStopsAtTheBound)
{
  // the entry points refuse a metric whose estimate is above the bound; the estimate can miss
  // what varies inside the input's elements, and then the split pass is what stops the count:
  // the driver itself (no estimate) on a metric asking for ~1e5 vertices, bound 3000
  Grid g = make_grid(4, 0., 1);
  const Uniform_metric_field<2> metric(M2::Identity() * 1e5);
  Triangle_mesh_2 mesh;
  build_mesh_from_triangles(g.pts, g.tris, {}, mesh);
  const Optimizer_options o = options_from_np(lct::maximum_number_of_vertices(3000).number_of_iterations(30));
  Optimizer_2<Uniform_metric_field<2>> opt(mesh, metric, o);
  opt.run();
  EXPECT_TRUE(opt.statistics().vertex_bound_reached);
  EXPECT_LE(mesh.number_of_vertices(), 3000u);
  EXPECT_GT(mesh.number_of_vertices(), 2000u);
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  export_mesh(mesh, pts, tris, nullptr);
  EXPECT_TRUE(array_mesh_is_valid(pts, tris, 1., 1));
}

TEST(HostileMetric_2, TimeLimitIsHonouredAndEndsWithTheWorstElementPass)
{
  // ~1e5 vertices asked of the unit square, anisotropy 1e3 (about 3 s in Release), in 1 s: the
  // optimiser stops within 10% of the limit (the worst-element pass included)
  const Loops square{{P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}};
  const auto metric = make_functor_metric_field<2>([](const P2& x) -> M2 {
    const Eigen::Rotation2Dd R(3. * x.x());
    return R.toRotationMatrix() * Eigen::Vector2d(3e6, 3e3).asDiagonal() * R.toRotationMatrix().transpose();
  });
  Triangle_mesh_2 mesh;
  const Optimizer_options o = options_from_np(lct::time_limit(1.0));
  build_initial_polygon_mesh(square, metric, 1., 0, mesh, o.max_vertices);
  Optimizer_2<std::decay_t<decltype(metric)>> opt(mesh, metric, o);
  const auto rc = opt.run();
  std::printf("time limit 1 s: %.3f s, %zu vertices\n", opt.statistics().seconds, mesh.number_of_vertices());
  EXPECT_EQ(rc, CGAL::TIME_LIMIT_REACHED);
#if defined(LCT_TEST_UNDER_ASAN)
  // under the sanitizers (about 12 times slower) an operation between two checks of the clock
  // lasts longer; measured 1.25 s on 2 busy cores
  EXPECT_LE(opt.statistics().seconds, 1.35);
#else
  EXPECT_LE(opt.statistics().seconds, 1.1);
#endif
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  export_mesh(mesh, pts, tris, nullptr);
  EXPECT_TRUE(array_mesh_is_valid(pts, tris, 1., 1));
}

TEST(HostileMetric_2, TimeLimitBoundsTheWholeCallWithALongBoundary)
{
  // diag(2.5e9, 1) on the unit square: 50 000 boundary points on each horizontal side. Before,
  // their insertion into the constrained Delaunay triangulation alone took about 80 s (327 s
  // with twice as many points) whatever the time limit; now it is spatially sorted, and its time
  // counts against maximum_running_time
  const Loops square{{P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1)}};
  const Uniform_metric_field<2> metric((M2() << 2.5e9, 0, 0, 1).finished());
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  CGAL::Real_timer t;
  t.start();
  const auto rc = mesh_polygon_2(square, metric, pts, tris, lct::maximum_running_time(0.5));
  const double elapsed = t.time();
  std::printf("time limit 0.5 s with 100 000 boundary points: %.3f s, %zu vertices\n", elapsed, pts.size());
  EXPECT_EQ(rc, CGAL::TIME_LIMIT_REACHED);
  EXPECT_GE(pts.size(), 100000u);
#if !defined(LCT_TEST_UNDER_ASAN)
  EXPECT_LE(elapsed, 0.5 * 1.1 + 0.15); // the limit, and the copy of the result out
#endif
  EXPECT_TRUE(array_mesh_is_valid(pts, tris, 1., 1));
}

namespace {
/// the fuzzer's star polygon: corners at angles `ang` and radii `r` around (0.5, 0.5)
Loops star_polygon(const std::vector<double>& ang, const std::vector<double>& r)
{
  Loops l(1);
  for(std::size_t i = 0; i < ang.size(); ++i)
    l[0].push_back(P2(0.5 + r[i] * std::cos(ang[i]), 0.5 + r[i] * std::sin(ang[i])));
  return l;
}
} // namespace

TEST(HostileMetric_2, ZeroWidthSpikesAndGapsAreRefused)
{
  // regression of the optimize_2 fuzz finding (corpus/optimize_2/zero-width-spike): three corners
  // of a star polygon on one ray, at radii 0.31, 0.42 and 0.055, so the boundary runs out to
  // corner 4 and back along the same line. The exact predicates do not see the fold (the corners
  // are collinear only up to rounding); the output kept a triangle of area 0.0 there.
  const std::vector<double> ang{0.3, 0.9, 1.5, 2.0, 2.0, 2.0, 2.9, 3.6, 4.3, 5.0, 5.7};
  const std::vector<double> rad{0.4, 0.3, 0.45, 0.31, 0.42, 0.055, 0.35, 0.4, 0.3, 0.45, 0.38};
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  const Uniform_metric_field<2> metric(M2::Identity() * 400.);
  std::string e = thrown_by([&] { mesh_polygon_2(star_polygon(ang, rad), metric, pts, tris); });
  EXPECT_NE(e.find("degenerate boundary: loop 0 folds back at vertex 4"), std::string::npos) << e;
  // a hole a hair (1e-12) away from the outer boundary: a gap of zero width
  Loops gap = unit_square();
  gap.push_back({P2(0.3, 1e-12), P2(0.5, 0.4), P2(0.7, 0.4)});
  e = thrown_by([&] { mesh_polygon_2(gap, metric, pts, tris); });
  // (segment 0 or 2 of the hole: both end at the corner near the outer boundary)
  EXPECT_NE(e.find("degenerate boundary: segment 0 of loop 0 and segment "), std::string::npos) << e;
  EXPECT_NE(e.find(" of loop 1 are 1e-12 apart, a gap of zero width"), std::string::npos) << e;
  // a narrow spike that is not degenerate (1e-3 rad wide), and a hole 1e-4 from the boundary: meshed
  std::vector<double> ang2 = ang;
  ang2[4] += 1e-3;
  ang2[5] += 2e-3;
  const Loops spike = star_polygon(ang2, rad);
  mesh_polygon_2(spike, metric, pts, tris);
  EXPECT_TRUE(array_mesh_is_valid(pts, tris, std::abs(loop_area(spike[0])), 1));
  gap[1][0] = P2(0.3, 1e-4);
  mesh_polygon_2(gap, metric, pts, tris);
  EXPECT_TRUE(array_mesh_is_valid(pts, tris, 1. - std::abs(loop_area(gap[1])), 0));
}
