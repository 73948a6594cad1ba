// Metrics from data: Hessian recovery (exactness on quadratics, second-order convergence,
// boundary vertices measured apart) and the metric operations (intersection, bounds, gradation,
// normalisation to a complexity, log-Euclidean interpolation), each against the property that
// defines it.
#include <CGAL/LCT/Hessian_recovery.h>
#include <CGAL/LCT/Metric_operations.h>
#include <CGAL/LCT/IO/Medit.h>

#include "test_meshes.h"

#include <gtest/gtest.h>
#include "lct_test_tools.h"

#include <cmath>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <sys/wait.h>
#include <random>
#include <vector>

namespace {

namespace lct = CGAL::LCT::parameters;
using CGAL::LCT::Invalid_input_error;

typedef Eigen::Vector2d P2;
typedef Eigen::Vector3d P3;
typedef Eigen::Matrix2d M2;
typedef Eigen::Matrix3d M3;

/// the unit square, n x n cells, interior vertices jittered by up to `jitter` of a cell, each
/// cell cut along a random diagonal
void square_mesh(int n, double jitter, unsigned seed, std::vector<P2>& p, std::vector<std::array<int, 3>>& t)
{
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  p.clear(); t.clear();
  const double h = 1. / n;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      P2 x(i * h, j * h);
      if(i > 0 && i < n && j > 0 && j < n) x += jitter * h * lct_test::random_vector<2>(U, g);
      p.push_back(x);
    }
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if(g() % 2) { t.push_back({{a, b, c}}); t.push_back({{a, c, d}}); }
      else { t.push_back({{a, b, d}}); t.push_back({{b, c, d}}); }
    }
}

/// the unit cube, n^3 cells, interior vertices jittered, each cell cut into the 6 tetrahedra
/// around its main diagonal (conforming), positively oriented
void cube_mesh(int n, double jitter, unsigned seed, std::vector<P3>& p, std::vector<std::array<int, 4>>& t)
{
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  p.clear(); t.clear();
  const double h = 1. / n;
  for(int k = 0; k <= n; ++k)
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i) {
        P3 x(i * h, j * h, k * h);
        if(i > 0 && i < n && j > 0 && j < n && k > 0 && k < n) x += jitter * h * lct_test::random_vector<3>(U, g);
        p.push_back(x);
      }
  auto id = [&](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int k = 0; k < n; ++k)
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
        for(const auto& pr : perm) {
          int c[3] = {i, j, k};
          std::array<int, 4> s;
          s[0] = id(c[0], c[1], c[2]);
          for(int m = 0; m < 3; ++m) { ++c[pr[m]]; s[m + 1] = id(c[0], c[1], c[2]); }
          if((p[s[1]] - p[s[0]]).cross(p[s[2]] - p[s[0]]).dot(p[s[3]] - p[s[0]]) < 0) std::swap(s[2], s[3]);
          t.push_back(s);
        }
}

template <int D>
Eigen::Matrix<double, D, D> random_symmetric(std::mt19937& g)
{
  std::uniform_real_distribution<double> U(-5, 5);
  Eigen::Matrix<double, D, D> A;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) A(i, j) = U(g);
  return 0.5 * (A + A.transpose());
}

template <int D>
Eigen::Matrix<double, D, D> random_spd(std::mt19937& g, double spread)
{
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::Matrix<double, D, D> A;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) A(i, j) = U(g);
  Eigen::HouseholderQR<Eigen::Matrix<double, D, D>> qr(A);
  const Eigen::Matrix<double, D, D> Q = qr.householderQ();
  Eigen::Matrix<double, D, 1> l;
  for(int i = 0; i < D; ++i) l[i] = std::pow(10., spread * U(g));
  return Q * l.asDiagonal() * Q.transpose();
}

/// smallest eigenvalue of A - B relative to the norm of A: >= -tol means A >= B
template <int D>
double loewner_gap(const Eigen::Matrix<double, D, D>& A, const Eigen::Matrix<double, D, D>& B)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es(A - B);
  return es.eigenvalues().minCoeff() / std::max(A.norm(), B.norm());
}

// ------------------------------------------------------------------------------- recovery

TEST(Metric_HessianRecovery, ExactOnQuadratics2D)
{
  std::vector<P2> p; std::vector<std::array<int, 3>> t;
  square_mesh(7, 0.3, 3, p, t);
  std::mt19937 g(5);
  for(int trial = 0; trial < 3; ++trial) {
    const M2 H = random_symmetric<2>(g);
    const P2 b(g() % 7 - 3., g() % 5 - 2.);
    std::vector<double> u;
    for(const auto& x : p) u.push_back(3. + b.dot(x) + 0.5 * x.dot(H * x));
    const auto R = CGAL::LCT::recover_hessians<2>(p, t, u);
    for(std::size_t v = 0; v < p.size(); ++v) ASSERT_LT((R[v] - H).norm(), 1e-10 * H.norm()) << "vertex " << v;
  }
}

TEST(Metric_HessianRecovery, ExactOnQuadraticsOnStretchedMeshes)
{
  // adapted meshes are anisotropic: patches stretched 1:10^4 (the fit runs in the patch's
  // whitened coordinates, else its conditioning test would refuse every ring)
  std::vector<P2> p; std::vector<std::array<int, 3>> t;
  square_mesh(12, 0.3, 9, p, t);
  const double c = std::cos(0.4), s = std::sin(0.4);
  for(auto& x : p) x = P2(c * x[0] - s * 1e-4 * x[1], s * x[0] + c * 1e-4 * x[1]);
  // a quadratic whose Hessian fits the mesh (as on an adapted mesh): 10^8 times larger across
  const M2 Q = (M2() << c, -s, s, c).finished();
  const M2 H = Q * (M2() << 2., 0., 0., -3e8).finished() * Q.transpose();
  std::vector<double> u;
  for(const auto& x : p) u.push_back(1. + x[0] + 0.5 * x.dot(H * x));
  const auto R = CGAL::LCT::recover_hessians<2>(p, t, u);
  for(std::size_t v = 0; v < p.size(); ++v) {
    const M2 E = Q.transpose() * (R[v] - H) * Q; // in the mesh's frame, each entry against its scale
    ASSERT_LT(std::abs(E(0, 0)), 1e-6 * 2) << "vertex " << v;
    ASSERT_LT(std::abs(E(0, 1)), 1e-6 * std::sqrt(2 * 3e8)) << "vertex " << v;
    ASSERT_LT(std::abs(E(1, 1)), 1e-6 * 3e8) << "vertex " << v;
  }
}

