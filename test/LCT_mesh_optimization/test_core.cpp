// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors

// Unit tests of the dimension-generic LCT core (Fu et al. 2014, Sections 3.2-3.3) and of the
// metric fields: CGAL/LCT/internal/{core,line_search,metric_tensors}.h, the metric field classes,
// Interpolated_metric_field_2 and the paper's analytic metrics. Closed forms, exact quadrature and
// finite differences; no CGAL mesh type is involved.

#include <CGAL/LCT/internal/Alternating_driver.h>
#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/line_search.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <CGAL/LCT/Hessian_metric_field.h>
#include <CGAL/LCT/Interpolated_metric_field.h>
#include <CGAL/LCT/Paper_metric_fields_2.h>
#include <CGAL/LCT/Scaled_metric_field.h>
#include <CGAL/LCT/Uniform_metric_field.h>

#include <CGAL/LCT/Quality_report_2.h>
#include <gtest/gtest.h>
#include "test_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

namespace {

using namespace CGAL::LCT;
using namespace CGAL::LCT::internal;

const double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------ helpers
template <int D>
Vec<D> random_vec(std::mt19937& rng, double lo = -1., double hi = 1.)
{
  std::uniform_real_distribution<double> U(lo, hi);
  Vec<D> v;
  for(int i = 0; i < D; ++i) v[i] = U(rng);
  return v;
}

/// random SPD matrix Q diag(l) Q^T with eigenvalues in [lmin, lmax]
template <int D>
Mat<D> random_spd(std::mt19937& rng, double lmin = 0.2, double lmax = 5.)
{
  std::normal_distribution<double> N(0., 1.);
  Mat<D> A;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) A(i, j) = N(rng);
  Eigen::HouseholderQR<Mat<D>> qr(A);
  const Mat<D> Q = qr.householderQ();
  std::uniform_real_distribution<double> U(std::log(lmin), std::log(lmax));
  Vec<D> l;
  for(int i = 0; i < D; ++i) l[i] = std::exp(U(rng));
  const Mat<D> M = Q * l.asDiagonal() * Q.transpose();
  return 0.5 * (M + M.transpose());
}

/// random symmetric (indefinite in general) matrix
template <int D>
Mat<D> random_symmetric(std::mt19937& rng)
{
  std::normal_distribution<double> N(0., 2.);
  Mat<D> A;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) A(i, j) = N(rng);
  return 0.5 * (A + A.transpose());
}

/// a random simplex with positive orientation and not too flat (volume >= 1e-2 * D!-normalised)
template <int D>
Simplex_points<D> random_simplex(std::mt19937& rng, double spread = 2.)
{
  for(;;) {
    Simplex_points<D> p;
    const Vec<D> c = random_vec<D>(rng, -3., 3.);
    for(int i = 0; i <= D; ++i) p[i] = c + random_vec<D>(rng, -spread, spread);
    double vol = signed_volume<D>(p);
    if(vol < 0) { std::swap(p[0], p[1]); vol = -vol; }
    if(vol > 0.05 * std::pow(spread, D)) return p;
  }
}

template <int D>
double quadratic(const Vec<D>& x, const Mat<D>& H) { return 0.5 * x.dot(H * x); }

/// exact integral over a triangle of (uhat - u), u = x^T H x / 2, by the 3 edge-midpoint rule
/// (exact for quadratics); uhat is the linear interpolant of u at the vertices
double exact_interpolation_error_2(const Simplex_points<2>& p, const Mat<2>& H)
{
  const double area = std::abs(signed_volume<2>(p));
  double s = 0.;
  for(int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const Vec<2> m = 0.5 * (p[i] + p[j]);
    const double uhat = 0.5 * (quadratic<2>(p[i], H) + quadratic<2>(p[j], H)); // linear along the edge
    s += uhat - quadratic<2>(m, H);
  }
  return area * s / 3.;
}

/// second check: the quality report's subdivided 7-point degree-5 rule (exact for quadratics,
/// so `n` is only kept for the call sites)
double subdivided_interpolation_error_2(const Simplex_points<2>& P, const Mat<2>& H, int /*n*/)
{
  return CGAL::LCT::internal::odt_triangle_error(P, [&](const Vec<2>& x) { return quadratic<2>(x, H); });
}

/// exact integral over a tetrahedron of (uhat - u) by the 4-point degree-2 rule
double exact_interpolation_error_3(const Simplex_points<3>& p, const Mat<3>& H)
{
  const double a = 0.5854101966249685, b = 0.1381966011250105; // (5 + 3 sqrt 5)/20, (5 - sqrt 5)/20
  const double vol = std::abs(signed_volume<3>(p));
  double u[4];
  for(int i = 0; i < 4; ++i) u[i] = quadratic<3>(p[i], H);
  double s = 0.;
  for(int q = 0; q < 4; ++q) {
    double bc[4] = {b, b, b, b};
    bc[q] = a;
    Vec<3> x = Vec<3>::Zero();
    double uh = 0.;
    for(int i = 0; i < 4; ++i) { x += bc[i] * p[i]; uh += bc[i] * u[i]; }
    s += 0.25 * (uh - quadratic<3>(x, H));
  }
  return vol * s;
}

template <int D>
double rel_err(const Vec<D>& a, const Vec<D>& b, double floor = 0.)
{
  return (a - b).norm() / std::max(floor, std::max(a.norm(), b.norm()));
}

// ------------------------------------------------------------------------------------------ 1. energy
TEST(Core_Energy, MatchesExactQuadrature2D)
{
  std::mt19937 rng(12345);
  for(int trial = 0; trial < 200; ++trial) {
    const Simplex_points<2> p = random_simplex<2>(rng);
    const Mat<2> H = random_spd<2>(rng, 0.01, 100.);
    const double E = simplex_energy<2>(p, H);
    const double I = exact_interpolation_error_2(p, H);
    EXPECT_GT(E, 0.);
    EXPECT_NEAR(E, I, 1e-12 * std::abs(I)) << "trial " << trial;
  }
}

TEST(Core_Energy, MatchesSubdividedHighOrderQuadrature2D)
{
  // independent of the midpoint rule: degree-5 rule on a 6x6 subdivision (exact for quadratics too)
  std::mt19937 rng(777);
  for(int trial = 0; trial < 30; ++trial) {
    const Simplex_points<2> p = random_simplex<2>(rng);
    const Mat<2> H = random_spd<2>(rng, 0.05, 20.);
    EXPECT_NEAR(simplex_energy<2>(p, H), subdivided_interpolation_error_2(p, H, 6),
                1e-10 * simplex_energy<2>(p, H));
  }
}

TEST(Core_Energy, MatchesExactQuadrature3D)
{
  std::mt19937 rng(4242);
  for(int trial = 0; trial < 200; ++trial) {
    const Simplex_points<3> p = random_simplex<3>(rng);
    const Mat<3> H = random_spd<3>(rng, 0.01, 100.);
    const double E = simplex_energy<3>(p, H);
    const double I = exact_interpolation_error_3(p, H);
    EXPECT_GT(E, 0.);
    EXPECT_NEAR(E, I, 1e-11 * std::abs(I)) << "trial " << trial;
  }
}

TEST(Core_Energy, ClosedFormsAndInvariances)
{
  // unit right triangle, H = I: |tau| = 1/2, sum |e|^2 = 1 + 1 + 2, E = 1/2 * 4 / 24 = 1/12
  Simplex_points<2> t = {{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0, 1)}};
  EXPECT_NEAR(simplex_energy<2>(t, Mat<2>::Identity()), 1. / 12., 1e-15);
  EXPECT_NEAR(edge_form<2>(t, Mat<2>::Identity()), 2., 1e-15);
  EXPECT_NEAR(signed_volume<2>(t), 0.5, 1e-15);
  // unit corner tetrahedron, H = I: |tau| = 1/6, sum |e|^2 = 3 * 1 + 3 * 2 = 9, E = (1/6) * 9 / 40
  Simplex_points<3> T = {{Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(0, 1, 0), Vec<3>(0, 0, 1)}};
  EXPECT_NEAR(simplex_energy<3>(T, Mat<3>::Identity()), 9. / 240., 1e-15);
  EXPECT_NEAR(signed_volume<3>(T), 1. / 6., 1e-15);

  std::mt19937 rng(99);
  for(int trial = 0; trial < 50; ++trial) {
    Simplex_points<2> p = random_simplex<2>(rng);
    const Mat<2> H = random_spd<2>(rng);
    const double E = simplex_energy<2>(p, H);
    // translation invariance (the linear part of u does not matter)
    Simplex_points<2> q = p;
    const Vec<2> d = random_vec<2>(rng, -10, 10);
    for(auto& x : q) x += d;
    EXPECT_NEAR(simplex_energy<2>(q, H), E, 1e-11 * E);
    // orientation invariance (|tau| is unsigned), vertex permutation invariance
    Simplex_points<2> r = {{p[1], p[0], p[2]}};
    EXPECT_LT(signed_volume<2>(r), 0.);
    EXPECT_NEAR(simplex_energy<2>(r, H), E, 1e-13 * E);
    Simplex_points<2> s = {{p[2], p[0], p[1]}};
    EXPECT_NEAR(simplex_energy<2>(s, H), E, 1e-13 * E);
    // homogeneity: linear in H, degree D + 2 = 4 in the coordinates
    EXPECT_NEAR(simplex_energy<2>(p, 3. * H), 3. * E, 1e-13 * E);
    Simplex_points<2> z = p;
    for(auto& x : z) x *= 2.;
    EXPECT_NEAR(simplex_energy<2>(z, H), 16. * E, 1e-12 * E);
  }
  // degenerate simplex: zero energy
  Simplex_points<2> flat = {{Vec<2>(0, 0), Vec<2>(1, 1), Vec<2>(2, 2)}};
  EXPECT_EQ(simplex_energy<2>(flat, Mat<2>::Identity()), 0.);
}

