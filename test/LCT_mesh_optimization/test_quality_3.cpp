// Tetrahedron quality report (metric space) against closed forms, and the paper's 3D metrics.
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/Paper_metric_fields_3.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <gtest/gtest.h>
#include "test_meshes.h"

#include <random>

namespace {
typedef Eigen::Vector3d P3;
typedef Eigen::Matrix3d M3;
using CGAL::LCT::compute_quality_report_3;
const double kRegularDihedral = std::acos(1. / 3.) * 180. / M_PI;
const double kRegularRho = std::sqrt(6.) / 4.;

std::vector<P3> regular_tet()
{
  return {P3(1, 1, 1), P3(1, -1, -1), P3(-1, 1, -1), P3(-1, -1, 1)};
}
std::vector<std::array<int, 4>> one_tet(const std::vector<P3>& p)
{
  std::array<int, 4> t = {{0, 1, 2, 3}};
  if(CGAL::LCT::internal::signed_volume<3>({{p[0], p[1], p[2], p[3]}}) < 0) std::swap(t[2], t[3]);
  return {t};
}
} // namespace

TEST(Quality3_, RegularTetrahedronIsOptimal)
{
  const auto p = regular_tet();
  const auto q = compute_quality_report_3(p, one_tet(p), CGAL::LCT::Uniform_metric_field<3>());
  EXPECT_NEAR(q.theta.min, kRegularDihedral, 1e-9);
  EXPECT_NEAR(q.rho.max, kRegularRho, 1e-12);
  EXPECT_EQ(q.slivers, 0u);
  EXPECT_EQ(q.inverted, 0u);
  std::size_t total = 0;
  for(auto c : q.dihedral_histogram) total += c;
  EXPECT_EQ(total, 6u);
  EXPECT_EQ(q.dihedral_histogram[std::size_t(kRegularDihedral / 5.)], 6u);
}

TEST(Quality3_, CornerTetrahedronClosedForm)
{
  const std::vector<P3> p = {P3(0, 0, 0), P3(1, 0, 0), P3(0, 1, 0), P3(0, 0, 1)};
  const auto q = compute_quality_report_3(p, one_tet(p), CGAL::LCT::Uniform_metric_field<3>());
  // three right dihedral angles at the edges through the corner, acos(1/sqrt 3) at the others
  EXPECT_NEAR(q.theta.min, std::acos(1. / std::sqrt(3.)) * 180. / M_PI, 1e-9);
  EXPECT_NEAR(q.rho.max, std::sqrt(3.) / 2. / 1., 1e-12); // circumradius sqrt(3)/2, shortest edge 1
  EXPECT_EQ(q.dihedral_histogram[std::size_t(90. / 5.)], 3u);
}

TEST(Quality3_, AnisotropicMetricMapsBackToRegular)
{
  // M = A^T A; the tetrahedron A^{-1} x_regular is regular in metric space
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for(int rep = 0; rep < 5; ++rep) {
    M3 A;
    for(int i = 0; i < 3; ++i) for(int j = 0; j < 3; ++j) A(i, j) = u(rng);
    A += 3. * M3::Identity();
    A.row(0) *= 20.; // strong anisotropy
    std::vector<P3> p = regular_tet();
    for(auto& x : p) x = A.inverse() * x;
    const auto q = compute_quality_report_3(p, one_tet(p), CGAL::LCT::Uniform_metric_field<3>(A.transpose() * A));
    EXPECT_NEAR(q.theta.min, kRegularDihedral, 1e-6);
    EXPECT_NEAR(q.rho.max, kRegularRho, 1e-9);
    // the same tetrahedron measured with the identity metric is bad
    const auto qe = compute_quality_report_3(p, one_tet(p), CGAL::LCT::Uniform_metric_field<3>());
    EXPECT_LT(qe.theta.min, 30.);
  }
}

TEST(Quality3_, SliverAndInvertedAreCounted)
{
  // four nearly coplanar points: a sliver (all dihedral angles near 0 or 180)
  std::vector<P3> p = {P3(0, 0, 0), P3(1, 0, 0), P3(1, 1, 0.01), P3(0, 1, 0)};
  auto t = one_tet(p);
  auto q = compute_quality_report_3(p, t, CGAL::LCT::Uniform_metric_field<3>());
  EXPECT_EQ(q.slivers, 1u);
  EXPECT_LT(q.theta.min, 5.);
  std::swap(t[0][0], t[0][1]);
  q = compute_quality_report_3(p, t, CGAL::LCT::Uniform_metric_field<3>());
  EXPECT_EQ(q.inverted, 1u);
  EXPECT_NE(q.to_json().find("\"slivers\": 1"), std::string::npos);
}

