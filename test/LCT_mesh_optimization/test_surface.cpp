// Surfaces (issue #4): curvature tensors against closed forms (sphere, cylinder, torus), and the
// tangent-plane relaxation of the shared triangle drivers through the surface adapter.
#include <CGAL/LCT/internal/curvature_tensors.h>
#include <CGAL/LCT/internal/Surface_geometry.h>
#include <CGAL/LCT/internal/Surface_domain.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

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

// ------------------------------------------------------------------------ tangent-plane relaxation
namespace {
struct Uniform_3
{
  Eigen::Matrix3d M;
  Eigen::Matrix3d operator()(const P3&) const { return M; }
};

double min_angle_deg(const std::vector<P3>& p, const Faces& f)
{
  double mn = 180.;
  for(const auto& t : f)
    for(int k = 0; k < 3; ++k) {
      const P3 a = p[t[(k + 1) % 3]] - p[t[k]], b = p[t[(k + 2) % 3]] - p[t[k]];
      mn = std::min(mn, std::acos(std::max(-1., std::min(1., a.normalized().dot(b.normalized())))) * 180. / M_PI);
    }
  return mn;
}
} // namespace

TEST(SurfaceRelaxer_, RelaxesAJitteredSphereOnItsReference)
{
  using namespace CGAL::LCT::internal;
  std::vector<P3> rp, p;
  Faces rf, f;
  icosphere(5, 1., rp, rf); // reference: 10242 vertices
  icosphere(3, 1., p, f);   // mesh: 642 vertices, jittered in the tangent planes then projected
  const Reference_surface ref(rp, rf);
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0., 0.012);
  for(auto& x : p) x = ref.project(x + P3(g(rng), g(rng), g(rng)));
  for(const auto& metric : {Uniform_3{Eigen::Matrix3d::Identity() * 400.},
                            Uniform_3{Eigen::Matrix3d::Identity() * 400. + 2000. * P3(0, 0, 1) * P3(0, 0, 1).transpose()}}) {
    Triangle_mesh<3> m;
    build_surface_mesh(p, f, {}, {}, m);
    const Surface_geometry<Uniform_3> geom(metric, ref, 0.);
    Optimizer_options o;
    o.refine = false;
    o.worst_element_target = 0;
    Triangle_optimizer<Surface_geometry<Uniform_3>> opt(m, geom, o);
    opt.update_tensors();
    const double e0 = opt.total_energy();
    const double a0 = min_angle_deg(p, f);
    double e_prev = e0;
    for(int s = 0; s < 15; ++s) {
      opt.relaxation_sweep();
      const double e = opt.total_energy();
      EXPECT_LE(e, e_prev * (1 + 1e-12)) << "energy rose in sweep " << s;
      e_prev = e;
    }
    EXPECT_LT(opt.total_energy(), e0);
    EXPECT_GT(opt.statistics().accepted_moves, 1000u);
    std::vector<P3> q;
    Faces qf;
    export_surface_mesh(m, q, qf);
    EXPECT_EQ(q.size(), p.size());
    for(const auto& x : q) EXPECT_LT((ref.project(x) - x).norm(), 1e-9) << "vertex off the reference";
    for(const auto& t : qf) {
      const P3 n = (q[t[1]] - q[t[0]]).cross(q[t[2]] - q[t[0]]);
      EXPECT_GT(n.dot((q[t[0]] + q[t[1]] + q[t[2]]) / 3.), 0.) << "folded triangle";
    }
    if(metric.M(2, 2) == metric.M(0, 0)) {
      const double a1 = min_angle_deg(q, qf);
      std::printf("isotropic sphere: smallest angle %.1f -> %.1f deg\n", a0, a1);
      EXPECT_GT(a1, a0);
    }
  }
}

TEST(SurfaceRelaxer_, BadInputIsRejected)
{
  using namespace CGAL::LCT::internal;
  std::vector<P3> p;
  Faces f;
  icosphere(1, 1., p, f);
  EXPECT_THROW(Reference_surface(p, {}), CGAL::LCT::Invalid_input_error);
  EXPECT_THROW(Reference_surface(p, {{{0, 1, 999}}}), CGAL::LCT::Invalid_input_error);
  EXPECT_THROW(Reference_surface(p, {{{0, 0, 0}}}), CGAL::LCT::Invalid_input_error);
  Triangle_mesh<3> m;
  Faces bad = {{{0, 1, 999}}};
  EXPECT_THROW(build_surface_mesh(p, bad, {}, {}, m), CGAL::LCT::Invalid_input_error);
}