TEST(Metric_HessianRecovery, ExactOnQuadratics3D)
{
  std::vector<P3> p; std::vector<std::array<int, 4>> t;
  cube_mesh(4, 0.2, 4, p, t);
  std::mt19937 g(6);
  for(int trial = 0; trial < 3; ++trial) {
    const M3 H = random_symmetric<3>(g);
    std::vector<double> u;
    for(const auto& x : p) u.push_back(-1. + x.sum() + 0.5 * x.dot(H * x));
    const auto R = CGAL::LCT::recover_hessians<3>(p, t, u);
    for(std::size_t v = 0; v < p.size(); ++v) ASSERT_LT((R[v] - H).norm(), 1e-10 * H.norm()) << "vertex " << v;
  }
}

TEST(Metric_HessianRecovery, ExactOnQuadraticsOnATiltedPlaneSurface)
{
  std::vector<P2> q; std::vector<std::array<int, 3>> t;
  square_mesh(8, 0.3, 7, q, t);
  std::mt19937 g(8);
  const M3 R = Eigen::AngleAxisd(0.7, P3(1, 2, -0.5).normalized()).toRotationMatrix();
  std::vector<P3> p;
  for(const auto& x : q) p.push_back(R * P3(2 * x[0], x[1], 0.) + P3(1, 2, 3));
  const M3 H = random_symmetric<3>(g);
  std::vector<double> u;
  for(const auto& x : p) u.push_back(x.dot(H * x) / 2 + x[2]);
  const auto Hs = CGAL::LCT::recover_surface_hessians(p, t, u);
  const P3 n = R.col(2);
  const M3 P = M3::Identity() - n * n.transpose();
  const M3 expected = P * H * P;
  for(std::size_t v = 0; v < p.size(); ++v) ASSERT_LT((Hs[v] - expected).norm(), 1e-10 * H.norm()) << "vertex " << v;
}

/// max error of the recovered Hessian over interior and boundary vertices
template <int D, typename Mesh, typename F, typename HF>
void recovery_errors(const Mesh& mesh, const F& f, const HF& hf, double& interior, double& boundary)
{
  const auto& p = mesh.first;
  std::vector<double> u;
  for(const auto& x : p) u.push_back(f(x));
  const auto R = CGAL::LCT::recover_hessians<D>(p, mesh.second, u);
  interior = boundary = 0;
  for(std::size_t v = 0; v < p.size(); ++v) {
    bool on_b = false;
    for(int k = 0; k < D; ++k) on_b = on_b || p[v][k] < 1e-12 || p[v][k] > 1 - 1e-12;
    const double e = (R[v] - hf(p[v])).norm();
    (on_b ? boundary : interior) = std::max(on_b ? boundary : interior, e);
  }
}

TEST(Metric_HessianRecovery, SecondOrderOnSmoothFields2D)
{
  auto f = [](const P2& x) { return std::sin(2 * x[0] + x[1]) * std::exp(x[1]); };
  auto hf = [](const P2& x) {
    const double s = std::sin(2 * x[0] + x[1]), c = std::cos(2 * x[0] + x[1]), e = std::exp(x[1]);
    M2 H;
    H << -4 * s * e, (-2 * s + 2 * c) * e, (-2 * s + 2 * c) * e, (-s + 2 * c + s) * e;
    return H;
  };
  double ei[3], eb[3];
  for(int l = 0; l < 3; ++l) {
    std::pair<std::vector<P2>, std::vector<std::array<int, 3>>> m;
    square_mesh(10 << l, 0.25, 11 + l, m.first, m.second);
    recovery_errors<2>(m, f, hf, ei[l], eb[l]);
  }
  const double oi = std::log2(ei[1] / ei[2]), ob = std::log2(eb[1] / eb[2]);
  std::printf("2D recovery, max error (interior / boundary) at h = 1/10, 1/20, 1/40: %.3g/%.3g %.3g/%.3g %.3g/%.3g; "
              "order %.2f / %.2f\n", ei[0], eb[0], ei[1], eb[1], ei[2], eb[2], oi, ob);
  EXPECT_GT(oi, 1.5);
  EXPECT_GT(ob, 1.5); // the boundary is not the weak spot: the same order
  EXPECT_LT(eb[2], 3 * ei[2]);
}

TEST(Metric_HessianRecovery, SecondOrderOnSmoothFields3D)
{
  auto f = [](const P3& x) { return std::sin(2 * x[0] + x[1] - x[2]) * std::exp(x[1]); };
  auto hf = [](const P3& x) {
    const double s = std::sin(2 * x[0] + x[1] - x[2]), c = std::cos(2 * x[0] + x[1] - x[2]), e = std::exp(x[1]);
    const P3 a(2, 1, -1);
    // d2/dxi dxj of s(a.x) e^y = -s a_i a_j e + c (a_i d_jy + a_j d_iy) e + s d_iy d_jy e
    M3 H = -s * e * a * a.transpose();
    const P3 ey(0, 1, 0);
    H += c * e * (a * ey.transpose() + ey * a.transpose()) + s * e * ey * ey.transpose();
    return H;
  };
  double ei[3], eb[3];
  for(int l = 0; l < 3; ++l) {
    std::pair<std::vector<P3>, std::vector<std::array<int, 4>>> m;
    cube_mesh(6 << l, 0.15, 21 + l, m.first, m.second);
    recovery_errors<3>(m, f, hf, ei[l], eb[l]);
  }
  const double oi = std::log2(ei[1] / ei[2]), ob = std::log2(eb[1] / eb[2]);
  std::printf("3D recovery, max error (interior / boundary) at h = 1/6, 1/12, 1/24: %.3g/%.3g %.3g/%.3g %.3g/%.3g; "
              "order %.2f / %.2f\n", ei[0], eb[0], ei[1], eb[1], ei[2], eb[2], oi, ob);
  EXPECT_GT(oi, 1.5);
  EXPECT_GT(ob, 1.5);
  EXPECT_LT(eb[2], 8 * ei[2]); // one-sided patches at the cube's edges and corners: a larger constant
}

