// Volume pipeline (issue #3): the working tetrahedral mesh, its flips (2-3, 3-2, 4-4, boundary
// 2-2), split/collapse, the relaxation with boundary sliding, the TetGen pipeline and the tool.
// Property tests: energy never increases, nothing inverts, the mesh stays conforming with its
// boundary faces bookkept, boundary vertices stay on the boundary, bad input gives clear errors.
#include <CGAL/LCT/mesh_volume_3.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <CGAL/LCT/IO/Medit.h>
#include <gtest/gtest.h>
#include "lct_test_tools.h"
#include "test_meshes.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sys/wait.h>
#include <unordered_map>

namespace {
typedef Eigen::Vector3d P3;
typedef Eigen::Matrix3d M3;
typedef std::array<int, 4> Tet;
using CGAL::LCT::internal::signed_volume;
using CGAL::LCT::internal::Tet_mesh_3;
using CGAL::LCT::internal::Volume_boundary_3;
using CGAL::LCT::Invalid_input_error;

struct Tet_grid
{
  std::vector<P3> pts;
  std::vector<Tet> tets;
};

// n^3 cubes of the unit box, each split into the 6 Kuhn tetrahedra; interior vertices jittered
Tet_grid kuhn_grid(int n, double jitter, unsigned seed)
{
  Tet_grid g;
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = 1. / n;
  for(int k = 0; k <= n; ++k)
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i) {
        P3 p(i * h, j * h, k * h);
        const bool interior = i > 0 && j > 0 && k > 0 && i < n && j < n && k < n;
        if(interior) p += jitter * h * lct_test::random_vector<3>(u, rng);
        g.pts.push_back(p);
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int k = 0; k < n; ++k)
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
        for(const auto& pm : perms) {
          int c[3] = {i, j, k};
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for(int s = 0; s < 3; ++s) {
            c[pm[s]]++;
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          if(signed_volume<3>({{g.pts[t[0]], g.pts[t[1]], g.pts[t[2]], g.pts[t[3]]}}) < 0) std::swap(t[2], t[3]);
          g.tets.push_back(t);
        }
  return g;
}

struct Aniso_metric
{
  double angle, ratio, scale;
  M3 operator()(const P3& p) const
  {
    const double a = angle + 2. * p[0];
    const P3 e = P3(std::cos(a), std::sin(a), 0.3).normalized();
    return scale * (M3::Identity() + (ratio - 1.) * e * e.transpose());
  }
};

typedef CGAL::LCT::internal::Tet_optimizer_3<CGAL::LCT::Uniform_metric_field<3>> Uniform_optimizer;

double mesh_volume(const Tet_mesh_3& m)
{
  double v = 0.;
  for(int t = 0; t < int(m.tet.size()); ++t)
    if(m.alive[t]) v += m.volume(m.tet[t]);
  return v;
}

// conforming (no face in more than two tets), positively oriented, and the bookkept boundary faces
// are exactly the faces of one tetrahedron; every boundary vertex on its patch or curve
void expect_valid(const Tet_mesh_3& m, const Volume_boundary_3& b)
{
  std::vector<P3> pts;
  std::vector<Tet> tets;
  m.export_arrays(pts, tets);
  for(const Tet& t : tets) ASSERT_GT(signed_volume<3>({{pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]}}), 0.);
  std::map<std::array<int, 3>, int> count;
  for(const Tet& t : tets)
    for(int k = 0; k < 4; ++k) {
      std::array<int, 3> f = {{t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]}};
      std::sort(f.begin(), f.end());
      ASSERT_LE(++count[f], 2) << "non-conforming face";
    }
  std::size_t nb = 0;
  for(const auto& kv : count) nb += kv.second == 1;
  EXPECT_EQ(nb, m.boundary_face.size()) << "boundary bookkeeping";
  std::vector<std::array<int, 3>> faces;
  m.export_arrays(pts, tets, nullptr, &faces);
  EXPECT_EQ(faces.size(), nb);
  for(int v = 0; v < int(m.point.size()); ++v) {
    if(!m.vertex_alive[v] || m.kind[v] == CGAL::LCT::internal::TET_INTERIOR || m.kind[v] == CGAL::LCT::internal::TET_CORNER)
      continue;
    EXPECT_LE(b.distance(m.kind[v], m.ref[v], m.point[v]), 1e-9 * b.diagonal()) << "vertex " << v << " left the boundary";
  }
}
} // namespace

TEST(Volume3_, MeanRatioIsOneForTheRegularTetrahedron)
{
  const CGAL::LCT::internal::Simplex_points<3> p = {{P3(1, 1, 1), P3(1, -1, -1), P3(-1, 1, -1), P3(-1, -1, 1)}};
  const double s = signed_volume<3>(p) > 0 ? 1. : -1.;
  EXPECT_NEAR(s * CGAL::LCT::internal::tetrahedron_mean_ratio(p, M3::Identity()), 1., 1e-12);
  const CGAL::LCT::internal::Simplex_points<3> flat = {{P3(0, 0, 0), P3(1, 0, 0), P3(0, 1, 0), P3(1, 1, 1e-9)}};
  EXPECT_LT(std::abs(CGAL::LCT::internal::tetrahedron_mean_ratio(flat, M3::Identity())), 1e-5);
  EXPECT_NEAR(CGAL::LCT::internal::metric_min_dihedral(p, M3::Identity()), std::acos(1. / 3.) * 180. / M_PI, 1e-9);
}

TEST(Volume3_, BoxBoundaryHasSixPatchesTwelveCurvesEightCorners)
{
  std::vector<P3> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::box_surface(P3(0, 0, 0), P3(1, 2, 3), 3, p, f);
  const Volume_boundary_3 b = CGAL::LCT::internal::build_volume_boundary(p, f, 60.);
  EXPECT_EQ(b.patches.size(), 6u);
  EXPECT_EQ(b.curves.size(), 12u);
  EXPECT_EQ(std::count(b.kind.begin(), b.kind.end(), char(CGAL::LCT::internal::TET_CORNER)), 8);
  // outward orientation: the divergence theorem gives the volume
  double vol = 0.;
  for(const auto& t : f) vol += p[t[0]].dot(p[t[1]].cross(p[t[2]])) / 6.;
  EXPECT_NEAR(vol, 6., 1e-12);
}

TEST(Volume3_, RelaxationNeverRaisesTheEnergyAndKeepsTheBoundary)
{
  for(unsigned seed : {1u, 2u}) {
    SCOPED_TRACE(seed);
    Tet_grid g = kuhn_grid(4, 0.25, seed);
    Volume_boundary_3 b;
    Tet_mesh_3 m = CGAL::LCT::internal::tet_mesh_from_tetrahedra(g.pts, g.tets, {}, 60., b);
    const auto metric = CGAL::LCT::make_functor_metric_field<3>(Aniso_metric{0.3 * seed, 6., 30.});
    CGAL::LCT::internal::Optimizer_options o;
    o.do_freeze = false;
    CGAL::LCT::internal::Tet_optimizer_3<decltype(metric)> opt(m, b, metric, o);
    opt.update_tensors();
    double e = opt.total_energy();
    const double v0 = mesh_volume(m);
    std::vector<P3> corners;
    for(int v = 0; v < int(m.point.size()); ++v) if(m.kind[v] == CGAL::LCT::internal::TET_CORNER) corners.push_back(m.point[v]);
    for(int s = 0; s < 8; ++s) {
      opt.relaxation_sweep();
      const double e2 = opt.total_energy();
      EXPECT_LE(e2, e * (1 + 1e-12));
      e = e2;
      expect_valid(m, b);
    }
    EXPECT_NEAR(mesh_volume(m), v0, 1e-9); // the box stays the box
    std::vector<P3> corners2;
    for(int v = 0; v < int(m.point.size()); ++v) if(m.kind[v] == CGAL::LCT::internal::TET_CORNER) corners2.push_back(m.point[v]);
    EXPECT_EQ(corners, corners2);
    // boundary vertices did move (they slide on the faces and the edges)
    std::size_t moved_boundary = 0;
    for(int v = 0; v < int(m.point.size()); ++v)
      if(m.kind[v] == CGAL::LCT::internal::TET_SURFACE || m.kind[v] == CGAL::LCT::internal::TET_CURVE)
        moved_boundary += (m.point[v] - g.pts[v]).norm() > 1e-6;
    EXPECT_GT(moved_boundary, 10u);
    EXPECT_GT(opt.statistics().accepted_moves, 0u);
  }
}