TEST(Core_Energy, SimplexTensorIsMeanOfVertexTensors)
{
  std::mt19937 rng(5);
  Simplex_tensors<2> m2 = {{random_spd<2>(rng), random_spd<2>(rng), random_spd<2>(rng)}};
  EXPECT_LT((simplex_tensor<2>(m2) - (m2[0] + m2[1] + m2[2]) / 3.).cwiseAbs().maxCoeff(), 1e-14);
  Simplex_tensors<3> m3 = {{random_spd<3>(rng), random_spd<3>(rng), random_spd<3>(rng), random_spd<3>(rng)}};
  EXPECT_LT((simplex_tensor<3>(m3) - (m3[0] + m3[1] + m3[2] + m3[3]) / 4.).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Core_Energy, MetricLength)
{
  std::mt19937 rng(6);
  for(int trial = 0; trial < 20; ++trial) {
    const Vec<2> p = random_vec<2>(rng), q = random_vec<2>(rng);
    const Mat<2> A = random_spd<2>(rng), B = random_spd<2>(rng);
    const Vec<2> e = q - p;
    EXPECT_NEAR(metric_length<2>(p, q, A, A), std::sqrt(e.dot(A * e)), 1e-14);
    EXPECT_NEAR(metric_length<2>(p, q, A, B), std::sqrt(0.5 * e.dot(A * e) + 0.5 * e.dot(B * e)), 1e-14);
    EXPECT_NEAR(metric_length<2>(p, q, A, B), metric_length<2>(q, p, B, A), 1e-14);
  }
  EXPECT_NEAR(metric_length<2>(Vec<2>(0, 0), Vec<2>(3, 4), Mat<2>::Identity(), Mat<2>::Identity()), 5., 1e-15);
}

// ------------------------------------------------------------------------------------------ 2. gradient
template <int D>
void check_gradient_against_fd(unsigned seed)
{
  std::mt19937 rng(seed);
  for(int trial = 0; trial < 100; ++trial) {
    const Simplex_points<D> p = random_simplex<D>(rng);
    const Mat<D> H = random_spd<D>(rng, 0.05, 20.);
    for(int k = 0; k <= D; ++k) {
      Vec<D> g = Vec<D>::Zero();
      Mat<D> h = Mat<D>::Zero();
      simplex_vertex_derivatives<D>(p, H, k, g, h);
      Vec<D> fd;
      const double step = 1e-5;
      for(int c = 0; c < D; ++c) {
        Simplex_points<D> pp = p, pm = p;
        pp[k][c] += step;
        pm[k][c] -= step;
        fd[c] = (simplex_energy<D>(pp, H) - simplex_energy<D>(pm, H)) / (2 * step);
      }
      EXPECT_LT(rel_err<D>(g, fd), 1e-6) << "D=" << D << " trial " << trial << " vertex " << k
                                          << "\n g  = " << g.transpose() << "\n fd = " << fd.transpose();
      // the Newton Hessian contribution is |tau| H / (D+1)
      const Mat<D> expected = signed_volume<D>(p) / double(D + 1) * H;
      EXPECT_LT((h - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
    }
  }
}

TEST(Core_Gradient, MatchesFiniteDifferences2D) { check_gradient_against_fd<2>(2024); }
TEST(Core_Gradient, MatchesFiniteDifferences3D) { check_gradient_against_fd<3>(2025); }

TEST(Core_Gradient, AccumulatesIntoOutputs)
{
  std::mt19937 rng(31);
  const Simplex_points<2> p = random_simplex<2>(rng);
  const Mat<2> H = random_spd<2>(rng);
  Vec<2> g0 = Vec<2>::Zero();
  Mat<2> h0 = Mat<2>::Zero();
  simplex_vertex_derivatives<2>(p, H, 1, g0, h0);
  Vec<2> g(3., -4.);
  Mat<2> h;
  h << 1, 2, 2, 7;
  const Vec<2> gi = g;
  const Mat<2> hi = h;
  simplex_vertex_derivatives<2>(p, H, 1, g, h);
  EXPECT_LT((g - (gi + g0)).norm(), 1e-14);
  EXPECT_LT((h - (hi + h0)).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Core_Gradient, SumOfVertexGradientsVanishes)
{
  // E is translation invariant: sum_k dE/dp_k = 0
  std::mt19937 rng(32);
  for(int trial = 0; trial < 20; ++trial) {
    const Simplex_points<3> p = random_simplex<3>(rng);
    const Mat<3> H = random_spd<3>(rng);
    Vec<3> g = Vec<3>::Zero();
    Vec<3> gmax = Vec<3>::Zero();
    for(int k = 0; k <= 3; ++k) {
      Vec<3> gk = Vec<3>::Zero();
      Mat<3> hk = Mat<3>::Zero();
      simplex_vertex_derivatives<3>(p, H, k, gk, hk);
      g += gk;
      if(gk.norm() > gmax.norm()) gmax = gk;
    }
    EXPECT_LT(g.norm(), 1e-12 * gmax.norm());
  }
}

// ------------------------------------------------------------------------------------------ 3. volume gradient
template <int D>
void check_volume_gradient(unsigned seed)
{
  std::mt19937 rng(seed);
  for(int trial = 0; trial < 100; ++trial) {
    Simplex_points<D> p = random_simplex<D>(rng);
    if(trial % 2) std::swap(p[0], p[1]); // negative orientation too
    for(int k = 0; k <= D; ++k) {
      const Vec<D> n = volume_gradient<D>(p, k);
      Vec<D> fd;
      const double step = 1e-3; // the volume is linear in each vertex: the difference is exact
      for(int c = 0; c < D; ++c) {
        Simplex_points<D> pp = p, pm = p;
        pp[k][c] += step;
        pm[k][c] -= step;
        fd[c] = (signed_volume<D>(pp) - signed_volume<D>(pm)) / (2 * step);
      }
      EXPECT_LT(rel_err<D>(n, fd), 1e-9) << "D=" << D << " vertex " << k;
      // Euler: sum_k n_k . p_k = D |tau| (volume is homogeneous of degree D) after centring
    }
    Vec<D> s = Vec<D>::Zero();
    for(int k = 0; k <= D; ++k) s += volume_gradient<D>(p, k);
    EXPECT_LT(s.norm(), 1e-12 * volume_gradient<D>(p, 0).norm()); // translation invariance
  }
}

TEST(Core_VolumeGradient, MatchesFiniteDifferences2D) { check_volume_gradient<2>(11); }
TEST(Core_VolumeGradient, MatchesFiniteDifferences3D) { check_volume_gradient<3>(12); }

TEST(Core_VolumeGradient, ClosedForm2D)
{
  // d|tau|/dp_0 for (0,0),(1,0),(0,1) is (-1/2, -1/2): moving p0 toward the hypotenuse shrinks it
  Simplex_points<2> t = {{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0, 1)}};
  EXPECT_LT((volume_gradient<2>(t, 0) - Vec<2>(-0.5, -0.5)).norm(), 1e-15);
  EXPECT_LT((volume_gradient<2>(t, 1) - Vec<2>(0.5, 0.)).norm(), 1e-15);
  EXPECT_LT((volume_gradient<2>(t, 2) - Vec<2>(0., 0.5)).norm(), 1e-15);
}

// ------------------------------------------------------------------------------------------ 4. Newton step
/// a star around an interior vertex: link simplices whose first vertex is the centre
template <int D>
struct Star
{
  std::vector<std::array<Vec<D>, D>> link; // the opposite facets, positively oriented with the centre first
  Simplex_points<D> simplex(const Vec<D>& c, std::size_t i) const
  {
    Simplex_points<D> p;
    p[0] = c;
    for(int k = 0; k < D; ++k) p[k + 1] = link[i][k];
    return p;
  }
  double energy(const Vec<D>& c, const Mat<D>& H) const
  {
    double e = 0;
    for(std::size_t i = 0; i < link.size(); ++i) e += simplex_energy<D>(simplex(c, i), H);
    return e;
  }
  bool valid(const Vec<D>& c) const
  {
    for(std::size_t i = 0; i < link.size(); ++i)
      if(!(signed_volume<D>(simplex(c, i)) > 0)) return false;
    return true;
  }
  double volume(const Vec<D>& c) const
  {
    double v = 0;
    for(std::size_t i = 0; i < link.size(); ++i) v += signed_volume<D>(simplex(c, i));
    return v;
  }
  void derivatives(const Vec<D>& c, const Mat<D>& H, Vec<D>& g, Mat<D>& h, Mat<D>* hp = nullptr) const
  {
    g.setZero();
    h.setZero();
    if(hp) hp->setZero();
    for(std::size_t i = 0; i < link.size(); ++i) {
      simplex_vertex_derivatives<D>(simplex(c, i), H, 0, g, h);
      if(hp) *hp += paper_vertex_hessian<D>(simplex(c, i), H);
    }
  }
};

/// random convex polygon link (perturbed regular n-gon) around the origin
Star<2> random_star_2(std::mt19937& rng, int n)
{
  std::uniform_real_distribution<double> U(-0.25, 0.25), R(0.8, 1.25);
  std::vector<Vec<2>> q;
  for(int i = 0; i < n; ++i) {
    const double a = 2 * kPi * (i + U(rng)) / n;
    const double r = R(rng);
    q.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  Star<2> s;
  for(int i = 0; i < n; ++i) s.link.push_back({{q[i], q[(i + 1) % n]}});
  return s;
}

/// perturbed octahedron link around the origin (8 tetrahedra)
Star<3> random_star_3(std::mt19937& rng)
{
  std::uniform_real_distribution<double> U(-0.15, 0.15);
  std::array<Vec<3>, 6> v = {{Vec<3>(1, 0, 0), Vec<3>(-1, 0, 0), Vec<3>(0, 1, 0), Vec<3>(0, -1, 0),
                              Vec<3>(0, 0, 1), Vec<3>(0, 0, -1)}};
  for(auto& x : v)
    for(int i = 0; i < 3; ++i) x[i] += U(rng);
  Star<3> s;
  for(int a : {0, 1})
    for(int b : {2, 3})
      for(int c : {4, 5}) {
        std::array<Vec<3>, 3> f = {{v[a], v[b], v[c]}};
        Simplex_points<3> p = {{Vec<3>::Zero(), f[0], f[1], f[2]}};
        if(signed_volume<3>(p) < 0) std::swap(f[1], f[2]);
        s.link.push_back(f);
      }
  return s;
}

template <int D>
void check_newton_exact(const Star<D>& star, const Mat<D>& H, const Vec<D>& c0, std::mt19937& rng, int& overshoots)
{
  ASSERT_TRUE(star.valid(c0));
  Vec<D> g;
  Mat<D> h, hp;
  star.derivatives(c0, H, g, h, &hp);
  ASSERT_GT(g.norm(), 0.);
  // the Newton Hessian of the star is |Omega_p| H / (D+1), the exact Hessian of the star energy
  const double vol = star.volume(c0);
  EXPECT_LT((h - vol / double(D + 1) * H).cwiseAbs().maxCoeff(), 1e-12 * H.cwiseAbs().maxCoeff());
  // ... equal to the finite-difference Hessian of the (exactly quadratic) star energy
  const double st = 1e-3;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) {
      Vec<D> ei = Vec<D>::Zero(), ej = Vec<D>::Zero();
      ei[i] = st;
      ej[j] = st;
      const double fd = (star.energy(c0 + ei + ej, H) - star.energy(c0 + ei - ej, H) -
                         star.energy(c0 - ei + ej, H) + star.energy(c0 - ei - ej, H)) / (4 * st * st);
      EXPECT_NEAR(fd, h(i, j), 1e-6 * h.cwiseAbs().maxCoeff()) << "Hessian entry " << i << "," << j;
    }
  const Vec<D> step = constrained_newton_step<D, D>(g, h, Mat<D>::Identity());
  const Vec<D> c1 = c0 + step;
  ASSERT_TRUE(star.valid(c1));
  Vec<D> g1;
  Mat<D> h1;
  star.derivatives(c1, H, g1, h1);
  EXPECT_LT(g1.norm(), 1e-10 * g.norm()) << "gradient after one Newton step";
  const double e1 = star.energy(c1, H);
  EXPECT_LT(e1, star.energy(c0, H));
  std::normal_distribution<double> N(0., 1.);
  for(int k = 0; k < 50; ++k) {
    Vec<D> d;
    for(int i = 0; i < D; ++i) d[i] = N(rng);
    d *= 1e-3 / d.norm();
    EXPECT_GE(star.energy(c1 + d, H), e1 - 1e-14 * e1);
  }
  // Departure from the paper: its Hessian |tau| H / ((D+1)(D+2)) is D+2 times smaller, so its full
  // Newton step is D+2 times LONGER than the exact one (it overshoots the minimiser).
  const Vec<D> paper_step = constrained_newton_step<D, D>(g, hp, Mat<D>::Identity());
  EXPECT_LT((paper_step - double(D + 2) * step).norm(), 1e-10 * paper_step.norm());
  EXPECT_LT((hp * double(D + 2) - h).cwiseAbs().maxCoeff(), 1e-12 * h.cwiseAbs().maxCoeff());
  // on the exact quadratic, alpha = 1 with the paper's Hessian raises the energy by
  // ((D+2)^2/2 - (D+2)) q, q = g^T h^-1 g > 0, while the line search's alpha = 0.2 lowers it
  const Vec<D> cp = c0 + paper_step;
  if(star.valid(cp)) {
    EXPECT_GT(star.energy(cp, H), star.energy(c0, H));
    const double q = g.dot(h.ldlt().solve(g));
    const double c = D + 2;
    EXPECT_NEAR(star.energy(cp, H) - star.energy(c0, H), (c * c / 2 - c) * q, 1e-8 * star.energy(c0, H));
    ++overshoots;
  }
  const Vec<D> cp2 = c0 + 0.2 * paper_step;
  if(star.valid(cp2)) {
    EXPECT_LT(star.energy(cp2, H), star.energy(c0, H));
  }
}

TEST(Core_Newton, ExactForUniformMetric2D)
{
  std::mt19937 rng(8);
  int overshoots = 0;
  for(int trial = 0; trial < 40; ++trial) {
    const Star<2> star = random_star_2(rng, 5 + trial % 4);
    const Mat<2> H = random_spd<2>(rng, 0.5, 2.);
    const Vec<2> c0 = random_vec<2>(rng, -0.2, 0.2);
    SCOPED_TRACE(trial);
    check_newton_exact<2>(star, H, c0, rng, overshoots);
  }
  EXPECT_GT(overshoots, 10) << "the paper's full step was rarely checkable";
}

TEST(Core_Newton, ExactForUniformMetric3D)
{
  std::mt19937 rng(9);
  int overshoots = 0;
  for(int trial = 0; trial < 40; ++trial) {
    const Star<3> star = random_star_3(rng);
    const Mat<3> H = random_spd<3>(rng, 0.5, 2.);
    const Vec<3> c0 = random_vec<3>(rng, -0.15, 0.15);
    SCOPED_TRACE(trial);
    check_newton_exact<3>(star, H, c0, rng, overshoots);
  }
  EXPECT_GT(overshoots, 10) << "the paper's full step was rarely checkable";
}

TEST(Core_Newton, IsotropicRegularStarMinimiserIsCentre)
{
  // regular hexagon, H = I: the ODT minimiser is the centre
  Star<2> s;
  for(int i = 0; i < 6; ++i) {
    const double a = 2 * kPi * i / 6, b = 2 * kPi * (i + 1) / 6;
    s.link.push_back({{Vec<2>(std::cos(a), std::sin(a)), Vec<2>(std::cos(b), std::sin(b))}});
  }
  const Vec<2> c0(0.3, -0.2);
  Vec<2> g;
  Mat<2> h;
  s.derivatives(c0, Mat<2>::Identity(), g, h);
  const Vec<2> c1 = c0 + constrained_newton_step<2, 2>(g, h, Mat<2>::Identity());
  EXPECT_LT(c1.norm(), 1e-12);
}

// ------------------------------------------------------------------------------------------ 5. constrained step
TEST(Core_Newton, ConstrainedStepAlongLine)
{
  std::mt19937 rng(10);
  for(int trial = 0; trial < 100; ++trial) {
    const Vec<2> g = random_vec<2>(rng);
    const Mat<2> h = random_spd<2>(rng);
    const double a = std::uniform_real_distribution<double>(0, kPi)(rng);
    const Eigen::Matrix<double, 2, 1> B(std::cos(a), std::sin(a));
    const Vec<2> s = constrained_newton_step<2, 1>(g, h, B);
    // parallel to the line
    EXPECT_LT(std::abs(s[0] * B[1] - s[1] * B[0]), 1e-14 * std::max(1., s.norm()));
    // minimises the quadratic model along the line: B^T (g + h s) = 0
    EXPECT_LT(std::abs(B.dot(g + h * s)), 1e-12 * std::max(1., g.norm()));
    // closed form: s = -B (B^T g) / (B^T h B)
    EXPECT_LT((s + B * (B.dot(g) / B.dot(h * B))).norm(), 1e-13 * std::max(1., s.norm()));
    // a descent direction unless g is orthogonal to the line
    EXPECT_LE(s.dot(g), 0.);
  }
  // gradient orthogonal to the line: no move
  const Vec<2> g(0., 1.);
  const Eigen::Matrix<double, 2, 1> B(1., 0.);
  EXPECT_EQ((constrained_newton_step<2, 1>(g, Mat<2>::Identity(), B).norm()), 0.);
}

TEST(Core_Newton, ConstrainedStepInPlane3D)
{
  std::mt19937 rng(13);
  for(int trial = 0; trial < 50; ++trial) {
    const Vec<3> g = random_vec<3>(rng);
    const Mat<3> h = random_spd<3>(rng);
    Eigen::Matrix<double, 3, 2> B;
    B.col(0) = random_vec<3>(rng).normalized();
    B.col(1) = random_vec<3>(rng);
    B.col(1) -= B.col(0) * B.col(0).dot(B.col(1));
    B.col(1).normalize();
    const Vec<3> s = constrained_newton_step<3, 2>(g, h, B);
    const Vec<3> nrm = B.col(0).cross(B.col(1));
    EXPECT_LT(std::abs(s.dot(nrm)), 1e-13 * std::max(1., s.norm()));
    EXPECT_LT((B.transpose() * (g + h * s)).norm(), 1e-12 * std::max(1., g.norm()));
  }
}

TEST(Core_Newton, FreeStepSolvesNewtonSystem)
{
  std::mt19937 rng(14);
  const Vec<2> g = random_vec<2>(rng);
  const Mat<2> h = random_spd<2>(rng);
  const Vec<2> s = constrained_newton_step<2, 2>(g, h, Mat<2>::Identity());
  EXPECT_LT((h * s + g).norm(), 1e-13);
}

// ------------------------------------------------------------------------------------------ 6. line search
TEST(Core_LineSearch, AcceptsFullStepWhenItDecreases)
{
  std::vector<double> tried;
  const double a = backtracking_line_search(1., [&](double alpha, double& e) {
    tried.push_back(alpha);
    e = 0.5;
    return true;
  });
  EXPECT_EQ(a, 1.);
  EXPECT_EQ(tried.size(), 1u);
}

TEST(Core_LineSearch, ShrinksByFactorPointTwo)
{
  std::vector<double> tried;
  // energy decreases only for alpha <= 0.04
  const double a = backtracking_line_search(1., [&](double alpha, double& e) {
    tried.push_back(alpha);
    e = alpha > 0.05 ? 2. : 0.9;
    return true;
  });
  EXPECT_NEAR(a, 0.04, 1e-15);
  ASSERT_EQ(tried.size(), 3u);
  EXPECT_EQ(tried[0], 1.);
  EXPECT_NEAR(tried[1], 0.2, 1e-15);
  EXPECT_NEAR(tried[2], 0.04, 1e-15);
}

TEST(Core_LineSearch, NeverAcceptsAnIncreaseOrEqualEnergy)
{
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> U(0., 1.);
  for(int trial = 0; trial < 200; ++trial) {
    const double e0 = U(rng);
    double accepted_e = std::numeric_limits<double>::quiet_NaN();
    const double a = backtracking_line_search(e0, [&](double, double& e) {
      e = e0 + (U(rng) - 0.7); // random energies, mostly increases
      if(U(rng) < 0.1) e = e0;  // sometimes exactly equal: not a decrease
      accepted_e = e;
      return U(rng) < 0.8;      // sometimes invalid
    });
    if(a > 0) {
      EXPECT_LT(accepted_e, e0);
    }
    EXPECT_GE(a, 0.);
    EXPECT_LE(a, 1.);
  }
  // equal energy everywhere: never accepted
  EXPECT_EQ(backtracking_line_search(1., [](double, double& e) { e = 1.; return true; }), 0.);
}

TEST(Core_LineSearch, InvalidPositionsAreRejectedEvenIfLowerEnergy)
{
  std::vector<double> tried;
  const double a = backtracking_line_search(1., [&](double alpha, double& e) {
    tried.push_back(alpha);
    e = 0.; // lower energy, but inverted for alpha > 0.1
    return alpha < 0.1;
  });
  EXPECT_NEAR(a, 0.04, 1e-15);
  EXPECT_EQ(tried.size(), 3u);
}

TEST(Core_LineSearch, ReturnsZeroWhenNothingWorks)
{
  std::vector<double> tried;
  const double a = backtracking_line_search(1., [&](double alpha, double& e) {
    tried.push_back(alpha);
    e = 2.;
    return true;
  });
  EXPECT_EQ(a, 0.);
  const Line_search_parameters def;
  ASSERT_EQ(int(tried.size()), def.max_trials);
  for(std::size_t k = 0; k < tried.size(); ++k) EXPECT_NEAR(tried[k], std::pow(0.2, double(k)), 1e-15);
  // all invalid
  EXPECT_EQ(backtracking_line_search(1., [](double, double& e) { e = 0.; return false; }), 0.);
}

TEST(Core_LineSearch, CustomParameters)
{
  Line_search_parameters ls;
  ls.shrink = 0.5;
  ls.max_trials = 3;
  std::vector<double> tried;
  EXPECT_EQ(backtracking_line_search(1., [&](double alpha, double& e) { tried.push_back(alpha); e = 5; return true; }, ls), 0.);
  ASSERT_EQ(tried.size(), 3u);
  EXPECT_EQ(tried[2], 0.25);
}

TEST(Core_LineSearch, OnRealStarNeverIncreasesEnergy)
{
  // the line search with the star energy: accepted positions lower the energy, keep orientation
  std::mt19937 rng(16);
  for(int trial = 0; trial < 50; ++trial) {
    const Star<2> star = random_star_2(rng, 6);
    const Mat<2> H = random_spd<2>(rng, 0.1, 10.);
    const Vec<2> c0 = random_vec<2>(rng, -0.3, 0.3);
    if(!star.valid(c0)) continue;
    Vec<2> g;
    Mat<2> h, hp;
    star.derivatives(c0, H, g, h, &hp);
    const double e0 = star.energy(c0, H);
    for(const Mat<2>* hh : {&h, &hp}) {
      const Vec<2> step = constrained_newton_step<2, 2>(g, *hh, Mat<2>::Identity());
      const double a = backtracking_line_search(e0, [&](double alpha, double& e) {
        const Vec<2> c = c0 + alpha * step;
        if(!star.valid(c)) return false;
        e = star.energy(c, H);
        return true;
      });
      if(a > 0) {
        EXPECT_TRUE(star.valid(c0 + a * step));
        EXPECT_LT(star.energy(c0 + a * step, H), e0);
      }
    }
  }
}

// ------------------------------------------------------------------------------------------ 6b. vertex update
template <int D>
std::vector<Star_simplex<D>> star_simplices(const Star<D>& s, const std::vector<std::array<Mat<D>, D>>& tensors)
{
  std::vector<Star_simplex<D>> r(s.link.size());
  for(std::size_t i = 0; i < s.link.size(); ++i) {
    r[i].q = s.link[i];
    r[i].tensor_sum = Mat<D>::Zero();
    for(int k = 0; k < D; ++k) r[i].tensor_sum += tensors[i][k];
  }
  return r;
}

template <int D>
std::vector<Star_simplex<D>> uniform_star_simplices(const Star<D>& s, const Mat<D>& H)
{
  std::array<Mat<D>, D> t;
  t.fill(H);
  return star_simplices<D>(s, std::vector<std::array<Mat<D>, D>>(s.link.size(), t));
}

template <int D>
double star_energy_of(const std::vector<Star_simplex<D>>& ss, const Vec<D>& p, const Mat<D>& Mp)
{
  double e = 0;
  for(const auto& x : ss) e += simplex_energy<D>(x.points(p), x.tensor(Mp));
  return e;
}

// the guard's measure, callable both as quality(P, H) and as eval(P, H, double* quality) -> E_tau
// (the two forms relax_vertex has taken)
struct Quality_eval_2
{
  double operator()(const Simplex_points<2>& P, const Mat<2>& H) const { return triangle_quality(P, H); }
  double operator()(const Simplex_points<2>& P, const Mat<2>& H, double* q) const
  {
    if(q) *q = triangle_quality(P, H);
    return simplex_energy<2>(P, H);
  }
};
struct Quality_eval_3
{
  double operator()(const Simplex_points<3>&, const Mat<3>&) const { return 1.; }
  double operator()(const Simplex_points<3>& P, const Mat<3>& H, double* q) const
  {
    if(q) *q = 1.;
    return simplex_energy<3>(P, H);
  }
};
const Quality_eval_2 no_quality_2;
const Quality_eval_3 no_quality_3;

TEST(Core_VertexRelaxation, UniformMetricLandsOnMinimiser)
{
  std::mt19937 rng(41);
  for(int trial = 0; trial < 20; ++trial) {
    {
      const Star<2> star = random_star_2(rng, 6);
      const Mat<2> H = random_spd<2>(rng, 0.5, 2.);
      const Vec<2> c0 = random_vec<2>(rng, -0.2, 0.2);
      const auto ss = uniform_star_simplices<2>(star, H);
      Vec<2> g;
      Mat<2> h;
      star.derivatives(c0, H, g, h);
      const Vec<2> expected = c0 + constrained_newton_step<2, 2>(g, h, Mat<2>::Identity());
      const auto u = relax_vertex<2, 2>(c0, H, ss, Mat<2>::Identity(), [&](const Vec<2>&) { return H; },
                                        [](const Vec<2>& p) { return p; }, no_quality_2, 0.);
      ASSERT_TRUE(u.moved);
      EXPECT_LT((u.p - expected).norm(), 1e-12) << "alpha = 1 accepted";
      EXPECT_EQ(u.M, H);
      const Vec<2> d = u.p - c0;
      EXPECT_NEAR(u.metric_move, std::sqrt(d.dot(H * d)), 1e-14);
      EXPECT_LT(star_energy_of<2>(ss, u.p, H), star_energy_of<2>(ss, c0, H));
    }
    {
      const Star<3> star = random_star_3(rng);
      const Mat<3> H = random_spd<3>(rng, 0.5, 2.);
      const Vec<3> c0 = random_vec<3>(rng, -0.15, 0.15);
      const auto ss = uniform_star_simplices<3>(star, H);
      Vec<3> g;
      Mat<3> h;
      star.derivatives(c0, H, g, h);
      const Vec<3> expected = c0 + constrained_newton_step<3, 3>(g, h, Mat<3>::Identity());
      const auto u = relax_vertex<3, 3>(c0, H, ss, Mat<3>::Identity(), [&](const Vec<3>&) { return H; },
                                        [](const Vec<3>& p) { return p; }, no_quality_3, 0.);
      ASSERT_TRUE(u.moved);
      EXPECT_LT((u.p - expected).norm(), 1e-12);
      // at the minimiser a second update does not move (no strict decrease left)
      const auto u2 = relax_vertex<3, 3>(u.p, H, ss, Mat<3>::Identity(), [&](const Vec<3>&) { return H; },
                                         [](const Vec<3>& p) { return p; }, no_quality_3, 0.);
      EXPECT_LT((u2.p - u.p).norm(), 1e-9);
    }
  }
}

TEST(Core_VertexRelaxation, ConstrainedToLineAndPlane)
{
  std::mt19937 rng(42);
  for(int trial = 0; trial < 20; ++trial) {
    const Star<2> star = random_star_2(rng, 7);
    const Mat<2> H = random_spd<2>(rng, 0.2, 5.);
    const Vec<2> c0 = random_vec<2>(rng, -0.2, 0.2);
    const auto ss = uniform_star_simplices<2>(star, H);
    const double y0 = c0[1];
    const Eigen::Matrix<double, 2, 1> B(1., 0.);
    const auto u = relax_vertex<2, 1>(c0, H, ss, B, [&](const Vec<2>&) { return H; },
                                      [y0](const Vec<2>& p) { return Vec<2>(p[0], y0); }, no_quality_2, 0.);
    EXPECT_EQ(u.p[1], y0);
    if(u.moved) {
      EXPECT_LT(star_energy_of<2>(ss, u.p, H), star_energy_of<2>(ss, c0, H));
    }
  }
  // 3D: restricted to the plane z = z0
  const Star<3> star = random_star_3(rng);
  const Mat<3> H = random_spd<3>(rng);
  const Vec<3> c0(0.1, -0.05, 0.08);
  Eigen::Matrix<double, 3, 2> B;
  B << 1, 0, 0, 1, 0, 0;
  const auto ss = uniform_star_simplices<3>(star, H);
  const auto u = relax_vertex<3, 2>(c0, H, ss, B, [&](const Vec<3>&) { return H; },
                                    [&](const Vec<3>& p) { return Vec<3>(p[0], p[1], c0[2]); }, no_quality_3, 0.);
  EXPECT_TRUE(u.moved);
  EXPECT_EQ(u.p[2], c0[2]);
}

TEST(Core_VertexRelaxation, VaryingMetricNeverRaisesEnergyNorInverts)
{
  std::mt19937 rng(43);
  int moved = 0;
  for(int trial = 0; trial < 100; ++trial) {
    const Star<2> star = random_star_2(rng, 5 + trial % 4);
    // a strongly varying anisotropic field
    const double a = std::uniform_real_distribution<double>(-3, 3)(rng);
    const double r = std::uniform_real_distribution<double>(2, 30)(rng);
    auto metric = [a, r](const Vec<2>& x) {
      const double th = a * (x[0] + 0.5 * x[1]);
      Mat<2> R;
      R << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
      return Mat<2>(R * Vec<2>(r * (1 + x.squaredNorm()), 1.).asDiagonal() * R.transpose());
    };
    std::vector<std::array<Mat<2>, 2>> ten;
    for(const auto& l : star.link) ten.push_back({{metric(l[0]), metric(l[1])}});
    const auto ss = star_simplices<2>(star, ten);
    const Vec<2> c0 = random_vec<2>(rng, -0.3, 0.3);
    if(!star.valid(c0)) continue;
    const Mat<2> M0 = metric(c0);
    const double guard = trial % 2 ? 0. : 1.; // 1: the worst quality may not drop
    double q0 = 1;
    for(const auto& x : ss) q0 = std::min(q0, triangle_quality(x.points(c0), x.tensor(M0)));
    const auto u = relax_vertex<2, 2>(c0, M0, ss, Mat<2>::Identity(), metric, [](const Vec<2>& p) { return p; },
                                      no_quality_2, guard);
    if(!u.moved) {
      EXPECT_EQ(u.p, c0);
      EXPECT_EQ(u.M, M0);
      continue;
    }
    ++moved;
    EXPECT_TRUE(star.valid(u.p));
    EXPECT_LT((u.M - metric(u.p)).cwiseAbs().maxCoeff(), 1e-15) << "tensor re-evaluated at the new position";
    EXPECT_LT(star_energy_of<2>(ss, u.p, u.M), star_energy_of<2>(ss, c0, M0));
    if(guard > 0) {
      double q1 = 1;
      for(const auto& x : ss) q1 = std::min(q1, triangle_quality(x.points(u.p), x.tensor(u.M)));
      EXPECT_GE(q1, q0 - 1e-15);
    }
  }
  EXPECT_GT(moved, 30);
}

TEST(Core_VertexRelaxation, NoMoveWhenNothingIsValid)
{
  std::mt19937 rng(44);
  const Star<2> star = random_star_2(rng, 6);
  const Mat<2> H = Mat<2>::Identity();
  const auto ss = uniform_star_simplices<2>(star, H);
  const Vec<2> c0(0.2, 0.1);
  // every trial projected far outside the star: inverted
  auto u = relax_vertex<2, 2>(c0, H, ss, Mat<2>::Identity(), [&](const Vec<2>&) { return H; },
                              [](const Vec<2>&) { return Vec<2>(10., 10.); }, no_quality_2, 0.);
  EXPECT_FALSE(u.moved);
  EXPECT_EQ(u.p, c0);
  EXPECT_EQ(u.metric_move, 0.);
  // empty star
  u = relax_vertex<2, 2>(c0, H, {}, Mat<2>::Identity(), [&](const Vec<2>&) { return H; },
                         [](const Vec<2>& p) { return p; }, no_quality_2, 0.);
  EXPECT_FALSE(u.moved);
  EXPECT_EQ(u.p, c0);
}

TEST(Core_VertexRelaxation, NonSpdMetricAtTrialThrows)
{
  std::mt19937 rng(45);
  const Star<2> star = random_star_2(rng, 6);
  const Mat<2> H = Mat<2>::Identity();
  const auto ss = uniform_star_simplices<2>(star, H);
  const Vec<2> c0(0.2, 0.1);
  auto nan_metric = [](const Vec<2>&) { return Mat<2>(Mat<2>::Identity() * std::nan("")); };
  auto indefinite = [](const Vec<2>&) { Mat<2> M; M << 1, 0, 0, -1; return M; };
  auto identity = [](const Vec<2>& p) { return p; };
  const Mat<2> B = Mat<2>::Identity();
  EXPECT_THROW((relax_vertex<2, 2>(c0, H, ss, B, nan_metric, identity, no_quality_2, 0.)), Invalid_input_error);
  EXPECT_THROW((relax_vertex<2, 2>(c0, H, ss, B, indefinite, identity, no_quality_2, 0.)), Invalid_input_error);
}

// ------------------------------------------------------------------------------------------ 7. metric tensors
template <int D>
void check_majorant(unsigned seed)
{
  std::mt19937 rng(seed);
  for(int trial = 0; trial < 100; ++trial) {
    const Mat<D> H = random_symmetric<D>(rng);
    const double delta = trial % 2 ? 1e-8 : 0.3;
    const Mat<D> M = majorant<D>(H, delta);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    Eigen::SelfAdjointEigenSolver<Mat<D>> eh(H), em(M);
    Vec<D> expected = eh.eigenvalues().cwiseAbs() + Vec<D>::Constant(delta);
    std::sort(expected.data(), expected.data() + D);
    for(int i = 0; i < D; ++i) EXPECT_NEAR(em.eigenvalues()[i], expected[i], 1e-12 * expected.maxCoeff());
    // same eigenvectors: M commutes with H
    EXPECT_LT((M * H - H * M).cwiseAbs().maxCoeff(), 1e-11 * H.cwiseAbs().maxCoeff() * M.cwiseAbs().maxCoeff());
    EXPECT_TRUE(is_spd<D>(M));
  }
  // SPD input: M = H + delta I
  const Mat<D> S = random_spd<D>(rng);
  EXPECT_LT((majorant<D>(S, 0.1) - S - 0.1 * Mat<D>::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  // negative definite input: M = -H + delta I
  EXPECT_LT((majorant<D>(-S, 0.) - S).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Core_MetricTensors, MajorantEigenvalues2D) { check_majorant<2>(17); }
TEST(Core_MetricTensors, MajorantEigenvalues3D) { check_majorant<3>(18); }

template <int D>
void check_normalisation(unsigned seed)
{
  std::mt19937 rng(seed);
  for(int trial = 0; trial < 50; ++trial) {
    const Mat<D> M = random_spd<D>(rng, 0.01, 100.);
    for(double p : {1., 2., 0.5}) {
      const Mat<D> N = normalise_hessian_metric<D>(M, p);
      // N = det(M)^(-1/(2p+D)) M, so det N = det(M)^(1 - D/(2p+D)) = det(M)^(2p/(2p+D))
      const double c = std::pow(M.determinant(), -1. / (2 * p + D));
      EXPECT_LT((N - c * M).cwiseAbs().maxCoeff(), 1e-12 * N.cwiseAbs().maxCoeff());
      EXPECT_NEAR(N.determinant(), std::pow(M.determinant(), 1. - double(D) / (2 * p + D)),
                  1e-11 * N.determinant());
      // invariance: normalising s M gives s^(2p/(2p+D)) times the result
      const double s = 7.;
      EXPECT_LT((normalise_hessian_metric<D>(s * M, p) - std::pow(s, 2 * p / (2 * p + D)) * N).cwiseAbs().maxCoeff(),
                1e-11 * N.cwiseAbs().maxCoeff());
    }
  }
  // D = 2, p = 1: det(M)^(-1/4) M, det of the result = sqrt(det M)
  if(D == 2) {
    Mat<D> M = Mat<D>::Identity();
    M(0, 0) = 16.;
    const Mat<D> N = normalise_hessian_metric<D>(M, 1.);
    EXPECT_NEAR(N(0, 0), 8., 1e-14);
    EXPECT_NEAR(N(1, 1), 0.5, 1e-14);
  }
}

TEST(Core_MetricTensors, Normalisation2D) { check_normalisation<2>(19); }
TEST(Core_MetricTensors, Normalisation3D) { check_normalisation<3>(20); }

TEST(Core_MetricTensors, IsSpd)
{
  Mat<2> M;
  M << 2, 1, 1, 2;
  EXPECT_TRUE(is_spd<2>(M));
  M << 1, 2, 2, 1; // eigenvalues 3, -1
  EXPECT_FALSE(is_spd<2>(M));
  M << 1, 0.5, 0.4, 1; // asymmetric
  EXPECT_FALSE(is_spd<2>(M));
  M << 1, 1e-13, 0, 1; // asymmetric below the 1e-9 relative tolerance: accepted
  EXPECT_TRUE(is_spd<2>(M));
  M << 1, 0, 0, 0; // singular
  EXPECT_FALSE(is_spd<2>(M));
  EXPECT_FALSE(is_spd<2>(Mat<2>::Zero()));
  M << std::nan(""), 0, 0, 1;
  EXPECT_FALSE(is_spd<2>(M));
  M << std::numeric_limits<double>::infinity(), 0, 0, 1;
  EXPECT_FALSE(is_spd<2>(M));
  M << -1, 0, 0, -1;
  EXPECT_FALSE(is_spd<2>(M));
  EXPECT_TRUE(is_spd<3>(Mat<3>::Identity() * 1e-20)); // tiny but well conditioned
  EXPECT_TRUE(is_spd<3>(Mat<3>::Identity() * 1e20));
}

TEST(Core_MetricTensors, CheckSpdThrowsNamingThePoint)
{
  Mat<2> M;
  M << 1, 2, 2, 1;
  try {
    check_spd<2>(M, Vec<2>(0.25, -3.5), "unit test");
    FAIL() << "no exception";
  } catch(const Invalid_input_error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("unit test"), std::string::npos) << w;
    EXPECT_NE(w.find("0.25"), std::string::npos) << w;
    EXPECT_NE(w.find("-3.5"), std::string::npos) << w;
  }
  M << std::nan(""), 0, 0, 1;
  EXPECT_THROW(check_spd<2>(M, Vec<2>::Zero()), Invalid_input_error);
  EXPECT_NO_THROW(check_spd<2>(Mat<2>::Identity(), Vec<2>::Zero()));
  static_assert(std::is_base_of<std::invalid_argument, Invalid_input_error>::value, "Invalid_input_error is-a invalid_argument");
}

TEST(Core_MetricFields, HessianMetricField)
{
  // u = x^2 - 3 y^2 + x y: constant indefinite Hessian
  auto hess = [](const Vec<2>&) { Mat<2> H; H << 2, 1, 1, -6; return H; };
  const auto field = make_hessian_metric_field<2>(hess);
  const Mat<2> M = field(Vec<2>(0.3, 0.4));
  const Mat<2> expected = normalise_hessian_metric<2>(majorant<2>(hess(Vec<2>::Zero()), 1e-8), 1.);
  EXPECT_LT((M - expected).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_TRUE(is_spd<2>(M));
  EXPECT_NEAR(M.determinant(), std::sqrt(majorant<2>(hess(Vec<2>::Zero()), 1e-8).determinant()), 1e-12);
  // a zero Hessian gives delta I normalised: det(delta I)^(-1/4) delta I = sqrt(delta) I
  auto zero = make_hessian_metric_field<2>([](const Vec<2>&) { return Mat<2>::Zero().eval(); }, 1e-8);
  EXPECT_LT((zero(Vec<2>::Zero()) - 1e-4 * Mat<2>::Identity()).cwiseAbs().maxCoeff(), 1e-16);
  EXPECT_TRUE(is_spd<2>(zero(Vec<2>::Zero())));
  // p and delta
  auto p2 = make_hessian_metric_field<2>(hess, 0.5, 2.);
  EXPECT_LT((p2(Vec<2>::Zero()) - normalise_hessian_metric<2>(majorant<2>(hess(Vec<2>::Zero()), 0.5), 2.)).cwiseAbs().maxCoeff(), 1e-14);
  // 3D
  auto h3 = make_hessian_metric_field<3>([](const Vec<3>& x) { return Mat<3>(Mat<3>::Identity() * (1 + x.squaredNorm())); });
  EXPECT_TRUE(is_spd<3>(h3(Vec<3>(1, 2, 3))));
}

TEST(Core_MetricFields, HessianMetricFieldThrowsOnNaN)
{
  auto nan_hess = [](const Vec<2>& x) {
    Mat<2> H = Mat<2>::Identity();
    if(x[0] > 0) H(0, 1) = H(1, 0) = std::nan("");
    return H;
  };
  const auto field = make_hessian_metric_field<2>(nan_hess);
  EXPECT_NO_THROW(field(Vec<2>(-1, 0)));
  EXPECT_THROW(field(Vec<2>(1, 0)), Invalid_input_error);
  auto inf_hess = [](const Vec<2>&) { return Mat<2>(Mat<2>::Identity() * std::numeric_limits<double>::infinity()); };
  EXPECT_THROW(make_hessian_metric_field<2>(inf_hess)(Vec<2>::Zero()), Invalid_input_error);
  // bad delta / p
  auto id = [](const Vec<2>&) { return Mat<2>::Identity().eval(); };
  EXPECT_THROW(make_hessian_metric_field<2>(id, 0.), Invalid_input_error);
  EXPECT_THROW(make_hessian_metric_field<2>(id, -1.), Invalid_input_error);
  EXPECT_THROW(make_hessian_metric_field<2>(id, 1e-8, 0.), Invalid_input_error);
  EXPECT_THROW(make_hessian_metric_field<2>(id, std::nan("")), Invalid_input_error);
}

TEST(Core_MetricFields, FunctorMetricFieldChecksEveryTensor)
{
  auto good = make_functor_metric_field<2>([](const Vec<2>& x) {
    Mat<2> M;
    M << 2 + x[0] * x[0], 0.5, 0.5, 1;
    return M;
  });
  EXPECT_NO_THROW(good(Vec<2>(1, 2)));
  EXPECT_NEAR(good(Vec<2>(1, 2))(0, 0), 3., 1e-15);

  auto negative = make_functor_metric_field<2>([](const Vec<2>&) { Mat<2> M; M << 1, 0, 0, -0.5; return M; });
  EXPECT_THROW(negative(Vec<2>::Zero()), Invalid_input_error);
  auto indefinite = make_functor_metric_field<2>([](const Vec<2>&) { Mat<2> M; M << 1, 2, 2, 1; return M; });
  EXPECT_THROW(indefinite(Vec<2>::Zero()), Invalid_input_error);
  auto nan = make_functor_metric_field<2>([](const Vec<2>&) { Mat<2> M; M << 1, 0, 0, std::nan(""); return M; });
  EXPECT_THROW(nan(Vec<2>::Zero()), Invalid_input_error);
  auto asym = make_functor_metric_field<2>([](const Vec<2>&) { Mat<2> M; M << 2, 0.5, -0.5, 2; return M; });
  EXPECT_THROW(asym(Vec<2>::Zero()), Invalid_input_error);
  auto zero = make_functor_metric_field<2>([](const Vec<2>&) { return Mat<2>::Zero().eval(); });
  EXPECT_THROW(zero(Vec<2>::Zero()), Invalid_input_error);
  // only where the functor misbehaves
  auto partly = make_functor_metric_field<3>([](const Vec<3>& x) {
    return Mat<3>(Mat<3>::Identity() * (x[2] > 0 ? 1. : -1.));
  });
  EXPECT_NO_THROW(partly(Vec<3>(0, 0, 1)));
  EXPECT_THROW(partly(Vec<3>(0, 0, -1)), Invalid_input_error);
}

TEST(Core_MetricFields, UniformAndScaledMetricFields)
{
  Mat<2> A;
  A << 4, 1, 1, 3;
  Uniform_metric_field<2> u(A);
  EXPECT_EQ(u(Vec<2>(5, 6)), A);
  EXPECT_EQ(Uniform_metric_field<2>()(Vec<2>::Zero()), Mat<2>::Identity());
  Mat<2> bad;
  bad << 1, 0, 0, -1;
  EXPECT_THROW(Uniform_metric_field<2>{bad}, Invalid_input_error);
  bad << 1, 0, 0, std::nan("");
  EXPECT_THROW(Uniform_metric_field<2>{bad}, Invalid_input_error);

  Scaled_metric_field<Uniform_metric_field<2>> s(u, 2.5);
  EXPECT_LT((s(Vec<2>(1, 1)) - 2.5 * A).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(s.scale(), 2.5);
  s.set_scale(4.);
  EXPECT_LT((s(Vec<2>(1, 1)) - 4. * A).cwiseAbs().maxCoeff(), 1e-15);
  typedef Scaled_metric_field<Uniform_metric_field<2>> S;
  EXPECT_THROW(S(u, 0.), Invalid_input_error);
  EXPECT_THROW(S(u, -1.), Invalid_input_error);
  EXPECT_THROW(S(u, std::nan("")), Invalid_input_error);
  EXPECT_THROW(S(u, std::numeric_limits<double>::infinity()), Invalid_input_error);
  static_assert(S::dimension == 2, "dimension forwarded");
}

// ------------------------------------------------------------------------------------------ 8. paper Hessians
/// 4th-order central second differences of f at p (Richardson-extrapolated mixed derivative)
template <typename F>
Mat<2> fd_hessian(const F& f, const Vec<2>& p, double h)
{
  auto at = [&](double dx, double dy) { return f.value(Vec<2>(p[0] + dx, p[1] + dy)); };
  Mat<2> H;
  const double f0 = at(0, 0);
  H(0, 0) = (-at(2 * h, 0) + 16 * at(h, 0) - 30 * f0 + 16 * at(-h, 0) - at(-2 * h, 0)) / (12 * h * h);
  H(1, 1) = (-at(0, 2 * h) + 16 * at(0, h) - 30 * f0 + 16 * at(0, -h) - at(0, -2 * h)) / (12 * h * h);
  auto mixed = [&](double s) { return (at(s, s) - at(s, -s) - at(-s, s) + at(-s, -s)) / (4 * s * s); };
  H(0, 1) = H(1, 0) = (4 * mixed(h / 2) - mixed(h)) / 3.;
  return H;
}

template <typename F>
void check_paper_hessian(const F& f, unsigned seed, double h, const char* name)
{
  std::mt19937 rng(seed);
  int checked = 0;
  for(int trial = 0; trial < 200; ++trial) {
    const Vec<2> p = random_vec<2>(rng, -5.5, 5.5);
    const Mat<2> H = f.hessian(p);
    const Mat<2> fd = fd_hessian(f, p, h);
    const double scale = std::max(H.cwiseAbs().maxCoeff(), 1e-3 * std::max(1., std::abs(f.value(p))));
    EXPECT_LT((H - fd).cwiseAbs().maxCoeff(), 1e-5 * scale)
      << name << " at " << p.transpose() << "\n exact\n" << H << "\n fd\n" << fd;
    EXPECT_EQ(H(0, 1), H(1, 0));
    ++checked;
  }
  EXPECT_EQ(checked, 200);
}

TEST(Core_PaperMetrics, Ex1HessianMatchesFiniteDifferences) { check_paper_hessian(paper::Ex1_function(), 21, 1e-2, "ex1"); }
TEST(Core_PaperMetrics, Ex2aHessianMatchesFiniteDifferences) { check_paper_hessian(paper::Ex2a_function(), 22, 2e-4, "ex2a"); }
TEST(Core_PaperMetrics, Ex2bHessianMatchesFiniteDifferences) { check_paper_hessian(paper::Ex2b_function(), 23, 1e-3, "ex2b"); }
TEST(Core_PaperMetrics, Ex4HessianMatchesFiniteDifferences) { check_paper_hessian(paper::Ex4_function(), 24, 1e-2, "ex4"); }

TEST(Core_PaperMetrics, Ex2aSteepFrontHessian)
{
  // on the front sin(5y) = 2x the tanh term's curvature vanishes; just off it, it is large
  const paper::Ex2a_function f;
  for(double y : {-1.0, 0.1, 0.7}) {
    const double x = std::sin(5 * y) / 2 + 0.01;
    const Vec<2> p(x, y);
    const Mat<2> H = f.hessian(p);
    const Mat<2> fd = fd_hessian(f, p, 1e-4);
    EXPECT_LT((H - fd).cwiseAbs().maxCoeff(), 1e-5 * H.cwiseAbs().maxCoeff()) << p.transpose();
  }
}

TEST(Core_PaperMetrics, Ex3Metric)
{
  const paper::Ex3_metric m;
  // at r = 50: radial eigenvalue lambda^2 = 100, tangential 1
  const Vec<2> p(30, 40);
  const Mat<2> M = m(p);
  const Vec<2> e = p.normalized(), t(-e[1], e[0]);
  EXPECT_NEAR(e.dot(M * e), 100., 1e-10);
  EXPECT_NEAR(t.dot(M * t), 1., 1e-12);
  EXPECT_NEAR(t.dot(M * e), 0., 1e-12);
  // far from r = 50: nearly isotropic
  EXPECT_LT((m(Vec<2>(100, 100)) - Mat<2>::Identity()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_TRUE(is_spd<2>(m(Vec<2>(0, 0))));
  std::mt19937 rng(25);
  for(int i = 0; i < 100; ++i) {
    const Vec<2> q = random_vec<2>(rng, -100, 100);
    const Mat<2> Mq = m(q);
    ASSERT_TRUE(is_spd<2>(Mq));
    Eigen::SelfAdjointEigenSolver<Mat<2>> es(Mq);
    EXPECT_NEAR(es.eigenvalues()[0], 1., 1e-9);
    EXPECT_GE(es.eigenvalues()[1], 1. - 1e-9);
    EXPECT_LE(es.eigenvalues()[1], 100. + 1e-9);
  }
}

TEST(Core_PaperMetrics, NamedMetrics)
{
  for(const char* name : {"ex1", "ex2a", "ex2b", "ex4"}) {
    const paper::Any_metric_field_2 f = paper::named_metric_2(name, 3.);
    ASSERT_TRUE(bool(f.function)) << name;
    ASSERT_TRUE(bool(f.hessian)) << name;
    EXPECT_EQ(f.xmin, -5.5);
    EXPECT_EQ(f.xmax, 5.5);
    std::mt19937 rng(26);
    for(int i = 0; i < 20; ++i) {
      const Vec<2> p = random_vec<2>(rng, -5.5, 5.5);
      const Mat<2> M = f(p);
      EXPECT_TRUE(is_spd<2>(M)) << name;
      const Mat<2> expected = 3. * normalise_hessian_metric<2>(majorant<2>(f.hessian(p), 1e-8), 1.);
      EXPECT_LT((M - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff()) << name;
    }
  }
  const paper::Any_metric_field_2 e1 = paper::named_metric_2("ex1");
  EXPECT_NEAR(e1.function(Vec<2>(1, 2)), std::exp(0.5), 1e-14);
  const paper::Any_metric_field_2 e3 = paper::named_metric_2("ex3", 2.);
  EXPECT_FALSE(bool(e3.function));
  EXPECT_LT((e3(Vec<2>(30, 40)) - 2. * paper::Ex3_metric()(Vec<2>(30, 40))).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(e3.xmax, 100.);
  const paper::Any_metric_field_2 un = paper::named_metric_2("uniform", 4.);
  EXPECT_LT((un(Vec<2>(0.5, 0.5)) - 4. * Mat<2>::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_THROW(paper::named_metric_2("ex5"), Invalid_input_error);
  EXPECT_THROW(paper::named_metric_2("ex1", 0.), Invalid_input_error);
  EXPECT_THROW(paper::named_metric_2("ex1", -2.), Invalid_input_error);
  EXPECT_THROW(paper::named_metric_2("ex1", std::nan("")), Invalid_input_error);
}

// ------------------------------------------------------------------------------------------ 9. interpolated field
struct Background
{
  std::vector<Vec<2>> pts;
  std::vector<std::array<int, 3>> tris;
  std::vector<Mat<2>> ten;
};

/// n x n grid on [0,2] x [0,1] with jittered interior vertices, random SPD tensors
Background make_background(std::mt19937& rng, int n)
{
  Background b;
  std::uniform_real_distribution<double> J(-0.25, 0.25);
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      Vec<2> p(2. * i / n, 1. * j / n);
      if(i > 0 && i < n && j > 0 && j < n) { const Vec<2> d = lct_test::random_vector<2>(J, rng); p += Vec<2>(2. * d[0] / n, d[1] / n); }
      b.pts.push_back(p);
      b.ten.push_back(random_spd<2>(rng, 0.1, 10.));
    }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      if((i + j) % 2) {
        b.tris.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
        b.tris.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
      } else {
        b.tris.push_back({{id(i, j), id(i + 1, j), id(i, j + 1)}});
        b.tris.push_back({{id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}});
      }
    }
  return b;
}

TEST(Core_InterpolatedMetric, ReproducesVertexTensors)
{
  std::mt19937 rng(27);
  const Background b = make_background(rng, 6);
  const Interpolated_metric_field_2 f(b.pts, b.tris, b.ten);
  for(std::size_t i = 0; i < b.pts.size(); ++i)
    EXPECT_LT((f(b.pts[i]) - b.ten[i]).cwiseAbs().maxCoeff(), 1e-12 * b.ten[i].cwiseAbs().maxCoeff()) << i;
  const auto bb = f.bounding_box();
  EXPECT_EQ(bb[0], 0.);
  EXPECT_EQ(bb[1], 2.);
  EXPECT_EQ(bb[2], 0.);
  EXPECT_EQ(bb[3], 1.);
}

TEST(Core_InterpolatedMetric, LinearInsideTriangles)
{
  std::mt19937 rng(28);
  const Background b = make_background(rng, 5);
  const Interpolated_metric_field_2 f(b.pts, b.tris, b.ten);
  std::uniform_real_distribution<double> U(0., 1.);
  for(std::size_t t = 0; t < b.tris.size(); ++t)
    for(int k = 0; k < 5; ++k) {
      double l0 = U(rng), l1 = U(rng);
      if(l0 + l1 > 1) { l0 = 1 - l0; l1 = 1 - l1; }
      const double l2 = 1 - l0 - l1;
      const auto& T = b.tris[t];
      const Vec<2> x = l0 * b.pts[T[0]] + l1 * b.pts[T[1]] + l2 * b.pts[T[2]];
      const Mat<2> expected = l0 * b.ten[T[0]] + l1 * b.ten[T[1]] + l2 * b.ten[T[2]];
      const Mat<2> M = f(x);
      EXPECT_LT((M - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff())
        << "triangle " << t << " at " << x.transpose();
      EXPECT_TRUE(is_spd<2>(M));
    }
  // along an edge: linear in the edge parameter
  const auto& T = b.tris[7];
  for(double s : {0.1, 0.5, 0.9}) {
    const Vec<2> x = (1 - s) * b.pts[T[0]] + s * b.pts[T[1]];
    EXPECT_LT((f(x) - ((1 - s) * b.ten[T[0]] + s * b.ten[T[1]])).cwiseAbs().maxCoeff(), 1e-9 * 10);
  }
}

TEST(Core_InterpolatedMetric, OutsideUsesClosestPoint)
{
  // unit square of two triangles
  std::vector<Vec<2>> pts = {Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 1), Vec<2>(0, 1)};
  std::vector<std::array<int, 3>> tris = {{{0, 1, 2}}, {{0, 2, 3}}};
  std::mt19937 rng(29);
  std::vector<Mat<2>> ten;
  for(int i = 0; i < 4; ++i) ten.push_back(random_spd<2>(rng));
  const Interpolated_metric_field_2 f(pts, tris, ten);
  const double tol = 1e-12;
  // beyond a corner: the corner's tensor
  EXPECT_LT((f(Vec<2>(3, 4)) - ten[2]).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<2>(-2, -0.5)) - ten[0]).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<2>(1.5, -7)) - ten[1]).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<2>(-1e3, 1e3)) - ten[3]).cwiseAbs().maxCoeff(), tol);
  // beside an edge: the interpolation at the foot of the perpendicular
  EXPECT_LT((f(Vec<2>(5, 0.25)) - (0.75 * ten[1] + 0.25 * ten[2])).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<2>(0.3, -2)) - (0.7 * ten[0] + 0.3 * ten[1])).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<2>(0.6, 1.01)) - (0.4 * ten[3] + 0.6 * ten[2])).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<2>(-0.2, 0.5)) - (0.5 * ten[0] + 0.5 * ten[3])).cwiseAbs().maxCoeff(), tol);
}