TEST(Metric_HessianRecovery, SurfaceConvergesToTheRiemannianHessianOnASphere)
{
  // F(x) = x^T A x / 2 + b.x restricted to the unit sphere: Hess = P (A - (grad F . x) I) P
  const M3 A = (M3() << 2, 1, 0, 1, -1, 0.5, 0, 0.5, 3).finished();
  const P3 b(1, -2, 0.5);
  double err[3];
  for(int l = 0; l < 3; ++l) {
    std::vector<P3> p; lct_test::Faces f;
    lct_test::icosphere(3 + l, 1., p, f);
    std::vector<double> u;
    for(const auto& x : p) u.push_back(0.5 * x.dot(A * x) + b.dot(x));
    const auto H = CGAL::LCT::recover_surface_hessians(p, f, u);
    err[l] = 0;
    for(std::size_t v = 0; v < p.size(); ++v) {
      const P3 n = p[v];
      const M3 P = M3::Identity() - n * n.transpose();
      const M3 ex = P * (A - (A * n + b).dot(n) * M3::Identity()) * P;
      err[l] = std::max(err[l], (H[v] - ex).norm());
    }
  }
  const double order = std::log2(err[1] / err[2]);
  std::printf("surface recovery on the unit sphere, max error at levels 3, 4, 5: %.3g %.3g %.3g; order %.2f\n", err[0],
              err[1], err[2], order);
  EXPECT_GT(order, 1.5);
}

TEST(Metric_HessianRecovery, BadInputIsNamed)
{
  std::vector<P2> p; std::vector<std::array<int, 3>> t;
  square_mesh(3, 0, 1, p, t);
  std::vector<double> u(p.size(), 1.);
  EXPECT_THROW(CGAL::LCT::recover_hessians<2>(p, t, std::vector<double>(3, 1.)), Invalid_input_error);
  u[4] = std::nan("");
  try { CGAL::LCT::recover_hessians<2>(p, t, u); FAIL(); }
  catch(const Invalid_input_error& e) { EXPECT_NE(std::string(e.what()).find("vertex 4"), std::string::npos) << e.what(); }
  u[4] = 1;
  // one triangle: its vertices cannot determine a quadratic
  std::vector<P2> q = {P2(0, 0), P2(1, 0), P2(0, 1)};
  EXPECT_THROW(CGAL::LCT::recover_hessians<2>(q, {{{0, 1, 2}}}, {0., 1., 2.}), Invalid_input_error);
  t[0][1] = 99;
  EXPECT_THROW(CGAL::LCT::recover_hessians<2>(p, t, u), Invalid_input_error);
}

// ----------------------------------------------------------------------------- operations

TEST(Metric_Operations, IntersectionUnitBallLiesInBothAndIsTheSmallerOne)
{
  std::mt19937 g(31);
  for(int trial = 0; trial < 200; ++trial) {
    const M3 A = random_spd<3>(g, 3), B = random_spd<3>(g, 3);
    const M3 I = CGAL::LCT::intersect_metrics<3>(A, B);
    // unit ball of I inside both: I >= A and I >= B
    EXPECT_GT(loewner_gap<3>(I, A), -1e-9);
    EXPECT_GT(loewner_gap<3>(I, B), -1e-9);
    // and it is tight: along each of the reduction's directions it equals one of them
    Eigen::GeneralizedSelfAdjointEigenSolver<M3> es(B, A);
    for(int k = 0; k < 3; ++k) {
      const P3 v = es.eigenvectors().col(k);
      const double vi = v.dot(I * v), va = v.dot(A * v), vb = v.dot(B * v);
      EXPECT_NEAR(vi, std::max(va, vb), 1e-8 * vi);
    }
    // one contains the other: the intersection is the larger metric
    const M3 C = A + random_spd<3>(g, 1);
    EXPECT_LT((CGAL::LCT::intersect_metrics<3>(A, C) - C).norm(), 1e-9 * C.norm());
    EXPECT_LT((CGAL::LCT::intersect_metrics<3>(C, A) - C).norm(), 1e-9 * C.norm());
    const M2 a = random_spd<2>(g, 2), c = a + random_spd<2>(g, 0);
    EXPECT_LT((CGAL::LCT::intersect_metrics<2>(c, a) - c).norm(), 1e-9 * c.norm());
  }
}

TEST(Metric_Operations, BoundsClampTheEigenvalues)
{
  std::mt19937 g(32);
  for(int trial = 0; trial < 100; ++trial) {
    const M3 M = random_spd<3>(g, 4);
    const double hmin = 0.01, hmax = 1., A = 20;
    const M3 B = CGAL::LCT::bound_metric<3>(M, hmin, hmax, A);
    Eigen::SelfAdjointEigenSolver<M3> e0(M), e1(B);
    const P3 l = e1.eigenvalues();
    EXPECT_GE(l.minCoeff(), 1. / (hmax * hmax) * (1 - 1e-12));
    EXPECT_LE(l.maxCoeff(), 1. / (hmin * hmin) * (1 + 1e-12));
    EXPECT_LE(std::sqrt(l.maxCoeff() / l.minCoeff()), A * (1 + 1e-9));
    // eigenvalues inside the bounds and the ratio are kept, with their directions
    for(int k = 0; k < 3; ++k) {
      const P3 v = e0.eigenvectors().col(k);
      const double lam = e0.eigenvalues()[k];
      if(lam > 1. / (hmax * hmax) && lam < 1. / (hmin * hmin) && lam > l.maxCoeff() / (A * A) * (1 + 1e-9))
        EXPECT_NEAR(v.dot(B * v), lam, 1e-9 * lam);
    }
  }
}