TEST(Volume3_, EnergyFlipsKeepAValidConformingMesh)
{
  for(unsigned seed : {4u, 5u}) {
    SCOPED_TRACE(seed);
    Tet_grid g = kuhn_grid(5, 0.2, seed);
    Volume_boundary_3 b;
    Tet_mesh_3 m = CGAL::LCT::internal::tet_mesh_from_tetrahedra(g.pts, g.tets, {}, 60., b);
    const auto metric = CGAL::LCT::make_functor_metric_field<3>(Aniso_metric{0.7 * seed, 12., 30.});
    CGAL::LCT::internal::Optimizer_options o;
    CGAL::LCT::internal::Tet_optimizer_3<decltype(metric)> opt(m, b, metric, o);
    opt.update_tensors();
    const double e0 = opt.total_energy(), v0 = mesh_volume(m);
    const std::size_t nf = opt.flip_pass();
    const auto& ts = opt.tet_statistics();
    std::printf("seed %u: %zu flips: %zu 2-3, %zu edge removals, %zu 2-2; energy %.4g -> %.4g\n", seed, nf, ts.flips_23,
                ts.edge_removals, ts.flips_22, e0, opt.total_energy());
    EXPECT_GT(ts.flips_23, 0u);
    EXPECT_GT(ts.edge_removals, 0u);
    EXPECT_GT(ts.flips_22, 0u);
    EXPECT_EQ(nf, ts.flips_23 + ts.edge_removals + ts.flips_22);
    EXPECT_LT(opt.total_energy(), e0);
    EXPECT_NEAR(mesh_volume(m), v0, 1e-12);
    expect_valid(m, b);
  }
}

namespace {
// edge (a, b) = (0, 1) along z with a ring of n points at radius 1 in the plane z = 0
Tet_grid bipyramid(int n, double half_height)
{
  Tet_grid g;
  g.pts = {P3(0, 0, -half_height), P3(0, 0, half_height)};
  for(int i = 0; i < n; ++i) g.pts.push_back(P3(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0.));
  for(int i = 0; i < n; ++i) {
    Tet t = {{0, 1, 2 + i, 2 + (i + 1) % n}};
    if(signed_volume<3>({{g.pts[t[0]], g.pts[t[1]], g.pts[t[2]], g.pts[t[3]]}}) < 0) std::swap(t[2], t[3]);
    g.tets.push_back(t);
  }
  return g;
}
} // namespace

TEST(Volume3_, EdgeRemovalDoes32And44FlipsAndTheInverse23)
{
  const CGAL::LCT::Uniform_metric_field<3> metric(M3::Identity());
  CGAL::LCT::internal::Optimizer_options o;
  o.quality_guard = 0.;
  for(int n : {3, 4, 5}) {
    SCOPED_TRACE(n);
    // a tall bipyramid: the axis edge is long, removing it lowers the energy
    Tet_grid g = bipyramid(n, 3.);
    Volume_boundary_3 b;
    Tet_mesh_3 m = CGAL::LCT::internal::tet_mesh_from_tetrahedra(g.pts, g.tets, {}, 80., b);
    Uniform_optimizer opt(m, b, metric, o);
    opt.update_tensors();
    const double e0 = opt.total_energy(), v0 = mesh_volume(m);
    ASSERT_TRUE(opt.try_edge_removal(0, 1, Uniform_optimizer::ENERGY));
    EXPECT_EQ(m.number_of_tetrahedra(), std::size_t(2 * (n - 2)));
    EXPECT_FALSE(m.edge_exists(0, 1));
    EXPECT_LT(opt.total_energy(), e0);
    EXPECT_NEAR(mesh_volume(m), v0, 1e-12);
    expect_valid(m, b);
    // the boundary faces are unchanged by an interior flip
    EXPECT_EQ(m.boundary_face.size(), std::size_t(2 * n));
  }
  {
    // two tetrahedra on a triangle with close apexes: the 2-3 flip adds the (short) axis edge
    Tet_grid g = bipyramid(3, 0.15);
    Tet_grid two;
    two.pts = g.pts;
    two.tets = {{{2, 3, 4, 1}}, {{2, 4, 3, 0}}};
    for(auto& t : two.tets)
      if(signed_volume<3>({{two.pts[t[0]], two.pts[t[1]], two.pts[t[2]], two.pts[t[3]]}}) < 0) std::swap(t[2], t[3]);
    Volume_boundary_3 b;
    Tet_mesh_3 m = CGAL::LCT::internal::tet_mesh_from_tetrahedra(two.pts, two.tets, {}, 80., b);
    Uniform_optimizer opt(m, b, metric, o);
    opt.update_tensors();
    const double e0 = opt.total_energy();
    bool done = false;
    for(int k = 0; k < 4 && !done; ++k) done = opt.try_flip_23(0, k, Uniform_optimizer::ENERGY);
    ASSERT_TRUE(done);
    EXPECT_EQ(m.number_of_tetrahedra(), 3u);
    EXPECT_TRUE(m.edge_exists(0, 1));
    EXPECT_LT(opt.total_energy(), e0);
    expect_valid(m, b);
  }
}