TEST(Quality3_, BadInputThrows)
{
  const auto p = regular_tet();
  std::vector<std::array<int, 4>> t = {{{0, 1, 2, 7}}};
  EXPECT_THROW(compute_quality_report_3(p, t, CGAL::LCT::Uniform_metric_field<3>()), CGAL::LCT::Invalid_input_error);
  auto nan_metric = [](const P3&) { M3 M = M3::Identity(); M(2, 2) = std::nan(""); return M; };
  struct F { std::function<M3(const P3&)> f; M3 operator()(const P3& x) const { return f(x); } };
  EXPECT_THROW(compute_quality_report_3(p, one_tet(p), F{nan_metric}), CGAL::LCT::Invalid_input_error);
}

TEST(Quality3_, PaperMetricsAreSpdAndMatchTheirDefinitions)
{
  using namespace CGAL::LCT::paper;
  for(const char* n : {"fig14", "fig15", "fig16", "fig1r"}) {
    const auto m = named_metric_3(n);
    std::mt19937 rng(7);
    for(int k = 0; k < 200; ++k) {
      P3 x;
      for(int i = 0; i < 3; ++i) x[i] = std::uniform_real_distribution<double>(m.lo[i], m.hi[i])(rng);
      EXPECT_TRUE(CGAL::LCT::internal::is_spd<3>(m(x))) << n;
    }
  }
  // fig14: h at x = 0.6 is 0.0025 -> M_xx = 1/0.0025^2
  EXPECT_NEAR(named_metric_3("fig14")(P3(0.6, 0.5, 0.5))(0, 0), 1. / (0.0025 * 0.0025), 1e-6);
  EXPECT_NEAR(named_metric_3("fig14")(P3(0.6, 0.5, 0.5))(1, 1), 25., 1e-12);
  // fig15 on the cylinder r = 7: lambda = 2/0.1 = 20 along e_r, 1 along e_theta and e_z
  const M3 M15 = named_metric_3("fig15")(P3(7, 0, 3));
  EXPECT_NEAR(M15(0, 0), 400., 1e-9);
  EXPECT_NEAR(M15(1, 1), 1., 1e-12);
  EXPECT_NEAR(M15(2, 2), 1., 1e-12);
  // fig16: eigenvalues 1000 (along q) and 10, 10
  Eigen::SelfAdjointEigenSolver<M3> es(named_metric_3("fig16")(P3(0.3, 0.1, -0.2)));
  EXPECT_NEAR(es.eigenvalues()[0], 10., 1e-9);
  EXPECT_NEAR(es.eigenvalues()[2], 1000., 1e-9);
  // fig1r on the sphere |x| = 7: lambda = 1/0.025 = 40 radially
  const P3 x = P3(4, 4, 1).normalized() * 7.;
  EXPECT_NEAR(x.normalized().dot(named_metric_3("fig1r")(x) * x.normalized()), 1600., 1e-6);
  EXPECT_THROW(named_metric_3("nope"), CGAL::LCT::Invalid_input_error);
}

// The fast smallest dihedral angle (one acos, no circumcentre) is the smallest of the six angles
// to the bit, on random, flat, needle and degenerate tetrahedra.
TEST(Quality3_, MinDihedralEqualsTheSmallestOfTheSixAngles)
{
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> U(-1., 1.);
  auto draw = [&] { return P3(lct_test::random_vector<3>(U, rng)); };
  for(int i = 0; i < 20000; ++i) {
    CGAL::LCT::internal::Simplex_points<3> p;
    for(auto& q : p) q = draw();
    if(i % 4 == 1) p[3] = 0.5 * (p[0] + p[1]) + 1e-9 * draw();   // a sliver
    if(i % 4 == 2) p[3] = p[2] + 1e-7 * draw();                  // a needle
    if(i == 3) p[3] = p[0];                                                          // degenerate
    std::array<double, 6> d;
    double rho;
    CGAL::LCT::internal::tetrahedron_angles(p, d, rho);
    ASSERT_EQ(CGAL::LCT::internal::tetrahedron_min_dihedral(p), *std::min_element(d.begin(), d.end())) << i;
  }
}