TEST(Metric_Operations, GradationBoundsGrowthAlongEveryEdgeAndOnlyRefines)
{
  std::vector<P2> p; std::vector<std::array<int, 3>> t;
  square_mesh(20, 0.3, 41, p, t);
  // a thin anisotropic layer along x = 0.5: sizes jump by 100 across one edge
  std::vector<M2> M;
  for(const auto& x : p) {
    const double w = std::abs(x[0] - 0.5) < 0.03 ? 1e6 : 1.;
    M.push_back((M2() << w, 0, 0, 4.).finished());
  }
  const std::vector<M2> M0 = M;
  const double beta = 1.5;
  const int sweeps = CGAL::LCT::grade_metrics<2, 3>(p, t, M, beta);
  EXPECT_GT(sweeps, 1);
  for(std::size_t v = 0; v < p.size(); ++v) EXPECT_GT(loewner_gap<2>(M[v], M0[v]), -1e-12); // M' >= M
  // along every edge pq: M_q >= M_p / (1 + l_p ln beta)^2, i.e. the size at q in every direction
  // is at most (1 + l ln beta) times that at p
  bool changed = false;
  for(const auto& e : CGAL::LCT::internal::simplex_edges<3>(t))
    for(int d = 0; d < 2; ++d) {
      const int a = e[d], b = e[1 - d];
      const P2 ab = p[b] - p[a];
      const double l = std::sqrt(ab.dot(M[a] * ab)), eta = 1 + l * std::log(beta);
      EXPECT_GT(loewner_gap<2>(M[b], M[a] / (eta * eta)), -1e-8) << "edge " << a << " " << b;
      changed = changed || (M[b] - M0[b]).norm() > 1e-6 * M0[b].norm();
    }
  EXPECT_TRUE(changed);
  // anisotropy kept: the spanned metrics are scaled copies, the y size is unchanged far away
  EXPECT_NEAR(M[0](1, 1), 4., 1e-9);
}

TEST(Metric_Operations, NormalisationHitsTheComplexity)
{
  auto hess = [](const P2& x) {
    const double k = 20, s = std::tanh(k * (std::sin(5 * x[1]) - 2 * x[0]));
    // the Hessian of tanh(k (sin 5y - 2x)) (the internal front)
    const double d1 = k * (1 - s * s), d2 = -2 * k * k * s * (1 - s * s);
    const P2 gp(-2, 5 * std::cos(5 * x[1]));
    M2 H = d2 * gp * gp.transpose();
    H(1, 1) += d1 * (-25 * std::sin(5 * x[1]));
    return H;
  };
  std::vector<P2> p; std::vector<std::array<int, 3>> t;
  square_mesh(30, 0.3, 51, p, t);
  std::vector<M2> H;
  for(const auto& x : p) H.push_back(hess(x));
  for(double N : {500., 4000.}) {
    for(int variant = 0; variant < 3; ++variant) {
      std::vector<M2> M;
      if(variant == 0) M = CGAL::LCT::hessian_metrics<2>(p, t, H, lct::target_complexity(N));
      else if(variant == 1) M = CGAL::LCT::hessian_metrics<2>(p, t, H, lct::target_complexity(N).norm_exponent(1.).maximum_size(0.2).maximum_anisotropy(50.));
      else M = CGAL::LCT::hessian_metrics<2>(p, t, H, lct::target_complexity(N).gradation(1.3).minimum_size(1e-3));
      const double c = CGAL::LCT::metric_complexity<2>(p, t, M);
      EXPECT_NEAR(c / N, 1., 0.05) << "variant " << variant;
      for(const auto& m : M) {
        Eigen::SelfAdjointEigenSolver<M2> es(m);
        if(variant == 1) {
          EXPECT_GE(es.eigenvalues().minCoeff(), 25 * (1 - 1e-9));
          EXPECT_LE(std::sqrt(es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff()), 50 * (1 + 1e-9));
        }
        if(variant == 2) EXPECT_LE(es.eigenvalues().maxCoeff(), 1e6 * (1 + 1e-9));
      }
    }
  }
  // the L^inf tolerance: M = (2/9) / eps |H|
  const auto M = CGAL::LCT::hessian_metrics<2>(p, t, H, lct::interpolation_error(0.01).maximum_size(10.));
  double top = 0;
  for(const auto& h : H) top = std::max(top, CGAL::LCT::internal::majorant<2>(h, 0.).norm());
  for(std::size_t v = 0; v < p.size(); v += 37) {
    const M2 expected = CGAL::LCT::bound_metric<2>((2. / 9.) / 0.01 * CGAL::LCT::internal::majorant<2>(H[v], 0.), 0., 10.);
    EXPECT_LT((M[v] - expected).norm(), 1e-6 * M[v].norm() + 1e-11 * (2. / 9.) / 0.01 * top) << "vertex " << v;
  }
  // bad parameters are named
  EXPECT_THROW(CGAL::LCT::hessian_metrics<2>(p, t, H, lct::target_complexity(-1.)), Invalid_input_error);
  EXPECT_THROW(CGAL::LCT::hessian_metrics<2>(p, t, H), Invalid_input_error);
  EXPECT_THROW(CGAL::LCT::hessian_metrics<2>(p, t, H, lct::target_complexity(10.).interpolation_error(1.)), Invalid_input_error);
  EXPECT_THROW(CGAL::LCT::hessian_metrics<2>(p, t, H, lct::target_complexity(10.).gradation(0.5)), Invalid_input_error);
  // a complexity the bounds cannot reach: hmax = 0.01 on the unit square needs about 10^4
  EXPECT_THROW(CGAL::LCT::hessian_metrics<2>(p, t, H, lct::target_complexity(100.).maximum_size(0.01)), Invalid_input_error);
}