// The edge removal's programme computes its triangle costs lazily (Ring_triangulation_dp): on
// random non-negative costs (some excluded) it finds the optimum of the eager programme (every
// cost known, the textbook recursion written out here), the same triangulation, and, with a
// bound, reports only optima below it
TEST(Volume3_, LazyRingTriangulationFindsTheEagerOptimum)
{
  using CGAL::LCT::internal::Ring_triangulation_dp;
  const double INF = Ring_triangulation_dp::INF;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0., 1.);
  std::size_t asked = 0, all = 0;
  for(int trial = 0; trial < 3000; ++trial) {
    const int n = 3 + trial % 6;
    const bool sums = trial % 5 != 0;
    double cost[8][8][8];
    for(int i = 0; i < n; ++i)
      for(int k = i + 1; k < n; ++k)
        for(int j = k + 1; j < n; ++j) cost[i][k][j] = U(rng) < 0.15 ? INF : (sums ? U(rng) : U(rng) - 0.5);
    // eager: every triangle's cost, the first best k of each sub-polygon
    double C[8][8];
    int K[8][8];
    for(int len = 1; len < n; ++len)
      for(int i = 0; i + len < n; ++i) {
        const int j = i + len;
        C[i][j] = len == 1 ? (sums ? 0. : -INF) : INF;
        K[i][j] = -1;
        for(int k = i + 1; k < j; ++k) {
          if(cost[i][k][j] == INF || C[i][k] == INF || C[k][j] == INF) continue;
          const double v = sums ? C[i][k] + C[k][j] + cost[i][k][j] : std::max({C[i][k], C[k][j], cost[i][k][j]});
          if(v < C[i][j]) { C[i][j] = v; K[i][j] = k; }
        }
      }
    all += std::size_t(n * (n - 1) * (n - 2) / 6);
    Ring_triangulation_dp dp;
    dp.n = n;
    dp.sum_costs = sums;
    const double bound = trial % 3 == 0 ? INF : C[0][n - 1] + (trial % 2 ? 1e-3 : -1e-3);
    const double best = dp.solve([&](int i, int k, int j) { return cost[i][k][j]; }, bound);
    asked += dp.costs_asked;
    if(C[0][n - 1] < bound) {
      ASSERT_EQ(best, C[0][n - 1]) << "trial " << trial;
      std::vector<std::array<int, 3>> lazy, eager;
      dp.for_each_triangle([&](int i, int k, int j) { lazy.push_back({{i, k, j}}); });
      std::vector<std::pair<int, int>> todo = {{0, n - 1}};
      while(!todo.empty()) {
        const auto ij = todo.back();
        todo.pop_back();
        if(ij.second - ij.first < 2) continue;
        const int k = K[ij.first][ij.second];
        eager.push_back({{ij.first, k, ij.second}});
        todo.push_back({ij.first, k});
        todo.push_back({k, ij.second});
      }
      EXPECT_EQ(lazy, eager) << "trial " << trial;
    } else {
      EXPECT_TRUE(!(best < bound)) << "trial " << trial;
    }
  }
  // the point of it: fewer costs computed
  EXPECT_LT(asked, all);
}

// Across energy passes the flip passes skip what failed while nothing around it has changed
// (the mesh's stamps); a move stamped as the relaxation stamps it makes them try again
TEST(Volume3_, EnergyFlipPassesRetryOnlyWhatChanged)
{
  const CGAL::LCT::Uniform_metric_field<3> metric(M3::Identity());
  CGAL::LCT::internal::Optimizer_options o;
  o.quality_guard = 0.;
  // a flat bipyramid: its short axis edge is the one of lowest energy
  Tet_grid g = bipyramid(4, 0.3);
  Volume_boundary_3 b;
  Tet_mesh_3 m = CGAL::LCT::internal::tet_mesh_from_tetrahedra(g.pts, g.tets, {}, 80., b);
  Uniform_optimizer opt(m, b, metric, o);
  opt.update_tensors();
  EXPECT_EQ(opt.flip_pass(), 0u);
  const std::uint64_t s = ++m.stamp_counter;
  EXPECT_FALSE(m.edge_star_changed_since(0, 1, s));
  // the apexes moved apart without a stamp: the memory still answers "fails"
  m.point[0] = P3(0, 0, -3);
  m.point[1] = P3(0, 0, 3);
  EXPECT_EQ(opt.flip_pass(), 0u);
  EXPECT_TRUE(m.edge_exists(0, 1));
  // stamped (Tet_optimizer_3::relax_vertex stamps every move): the edge is tried and removed
  m.stamp_star(1);
  EXPECT_TRUE(m.edge_star_changed_since(0, 1, s));
  EXPECT_GE(opt.flip_pass(), 1u);
  EXPECT_FALSE(m.edge_exists(0, 1));
  for(int t = 0; t < int(m.tet.size()); ++t)
    if(m.alive[t]) EXPECT_GT(m.volume(m.tet[t]), 0.); // (the moved apexes are off the old boundary: no expect_valid)
  // a ring vertex's stamp counts too (the chords between ring vertices are looked up elsewhere)
  Tet_grid g2 = bipyramid(5, 0.3);
  Tet_mesh_3 m2 = CGAL::LCT::internal::tet_mesh_from_tetrahedra(g2.pts, g2.tets, {}, 80., b);
  const std::uint64_t s2 = ++m2.stamp_counter;
  m2.stamp(4);
  EXPECT_TRUE(m2.edge_star_changed_since(0, 1, s2));
  EXPECT_FALSE(m2.edge_star_changed_since(0, 1, m2.stamp_counter + 1));
}

// The flip passes' memory (Flat_stamp_map) answers as a std::unordered_map would, through
// insertions, overwrites, erasures, clears and growth
TEST(Volume3_, FlatStampMapAnswersAsAnUnorderedMap)
{
  using namespace CGAL::LCT::internal;
  Flat_stamp_map<std::uint64_t, Mixed_uint64_hash> flat;
  Flat_stamp_map<Tet_face_key, Tet_face_hash> faces;
  std::unordered_map<std::uint64_t, std::uint64_t> ref;
  std::mt19937 rng(3);
  // stamps as 32-bit offsets from the base: from 2^40 on
  const std::uint64_t base = std::uint64_t(1) << 40;
  flat.release(base);
  std::uint64_t got = 0;
  for(int step = 0; step < 400000; ++step) {
    const std::uint64_t k = tet_edge_key(int(rng() % 3000), int(rng() % 3000));
    const unsigned op = rng() % 100;
    if(op < 50) {
      flat.set(k, base + std::uint64_t(step));
      ref[k] = base + std::uint64_t(step);
    } else if(op < 75) {
      flat.erase(k);
      ref.erase(k);
    } else if(op == 99 && step % 7 == 0) {
      flat.clear(base);
      ref.clear();
    }
    const auto it = ref.find(k);
    const bool f = flat.find(k, got);
    ASSERT_EQ(f, it != ref.end()) << "step " << step;
    if(f) ASSERT_EQ(got, it->second);
  }
  for(const auto& kv : ref) ASSERT_TRUE(flat.find(kv.first, got) && got == kv.second);
  // retain: only the keys kept stay, the others are gone
  ASSERT_FALSE(ref.empty());
  flat.retain([](std::uint64_t k) { return k % 3 == 0; });
  for(const auto& kv : ref) {
    if(kv.first % 3 == 0) ASSERT_TRUE(flat.find(kv.first, got) && got == kv.second);
    else ASSERT_FALSE(flat.find(kv.first, got));
  }
  // face keys: any vertex order names the same face
  faces.set(Tet_face_key(5, 1, 9), 42);
  ASSERT_TRUE(faces.find(Tet_face_key(9, 5, 1), got) && got == 42);
  EXPECT_FALSE(faces.find(Tet_face_key(5, 1, 8), got));
  faces.erase(Tet_face_key(1, 5, 9));
  EXPECT_FALSE(faces.find(Tet_face_key(5, 1, 9), got));
  // 70 000 epochs: the 16-bit epoch wraps and still empties the table
  for(int e = 0; e < 70000; ++e) {
    faces.clear(0);
    EXPECT_FALSE(faces.find(Tet_face_key(1, 2, 3), got));
    faces.set(Tet_face_key(1, 2, 3), std::uint64_t(e));
  }
}

