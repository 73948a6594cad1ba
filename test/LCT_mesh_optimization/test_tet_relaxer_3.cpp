// Volume groundwork (issue #3): the generic core vertex update in 3D (relaxation of the interior
// vertices of a tetrahedral mesh) and energy-decreasing 2-3 / 3-2 flips. Property tests: the energy never increases, no tetrahedron inverts, the
// boundary stays, and the metric quality of a perturbed grid improves.
#include <CGAL/LCT/internal/Tet_relaxer_3.h>
#include <CGAL/LCT/internal/Tet_flips_3.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

namespace {
typedef Eigen::Vector3d P3;
typedef Eigen::Matrix3d M3;
using CGAL::LCT::internal::Tet_relaxer_3;
using CGAL::LCT::internal::signed_volume;

struct Tet_grid
{
  std::vector<P3> pts;
  std::vector<std::array<int, 4>> tets;
};

// n^3 cubes, each split into the 6 Kuhn tetrahedra; interior vertices jittered by `jitter` * h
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
        if(interior) p += jitter * h * P3(u(rng), u(rng), u(rng));
        g.pts.push_back(p);
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int k = 0; k < n; ++k)
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
        for(const auto& pm : perms) {
          int c[3] = {i, j, k};
          std::array<int, 4> t;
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
    const P3 e(std::cos(a), std::sin(a), 0.3);
    const P3 en = e.normalized();
    return scale * (M3::Identity() + (ratio - 1.) * en * en.transpose());
  }
};
} // namespace

TEST(TetRelaxer3_, EnergyNeverIncreasesAndNothingInverts)
{
  for(unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    Tet_grid g = kuhn_grid(5, 0.25, seed);
    const std::vector<P3> before = g.pts;
    const auto metric = CGAL::LCT::make_functor_metric_field<3>(Aniso_metric{0.3 * seed, 6., 30.});
    Tet_relaxer_3<decltype(metric)> r(g.pts, g.tets, metric);
    double e = r.total_energy();
    for(int s = 0; s < 10; ++s) {
      int nv = 0;
      for(int v = 0; v < int(g.pts.size()); ++v) { r.relax_vertex(v); ++nv; }
      const double e2 = r.total_energy();
      EXPECT_LE(e2, e * (1 + 1e-12));
      e = e2;
      for(const auto& t : g.tets)
        ASSERT_GT(signed_volume<3>({{g.pts[t[0]], g.pts[t[1]], g.pts[t[2]], g.pts[t[3]]}}), 0.);
    }
    for(int v = 0; v < int(g.pts.size()); ++v)
      if(r.is_boundary(v)) EXPECT_EQ(g.pts[v], before[v]);
    EXPECT_GT(r.statistics().accepted_moves, 0u);
  }
}

TEST(TetRelaxer3_, RelaxationImprovesAJitteredGridUnderAUniformMetric)
{
  Tet_grid g = kuhn_grid(6, 0.3, 9);
  const CGAL::LCT::Uniform_metric_field<3> metric(M3::Identity() * 36.);
  const auto q0 = CGAL::LCT::compute_quality_report_3(g.pts, g.tets, metric);
  Tet_relaxer_3<CGAL::LCT::Uniform_metric_field<3>> r(g.pts, g.tets, metric);
  const double e0 = r.total_energy();
  r.relax(50, 1e-4);
  const auto q1 = CGAL::LCT::compute_quality_report_3(g.pts, g.tets, metric);
  std::printf("jittered: dihedral min/avg %.2f/%.2f, rho avg %.3f, slivers %zu; relaxed: %.2f/%.2f, %.3f, %zu\n",
              q0.theta.min, q0.theta.avg, q0.rho.avg, q0.slivers, q1.theta.min, q1.theta.avg, q1.rho.avg, q1.slivers);
  EXPECT_LT(r.total_energy(), e0);
  // (energy minimisation is not expected to remove every sliver: that is the sliver pass's job)
  EXPECT_GE(q1.theta.min, q0.theta.min);
  EXPECT_LE(q1.slivers, q0.slivers);
  EXPECT_GT(q1.theta.avg, q0.theta.avg + 2.);
  EXPECT_LT(q1.rho.avg, q0.rho.avg);
  EXPECT_EQ(q1.inverted, 0u);
}

TEST(TetRelaxer3_, BadInputIsRejected)
{
  Tet_grid g = kuhn_grid(2, 0., 1);
  const CGAL::LCT::Uniform_metric_field<3> metric;
  auto bad = g.tets;
  std::swap(bad[0][0], bad[0][1]); // inverted
  EXPECT_THROW((Tet_relaxer_3<CGAL::LCT::Uniform_metric_field<3>>(g.pts, bad, metric)), CGAL::LCT::Invalid_input_error);
  bad = g.tets;
  bad[3][2] = 1000;
  EXPECT_THROW((Tet_relaxer_3<CGAL::LCT::Uniform_metric_field<3>>(g.pts, bad, metric)), CGAL::LCT::Invalid_input_error);
  std::vector<std::array<int, 4>> none;
  EXPECT_THROW((Tet_relaxer_3<CGAL::LCT::Uniform_metric_field<3>>(g.pts, none, metric)), CGAL::LCT::Invalid_input_error);
  auto nan_metric = CGAL::LCT::make_functor_metric_field<3>([](const P3& p) {
    M3 M = M3::Identity();
    if(p[0] > 0.7) M(0, 0) = std::nan("");
    return M;
  });
  EXPECT_THROW((Tet_relaxer_3<decltype(nan_metric)>(g.pts, g.tets, nan_metric)), CGAL::LCT::Invalid_input_error);
}