TEST(Core_InterpolatedMetric, MatchesBruteForceEverywhere)
{
  // the bucket grid finds the same (closest) triangle as a brute-force search, inside and outside
  std::mt19937 rng(30);
  const Background b = make_background(rng, 8);
  const Interpolated_metric_field_2 f(b.pts, b.tris, b.ten);
  auto brute = [&](const Vec<2>& x) {
    double best = std::numeric_limits<double>::max();
    Mat<2> M = Mat<2>::Zero();
    for(const auto& T : b.tris) {
      const Vec<2> P[3] = {b.pts[T[0]], b.pts[T[1]], b.pts[T[2]]};
      const Vec<2> e1 = P[1] - P[0], e2 = P[2] - P[0], d = x - P[0];
      const double det = e1[0] * e2[1] - e1[1] * e2[0];
      const double s = (d[0] * e2[1] - d[1] * e2[0]) / det, r = (e1[0] * d[1] - e1[1] * d[0]) / det;
      if(s >= 0 && r >= 0 && s + r <= 1) return Mat<2>((1 - s - r) * b.ten[T[0]] + s * b.ten[T[1]] + r * b.ten[T[2]]);
      for(int k = 0; k < 3; ++k) {
        const Vec<2> u = P[k], w = P[(k + 1) % 3], e = w - u;
        const double l = std::max(0., std::min(1., (x - u).dot(e) / e.squaredNorm()));
        const double dist = (u + l * e - x).squaredNorm();
        if(dist < best) {
          best = dist;
          M = (1 - l) * b.ten[T[k]] + l * b.ten[T[(k + 1) % 3]];
        }
      }
    }
    return M;
  };
  for(int i = 0; i < 400; ++i) {
    const Vec<2> x = i < 300 ? random_vec<2>(rng, 0., 1.) .cwiseProduct(Vec<2>(2., 1.)) : random_vec<2>(rng, -3., 4.);
    const Mat<2> M = f(x), Mb = brute(x);
    EXPECT_LT((M - Mb).cwiseAbs().maxCoeff(), 1e-8 * Mb.cwiseAbs().maxCoeff()) << x.transpose();
  }
}