TEST(Metric_Operations, NormalisationHitsTheComplexity3DAndOnSurfaces)
{
  std::vector<P3> p; std::vector<std::array<int, 4>> t;
  cube_mesh(6, 0.15, 61, p, t);
  std::vector<M3> H;
  for(const auto& x : p) H.push_back((M3() << 100 * (1 + x[0]), 0, 0, 0, 1, 0, 0, 0, 10).finished());
  const auto M = CGAL::LCT::hessian_metrics<3>(p, t, H, lct::target_complexity(2000.).gradation(1.5));
  EXPECT_NEAR(CGAL::LCT::metric_complexity<3>(p, t, M) / 2000., 1., 0.05);

  std::vector<P3> q; lct_test::Faces f;
  lct_test::icosphere(3, 1., q, f);
  std::vector<double> u;
  for(const auto& x : q) u.push_back(std::tanh(10 * x[2]));
  const auto Hs = CGAL::LCT::recover_surface_hessians(q, f, u);
  const auto Ms = CGAL::LCT::surface_hessian_metrics(q, f, Hs, lct::target_complexity(800.).gradation(2.));
  double c = 0;
  for(const auto& tr : f) {
    const double a = 0.5 * (q[tr[1]] - q[tr[0]]).cross(q[tr[2]] - q[tr[0]]).norm();
    for(int k = 0; k < 3; ++k) {
      const Eigen::Matrix<double, 3, 2> B = CGAL::LCT::internal::tangent_basis(q[tr[k]].normalized());
      c += a / 3 * std::sqrt((B.transpose() * Ms[tr[k]] * B).determinant());
    }
  }
  EXPECT_NEAR(c / 800., 1., 0.05);
  const auto frames = CGAL::LCT::internal::surface_frames(q, f);
  for(std::size_t v = 0; v < q.size(); ++v) { // zero along the normal
    const P3 n = frames[v].col(0).cross(frames[v].col(1));
    EXPECT_LT((Ms[v] * n).norm(), 1e-9 * Ms[v].norm());
  }
}

TEST(Metric_Operations, LogEuclideanInterpolation)
{
  std::mt19937 g(71);
  // commuting tensors: the weighted geometric mean of the eigenvalues
  const M2 A = (M2() << 4, 0, 0, 1).finished(), B = (M2() << 1, 0, 0, 100).finished();
  const M2 C = CGAL::LCT::log_euclidean_interpolation<2>({A, B}, {0.5, 0.5});
  EXPECT_NEAR(C(0, 0), 2., 1e-12);
  EXPECT_NEAR(C(1, 1), 10., 1e-12);
  for(int trial = 0; trial < 50; ++trial) {
    const M3 X = random_spd<3>(g, 3), Y = random_spd<3>(g, 3), Z = random_spd<3>(g, 3);
    const double w0 = 0.2, w1 = 0.3, w2 = 0.5;
    const M3 R = CGAL::LCT::log_euclidean_interpolation<3>({X, Y, Z}, {w0, w1, w2});
    EXPECT_TRUE(CGAL::LCT::internal::is_spd<3>(R));
    // the determinant is the weighted geometric mean of the determinants
    EXPECT_NEAR(std::log(R.determinant()),
                w0 * std::log(X.determinant()) + w1 * std::log(Y.determinant()) + w2 * std::log(Z.determinant()), 1e-8);
    // at a vertex it is that vertex's tensor
    EXPECT_LT((CGAL::LCT::log_euclidean_interpolation<3>({X, Y}, {1., 0.}) - X).norm(), 1e-9 * X.norm());
  }
}

TEST(Metric_Operations, TransferToAnotherMesh)
{
  std::vector<P2> p, q; std::vector<std::array<int, 3>> t, tq;
  square_mesh(12, 0.3, 81, p, t);
  square_mesh(17, 0.3, 82, q, tq);
  // a linear field is transferred exactly, a smooth one to second order at the new vertices
  std::vector<double> u;
  for(const auto& x : p) u.push_back(1 + 2 * x[0] - 3 * x[1]);
  const auto r = CGAL::LCT::transfer_field<2>(p, t, u, q);
  for(std::size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(r[i], 1 + 2 * q[i][0] - 3 * q[i][1], 1e-12);
  // metrics: the old vertices get their own tensors back; a point outside gets the closest point's
  std::mt19937 g(83);
  std::vector<M2> M;
  for(std::size_t i = 0; i < p.size(); ++i) M.push_back(random_spd<2>(g, 2));
  const auto back = CGAL::LCT::transfer_metrics<2>(p, t, M, p);
  for(std::size_t i = 0; i < p.size(); ++i) EXPECT_LT((back[i] - M[i]).norm(), 1e-9 * M[i].norm()) << "vertex " << i;
  const auto out = CGAL::LCT::transfer_metrics<2>(p, t, M, {P2(-1, -1)});
  EXPECT_LT((out[0] - M[0]).norm(), 1e-9 * M[0].norm()); // vertex 0 is the corner (0, 0)
  // log-Euclidean inside a simplex: det is the geometric mean, not the (larger) arithmetic one
  const P2 c = (p[t[5][0]] + p[t[5][1]] + p[t[5][2]]) / 3.;
  const M2 m = CGAL::LCT::transfer_metrics<2>(p, t, M, {c})[0];
  double logdet = 0;
  for(int k = 0; k < 3; ++k) logdet += std::log(M[t[5][k]].determinant()) / 3;
  EXPECT_NEAR(std::log(m.determinant()), logdet, 1e-9);
  const CGAL::LCT::Interpolated_metric_field_2 lin(p, t, M);
  EXPECT_GE(lin(c).determinant(), m.determinant() * (1 - 1e-12));
}

TEST(Metric_Operations, BadMeshesAreNamedAndFarTargetsStayDefined)
{
  std::vector<P2> p; std::vector<std::array<int, 3>> t;
  square_mesh(6, 0.3, 91, p, t);
  std::vector<M2> M(p.size(), M2::Identity());
  // an index out of range: grade_metrics and metric_complexity read the arrays through it
  // (found by the Python bindings' checks; before, an out-of-bounds read)
  std::vector<std::array<int, 3>> bad = t;
  bad[3][1] = int(p.size()) + 7;
  try { CGAL::LCT::grade_metrics<2, 3>(p, bad, M, 1.5); FAIL() << "no error"; }
  catch(const CGAL::LCT::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("grade_metrics: simplex 3 has a vertex index out of range"), std::string::npos) << e.what();
  }
  try { CGAL::LCT::metric_complexity<2>(p, bad, M); FAIL() << "no error"; }
  catch(const CGAL::LCT::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("metric_complexity: simplex 3"), std::string::npos) << e.what();
  }
  M.pop_back();
  EXPECT_THROW(CGAL::LCT::metric_complexity<2>(p, t, M), CGAL::LCT::Invalid_input_error);
  // a target far outside the mesh: its grid column was converted to int unclamped (undefined
  // behaviour, caught by the sanitizer build); now it is clamped, and the value is the field's
  // at a point of the mesh's border (which one is a rounding matter that far away)
  std::vector<double> u;
  for(const auto& x : p) u.push_back(1 + x[1]);
  const auto r = CGAL::LCT::transfer_field<2>(p, t, u, {P2(1e300, 0.5), P2(-1e300, -1e300), P2(0.5, 1e20)});
  for(double v : r) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 1. - 1e-12);
    EXPECT_LE(v, 2. + 1e-12);
  }
}