TEST(TetRelaxer3_, MeanRatioIsOneForTheRegularTetrahedron)
{
  const CGAL::LCT::internal::Simplex_points<3> p = {{P3(1, 1, 1), P3(1, -1, -1), P3(-1, 1, -1), P3(-1, -1, 1)}};
  const double s = signed_volume<3>(p) > 0 ? 1. : -1.;
  EXPECT_NEAR(s * CGAL::LCT::internal::tetrahedron_mean_ratio(p, M3::Identity()), 1., 1e-12);
  const CGAL::LCT::internal::Simplex_points<3> flat = {{P3(0, 0, 0), P3(1, 0, 0), P3(0, 1, 0), P3(1, 1, 1e-9)}};
  EXPECT_LT(std::abs(CGAL::LCT::internal::tetrahedron_mean_ratio(flat, M3::Identity())), 1e-5);
}

namespace {
std::map<std::array<int, 3>, int> face_counts(const std::vector<std::array<int, 4>>& tets)
{
  std::map<std::array<int, 3>, int> f;
  for(const auto& t : tets)
    for(int k = 0; k < 4; ++k) {
      std::array<int, 3> x = {{t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]}};
      std::sort(x.begin(), x.end());
      f[x]++;
    }
  return f;
}
} // namespace

TEST(TetFlips3_, EnergyFlipsKeepAValidConformingMesh)
{
  for(unsigned seed : {4u, 5u}) {
    SCOPED_TRACE(seed);
    Tet_grid g = kuhn_grid(5, 0.2, seed);
    std::vector<M3> M;
    const Aniso_metric metric{0.7 * seed, 12., 30.};
    for(const auto& p : g.pts) M.push_back(metric(p));
    double vol0 = 0.;
    for(const auto& t : g.tets) vol0 += signed_volume<3>({{g.pts[t[0]], g.pts[t[1]], g.pts[t[2]], g.pts[t[3]]}});
    std::set<std::array<int, 3>> boundary0;
    for(const auto& kv : face_counts(g.tets)) if(kv.second == 1) boundary0.insert(kv.first);
    CGAL::LCT::internal::Tet_flipper_3 fl(g.pts, M, g.tets);
    const double e0 = fl.total_energy();
    const std::size_t nf = fl.flip_all();
    EXPECT_GT(fl.flips_23() + fl.flips_32(), 0u);
    EXPECT_EQ(nf, fl.flips_23() + fl.flips_32());
    EXPECT_LT(fl.total_energy(), e0);
    double vol1 = 0.;
    for(const auto& t : g.tets) {
      const double v = signed_volume<3>({{g.pts[t[0]], g.pts[t[1]], g.pts[t[2]], g.pts[t[3]]}});
      EXPECT_GT(v, 0.);
      vol1 += v;
    }
    EXPECT_NEAR(vol1, vol0, 1e-12);
    std::set<std::array<int, 3>> boundary1;
    for(const auto& kv : face_counts(g.tets)) {
      EXPECT_LE(kv.second, 2) << "non-conforming face";
      if(kv.second == 1) boundary1.insert(kv.first);
    }
    EXPECT_EQ(boundary1, boundary0) << "a boundary face changed";
    std::printf("seed %u: %zu 2-3 and %zu 3-2 flips, energy %.4g -> %.4g, %zu tetrahedra\n", seed, fl.flips_23(),
                fl.flips_32(), e0, fl.total_energy(), g.tets.size());
  }
}

TEST(TetFlips3_, RelaxationWithFlipsImprovesMetricQuality)
{
  // a jittered grid under a uniform anisotropic metric (ratio 3 along a fixed axis); strongly
  // varying anisotropy needs the regularisation and the sliver pass, which are still to come
  Tet_grid g = kuhn_grid(6, 0.3, 8);
  const P3 axis = P3(1, 2, 0.5).normalized();
  const CGAL::LCT::Uniform_metric_field<3> metric(36. * (M3::Identity() + 8. * axis * axis.transpose()));
  const auto q0 = CGAL::LCT::compute_quality_report_3(g.pts, g.tets, metric);
  const std::size_t nv = g.pts.size();
  const int its = CGAL::LCT::internal::relax_tetrahedral_mesh_3(g.pts, g.tets, metric, 15, 0.01);
  const auto q1 = CGAL::LCT::compute_quality_report_3(g.pts, g.tets, metric);
  std::printf("relax+flips (%d iterations): dihedral avg %.2f -> %.2f, rho avg %.3f -> %.3f, slivers %zu -> %zu, E %.4g -> %.4g\n",
              its, q0.theta.avg, q1.theta.avg, q0.rho.avg, q1.rho.avg, q0.slivers, q1.slivers, q0.lct_energy, q1.lct_energy);
  EXPECT_EQ(g.pts.size(), nv);
  EXPECT_EQ(q1.inverted, 0u);
  EXPECT_LT(q1.lct_energy, q0.lct_energy);
  EXPECT_GT(q1.theta.avg, q0.theta.avg + 2.);
  EXPECT_LT(q1.rho.avg, q0.rho.avg);
  EXPECT_LT(q1.slivers, q0.slivers / 2);
}