TEST(Core_InterpolatedMetric, ThrowsOnBadInput)
{
  std::vector<Vec<2>> pts = {Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 1), Vec<2>(0, 1)};
  std::vector<std::array<int, 3>> tris = {{{0, 1, 2}}, {{0, 2, 3}}};
  std::vector<Mat<2>> ten(4, Mat<2>::Identity());
  EXPECT_NO_THROW(Interpolated_metric_field_2(pts, tris, ten));
  // non-SPD tensor
  auto bad = ten;
  bad[2] << 1, 0, 0, -1;
  EXPECT_THROW(Interpolated_metric_field_2(pts, tris, bad), Invalid_input_error);
  bad = ten;
  bad[1](0, 0) = std::nan("");
  EXPECT_THROW(Interpolated_metric_field_2(pts, tris, bad), Invalid_input_error);
  bad = ten;
  bad[3] << 1, 0.5, -0.5, 1; // asymmetric
  EXPECT_THROW(Interpolated_metric_field_2(pts, tris, bad), Invalid_input_error);
  // bad index
  auto badt = tris;
  badt[1][2] = 4;
  EXPECT_THROW(Interpolated_metric_field_2(pts, badt, ten), Invalid_input_error);
  badt = tris;
  badt[0][0] = -1;
  EXPECT_THROW(Interpolated_metric_field_2(pts, badt, ten), Invalid_input_error);
  // empty mesh
  EXPECT_THROW(Interpolated_metric_field_2({}, {}, {}), Invalid_input_error);
  EXPECT_THROW(Interpolated_metric_field_2(pts, {}, ten), Invalid_input_error);
  // tensor count mismatch
  EXPECT_THROW(Interpolated_metric_field_2(pts, tris, std::vector<Mat<2>>(3, Mat<2>::Identity())), Invalid_input_error);
  // degenerate triangle
  auto pd = pts;
  pd.push_back(Vec<2>(2, 2));
  auto td = tris;
  td.push_back({{0, 2, 4}}); // (0,0), (1,1), (2,2): collinear
  EXPECT_THROW(Interpolated_metric_field_2(pd, td, std::vector<Mat<2>>(5, Mat<2>::Identity())), Invalid_input_error);
}