TEST(Metric_Operations, IntersectedFieldsScaledBackToTheComplexity)
{
  std::vector<P2> p; std::vector<std::array<int, 3>> t;
  square_mesh(25, 0.3, 91, p, t);
  std::vector<double> u1, u2;
  for(const auto& x : p) { u1.push_back(std::tanh(20 * (x[0] - 0.5))); u2.push_back(std::tanh(20 * (x[1] - 0.3))); }
  const auto H1 = CGAL::LCT::recover_hessians<2>(p, t, u1), H2 = CGAL::LCT::recover_hessians<2>(p, t, u2);
  const auto M1 = CGAL::LCT::hessian_metrics<2>(p, t, H1, lct::target_complexity(1000.));
  const auto M2s = CGAL::LCT::hessian_metrics<2>(p, t, H2, lct::target_complexity(1000.));
  std::vector<M2> I;
  for(std::size_t v = 0; v < p.size(); ++v) I.push_back(CGAL::LCT::intersect_metrics<2>(M1[v], M2s[v]));
  EXPECT_GT(CGAL::LCT::metric_complexity<2>(p, t, I), 1000.);
  const auto S = CGAL::LCT::scale_metrics_to_complexity<2>(p, t, I, lct::target_complexity(1000.).gradation(1.5));
  EXPECT_NEAR(CGAL::LCT::metric_complexity<2>(p, t, S) / 1000., 1., 0.05);
  // both fronts are followed: refined across x = 0.5 and across y = 0.3
  auto nearest = [&](const P2& x) {
    std::size_t b = 0;
    for(std::size_t v = 0; v < p.size(); ++v) if((p[v] - x).norm() < (p[b] - x).norm()) b = v;
    return b;
  };
  const M2 a = S[nearest(P2(0.5, 0.8))], b = S[nearest(P2(0.1, 0.3))];
  EXPECT_GT(a(0, 0), 10 * a(1, 1));
  EXPECT_GT(b(1, 1), 10 * b(0, 0));
}

// ---------------------------------------------------------------------------------- lct_adapt