TEST(Volume3_, Boundary22FlipSwapsTheDiagonalOfACoplanarQuad)
{
  // quad a c b d in the plane z = 0 with the long diagonal ab, apex e above
  Tet_grid g;
  g.pts = {P3(-2, 0, 0), P3(2, 0, 0), P3(0, -0.5, 0), P3(0, 0.5, 0), P3(0, 0, 1)};
  g.tets = {{{0, 1, 2, 4}}, {{0, 1, 3, 4}}};
  for(auto& t : g.tets)
    if(signed_volume<3>({{g.pts[t[0]], g.pts[t[1]], g.pts[t[2]], g.pts[t[3]]}}) < 0) std::swap(t[2], t[3]);
  Volume_boundary_3 b;
  Tet_mesh_3 m = CGAL::LCT::internal::tet_mesh_from_tetrahedra(g.pts, g.tets, {}, 80., b);
  const CGAL::LCT::Uniform_metric_field<3> metric(M3::Identity());
  CGAL::LCT::internal::Optimizer_options o;
  o.quality_guard = 0.;
  Uniform_optimizer opt(m, b, metric, o);
  opt.update_tensors();
  const double e0 = opt.total_energy();
  ASSERT_EQ(m.face_patch(0, 1, 2), m.face_patch(0, 1, 3));
  ASSERT_TRUE(opt.try_edge_removal(0, 1, Uniform_optimizer::ENERGY));
  EXPECT_EQ(opt.tet_statistics().flips_22, 1u);
  EXPECT_FALSE(m.edge_exists(0, 1));
  EXPECT_TRUE(m.edge_exists(2, 3));
  EXPECT_GE(m.face_patch(0, 2, 3), 0);
  EXPECT_GE(m.face_patch(1, 2, 3), 0);
  EXPECT_LT(opt.total_energy(), e0);
  expect_valid(m, b);
  // a non-coplanar pair of boundary faces is never flipped: lift d out of the plane
  Tet_grid h = g;
  h.pts[3] = P3(0, 0.5, 0.4);
  Volume_boundary_3 b2;
  Tet_mesh_3 m2 = CGAL::LCT::internal::tet_mesh_from_tetrahedra(h.pts, h.tets, {}, 10., b2);
  Uniform_optimizer opt2(m2, b2, metric, o);
  opt2.update_tensors();
  EXPECT_FALSE(opt2.try_edge_removal(0, 1, Uniform_optimizer::ENERGY));
}

TEST(Volume3_, SplitsAndCollapsesKeepTheMeshAndItsBoundaryBookkeeping)
{
  Tet_grid g = kuhn_grid(4, 0.2, 3);
  Volume_boundary_3 b;
  Tet_mesh_3 m = CGAL::LCT::internal::tet_mesh_from_tetrahedra(g.pts, g.tets, {}, 60., b);
  const CGAL::LCT::Uniform_metric_field<3> metric(M3::Identity() * 100.); // edges of 0.1: split
  CGAL::LCT::internal::Optimizer_options o;
  Uniform_optimizer opt(m, b, metric, o);
  opt.update_tensors();
  const double v0 = mesh_volume(m);
  const std::size_t nv0 = m.number_of_vertices();
  const std::size_t ns = opt.split_pass();
  EXPECT_GT(ns, 100u);
  EXPECT_EQ(m.number_of_vertices(), nv0 + ns);
  expect_valid(m, b);
  EXPECT_NEAR(mesh_volume(m), v0, 1e-12);
  // a coarser metric: collapses, on the boundary too
  const CGAL::LCT::Uniform_metric_field<3> coarse(M3::Identity() * 4.);
  Uniform_optimizer opt2(m, b, coarse, o);
  opt2.update_tensors();
  const std::size_t n1 = m.number_of_vertices();
  const std::size_t nc = opt2.collapse_pass();
  EXPECT_GT(nc, 50u);
  EXPECT_EQ(m.number_of_vertices(), n1 - nc);
  expect_valid(m, b);
  EXPECT_NEAR(mesh_volume(m), v0, 1e-9); // boundary collapses stay in the planes of the box
  std::size_t corners = 0;
  for(int v = 0; v < int(m.point.size()); ++v) corners += m.vertex_alive[v] && m.kind[v] == CGAL::LCT::internal::TET_CORNER;
  EXPECT_EQ(corners, 8u);
}

TEST(Volume3_, BoxMeshingFromTetGenFollowsAnAnisotropicMetric)
{
  std::vector<P3> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::box_surface(P3(0, 0, 0), P3(1, 1, 1), 2, p, f);
  const CGAL::LCT::Uniform_metric_field<3> metric(P3(144., 36., 36.).asDiagonal().toDenseMatrix());
  CGAL::LCT::Tetrahedral_mesh_3 out;
  CGAL::LCT::Volume_statistics st;
  const auto rc = CGAL::LCT::mesh_volume_from_surface(p, f, metric, out, CGAL::LCT::parameters::target_edge_length(1.), &st);
  EXPECT_NE(rc, CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR);
  const auto q = CGAL::LCT::compute_quality_report_3(out.points, out.tetrahedra, metric);
  std::printf("box 12x6x6: %zu vertices, %zu tets, dihedral min/avg %.2f/%.2f, rho max/avg %.3f/%.3f, slivers %zu (before %zu)\n",
              q.vertices, q.tetrahedra, q.theta.min, q.theta.avg, q.rho.max, q.rho.avg, q.slivers, st.tetrahedra.slivers_before);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.slivers, 0u);
  EXPECT_GT(q.theta.min, 15.);
  EXPECT_GT(q.theta.avg, 48.);
  EXPECT_LT(q.rho.avg, 0.8);
  EXPECT_NEAR(q.edge_length.avg, 1., 0.1);
  // about (12 * 6 * 6) / (volume of a unit regular tet * 5.5) vertices, plus the boundary layer
  EXPECT_GT(q.vertices, 400u);
  EXPECT_LT(q.vertices, 1100u);
  double vol = 0.;
  for(const auto& t : out.tetrahedra) vol += signed_volume<3>({{out.points[t[0]], out.points[t[1]], out.points[t[2]], out.points[t[3]]}});
  EXPECT_NEAR(vol, 1., 1e-9);
  // boundary faces on the box, every vertex inside it
  for(const auto& x : out.points)
    for(int k = 0; k < 3; ++k) { EXPECT_GE(x[k], -1e-12); EXPECT_LE(x[k], 1 + 1e-12); }
  for(const auto& bf : out.boundary_faces) {
    int on = 0;
    for(int k = 0; k < 3; ++k) {
      bool all0 = true, all1 = true;
      for(int i = 0; i < 3; ++i) { all0 = all0 && std::abs(out.points[bf[i]][k]) < 1e-12; all1 = all1 && std::abs(out.points[bf[i]][k] - 1) < 1e-12; }
      on += all0 || all1;
    }
    EXPECT_EQ(on, 1) << "a boundary face off the box faces";
  }
  // the vertex count is kept under pure relaxation
  CGAL::LCT::Tetrahedral_mesh_3 again = out;
  const std::size_t nv = again.points.size();
  CGAL::LCT::optimize_tetrahedral_mesh(again, metric, CGAL::LCT::parameters::relaxation_only(true).number_of_iterations(3));
  EXPECT_EQ(again.points.size(), nv);
}