namespace {
// the unit cube [0,1]^3 cut into six tetrahedra around the diagonal 0-6, random SPD tensors
struct Background_3
{
  std::vector<Vec<3>> pts;
  std::vector<std::array<int, 4>> tets;
  std::vector<Mat<3>> ten;
};
Background_3 make_cube_background(std::mt19937& rng)
{
  Background_3 b;
  for(int i = 0; i < 8; ++i) b.pts.push_back(Vec<3>(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  // the diagonal from vertex 0 (0,0,0) to vertex 7 (1,1,1); paths 0-a-b-7 through the cube
  const int paths[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for(const auto& q : paths) {
    std::array<int, 4> t = {{0, q[0], q[1], 7}};
    if(signed_volume<3>({{b.pts[t[0]], b.pts[t[1]], b.pts[t[2]], b.pts[t[3]]}}) < 0) std::swap(t[2], t[3]);
    b.tets.push_back(t);
  }
  for(int i = 0; i < 8; ++i) b.ten.push_back(random_spd<3>(rng));
  return b;
}
} // namespace

TEST(Core_InterpolatedMetric3, CubeOfSixTetsFillsTheCube)
{
  std::mt19937 rng(31);
  const Background_3 b = make_cube_background(rng);
  double V = 0.;
  for(const auto& t : b.tets) V += signed_volume<3>({{b.pts[t[0]], b.pts[t[1]], b.pts[t[2]], b.pts[t[3]]}});
  EXPECT_NEAR(V, 1., 1e-14);
}

TEST(Core_InterpolatedMetric3, LinearInsideAndClosestPointOutside)
{
  std::mt19937 rng(32);
  const Background_3 b = make_cube_background(rng);
  const Interpolated_metric_field_3 f(b.pts, b.tets, b.ten);
  for(std::size_t i = 0; i < b.pts.size(); ++i)
    EXPECT_LT((f(b.pts[i]) - b.ten[i]).cwiseAbs().maxCoeff(), 1e-12 * b.ten[i].cwiseAbs().maxCoeff()) << i;
  // inside: trilinear data are not linear, but each tet's barycentric interpolation is
  std::uniform_real_distribution<double> U(0., 1.);
  for(const auto& T : b.tets)
    for(int k = 0; k < 20; ++k) {
      double l[4], s = 0.;
      for(double& x : l) { x = -std::log(U(rng) + 1e-300); s += x; } // uniform on the simplex
      Vec<3> x = Vec<3>::Zero();
      Mat<3> expected = Mat<3>::Zero();
      for(int j = 0; j < 4; ++j) { x += l[j] / s * b.pts[T[j]]; expected += l[j] / s * b.ten[T[j]]; }
      const Mat<3> M = f(x);
      EXPECT_LT((M - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff()) << x.transpose();
      EXPECT_TRUE(is_spd<3>(M));
    }
  const auto bb = f.bounding_box();
  EXPECT_EQ(bb[0], 0.); EXPECT_EQ(bb[1], 1.); EXPECT_EQ(bb[4], 0.); EXPECT_EQ(bb[5], 1.);
  const double tol = 1e-12;
  // beyond a corner: the corner's tensor
  EXPECT_LT((f(Vec<3>(3, 4, 5)) - b.ten[7]).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<3>(-2, -0.5, -1)) - b.ten[0]).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<3>(2, -1, -3)) - b.ten[1]).cwiseAbs().maxCoeff(), tol);
  // beside an edge of the cube: the interpolation along the edge at the foot of the perpendicular
  EXPECT_LT((f(Vec<3>(0.3, -2, -1)) - (0.7 * b.ten[0] + 0.3 * b.ten[1])).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((f(Vec<3>(2, 2, 0.25)) - (0.75 * b.ten[3] + 0.25 * b.ten[7])).cwiseAbs().maxCoeff(), tol);
  // beside a face of the cube: the face's interpolation at the foot (face z = 0, cut by 0-3)
  {
    const Vec<3> foot(0.7, 0.2, 0.); // in triangle (0, 1, 3): 0.3 * p0 + 0.5 * p1 + 0.2 * p3
    const Mat<3> expected = 0.3 * b.ten[0] + 0.5 * b.ten[1] + 0.2 * b.ten[3];
    EXPECT_LT((f(Vec<3>(0.7, 0.2, -5.)) - expected).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((f(foot) - expected).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(Core_InterpolatedMetric3, ThrowsOnBadInputAndReadsMedit)
{
  std::mt19937 rng(33);
  Background_3 b = make_cube_background(rng);
  EXPECT_NO_THROW(Interpolated_metric_field_3(b.pts, b.tets, b.ten));
  auto bad = b.ten;
  bad[5](1, 1) = -3.;
  EXPECT_THROW(Interpolated_metric_field_3(b.pts, b.tets, bad), Invalid_input_error);
  auto badt = b.tets;
  badt[2][1] = 8;
  EXPECT_THROW(Interpolated_metric_field_3(b.pts, badt, b.ten), Invalid_input_error);
  badt = b.tets;
  badt[0] = {{0, 1, 2, 3}}; // the square z = 0: flat
  EXPECT_THROW(Interpolated_metric_field_3(b.pts, badt, b.ten), Invalid_input_error);
  EXPECT_THROW(Interpolated_metric_field_3(b.pts, {}, b.ten), Invalid_input_error);
  // Medit round trip: the .sol's m11 m12 m22 m13 m23 m33 order
  const std::string base = ::testing::TempDir() + "interp3";
  IO::Medit_mesh m;
  m.dimension = 3;
  for(const auto& p : b.pts) m.vertices.push_back({{p[0], p[1], p[2]}});
  m.vertex_refs.assign(8, 0);
  m.tetrahedra = b.tets;
  m.tetrahedron_refs.assign(b.tets.size(), 1);
  IO::write_medit_mesh(base + ".mesh", m);
  std::vector<std::array<double, 9>> rows;
  for(const auto& M : b.ten) {
    std::array<double, 9> r;
    for(int i = 0; i < 9; ++i) r[i] = M(i / 3, i % 3);
    rows.push_back(r);
  }
  IO::write_medit_sol(base + ".sol", IO::tensors_to_sol_3(rows));
  const Interpolated_metric_field_3 g = Interpolated_metric_field_3::from_medit(base + ".mesh", base + ".sol");
  for(int k = 0; k < 50; ++k) {
    const Vec<3> x = random_vec<3>(rng, -0.5, 1.5);
    const Interpolated_metric_field_3 f(b.pts, b.tets, b.ten);
    EXPECT_LT((g(x) - f(x)).cwiseAbs().maxCoeff(), 1e-9 * f(x).cwiseAbs().maxCoeff());
  }
  // a 2D background is not a 3D one
  EXPECT_THROW(Interpolated_metric_field_2::from_medit(base + ".mesh", base + ".sol"), File_format_error);
}

// ------------------------------------------------------------------------------------------ 10. triangle quality
Mat<2> spd_sqrt(const Mat<2>& M)
{
  Eigen::SelfAdjointEigenSolver<Mat<2>> es(M);
  return es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
}

TEST(Core_TriangleQuality, EquilateralInMetricSpace)
{
  std::mt19937 rng(33);
  for(int trial = 0; trial < 100; ++trial) {
    const Mat<2> H = random_spd<2>(rng, 0.01, 100.);
    const Mat<2> Hinv_sqrt = spd_sqrt(H).inverse(); // maps metric space to physical space
    const double a = std::uniform_real_distribution<double>(0, 2 * kPi)(rng);
    const double s = std::uniform_real_distribution<double>(0.1, 10.)(rng);
    const Vec<2> c = random_vec<2>(rng, -5, 5);
    Simplex_points<2> p;
    for(int k = 0; k < 3; ++k) {
      const Vec<2> q = s * Vec<2>(std::cos(a + 2 * kPi * k / 3), std::sin(a + 2 * kPi * k / 3));
      p[k] = c + Hinv_sqrt * q;
    }
    double theta = -1;
    const double xi = triangle_quality(p, H, &theta);
    EXPECT_NEAR(xi, 1., 1e-10);
    EXPECT_NEAR(theta, 60., 1e-6);
    // the identity metric sees the physical (anisotropic) triangle: worse unless H ~ c I
    const double xi_euclid = triangle_quality(p, Mat<2>::Identity());
    EXPECT_LE(xi_euclid, 1. + 1e-12);
    // invariance under scaling the metric
    EXPECT_NEAR(triangle_quality(p, 42. * H), 1., 1e-10);
  }
}

TEST(Core_TriangleQuality, ClosedFormsAndDegenerate)
{
  // right isosceles triangle, H = I: a = 1/2, p = 2 + sqrt 2, h = sqrt 2 -> xi = 2 sqrt 3 / (2 sqrt 2 + 2)
  Simplex_points<2> r = {{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0, 1)}};
  double theta = 0;
  EXPECT_NEAR(triangle_quality(r, Mat<2>::Identity(), &theta), 2 * std::sqrt(3.) / (2 * std::sqrt(2.) + 2), 1e-14);
  EXPECT_NEAR(theta, 45., 1e-10);
  // the same triangle is equilateral for the metric of the map to (0,0),(1,0),(1/2, sqrt3/2)
  Mat<2> F;
  F << 1, 0.5, 0, std::sqrt(3.) / 2;
  EXPECT_NEAR(triangle_quality(r, F.transpose() * F, &theta), 1., 1e-12);
  EXPECT_NEAR(theta, 60., 1e-8);
  // flat
  Simplex_points<2> flat = {{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(2, 0)}};
  EXPECT_NEAR(triangle_quality(flat, Mat<2>::Identity(), &theta), 0., 1e-15);
  EXPECT_NEAR(theta, 0., 1e-6);
  // nearly flat
  Simplex_points<2> sliver = {{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0.5, 1e-6)}};
  EXPECT_LT(triangle_quality(sliver, Mat<2>::Identity(), &theta), 1e-5);
  EXPECT_LT(theta, 1e-3);
  // all three vertices equal
  Simplex_points<2> point = {{Vec<2>(1, 1), Vec<2>(1, 1), Vec<2>(1, 1)}};
  EXPECT_EQ(triangle_quality(point, Mat<2>::Identity(), &theta), 0.);
  EXPECT_EQ(theta, 0.);
  // clockwise: the quality is signed (negative), which lets guards reject inverted triangles
  Simplex_points<2> cw = {{Vec<2>(0, 0), Vec<2>(0, 1), Vec<2>(1, 0)}};
  EXPECT_LT(triangle_quality(cw, Mat<2>::Identity()), 0.);
}

TEST(Core_TriangleQuality, BoundedAndAffineInvariant)
{
  std::mt19937 rng(34);
  for(int trial = 0; trial < 200; ++trial) {
    const Simplex_points<2> p = random_simplex<2>(rng);
    const Mat<2> H = random_spd<2>(rng, 0.01, 100.);
    double theta;
    const double xi = triangle_quality(p, H, &theta);
    EXPECT_GT(xi, 0.);
    EXPECT_LE(xi, 1. + 1e-12);
    EXPECT_GT(theta, 0.);
    EXPECT_LE(theta, 60. + 1e-9);
    // affine map A: points A p, metric A^-T H A^-1 give the same metric triangle
    Mat<2> A = random_spd<2>(rng);
    A(0, 1) += 0.3; // not symmetric, still invertible
    if(A.determinant() < 0.1) continue;
    Simplex_points<2> q;
    for(int k = 0; k < 3; ++k) q[k] = A * p[k] + Vec<2>(1, 2);
    const Mat<2> Ai = A.inverse();
    double theta2;
    EXPECT_NEAR(triangle_quality(q, Ai.transpose() * H * Ai, &theta2), xi, 1e-9);
    EXPECT_NEAR(theta2, theta, 1e-6);
  }
}

} // namespace

// The progress lines' estimate of the time left (issue 15, item 5): none at the first iteration
// nor while the refinement changes 5% of the vertices or more; then the closed form of the
// geometric model (iterations left from the decay of the changes and of the convergence measure,
// durations shrinking by the ratio of the last two)
TEST(Core_Progress, RemainingTimeEstimateFollowsTheTrend)
{
  CGAL::LCT::internal::Remaining_time_estimate e;
  EXPECT_LT(e.update(1.0, 1000, 1000, 3, true, 50, 1.0, 0.02), 0.);  // first iteration
  EXPECT_LT(e.update(2.0, 600, 10000, 3, true, 50, 1.0, 0.02), 0.);  // 6% of the vertices changed
  // duration 0.5 after 1.0: ratio 0.5; changes 600 -> 100: n_reg = log(3/100)/log(1/6); the
  // convergence measure 1 -> 0.1 (ratio 0.1): n_conv = log(0.2)/log(0.1); n = max + 1
  const double n = std::log(3. / 100.) / std::log(100. / 600.) + 1.;
  EXPECT_NEAR(e.update(2.5, 100, 10000, 3, true, 50, 0.1, 0.02), 0.5 * 0.5 * (1 - std::pow(0.5, n)) / 0.5, 1e-12);
  // settled (no regularisation, converged): one iteration left, 0.3 times the last (ratio floor)
  EXPECT_NEAR(e.update(2.6, 0, 10000, 3, false, 50, 0.01, 0.02), 0.1 * 0.3, 1e-12);
  // the regularisation's cap bounds the iterations: a slowly falling count with 2 iterations left
  CGAL::LCT::internal::Remaining_time_estimate f;
  f.update(1.0, 400, 10000, 3, true, 3, 0.01, 0.02);
  f.update(2.0, 390, 10000, 3, true, 3, 0.01, 0.02);
  EXPECT_NEAR(f.update(3.0, 380, 10000, 3, true, 2, 0.01, 0.02), 1.0 * 3, 1e-12); // duration ratio 1: 3 x 1 s
}