#ifdef LCT_BIN_DIR
int run_adapt(const std::string& args)
{
  const std::string cmd = std::string(LCT_BIN_DIR) + "/lct_adapt --quiet " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

void write_scalar_sol(const std::string& file, int dim, const std::vector<double>& u)
{
  CGAL::LCT::IO::Medit_sol s;
  s.dimension = dim;
  s.types = {1};
  s.n_vertices = u.size();
  s.values = u;
  CGAL::LCT::IO::write_medit_sol(file, s);
}

TEST(Metric_LctAdapt, TwoDimensionalStepKeepsReferencesAndFollowsTheFront)
{
  LCT_REQUIRE_TOOLS();
  const std::string dir = ::testing::TempDir();
  const int n = 16;
  std::vector<P2> p; std::vector<std::array<int, 3>> t;
  square_mesh(n, 0.25, 101, p, t);
  for(int j = 0; j <= n; ++j) p[j * (n + 1) + n / 2][0] = 0.5; // a straight interface at x = 0.5
  CGAL::LCT::IO::Medit_mesh m;
  m.dimension = 2;
  for(const auto& x : p) { m.vertices.push_back({{x[0], x[1], 0.}}); m.vertex_refs.push_back(0); }
  m.triangles = t;
  for(const auto& tr : t) m.triangle_refs.push_back((p[tr[0]] + p[tr[1]] + p[tr[2]])[0] / 3 < 0.5 ? 1 : 2);
  auto ref_of = [](const P2& a, const P2& b) {
    if(a[1] == 0 && b[1] == 0) return 1;
    if(a[0] == 1 && b[0] == 1) return 2;
    if(a[1] == 1 && b[1] == 1) return 3;
    if(a[0] == 0 && b[0] == 0) return 4;
    if(a[0] == 0.5 && b[0] == 0.5) return 5;
    return 0;
  };
  for(const auto& e : CGAL::LCT::internal::simplex_edges<3>(t)) {
    const int r = ref_of(p[e[0]], p[e[1]]);
    if(r) { m.edges.push_back(e); m.edge_refs.push_back(r); }
  }
  auto u = [](const P2& x) { return std::tanh(10 * (x[0] + x[1] - 0.8)); };
  std::vector<double> uv;
  for(const auto& x : p) uv.push_back(u(x));
  CGAL::LCT::IO::write_medit_mesh(dir + "adapt_in.mesh", m);
  write_scalar_sol(dir + "adapt_u.sol", 2, uv);
  ASSERT_EQ(run_adapt("--mesh " + dir + "adapt_in.mesh --field " + dir + "adapt_u.sol --complexity 400 --gradation 2 -o " +
                      dir + "adapt_out.mesh --field-out " + dir + "adapt_uo.sol --metric-out " + dir + "adapt_m.sol"), 0);
  const auto o = CGAL::LCT::IO::read_medit_mesh(dir + "adapt_out.mesh");
  std::vector<P2> q;
  for(const auto& v : o.vertices) q.emplace_back(v[0], v[1]);
  EXPECT_GT(q.size(), 250u);
  EXPECT_LT(q.size(), 1200u);
  // every edge keeps the reference of the side or interface it lies on, and all of them are there
  std::set<int> seen;
  ASSERT_EQ(o.edges.size(), o.edge_refs.size());
  for(std::size_t e = 0; e < o.edges.size(); ++e) {
    EXPECT_EQ(ref_of(q[o.edges[e][0]], q[o.edges[e][1]]), o.edge_refs[e]) << "edge " << e;
    seen.insert(o.edge_refs[e]);
  }
  EXPECT_EQ(seen, (std::set<int>{1, 2, 3, 4, 5}));
  // the subdomains: each triangle on its side of the interface
  ASSERT_EQ(o.triangles.size(), o.triangle_refs.size());
  for(std::size_t k = 0; k < o.triangles.size(); ++k) {
    const auto& tr = o.triangles[k];
    EXPECT_EQ((q[tr[0]] + q[tr[1]] + q[tr[2]])[0] / 3 < 0.5 ? 1 : 2, o.triangle_refs[k]) << "triangle " << k;
  }
  // the corners and the interface's end points are kept
  for(const P2& c : {P2(0, 0), P2(1, 0), P2(1, 1), P2(0, 1), P2(0.5, 0), P2(0.5, 1)}) {
    bool found = false;
    for(const auto& x : q) found = found || (x - c).norm() == 0;
    EXPECT_TRUE(found) << c.transpose();
  }
  // the field on the new mesh, and denser along the front than away from it
  const auto so = CGAL::LCT::IO::read_medit_sol(dir + "adapt_uo.sol");
  ASSERT_EQ(so.n_vertices, q.size());
  double near = 0, far = 0;
  // the transfer interpolates the P1 field of the 16 x 16 source: across the front its error
  // reaches h^2 |u''| / 8 = 0.088^2 * 154 / 8 = 0.15 (diagonal edges h = 0.088, |u''| <= 0.77 * 200),
  // more on the jittered triangles; a value taken from a wrong triangle would be off by up to 2
  for(std::size_t v = 0; v < q.size(); ++v) {
    EXPECT_NEAR(so.values[v], u(q[v]), 0.25) << "vertex " << v;
    const double d = std::abs(q[v][0] + q[v][1] - 0.8) / std::sqrt(2.);
    (d < 0.1 ? near : far) += 1;
  }
  EXPECT_GT(near / 0.2, 3 * far / 0.8); // the band of width 0.2 around the front covers about 0.2 of the area
  EXPECT_EQ(CGAL::LCT::IO::read_medit_sol(dir + "adapt_m.sol").n_vertices, p.size());
  // bad input: a field with the wrong number of values, a missing option, a bad number
  write_scalar_sol(dir + "adapt_bad.sol", 2, std::vector<double>(7, 1.));
  EXPECT_EQ(run_adapt("--mesh " + dir + "adapt_in.mesh --field " + dir + "adapt_bad.sol --complexity 400 -o " + dir + "x.mesh"), 2);
  EXPECT_EQ(run_adapt("--mesh " + dir + "adapt_in.mesh --field " + dir + "adapt_u.sol -o " + dir + "x.mesh"), 2);
  EXPECT_EQ(run_adapt("--mesh " + dir + "adapt_in.mesh --field " + dir + "adapt_u.sol --complexity -3 -o " + dir + "x.mesh"), 2);
  EXPECT_EQ(run_adapt("--mesh " + dir + "adapt_in.mesh --field " + dir + "adapt_u.sol --complexity 400 --gradation 1 -o " + dir + "x.mesh"), 2);
  EXPECT_EQ(run_adapt("--mesh " + dir + "missing.mesh --field " + dir + "adapt_u.sol --complexity 400 -o " + dir + "x.mesh"), 2);
}

TEST(Metric_LctAdapt, VolumeStepKeepsTheBoundaryReferences)
{
  LCT_REQUIRE_TOOLS();
  const std::string dir = ::testing::TempDir();
  std::vector<P3> p; std::vector<std::array<int, 4>> t;
  cube_mesh(4, 0.15, 111, p, t);
  CGAL::LCT::IO::Medit_mesh m;
  m.dimension = 3;
  for(const auto& x : p) { m.vertices.push_back({{x[0], x[1], x[2]}}); m.vertex_refs.push_back(0); }
  m.tetrahedra = t;
  m.tetrahedron_refs.assign(t.size(), 3);
  auto face_ref = [](const P3& c) { // the cube's faces: 1 + 2 axis + (upper side)
    for(int k = 0; k < 3; ++k) {
      if(std::abs(c[k]) < 1e-12) return 1 + 2 * k;
      if(std::abs(c[k] - 1) < 1e-12) return 2 + 2 * k;
    }
    return 0;
  };
  std::map<std::array<int, 3>, int> cnt;
  for(const auto& tt : t)
    for(int s = 0; s < 4; ++s) {
      std::array<int, 3> f; int k = 0;
      for(int j = 0; j < 4; ++j) if(j != s) f[k++] = tt[j];
      std::sort(f.begin(), f.end());
      ++cnt[f];
    }
  for(const auto& kv : cnt)
    if(kv.second == 1) {
      m.triangles.push_back(kv.first);
      m.triangle_refs.push_back(face_ref((p[kv.first[0]] + p[kv.first[1]] + p[kv.first[2]]) / 3));
    }
  std::vector<double> uv;
  for(const auto& x : p) uv.push_back(std::tanh(8 * (x[2] - 0.4)));
  CGAL::LCT::IO::write_medit_mesh(dir + "adapt3_in.mesh", m);
  write_scalar_sol(dir + "adapt3_u.sol", 3, uv);
  ASSERT_EQ(run_adapt("--mesh " + dir + "adapt3_in.mesh --field " + dir + "adapt3_u.sol --complexity 150 --max-anisotropy 10 -o " +
                      dir + "adapt3_out.mesh"), 0);
  const auto o = CGAL::LCT::IO::read_medit_mesh(dir + "adapt3_out.mesh");
  EXPECT_GT(o.vertices.size(), 60u);
  ASSERT_EQ(o.triangles.size(), o.triangle_refs.size());
  ASSERT_FALSE(o.triangles.empty());
  std::set<int> seen;
  for(std::size_t f = 0; f < o.triangles.size(); ++f) {
    P3 c = P3::Zero();
    for(int k = 0; k < 3; ++k) c += P3(o.vertices[o.triangles[f][k]][0], o.vertices[o.triangles[f][k]][1], o.vertices[o.triangles[f][k]][2]) / 3;
    EXPECT_EQ(face_ref(c), o.triangle_refs[f]) << "face " << f;
    seen.insert(o.triangle_refs[f]);
  }
  EXPECT_EQ(seen.size(), 6u);
  for(int r : o.tetrahedron_refs) EXPECT_EQ(r, 3);
}

// the L2 norm over a sphere's triangulation of (P1 interpolant of u) - u, u taken at the sample's
// projection on the unit sphere (28 barycentric samples per triangle)
double sphere_l2_interpolation_error(const std::vector<P3>& p, const std::vector<std::array<int, 3>>& t,
                                     const std::function<double(const P3&)>& u)
{
  double s = 0;
  for(const auto& tr : t) {
    const double area = 0.5 * (p[tr[1]] - p[tr[0]]).cross(p[tr[2]] - p[tr[0]]).norm();
    double e2 = 0;
    int n = 0;
    for(int i = 0; i <= 6; ++i)
      for(int j = 0; i + j <= 6; ++j, ++n) {
        const double b1 = i / 6., b2 = j / 6., b0 = 1 - b1 - b2;
        const P3 x = b0 * p[tr[0]] + b1 * p[tr[1]] + b2 * p[tr[2]];
        const double e = b0 * u(p[tr[0]]) + b1 * u(p[tr[1]]) + b2 * u(p[tr[2]]) - u(x.normalized());
        e2 += e * e;
      }
    s += area * e2 / n;
  }
  return std::sqrt(s);
}

TEST(Metric_LctAdapt, SurfaceStepFollowsTheFrontOnTheSurface)
{
  LCT_REQUIRE_TOOLS();
  const std::string dir = ::testing::TempDir();
  std::vector<P3> p;
  lct_test::Faces t;
  lct_test::icosphere(4, 1., p, t); // 2562 vertices
  CGAL::LCT::IO::Medit_mesh m;
  m.dimension = 3;
  for(const auto& x : p) { m.vertices.push_back({{x[0], x[1], x[2]}}); m.vertex_refs.push_back(0); }
  m.triangles = t;
  for(const auto& tr : t) m.triangle_refs.push_back((p[tr[0]] + p[tr[1]] + p[tr[2]])[2] > 0 ? 2 : 1);
  auto u = [](const P3& x) { return std::tanh(20 * (x[2] - 0.3)); };
  std::vector<double> uv;
  for(const auto& x : p) uv.push_back(u(x));
  CGAL::LCT::IO::write_medit_mesh(dir + "adapt_s_in.mesh", m);
  write_scalar_sol(dir + "adapt_s_u.sol", 3, uv);
  ASSERT_EQ(run_adapt("--mesh " + dir + "adapt_s_in.mesh --field " + dir + "adapt_s_u.sol --vertices 1500 -o " + dir +
                      "adapt_s_out.mesh --field-out " + dir + "adapt_s_uo.sol --metric-out " + dir + "adapt_s_m.sol"), 0);
  const auto o = CGAL::LCT::IO::read_medit_mesh(dir + "adapt_s_out.mesh");
  std::vector<P3> q;
  for(const auto& v : o.vertices) q.emplace_back(v[0], v[1], v[2]);
  EXPECT_NEAR(double(q.size()), 1500., 150.);
  ASSERT_TRUE(o.tetrahedra.empty());
  ASSERT_EQ(o.triangles.size(), 2 * q.size() - 4); // a closed surface of genus 0
  // on the input surface (no point of it is nearer the centre than the nearest plane of its
  // faces), and no chord of the result cuts across the sphere (the geometric metric, --hausdorff 1e-3)
  double depth = 1;
  for(const auto& tr : t)
    depth = std::min(depth, std::abs((p[tr[1]] - p[tr[0]]).cross(p[tr[2]] - p[tr[0]]).normalized().dot(p[tr[0]])));
  for(const auto& x : q) {
    EXPECT_LE(x.norm(), 1 + 1e-9);
    EXPECT_GE(x.norm(), depth - 1e-9);
  }
  double sag = 0;
  for(const auto& tr : o.triangles) sag = std::max(sag, 1 - ((q[tr[0]] + q[tr[1]] + q[tr[2]]) / 3).norm());
  EXPECT_LT(sag, 0.02);
  // the adapted 1500 vertices interpolate the front far better than the uniform 2562
  const double e_in = sphere_l2_interpolation_error(p, t, u), e_out = sphere_l2_interpolation_error(q, o.triangles, u);
  std::printf("surface step: %zu -> %zu vertices, L2 interpolation error %.4g -> %.4g, largest sag %.3g\n", p.size(), q.size(),
              e_in, e_out, sag);
  EXPECT_LT(e_out, 0.3 * e_in);
  // references: each triangle keeps its hemisphere's (away from the input's ragged border)
  ASSERT_EQ(o.triangle_refs.size(), o.triangles.size());
  std::set<int> seen;
  for(std::size_t k = 0; k < o.triangles.size(); ++k) {
    const double z = ((q[o.triangles[k][0]] + q[o.triangles[k][1]] + q[o.triangles[k][2]]) / 3)[2];
    if(std::abs(z) > 0.15) EXPECT_EQ(o.triangle_refs[k], z > 0 ? 2 : 1) << "triangle " << k;
    seen.insert(o.triangle_refs[k]);
  }
  EXPECT_EQ(seen, (std::set<int>{1, 2}));
  EXPECT_FALSE(o.edges.empty()); // the border between the references is a feature line
  // the field on the new vertices (the P1 field of the uniform mesh there: its error across the front)
  const auto so = CGAL::LCT::IO::read_medit_sol(dir + "adapt_s_uo.sol");
  ASSERT_EQ(so.n_vertices, q.size());
  for(std::size_t v = 0; v < q.size(); ++v) EXPECT_NEAR(so.values[v], u(q[v]), 0.25) << "vertex " << v;
  EXPECT_EQ(CGAL::LCT::IO::read_medit_sol(dir + "adapt_s_m.sol").n_vertices, p.size());
  // bad input: a vertex on no triangle
  m.vertices.push_back({{3., 0., 0.}});
  m.vertex_refs.push_back(0);
  uv.push_back(0.);
  CGAL::LCT::IO::write_medit_mesh(dir + "adapt_s_bad.mesh", m);
  write_scalar_sol(dir + "adapt_s_bad.sol", 3, uv);
  EXPECT_EQ(run_adapt("--mesh " + dir + "adapt_s_bad.mesh --field " + dir + "adapt_s_bad.sol --vertices 1500 -o " + dir + "x.mesh"), 2);
}
#endif

} // namespace