// Issue 12, item 2: a closed surface given as a sample of a smooth one (an icosphere). The
// boundary vertices of the result lie on the input triangles, its boundary faces within the
// boundary tolerance of them (the volume is not flattened), and the smooth sample gets no
// invented feature curve or corner.
TEST(Volume3_, SmoothSampleBoundaryStaysOnTheInputSurface)
{
  std::vector<P3> p;
  lct_test::Faces f;
  lct_test::icosphere(3, 1., p, f); // 642 vertices
  const CGAL::LCT::Uniform_metric_field<3> metric(P3(100., 25., 25.).asDiagonal().toDenseMatrix());
  CGAL::LCT::Tetrahedral_mesh_3 out;
  CGAL::LCT::mesh_volume_from_surface(p, f, metric, out);
  const auto q = CGAL::LCT::compute_quality_report_3(out.points, out.tetrahedra, metric);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.slivers, 0u);
  EXPECT_GT(q.theta.avg, 40.);
  const CGAL::LCT::internal::Reference_surface input(p, f);
  P3 lo = p[0], hi = p[0];
  for(const P3& x : p) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  const double diag = (hi - lo).norm();
  std::set<int> bv;
  double d_vertex = 0., d_face = 0.;
  for(const auto& t : out.boundary_faces) {
    for(int k = 0; k < 3; ++k) {
      bv.insert(t[k]);
      const P3& x = out.points[t[k]];
      d_vertex = std::max(d_vertex, (input.project(x) - x).norm());
      const P3 mid = 0.5 * (x + out.points[t[(k + 1) % 3]]);
      d_face = std::max(d_face, (input.project(mid) - mid).norm());
    }
    const P3 c = (out.points[t[0]] + out.points[t[1]] + out.points[t[2]]) / 3.;
    d_face = std::max(d_face, (input.project(c) - c).norm());
  }
  double v_in = 0., v_out = 0., area = 0.;
  for(const auto& t : f) {
    v_in += p[t[0]].dot(p[t[1]].cross(p[t[2]])) / 6.;
    area += 0.5 * (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
  }
  for(const auto& t : out.tetrahedra)
    v_out += signed_volume<3>({{out.points[t[0]], out.points[t[1]], out.points[t[2]], out.points[t[3]]}});
  std::printf("icosphere 642: %zu vertices (%zu on the boundary), dihedral min/avg %.2f/%.2f, boundary vertices "
              "%.2e diag off the input, faces %.2e diag, volume %+.3f%%\n", q.vertices, bv.size(), q.theta.min,
              q.theta.avg, d_vertex / diag, d_face / diag, 100. * (v_out - v_in) / v_in);
  EXPECT_GT(bv.size(), 200u);
  EXPECT_LE(d_vertex, 1e-9 * diag);
  // measured (g++ -O2): 1813 vertices, 581 on the boundary, faces 2.9999e-3 diag (the error
  // control splits beyond the tolerance, every other operation stays within it), volume -1.15%
  // (the metric's 0.2-long tangential edges sag 5e-3 on the unit sphere)
  const double tol = CGAL::LCT::internal::defaults::volume_geometric_tolerance * diag;
  EXPECT_LE(d_face, tol);
  EXPECT_LT(std::abs(v_out - v_in), area * tol); // within the tolerance everywhere
  for(int v : bv) EXPECT_EQ(out.dimensions[v], 2) << "vertex " << v << " of the smooth sample is on a feature";
}

TEST(Volume3_, BadInputGivesClearErrors)
{
  const CGAL::LCT::Uniform_metric_field<3> metric;
  auto expect_error = [&](CGAL::LCT::Tetrahedral_mesh_3 m, const std::string& word) {
    try {
      CGAL::LCT::optimize_tetrahedral_mesh(m, metric);
      ADD_FAILURE() << "no error, expected '" << word << "'";
    } catch(const Invalid_input_error& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  Tet_grid g = kuhn_grid(2, 0., 1);
  CGAL::LCT::Tetrahedral_mesh_3 m;
  m.points = g.pts;
  m.tetrahedra = g.tets;
  auto bad = m;
  std::swap(bad.tetrahedra[0][0], bad.tetrahedra[0][1]);
  expect_error(bad, "inverted");
  bad = m;
  bad.tetrahedra[3][2] = 1000;
  expect_error(bad, "out of range");
  bad = m;
  bad.tetrahedra.clear();
  expect_error(bad, "empty");
  bad = m;
  bad.points[5][1] = std::nan("");
  expect_error(bad, "non-finite");
  bad = m;
  bad.tetrahedra.push_back(bad.tetrahedra[0]); // a face in three tetrahedra
  expect_error(bad, "non-manifold");
  bad = m;
  bad.points[bad.tetrahedra[0][3]] = bad.points[bad.tetrahedra[0][0]]; // zero volume
  EXPECT_THROW(CGAL::LCT::optimize_tetrahedral_mesh(bad, metric), Invalid_input_error);
  {
    auto nan_metric = CGAL::LCT::make_functor_metric_field<3>([](const P3& p) {
      M3 M = M3::Identity();
      if(p[0] > 0.7) M(0, 0) = std::nan("");
      return M;
    });
    auto mm = m;
    EXPECT_THROW(CGAL::LCT::optimize_tetrahedral_mesh(mm, nan_metric), Invalid_input_error);
    auto indefinite = CGAL::LCT::make_functor_metric_field<3>([](const P3&) { return M3(P3(1, -1, 1).asDiagonal()); });
    mm = m;
    EXPECT_THROW(CGAL::LCT::optimize_tetrahedral_mesh(mm, indefinite), Invalid_input_error);
  }
  // surfaces: open, self-intersecting
  std::vector<P3> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::box_surface(P3(0, 0, 0), P3(1, 1, 1), 1, p, f);
  CGAL::LCT::Tetrahedral_mesh_3 out;
  auto open = f;
  open.pop_back();
  try {
    CGAL::LCT::mesh_volume_from_surface(p, open, metric, out);
    ADD_FAILURE() << "open surface accepted";
  } catch(const Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("open"), std::string::npos) << e.what();
  }
  // two interpenetrating boxes in one soup
  std::vector<P3> p2;
  std::vector<std::array<int, 3>> f2;
  CGAL::LCT::box_surface(P3(0.5, 0.5, 0.5), P3(1.5, 1.5, 1.5), 1, p2, f2);
  const int off = int(p.size());
  for(const auto& x : p2) p.push_back(x);
  for(auto t : f2) f.push_back({{t[0] + off, t[1] + off, t[2] + off}});
  try {
    CGAL::LCT::mesh_volume_from_surface(p, f, metric, out);
    ADD_FAILURE() << "self-intersecting surface accepted";
  } catch(const Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("self-intersect"), std::string::npos) << e.what();
  }
}

