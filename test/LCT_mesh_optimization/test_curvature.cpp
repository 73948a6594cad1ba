// Curvature tensors (issue #4 groundwork) against closed forms: sphere, cylinder, torus.
#include <CGAL/LCT/internal/curvature_tensors.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {
typedef Eigen::Vector3d P3;
using CGAL::LCT::internal::estimate_curvature_tensors;
typedef std::vector<std::array<int, 3>> Faces;

// icosahedron subdivided `levels` times, projected on the sphere of radius R
void icosphere(int levels, double R, std::vector<P3>& p, Faces& f)
{
  const double t = (1. + std::sqrt(5.)) / 2.;
  p = {P3(-1, t, 0), P3(1, t, 0), P3(-1, -t, 0), P3(1, -t, 0), P3(0, -1, t), P3(0, 1, t),
       P3(0, -1, -t), P3(0, 1, -t), P3(t, 0, -1), P3(t, 0, 1), P3(-t, 0, -1), P3(-t, 0, 1)};
  f = {{{0, 11, 5}}, {{0, 5, 1}}, {{0, 1, 7}}, {{0, 7, 10}}, {{0, 10, 11}}, {{1, 5, 9}}, {{5, 11, 4}},
       {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}}, {{3, 9, 4}}, {{3, 4, 2}}, {{3, 2, 6}}, {{3, 6, 8}},
       {{3, 8, 9}}, {{4, 9, 5}}, {{2, 4, 11}}, {{6, 2, 10}}, {{8, 6, 7}}, {{9, 8, 1}}};
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      p.push_back(0.5 * (p[a] + p[b]));
      return mid[key] = int(p.size()) - 1;
    };
    Faces g;
    for(const auto& tr : f) {
      const int a = m(tr[0], tr[1]), b = m(tr[1], tr[2]), c = m(tr[2], tr[0]);
      g.push_back({{tr[0], a, c}}); g.push_back({{tr[1], b, a}}); g.push_back({{tr[2], c, b}}); g.push_back({{a, b, c}});
    }
    f.swap(g);
  }
  for(auto& x : p) x = R * x.normalized();
}

// parametric grid (u periodic, v open or periodic) -> triangles
template <typename F>
void param_grid(int nu, int nvv, bool v_periodic, F xyz, std::vector<P3>& p, Faces& f)
{
  const int rows = v_periodic ? nvv : nvv + 1;
  p.clear(); f.clear();
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < nu; ++i) p.push_back(xyz(2 * M_PI * i / nu, double(j) / nvv));
  auto id = [&](int i, int j) { return (j % rows) * nu + (i % nu); };
  for(int j = 0; j < nvv; ++j)
    for(int i = 0; i < nu; ++i) {
      f.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      f.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
}
} // namespace

TEST(Curvature_, SphereHasConstantCurvature)
{
  std::vector<P3> p;
  Faces f;
  icosphere(4, 2., p, f);
  const auto c = estimate_curvature_tensors(p, f);
  for(std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(c[i].k1, 0.5, 0.02);
    EXPECT_NEAR(c[i].k2, 0.5, 0.02);
    EXPECT_GT(c[i].normal.dot(p[i].normalized()), 0.999);
  }
}

TEST(Curvature_, CylinderPrincipalDirections)
{
  std::vector<P3> p;
  Faces f;
  const double R = 1.5;
  param_grid(96, 40, false, [&](double u, double v) { return P3(R * std::cos(u), R * std::sin(u), 4. * v); }, p, f);
  const auto c = estimate_curvature_tensors(p, f);
  int checked = 0;
  for(std::size_t i = 0; i < p.size(); ++i) {
    if(p[i][2] < 0.5 || p[i][2] > 3.5) continue; // away from the open ends
    ++checked;
    EXPECT_NEAR(std::abs(c[i].k1), 1. / R, 0.02 / R);
    EXPECT_NEAR(c[i].k2, 0., 0.02);
    EXPECT_GT(std::abs(c[i].d2[2]), 0.99) << "minimal curvature direction along the axis";
  }
  EXPECT_GT(checked, 1000);
}

TEST(Curvature_, TorusClosedForm)
{
  // torus R = 3, r = 1: k along the tube = 1/r; around the axis = cos(v) / (R + r cos(v))
  std::vector<P3> p;
  Faces f;
  const double R = 3., r = 1.;
  param_grid(160, 64, true, [&](double u, double s) {
    const double v = 2 * M_PI * s;
    return P3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  }, p, f);
  const auto c = estimate_curvature_tensors(p, f, 0);
  double max_err_tube = 0, max_err_axis = 0;
  for(std::size_t i = 0; i < p.size(); ++i) {
    const double rho = std::hypot(p[i][0], p[i][1]);
    const double cv = (rho - R) / r; // cos(v)
    const double k_axis = cv / (R + r * cv);
    // k1 (largest |k|) is the tube curvature 1/r; k2 the other one
    max_err_tube = std::max(max_err_tube, std::abs(std::abs(c[i].k1) - 1. / r));
    max_err_axis = std::max(max_err_axis, std::abs(std::abs(c[i].k2) - std::abs(k_axis)));
    // Gaussian curvature sign: positive outside, negative inside
    if(std::abs(cv) > 0.5) EXPECT_EQ(c[i].k1 * c[i].k2 > 0, cv > 0) << "at cos(v) = " << cv;
  }
  EXPECT_LT(max_err_tube, 0.05);
  EXPECT_LT(max_err_axis, 0.03);
}

TEST(Curvature_, SmoothingKeepsConstantCurvatureAndMetricFloor)
{
  std::vector<P3> p;
  Faces f;
  icosphere(3, 1., p, f);
  const auto c = estimate_curvature_tensors(p, f, 3);
  for(const auto& x : c) EXPECT_NEAR(x.k1, 1., 0.03);
  // the metric of a flat region is floored at 1e-4, the normal direction gets 0
  CGAL::LCT::internal::Curvature_at_vertex flat;
  const Eigen::Matrix3d M = CGAL::LCT::internal::curvature_metric(flat);
  EXPECT_NEAR(M(0, 0), 1e-4, 1e-16);
  EXPECT_NEAR(M(1, 1), 1e-4, 1e-16);
  EXPECT_NEAR(M(2, 2), 0., 1e-16);
  EXPECT_THROW(estimate_curvature_tensors(p, {{{0, 1, int(p.size())}}}), CGAL::LCT::Invalid_input_error);
}