namespace {
int run_volume_tool(const std::string& args)
{
  const std::string cmd = std::string(LCT_BIN_DIR) + "/lct_mesh_3 --quiet " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
std::string slurp(const std::string& f)
{
  std::ifstream in(f);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
} // namespace

TEST(Volume3_, ToolMeshesABoxAndRejectsBadInput)
{
  LCT_REQUIRE_TOOLS();
  const std::string out = ::testing::TempDir() + "lct_mesh_3_tool";
  ASSERT_EQ(run_volume_tool("--metric fig14 --metric-scale 0.2 -o " + out + ".mesh --report " + out + ".json --metric-out " +
                            out + ".sol"), 0);
  const CGAL::LCT::IO::Medit_mesh mm = CGAL::LCT::IO::read_medit_mesh(out + ".mesh");
  EXPECT_GT(mm.tetrahedra.size(), 100u);
  EXPECT_GT(mm.triangles.size(), 20u);
  const std::string json = slurp(out + ".json");
  EXPECT_NE(json.find("\"slivers\": 0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"inverted\": 0"), std::string::npos) << json;
  EXPECT_EQ(CGAL::LCT::IO::read_medit_sol(out + ".sol").n_vertices, mm.vertices.size());
  // relaxing the result again keeps its vertex count
  ASSERT_EQ(run_volume_tool("--initial " + out + ".mesh --metric fig14 --metric-scale 0.2 --no-refine --iterations 2 -o " +
                            out + "_relaxed.mesh"), 0);
  EXPECT_EQ(CGAL::LCT::IO::read_medit_mesh(out + "_relaxed.mesh").vertices.size(), mm.vertices.size());
  // the metric written with the mesh, read back as a background field, gives about the same mesh
  ASSERT_EQ(run_volume_tool("--metric-sol " + out + ".sol --metric-mesh " + out + ".mesh -o " + out + "_bg.mesh --report " +
                            out + "_bg.json"), 0);
  const std::size_t nbg = CGAL::LCT::IO::read_medit_mesh(out + "_bg.mesh").vertices.size();
  EXPECT_GT(nbg, mm.vertices.size() * 0.8);
  EXPECT_LT(nbg, mm.vertices.size() * 1.2);
  EXPECT_NE(slurp(out + "_bg.json").find("\"slivers\": 0"), std::string::npos);
  EXPECT_EQ(run_volume_tool("--metric-sol " + out + ".sol"), 2);                      // no background mesh
  EXPECT_EQ(run_volume_tool("--metric-sol " + out + ".sol --metric-mesh " + out + ".mesh --metric fig14"), 2);
  EXPECT_EQ(run_volume_tool("--metric-sol " + out + ".json --metric-mesh " + out + ".mesh"), 2); // not a .sol
  EXPECT_EQ(run_volume_tool("--metric nosuch"), 2);
  EXPECT_EQ(run_volume_tool("--box 0,1,0,1,0"), 2);
  EXPECT_EQ(run_volume_tool("--box 0,1,1,0,0,1"), 2);
  EXPECT_EQ(run_volume_tool("--surface /nonexistent.off"), 2);
  EXPECT_EQ(run_volume_tool("--initial /nonexistent.mesh"), 2);
  {
    std::ofstream bad(out + "_bad.mesh");
    bad << "MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n1 0 0 0\nTetrahedra\n1\n1 2 3 4 0\nEnd\n";
  }
  EXPECT_EQ(run_volume_tool("--initial " + out + "_bad.mesh"), 2);
  EXPECT_EQ(run_volume_tool("--frobnicate"), 2);
  EXPECT_EQ(run_volume_tool("--metric fig14 --feature-angle 500"), 2); // out of [0, 180]
  EXPECT_EQ(run_volume_tool("--metric fig14 --feature-angle -1"), 2);
}

namespace {
// mean |dx|, |dy|, |dz| over the edges of the tetrahedra of a Medit mesh
std::array<double, 3> mean_edge_extent(const CGAL::LCT::IO::Medit_mesh& mm)
{
  std::set<std::pair<int, int>> edges;
  for(const auto& t : mm.tetrahedra)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) edges.insert(std::minmax(t[i], t[j]));
  std::array<double, 3> s = {{0., 0., 0.}};
  for(const auto& e : edges)
    for(int k = 0; k < 3; ++k) s[k] += std::abs(mm.vertices[e.first][k] - mm.vertices[e.second][k]);
  for(double& x : s) x /= double(edges.size());
  return s;
}
} // namespace

// lct_mesh_3 without a metric file: --metric uniform with --target-edge-length, and a constant
// anisotropic tensor. The edges must have the asked metric length, and the anisotropy must show in
// the Euclidean edge extents.
TEST(Volume3_, ToolMeshesWithAUniformOrAConstantTensorMetric)
{
  LCT_REQUIRE_TOOLS();
  const std::string out = ::testing::TempDir() + "lct_mesh_3_constant";
  ASSERT_EQ(run_volume_tool("--metric uniform --target-edge-length 0.2 -o " + out + "_u.mesh"), 0);
  const CGAL::LCT::IO::Medit_mesh u = CGAL::LCT::IO::read_medit_mesh(out + "_u.mesh");
  std::vector<P3> pu;
  for(const auto& v : u.vertices) pu.emplace_back(v[0], v[1], v[2]);
  const auto qu = CGAL::LCT::compute_quality_report_3(pu, u.tetrahedra, CGAL::LCT::Uniform_metric_field<3>(), 15.);
  EXPECT_NEAR(qu.edge_length.avg, 0.2, 0.04);
  EXPECT_EQ(qu.inverted, 0u);
  EXPECT_EQ(qu.slivers, 0u);
  for(const auto& v : u.vertices)
    for(int k = 0; k < 3; ++k) { EXPECT_GE(v[k], -1e-12); EXPECT_LE(v[k], 1. + 1e-12); } // the unit cube
  const std::array<double, 3> eu = mean_edge_extent(u);
  EXPECT_NEAR(eu[0] / eu[1], 1., 0.25);
  EXPECT_NEAR(eu[0] / eu[2], 1., 0.25);

  // M = diag(400, 25, 25): unit edges 0.05 long across x, 0.2 along y and z
  ASSERT_EQ(run_volume_tool("--metric-tensor 400,0,25,0,0,25 --target-edge-length 1 -o " + out + "_t.mesh"), 0);
  const CGAL::LCT::IO::Medit_mesh t = CGAL::LCT::IO::read_medit_mesh(out + "_t.mesh");
  std::vector<P3> pt;
  for(const auto& v : t.vertices) pt.emplace_back(v[0], v[1], v[2]);
  const CGAL::LCT::Uniform_metric_field<3> M(M3(Eigen::Vector3d(400., 25., 25.).asDiagonal()));
  const auto qt = CGAL::LCT::compute_quality_report_3(pt, t.tetrahedra, M, 15.);
  EXPECT_NEAR(qt.edge_length.avg, 1., 0.2);
  EXPECT_EQ(qt.inverted, 0u);
  const std::array<double, 3> et = mean_edge_extent(t);
  EXPECT_LT(et[0] / et[1], 0.5); // 0.25 for edges that follow the metric exactly
  EXPECT_LT(et[0] / et[2], 0.5);
  EXPECT_GT(et[1] / et[2], 0.75);
  EXPECT_LT(et[1] / et[2], 1.33);

  EXPECT_EQ(run_volume_tool("--metric-tensor 1,2,1,0,0,1"), 2);             // not positive definite
  EXPECT_EQ(run_volume_tool("--metric-tensor 1,0,1"), 2);                   // six numbers needed
  EXPECT_EQ(run_volume_tool("--metric-tensor 1,0,1,0,0,nan"), 2);
  EXPECT_EQ(run_volume_tool("--metric uniform --metric-tensor 1,0,1,0,0,1"), 2); // two metrics
}

// Three subdomains of the unit cube (x < 1/2; x > 1/2, y < 1/2; x > 1/2, y > 1/2): their
// interfaces are two half-planes and a quarter-plane meeting on the line x = y = 1/2, and they
// meet the boundary along non-manifold edges. The whole pipeline (refinement, relaxation, flips,
// sliver pass) must keep every interface in place, every tetrahedron in its subdomain, and report
// the interface faces once.
TEST(Volume3_, InternalInterfacesStayInPlaceThroughTheWholePipeline)
{
  const Tet_grid g = kuhn_grid(6, 0., 1);
  CGAL::LCT::Tetrahedral_mesh_3 mesh;
  mesh.points = g.pts;
  mesh.tetrahedra = g.tets;
  auto subdomain_at = [](const P3& c) { return c.x() < 0.5 ? 1 : (c.y() < 0.5 ? 2 : 3); };
  for(const Tet& t : g.tets) mesh.subdomains.push_back(subdomain_at((g.pts[t[0]] + g.pts[t[1]] + g.pts[t[2]] + g.pts[t[3]]) / 4.));
  const CGAL::LCT::Uniform_metric_field<3> metric(P3(400., 100., 100.).asDiagonal().toDenseMatrix());
  const auto q0 = CGAL::LCT::compute_quality_report_3(mesh.points, mesh.tetrahedra, metric);
  CGAL::LCT::optimize_tetrahedral_mesh(mesh, metric);
  const auto q1 = CGAL::LCT::compute_quality_report_3(mesh.points, mesh.tetrahedra, metric);
  std::printf("three subdomains: %zu -> %zu vertices, dihedral min/avg %.2f/%.2f -> %.2f/%.2f, slivers %zu\n", q0.vertices,
              q1.vertices, q0.theta.min, q0.theta.avg, q1.theta.min, q1.theta.avg, q1.slivers);
  EXPECT_GT(q1.vertices, 5 * q0.vertices); // refined
  EXPECT_EQ(q1.inverted, 0u);
  EXPECT_EQ(q1.slivers, 0u);
  EXPECT_GT(q1.theta.avg, q0.theta.avg + 10.);
  // every tetrahedron in its subdomain, the subdomains' volumes kept
  double volume[4] = {0., 0., 0., 0.};
  std::vector<int> mask(mesh.points.size(), 0);
  std::map<std::array<int, 3>, std::vector<int>> face_tets;
  ASSERT_EQ(mesh.subdomains.size(), mesh.tetrahedra.size());
  for(std::size_t t = 0; t < mesh.tetrahedra.size(); ++t) {
    const Tet& T = mesh.tetrahedra[t];
    const int s = mesh.subdomains[t];
    ASSERT_TRUE(s >= 1 && s <= 3);
    const P3 c = (mesh.points[T[0]] + mesh.points[T[1]] + mesh.points[T[2]] + mesh.points[T[3]]) / 4.;
    EXPECT_EQ(subdomain_at(c), s) << "tetrahedron " << t << " left its subdomain";
    volume[s] += signed_volume<3>({{mesh.points[T[0]], mesh.points[T[1]], mesh.points[T[2]], mesh.points[T[3]]}});
    for(int k = 0; k < 4; ++k) {
      mask[T[k]] |= 1 << s;
      std::array<int, 3> f = {{T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]}};
      std::sort(f.begin(), f.end());
      face_tets[f].push_back(int(t));
    }
  }
  EXPECT_NEAR(volume[1], 0.5, 1e-9);
  EXPECT_NEAR(volume[2], 0.25, 1e-9);
  EXPECT_NEAR(volume[3], 0.25, 1e-9);
  // vertices on the interfaces lie on them; the junction line's vertices are curve vertices
  std::size_t on_junction = 0, on_planes = 0;
  for(std::size_t v = 0; v < mesh.points.size(); ++v) {
    const P3& p = mesh.points[v];
    const int m = mask[v];
    if(m == (2 | 4) || m == (2 | 8)) EXPECT_NEAR(p.x(), 0.5, 1e-12) << "vertex " << v << " left the plane x = 1/2";
    if(m == (4 | 8)) EXPECT_NEAR(p.y(), 0.5, 1e-12) << "vertex " << v << " left the plane y = 1/2";
    if(m == (2 | 4 | 8)) {
      EXPECT_NEAR(p.x(), 0.5, 1e-12);
      EXPECT_NEAR(p.y(), 0.5, 1e-12);
      if(p.z() > 1e-9 && p.z() < 1 - 1e-9) { EXPECT_EQ(mesh.dimensions[v], 1) << "junction vertex " << v; ++on_junction; }
    } else if(m == (2 | 4) || m == (2 | 8) || m == (4 | 8)) {
      const bool on_box = p.minCoeff() < 1e-9 || p.maxCoeff() > 1 - 1e-9;
      if(!on_box) { EXPECT_EQ(mesh.dimensions[v], 2) << "interface vertex " << v; ++on_planes; }
    }
  }
  EXPECT_GE(on_junction, 6u);
  EXPECT_GT(on_planes, 50u);
  // the reported faces: every face of one tetrahedron and every face between two subdomains, once
  std::size_t outer = 0, between = 0;
  for(const auto& kv : face_tets) {
    if(kv.second.size() == 1) ++outer;
    else if(mesh.subdomains[kv.second[0]] != mesh.subdomains[kv.second[1]]) ++between;
  }
  EXPECT_GT(between, 50u);
  EXPECT_EQ(mesh.boundary_faces.size(), outer + between);
  std::set<std::array<int, 3>> reported;
  for(auto f : mesh.boundary_faces) {
    std::sort(f.begin(), f.end());
    EXPECT_TRUE(reported.insert(f).second) << "a face reported twice";
    const auto& ts = face_tets.at(f);
    EXPECT_TRUE(ts.size() == 1 || mesh.subdomains[ts[0]] != mesh.subdomains[ts[1]]);
  }
}

// the tool on a Medit file of three subdomains (Tetrahedra references): the relaxed mesh keeps
// the references and writes the interface triangles once, with the outer ones
TEST(Volume3_, ToolRelaxesAMeshWithSubdomainsFromAMeditFile)
{
  LCT_REQUIRE_TOOLS();
  const Tet_grid g = kuhn_grid(4, 0., 1);
  CGAL::LCT::IO::Medit_mesh in;
  in.dimension = 3;
  std::set<int> refs;
  for(const auto& p : g.pts) in.vertices.push_back({{p[0], p[1], p[2]}});
  for(const Tet& t : g.tets) {
    const P3 c = (g.pts[t[0]] + g.pts[t[1]] + g.pts[t[2]] + g.pts[t[3]]) / 4.;
    in.tetrahedra.push_back(t);
    in.tetrahedron_refs.push_back(c.x() < 0.5 ? 7 : (c.y() < 0.5 ? 8 : 9));
  }
  const std::string file = ::testing::TempDir() + "lct_mesh_3_subdomains";
  CGAL::LCT::IO::write_medit_mesh(file + ".mesh", in);
  ASSERT_EQ(run_volume_tool("--initial " + file + ".mesh --metric fig14 --metric-scale 0.2 --no-refine --iterations 3 -o " +
                            file + "_out.mesh"), 0);
  const CGAL::LCT::IO::Medit_mesh out = CGAL::LCT::IO::read_medit_mesh(file + "_out.mesh");
  EXPECT_EQ(out.vertices.size(), in.vertices.size());
  std::map<std::array<int, 3>, std::vector<int>> face_refs;
  for(std::size_t t = 0; t < out.tetrahedra.size(); ++t) {
    refs.insert(out.tetrahedron_refs[t]);
    for(int k = 0; k < 4; ++k) {
      std::array<int, 3> f = {{out.tetrahedra[t][(k + 1) % 4], out.tetrahedra[t][(k + 2) % 4], out.tetrahedra[t][(k + 3) % 4]}};
      std::sort(f.begin(), f.end());
      face_refs[f].push_back(out.tetrahedron_refs[t]);
    }
  }
  EXPECT_EQ(refs, (std::set<int>{7, 8, 9}));
  std::size_t expected = 0;
  for(const auto& kv : face_refs) expected += kv.second.size() == 1 || kv.second[0] != kv.second[1];
  EXPECT_EQ(out.triangles.size(), expected);
  for(std::size_t v = 0; v < out.vertices.size(); ++v) {
    std::set<int> around;
    for(std::size_t t = 0; t < out.tetrahedra.size(); ++t)
      for(int x : out.tetrahedra[t]) if(x == int(v)) around.insert(out.tetrahedron_refs[t]);
    if(around.count(7) && (around.count(8) || around.count(9))) EXPECT_NEAR(out.vertices[v][0], 0.5, 1e-12);
    if(around.count(8) && around.count(9)) EXPECT_NEAR(out.vertices[v][1], 0.5, 1e-12);
  }
}

// A subdomain enclosed in another (the cube [1/3, 2/3]^3 inside the unit cube): its interface is a
// closed manifold surface with sharp edges and corners, apart from the outer boundary; it stays in
// place and the inner volume is kept exactly
TEST(Volume3_, AnEnclosedSubdomainKeepsItsInterface)
{
  const Tet_grid g = kuhn_grid(6, 0., 1);
  CGAL::LCT::Tetrahedral_mesh_3 mesh;
  mesh.points = g.pts;
  mesh.tetrahedra = g.tets;
  auto inside = [](const P3& c) { return (c.array() > 1. / 3).all() && (c.array() < 2. / 3).all(); };
  for(const Tet& t : g.tets) mesh.subdomains.push_back(inside((g.pts[t[0]] + g.pts[t[1]] + g.pts[t[2]] + g.pts[t[3]]) / 4.) ? 2 : 1);
  const CGAL::LCT::Uniform_metric_field<3> metric(P3(400., 100., 100.).asDiagonal().toDenseMatrix());
  CGAL::LCT::optimize_tetrahedral_mesh(mesh, metric);
  const auto q = CGAL::LCT::compute_quality_report_3(mesh.points, mesh.tetrahedra, metric);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.slivers, 0u);
  EXPECT_GT(q.vertices, 2000u);
  double inner = 0.;
  std::vector<int> mask(mesh.points.size(), 0);
  for(std::size_t t = 0; t < mesh.tetrahedra.size(); ++t) {
    const Tet& T = mesh.tetrahedra[t];
    const P3 c = (mesh.points[T[0]] + mesh.points[T[1]] + mesh.points[T[2]] + mesh.points[T[3]]) / 4.;
    EXPECT_EQ(inside(c) ? 2 : 1, mesh.subdomains[t]) << "tetrahedron " << t << " left its subdomain";
    if(mesh.subdomains[t] == 2)
      inner += signed_volume<3>({{mesh.points[T[0]], mesh.points[T[1]], mesh.points[T[2]], mesh.points[T[3]]}});
    for(int v : T) mask[v] |= 1 << mesh.subdomains[t];
  }
  EXPECT_NEAR(inner, 1. / 27, 1e-9);
  std::size_t on_interface = 0;
  for(std::size_t v = 0; v < mesh.points.size(); ++v) {
    if(mask[v] != (2 | 4)) continue;
    ++on_interface;
    const P3& p = mesh.points[v];
    double d = 1.; // distance to the inner cube's surface, for a point in the closed cube
    for(int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], 1. / 3 - 1e-12);
      EXPECT_LE(p[k], 2. / 3 + 1e-12);
      d = std::min(d, std::min(std::abs(p[k] - 1. / 3), std::abs(p[k] - 2. / 3)));
    }
    EXPECT_LE(d, 1e-12) << "interface vertex " << v << " left the inner cube's surface";
  }
  EXPECT_GT(on_interface, 50u);
}

// Hostile metrics (issue 16, item 6): refused before allocation above maximum_number_of_vertices;
// a run stopped by time_limit still ends with its sliver pass and honours the limit
TEST(HostileMetric_3, VertexCountAboveTheBoundIsRefusedBeforeAllocation)
{
  std::vector<P3> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::box_surface(P3(0, 0, 0), P3(1, 1, 1), 1, p, f);
  CGAL::LCT::Tetrahedral_mesh_3 out;
  auto message = [&](const M3& M, std::size_t bound) {
    try {
      CGAL::LCT::mesh_volume_from_surface(p, f, CGAL::LCT::Uniform_metric_field<3>(M), out,
                                          CGAL::LCT::parameters::maximum_number_of_vertices(bound));
    } catch(const Invalid_input_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CGAL::Real_timer timer;
  timer.start();
  std::string e = message(M3::Identity() * 1e12, CGAL::LCT::internal::defaults::volume_maximum_number_of_vertices);
  EXPECT_NE(e.find("vertices over the domain, more than maximum_number_of_vertices (5000000)"), std::string::npos) << e;
  e = message(M3::Identity() * 1e4, 10000);
  EXPECT_NE(e.find("the metric asks for about 1.2"), std::string::npos) << e; // 1.2e+05 or so
  EXPECT_LT(timer.time(), 5.);
  EXPECT_EQ(message(M3::Identity() * 36., 10000), "no error");
}

TEST(HostileMetric_3, TimeLimitEndsWithTheSliverPass)
{
  // the same box twice: without a limit (t_full seconds), then with time_limit = t_full / 2 (the
  // test scales with the machine and the build: about 12 times slower under the sanitizers)
  std::vector<P3> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::box_surface(P3(0, 0, 0), P3(1, 1, 1), 2, p, f);
  const CGAL::LCT::Uniform_metric_field<3> metric(P3(900., 100., 100.).asDiagonal().toDenseMatrix());
  CGAL::LCT::Tetrahedral_mesh_3 full, cut;
  CGAL::LCT::Volume_statistics sf, sc;
  CGAL::LCT::mesh_volume_from_surface(p, f, metric, full, CGAL::LCT::parameters::default_values(), &sf);
  const double t_full = sf.optimizer.seconds, limit = 0.5 * t_full;
  const auto rc = CGAL::LCT::mesh_volume_from_surface(p, f, metric, cut, CGAL::LCT::parameters::time_limit(limit), &sc);
  const auto qf = CGAL::LCT::compute_quality_report_3(full.points, full.tetrahedra, metric);
  const auto q = CGAL::LCT::compute_quality_report_3(cut.points, cut.tetrahedra, metric);
  std::printf("full run %.2f s: %zu vertices, slivers %zu, dihedral min %.2f; time limit %.2f s: %.2f s (post-passes %.2f), "
              "%zu vertices, slivers %zu (before the sliver pass %zu), dihedral min %.2f\n",
              t_full, qf.vertices, qf.slivers, qf.theta.min, limit, sc.optimizer.seconds, sc.tetrahedra.post_seconds,
              q.vertices, q.slivers, sc.tetrahedra.slivers_before, q.theta.min);
  EXPECT_EQ(rc, CGAL::TIME_LIMIT_REACHED);
  EXPECT_LE(sc.optimizer.seconds, 1.1 * limit); // honoured within 10%
  EXPECT_GT(sc.tetrahedra.post_seconds, 0.);   // the sliver pass ran ...
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.slivers, 0u);                    // ... to its end
}
