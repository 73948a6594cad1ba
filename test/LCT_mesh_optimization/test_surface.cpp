// Surfaces (issue #4): curvature tensors against closed forms (sphere, cylinder, torus), and the
// tangent-plane relaxation of the shared triangle drivers through the surface adapter.
#include <CGAL/LCT/internal/curvature_tensors.h>
#include <CGAL/LCT/internal/Surface_geometry.h>
#include <CGAL/LCT/internal/Surface_domain.h>
#include <CGAL/Polygon_mesh_processing/anisotropic_remeshing.h>
#include <CGAL/LCT/Quality_report_surface.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>
#include "lct_test_tools.h"
#include "test_meshes.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sys/wait.h>

namespace {
typedef Eigen::Vector3d P3;
using CGAL::LCT::internal::estimate_curvature_tensors;
typedef std::vector<std::array<int, 3>> Faces;
using lct_test::icosphere;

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
  static constexpr int dimension = 3;
  typedef Eigen::Vector3d Point;
  typedef Eigen::Matrix3d Tensor;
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
  for(auto& x : p) x = ref.project(x + lct_test::random_vector<3>(g, rng));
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

// ------------------------------------------------------------------------ surface remeshing

namespace {
typedef CGAL::Exact_predicates_inexact_constructions_kernel EK;
typedef CGAL::Surface_mesh<EK::Point_3> SMesh;

// the cube [-1,1]^3, each face an n x n grid of squares split into two triangles, outward
void grid_cube(int n, std::vector<P3>& p, Faces& f)
{
  p.clear();
  f.clear();
  std::map<std::array<long, 3>, int> id;
  auto vid = [&](const P3& x) {
    const std::array<long, 3> k = {{std::lround(x[0] * 1000), std::lround(x[1] * 1000), std::lround(x[2] * 1000)}};
    auto it = id.find(k);
    if(it != id.end()) return it->second;
    p.push_back(x);
    return id[k] = int(p.size()) - 1;
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int side = -1; side <= 1; side += 2) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j) {
          auto at = [&](int a, int b) {
            P3 x;
            x[axis] = side;
            x[u] = -1 + 2. * a / n;
            x[v] = -1 + 2. * b / n;
            return vid(x);
          };
          const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
          if(side > 0) { f.push_back({{a, b, c}}); f.push_back({{a, c, d}}); }
          else { f.push_back({{a, c, b}}); f.push_back({{a, d, c}}); }
        }
    }
}

SMesh to_surface_mesh(const std::vector<P3>& p, const Faces& f)
{
  SMesh m;
  std::vector<SMesh::Vertex_index> v;
  for(const auto& x : p) v.push_back(m.add_vertex(EK::Point_3(x[0], x[1], x[2])));
  for(const auto& t : f) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return m;
}

void from_surface_mesh(const SMesh& m, std::vector<P3>& p, Faces& f)
{
  p.clear();
  f.clear();
  CGAL::LCT::Curvature_metric_field_3::to_arrays(m, p, f);
}

double distance_to_cube_edges(const P3& x)
{
  // a point on a cube edge has two coordinates at +-1
  double d[3];
  for(int k = 0; k < 3; ++k) d[k] = 1. - std::abs(x[k]);
  std::sort(d, d + 3);
  return std::hypot(d[0], d[1]);
}
} // namespace

TEST(SurfaceFeatures_, ChainsGoOnThroughWeakerStretchesOfTheirCrease)
{
  using namespace CGAL::LCT::internal;
  // a roof over [0, 20] x [-2, 2]: z = -s(x) |y|, ridge along y = 0. Its dihedral angle is 2 atan(s):
  // 70 degrees on the first and last 3 ridge edges, 44 between them (a rim whose bend varies
  // around the feature angle, 60)
  auto roof = [](double weak_slope, std::vector<P3>& p, Faces& f) {
    const int n = 20;
    for(int i = 0; i <= n; ++i)
      for(int j = -2; j <= 2; ++j) {
        const double s = (i <= 3 || i >= n - 3) ? std::tan(35. * M_PI / 180.) : weak_slope;
        p.emplace_back(double(i), double(j), -s * std::abs(double(j)));
      }
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < 4; ++j) {
        const int a = i * 5 + j;
        f.push_back({{a, a + 5, a + 6}});
        f.push_back({{a, a + 6, a + 1}});
      }
  };
  auto ridge_edges = [](const std::set<Edge_key>& e) {
    int k = 0;
    for(int i = 0; i < 20; ++i) k += int(e.count(edge_key(i * 5 + 2, (i + 1) * 5 + 2)));
    return k;
  };
  std::vector<P3> p;
  Faces f;
  roof(std::tan(22. * M_PI / 180.), p, f);
  EXPECT_EQ(ridge_edges(detect_feature_edges(p, f, 60.)), 20) << "the whole ridge is one chain";
  // the weak stretch bent by 24 degrees only (less than 0.45 x 60 = 27): the strong pieces hang free and go
  p.clear();
  f.clear();
  roof(std::tan(12. * M_PI / 180.), p, f);
  EXPECT_EQ(ridge_edges(detect_feature_edges(p, f, 60.)), 0);

  // the rules of the extension, in the plane: the chain 0-1-2 ends at 2
  const std::vector<P3> q = {P3(0, 0, 0), P3(1, 0, 0), P3(2, 0, 0), P3(3, 0, 0), P3(3, 0.5, 0), P3(3, -1, 0), P3(2.2, 0.5, 0), P3(3, 0.18, 0)};
  const auto deg = [](double a) { return std::cos(a * M_PI / 180.); };
  auto extend = [&](std::map<int, std::vector<int>> weak, std::set<Edge_key> chain) {
    extend_feature_chains(q, weak, chain, deg(25.), deg(45.));
    return chain;
  };
  const std::set<Edge_key> chain = {edge_key(0, 1), edge_key(1, 2)};
  // the straightest weak edge is taken (2-3, not 2-7 which turns by 10 degrees)
  auto e = extend({{2, {7, 3}}, {3, {2}}, {7, {2}}}, chain);
  EXPECT_TRUE(e.count(edge_key(2, 3)));
  EXPECT_FALSE(e.count(edge_key(2, 7)));
  // a turn beyond 25 degrees (2-4: 26.6) is not followed
  e = extend({{2, {4}}, {4, {2}}}, chain);
  EXPECT_EQ(e.size(), 2u);
  // arriving at another chain (3-6) at a wedge of 32 degrees: refused; at 3-5 (90 degrees): taken
  std::set<Edge_key> two = chain;
  two.insert(edge_key(3, 6));
  e = extend({{2, {3}}, {3, {2}}}, two);
  EXPECT_FALSE(e.count(edge_key(2, 3)));
  two = chain;
  two.insert(edge_key(3, 5));
  e = extend({{2, {3}}, {3, {2}}}, two);
  EXPECT_TRUE(e.count(edge_key(2, 3)));
}

TEST(SurfaceRemeshing_, CubeKeepsItsFeaturesAndCorners)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  namespace lct = CGAL::LCT::parameters;
  std::vector<P3> p;
  Faces f;
  grid_cube(8, p, f);
  SMesh m = to_surface_mesh(p, f);
  ASSERT_EQ(m.number_of_vertices(), 386u);
  const Uniform_3 metric{Eigen::Matrix3d::Identity() * 36.}; // unit edges of length 1/6
  auto ecm = m.add_property_map<SMesh::Edge_index, bool>("e:f", false).first;
  for(const auto& e : CGAL::LCT::internal::detect_feature_edges(p, f, 60.))
    ecm[m.edge(m.halfedge(SMesh::Vertex_index(e.first), SMesh::Vertex_index(e.second)))] = true;
  const auto rc = PMP::anisotropic_remeshing(faces(m), metric, m, lct::edge_is_constrained_map(ecm).geometric_tolerance(0));
  EXPECT_TRUE(rc == CGAL::CONVERGENCE_REACHED || rc == CGAL::ALL_VERTICES_FROZEN) << int(rc);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_TRUE(CGAL::is_closed(m));
  std::vector<P3> q;
  Faces qf;
  from_surface_mesh(m, q, qf);
  // refined from 1/4 to about 1/6 edges: more vertices, all on the cube, no fold
  EXPECT_GT(q.size(), 500u);
  for(const auto& x : q) EXPECT_NEAR(x.cwiseAbs().maxCoeff(), 1., 1e-9) << "vertex off the cube";
  for(const auto& t : qf) {
    const P3 n = (q[t[1]] - q[t[0]]).cross(q[t[2]] - q[t[0]]);
    const P3 c = (q[t[0]] + q[t[1]] + q[t[2]]) / 3.;
    int axis = 0;
    c.cwiseAbs().maxCoeff(&axis);
    EXPECT_GT(n[axis] * c[axis], 0.) << "folded or misoriented triangle";
    EXPECT_GT(n.norm(), 1e-10) << "degenerate triangle";
  }
  // the 8 corners are still vertices; every output feature edge lies on a cube edge, and the
  // feature edges cover the 12 cube edges (total length 24)
  int corners = 0;
  for(const auto& x : q) if((x.cwiseAbs() - P3(1, 1, 1)).norm() < 1e-12) ++corners;
  EXPECT_EQ(corners, 8);
  double length = 0;
  std::size_t nfe = 0;
  for(auto e : m.edges()) {
    if(!ecm[e]) continue;
    ++nfe;
    const auto& a = m.point(m.vertex(e, 0));
    const auto& b = m.point(m.vertex(e, 1));
    const P3 pa(a.x(), a.y(), a.z()), pb(b.x(), b.y(), b.z());
    EXPECT_LT(distance_to_cube_edges(pa), 1e-9);
    EXPECT_LT(distance_to_cube_edges(0.5 * (pa + pb)), 1e-9) << "feature edge across a face";
    length += (pb - pa).norm();
  }
  EXPECT_GT(nfe, 12u * 8u);
  EXPECT_NEAR(length, 24., 1e-9);
  // quality under the metric: a uniform metric on planar faces
  const auto r = CGAL::LCT::compute_quality_report_surface(q, qf, metric);
  EXPECT_GT(r.xi.min, 0.5);
  EXPECT_GT(r.xi.avg, 0.9);
}

TEST(SurfaceRemeshing_, PureRelaxationOfAnEllipsoidKeepsCountAndStaysOnTheReference)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  namespace lct = CGAL::LCT::parameters;
  std::vector<P3> rp, p;
  Faces rf, f;
  icosphere(4, 1., rp, rf);
  for(auto& x : rp) x = P3(2. * x[0], x[1], 0.5 * x[2]);
  icosphere(2, 1., p, f);
  SMesh ref = to_surface_mesh(rp, rf);
  const CGAL::LCT::Curvature_metric_field_3 metric(ref);
  const auto& R = metric.reference();
  // the start mesh: an icosphere stretched onto the ellipsoid, jittered on it
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0., 0.015);
  for(auto& x : p) x = R.project(P3(2. * x[0], x[1], 0.5 * x[2]) + lct_test::random_vector<3>(g, rng));
  SMesh m = to_surface_mesh(p, f);
  std::vector<P3> q0;
  Faces f0;
  from_surface_mesh(m, q0, f0);
  const auto r0 = CGAL::LCT::compute_quality_report_surface(q0, f0, metric, &R);
  const auto rc = PMP::anisotropic_remeshing(faces(m), metric, m, lct::relaxation_only(true).reference_mesh(&ref));
  EXPECT_NE(rc, CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR);
  std::vector<P3> q;
  Faces qf;
  from_surface_mesh(m, q, qf);
  EXPECT_EQ(q.size(), p.size()) << "pure relaxation changed the vertex count";
  for(const auto& x : q) EXPECT_LT(std::sqrt(R.squared_distance(x)), 1e-9 * R.bbox_diagonal()) << "vertex off the reference";
  const auto r1 = CGAL::LCT::compute_quality_report_surface(q, qf, metric, &R);
  std::printf("ellipsoid, pure relaxation: xi %.3f/%.3f -> %.3f/%.3f, LCT energy %.4g -> %.4g\n", r0.xi.min, r0.xi.avg,
              r1.xi.min, r1.xi.avg, r0.lct_energy, r1.lct_energy);
  EXPECT_LT(r1.lct_energy, r0.lct_energy);
  EXPECT_GT(r1.xi.avg, r0.xi.avg);
  EXPECT_TRUE(r1.has_hausdorff);
  EXPECT_LT(r1.hausdorff, 0.05);
  // do_project(false): the same relaxation without projecting the vertices onto the reference
  {
    SMesh m2 = to_surface_mesh(q0, f0);
    PMP::anisotropic_remeshing(faces(m2), metric, m2, lct::relaxation_only(true).reference_mesh(&ref).do_project(false));
    std::vector<P3> q2;
    Faces qf2;
    from_surface_mesh(m2, q2, qf2);
    EXPECT_EQ(q2.size(), p.size());
    double off = 0.;
    for(const auto& x : q2) off = std::max(off, std::sqrt(R.squared_distance(x)));
    const auto r2 = CGAL::LCT::compute_quality_report_surface(q2, qf2, metric, &R);
    std::printf("ellipsoid, pure relaxation without projection: xi -> %.3f/%.3f, LCT energy -> %.4g, farthest vertex %.3g\n",
                r2.xi.min, r2.xi.avg, r2.lct_energy, off);
    EXPECT_GT(off, 1e-6) << "the vertices were projected";
    EXPECT_LT(off, 0.05 * R.bbox_diagonal());
    EXPECT_LT(r2.lct_energy, r0.lct_energy);
    EXPECT_GT(r2.xi.min, 0.);
  }
}

// a metric much coarser than the geometric tolerance allows (100 I on the unit sphere: edges of
// 0.1 where the tolerance needs about 0.05): the error control refines and the regularisation
// settles. Before the error-vertex rule, error splits and metric collapses cycled until the
// 200-iteration cap, with thousands of each per iteration, on the first case.
TEST(SurfaceRemeshing_, CoarseMetricWithToleranceSettlesWithinTheTolerance)
{
  using namespace CGAL::LCT::internal;
  std::vector<P3> fine, coarse, medium;
  Faces ffine, fcoarse, fmedium;
  icosphere(5, 1., fine, ffine);       // 10242 vertices
  icosphere(4, 1., medium, fmedium);   // 2562 vertices
  icosphere(3, 1., coarse, fcoarse);   // 642 vertices
  const Uniform_3 metric{100. * Eigen::Matrix3d::Identity()};
  struct Case { const char* name; const std::vector<P3>* rp; const Faces* rf; const std::vector<P3>* p; const Faces* f; };
  for(const Case& c : {Case{"the reference itself (2562 v)", &medium, &fmedium, &medium, &fmedium},
                       Case{"642 v on a 10242 v reference", &fine, &ffine, &coarse, &fcoarse}}) {
    const Reference_surface R(*c.rp, *c.rf);
    std::vector<P3> p = *c.p;
    Faces f = *c.f;
    std::vector<Edge_key> features;
    Surface_remeshing_statistics st;
    const double tol = 1e-4;
    const auto rc = CGAL::LCT::remesh_surface(p, f, features, {}, metric, R, CGAL::LCT::parameters::geometric_tolerance(tol), &st);
    std::printf("unit sphere, 100 I, tolerance %g, %s: %zu vertices, %d outer iterations, %zu splits, %zu collapses, %.2f s\n",
                tol, c.name, p.size(), st.outer_iterations, st.splits, st.collapses, st.seconds);
    EXPECT_EQ(rc, CGAL::CONVERGENCE_REACHED) << c.name;
    EXPECT_LT(st.outer_iterations, 40) << c.name;
    const double eps = tol * R.bbox_diagonal();
    double worst = 0.;
    for(const auto& t : f) {
      worst = std::max(worst, R.squared_distance((p[t[0]] + p[t[1]] + p[t[2]]) / 3.));
      for(int k = 0; k < 3; ++k) worst = std::max(worst, R.squared_distance(0.5 * (p[t[k]] + p[t[(k + 1) % 3]])));
    }
    // the last relaxation sweeps run after the last error scan: 50% of slack (measured: 31%)
    EXPECT_LT(std::sqrt(worst), 1.5 * eps) << c.name << ": centres and midpoints beyond the tolerance";
    for(const auto& x : p) EXPECT_LT(R.squared_distance(x), 1e-18) << "vertex off the reference";
  }
}

// the reference-to-mesh side of the error control: a narrow dent of the reference that no mesh
// centre or edge midpoint sees (a triangle bridges it) is found and inserted
/// the unit square on (n + 1) x (n + 1) vertices lifted to z = height(x, y), two triangles per cell
template <typename Height>
void height_grid(int n, const Height& height, std::vector<P3>& p, Faces& f)
{
  p.clear();
  f.clear();
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) p.emplace_back(double(i) / n, double(j) / n, height(double(i) / n, double(j) / n));
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      f.push_back({{a, a + 1, a + n + 2}});
      f.push_back({{a, a + n + 2, a + n + 1}});
    }
}

/// a dent of depth 0.05 and width 0.015 at (0.40, 0.45) in the unit square
inline P3 dent_centre() { return P3(0.40, 0.45, 0.); }
inline double dent_height(double x, double y)
{
  const P3 c = dent_centre();
  const double r2 = (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]);
  return -0.05 * std::exp(-r2 / (2. * 0.015 * 0.015));
}

TEST(SurfaceRemeshing_, ErrorControlFindsADentBridgedByATriangle)
{
  using namespace CGAL::LCT::internal;
  // the reference: the unit square, 201 x 201 vertices, a dent of depth 0.05 and width 0.015 at
  // (0.40, 0.45), 0.08 or more from every centre and midpoint of the start mesh. (On 101 x 101
  // vertices the dent's bottom is a cone of slope 1 over one grid cell: whether the last
  // insertion there passes the fold test depends on where the relaxation has put the vertices
  // around it, and the final distance went from 1.2 to 2.8 tolerances with the order of the
  // operations.)
  const P3 dent = dent_centre();
  std::vector<P3> rp, p;
  Faces rf, f;
  height_grid(200, dent_height, rp, rf);
  height_grid(3, [](double, double) { return 0.; }, p, f); // vertices at thirds: no centre or midpoint within 0.05 of the dent
  const Reference_surface R(rp, rf);
  const Uniform_3 metric{9. * Eigen::Matrix3d::Identity()};
  const double eps = 1e-3 * R.bbox_diagonal();
  Triangle_mesh<3> m;
  build_surface_mesh(p, f, {}, {}, m);
  Surface_geometry<Uniform_3> geom(metric, R, eps);
  for(int t = 0; t < int(m.v.size()); ++t) {
    const P3 c = (m.point[m.v[t][0]] + m.point[m.v[t][1]] + m.point[m.v[t][2]]) / 3.;
    EXPECT_FALSE(geom.beyond_tolerance(c)) << "the test needs the dent unseen by the centres";
    for(int k = 0; k < 3; ++k) EXPECT_FALSE(geom.beyond_tolerance(0.5 * (m.point[m.v[t][k]] + m.point[m.v[t][(k + 1) % 3]])));
  }
  const auto u = geom.reference_points_beyond_tolerance(m);
  ASSERT_FALSE(u.empty());
  EXPECT_NEAR(std::sqrt(u.front().squared_distance), 0.05, 0.005) << "the deepest point first";
  EXPECT_LT((u.front().point - P3(dent[0], dent[1], -0.05)).norm(), 0.02);
  for(std::size_t i = 1; i < u.size(); ++i) EXPECT_LE(u[i].squared_distance, u[i - 1].squared_distance);
  // the whole run: every reference vertex ends within the tolerance (plus the relaxation's slack)
  std::vector<Edge_key> features;
  CGAL::LCT::remesh_surface(p, f, features, {}, metric, R, CGAL::LCT::parameters::geometric_tolerance(1e-3));
  const Reference_surface out(p, f);
  double worst = 0.;
  for(const auto& x : rp) worst = std::max(worst, out.squared_distance(x));
  std::printf("dent: %zu vertices, reference-to-mesh %.3g (tolerance %.3g)\n", p.size(), std::sqrt(worst), eps);
  EXPECT_LT(std::sqrt(worst), 1.5 * eps);
}

TEST(SurfaceQuality_, TriangleDistancesShowWhereTheMeshBridgesADent)
{
  using namespace CGAL::LCT::internal;
  // the reference: the unit square with a dent of depth 0.05 and width 0.015 at (0.40, 0.45), on
  // 101 x 101 vertices; the mesh: the flat grid of 3 x 3 cells, one of whose triangles bridges the dent
  const P3 dent = dent_centre();
  std::vector<P3> rp, p;
  Faces rf, f;
  height_grid(100, dent_height, rp, rf);
  height_grid(3, [](double, double) { return 0.; }, p, f);
  const Reference_surface R(rp, rf);
  const std::vector<double> d = CGAL::LCT::triangle_distances_to_reference(p, f, R);
  ASSERT_EQ(d.size(), f.size());
  const Uniform_3 metric{Eigen::Matrix3d::Identity()};
  const auto r = CGAL::LCT::compute_quality_report_surface(p, f, metric, &R);
  const std::size_t worst = std::size_t(std::max_element(d.begin(), d.end()) - d.begin());
  EXPECT_NEAR(d[worst], r.hausdorff, 1e-12) << "the largest value is the report's D_H";
  EXPECT_NEAR(d[worst] * R.bbox_diagonal(), 0.05, 0.005) << "the dent's depth";
  // the worst triangle is the one over the dent, and it alone is far
  const P3 a = p[f[worst][0]], b = p[f[worst][1]], c = p[f[worst][2]];
  auto side = [](const P3& u, const P3& v, const P3& w) { return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0]); };
  EXPECT_GE(side(a, b, dent) * side(a, b, c), 0.);
  EXPECT_GE(side(b, c, dent) * side(b, c, a), 0.);
  EXPECT_GE(side(c, a, dent) * side(c, a, b), 0.);
  EXPECT_EQ(std::count_if(d.begin(), d.end(), [&](double x) { return x > 0.1 * d[worst]; }), 1);
  EXPECT_THROW(CGAL::LCT::triangle_distances_to_reference(p, f, R, 0), CGAL::LCT::Invalid_input_error);
  Faces bad = f;
  bad[0][1] = int(p.size());
  EXPECT_THROW(CGAL::LCT::triangle_distances_to_reference(p, bad, R), CGAL::LCT::Invalid_input_error);
}

TEST(SurfaceRemeshing_, TangentStepMatchesFiniteDifferencesOfThe3DEnergy)
{
  // a planar star in a tilted plane: the star expressed in the vertex's tangent frame with the
  // tangent metrics B^T M B gives the gradient of the 3D star energy along the tangent plane
  using namespace CGAL::LCT::internal;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  const P3 N = P3(0.3, -0.5, 0.8).normalized();
  const auto B = tangent_basis(N);
  Eigen::Matrix3d A;
  A << 3, 1, 0.5, 1, 2, 0.2, 0.5, 0.2, 1.5;
  const P3 p0(0.05, -0.02, 0.03);
  std::vector<P3> ring;
  for(int k = 0; k < 6; ++k) {
    const double t = k * M_PI / 3 + 0.2 * u(rng);
    ring.push_back(p0 + B * Eigen::Vector2d(std::cos(t), std::sin(t)) * (1 + 0.2 * u(rng)));
  }
  auto tensor = [&](const P3& x) { return Eigen::Matrix3d(A + 0.5 * x[0] * Eigen::Matrix3d::Identity()); };
  // 3D energy of the star with the vertex at p (tensors at the vertices)
  auto E3 = [&](const P3& p) {
    double e = 0;
    for(int k = 0; k < 6; ++k) {
      const P3 b = ring[k], c = ring[(k + 1) % 6];
      const Local_triangle L = surface_local_triangle(p, b, c, (tensor(p) + tensor(b) + tensor(c)) / 3.);
      e += simplex_energy<2>(L.P, L.H);
    }
    return e;
  };
  // gradient from the tangent-frame star with the metric frozen (as in the Newton step)
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  auto tan = [&](const Eigen::Matrix3d& M) { return Eigen::Matrix2d(B.transpose() * M * B); };
  for(int k = 0; k < 6; ++k) {
    const P3 b = ring[k], c = ring[(k + 1) % 6];
    const Simplex_points<2> P = {{Eigen::Vector2d::Zero(), Eigen::Vector2d(B.transpose() * (b - p0)),
                                  Eigen::Vector2d(B.transpose() * (c - p0))}};
    simplex_vertex_derivatives<2>(P, Eigen::Matrix2d((tan(tensor(p0)) + tan(tensor(b)) + tan(tensor(c))) / 3.), 0, g, h);
  }
  // finite differences of E3 with the vertex tensor frozen at p0
  auto E3f = [&](const P3& p) {
    double e = 0;
    for(int k = 0; k < 6; ++k) {
      const P3 b = ring[k], c = ring[(k + 1) % 6];
      const Local_triangle L = surface_local_triangle(p, b, c, (tensor(p0) + tensor(b) + tensor(c)) / 3.);
      e += simplex_energy<2>(L.P, L.H);
    }
    return e;
  };
  const double eps = 1e-6;
  for(int d = 0; d < 2; ++d) {
    const P3 t = B.col(d);
    const double fd = (E3f(p0 + eps * t) - E3f(p0 - eps * t)) / (2 * eps);
    EXPECT_NEAR(g[d], fd, 1e-6 * (1 + std::abs(fd)));
  }
  (void)E3;
}

TEST(SurfaceRemeshing_, BadInputGivesClearErrors)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using CGAL::LCT::Invalid_input_error;
  using namespace CGAL::LCT::internal;
  std::vector<P3> p;
  Faces f;
  icosphere(1, 1., p, f);
  Triangle_mesh<3> m;
  auto message = [&](const std::vector<P3>& pp, const Faces& ff) -> std::string {
    try { build_surface_mesh(pp, ff, {}, {}, m); } catch(const Invalid_input_error& e) { return e.what(); }
    return "";
  };
  // non-manifold edge: a third triangle on an edge
  Faces nm = f;
  std::vector<P3> pn = p;
  pn.push_back(P3(0, 0, 3));
  nm.push_back({{f[0][0], f[0][1], int(pn.size()) - 1}});
  EXPECT_NE(message(pn, nm).find("non-manifold"), std::string::npos) << message(pn, nm);
  // inconsistent orientation
  Faces flipped = f;
  std::swap(flipped[3][0], flipped[3][1]);
  EXPECT_NE(message(p, flipped).find("orient"), std::string::npos) << message(p, flipped);
  // degenerate face
  std::vector<P3> pd = p;
  pd[f[0][2]] = 0.5 * (pd[f[0][0]] + pd[f[0][1]]);
  EXPECT_NE(message(pd, f).find("degenerate"), std::string::npos) << message(pd, f);
  // index out of range, NaN coordinate, empty
  Faces oor = f;
  oor[1][2] = 1000;
  EXPECT_NE(message(p, oor).find("out of range"), std::string::npos);
  std::vector<P3> pnan = p;
  pnan[2][1] = std::nan("");
  EXPECT_NE(message(pnan, f).find("non-finite"), std::string::npos);
  EXPECT_NE(message({}, {}).find("empty"), std::string::npos);
  // non-manifold vertex: two spheres sharing one vertex
  {
    std::vector<P3> p2 = p;
    Faces f2 = f;
    const int off = int(p2.size());
    for(const auto& x : p) p2.push_back(x + P3(2, 0, 0));
    for(auto t : f) { for(int& k : t) k += off; f2.push_back(t); }
    // identify the vertex of the second sphere at (1,0,0)+(2,0,0)-... simply merge vertex `off + i` with `j`
    int i1 = 0, j1 = 0;
    for(int k = 0; k < int(p.size()); ++k) { if(p[k][0] > p[i1][0]) i1 = k; if(p[k][0] < p[j1][0]) j1 = k; }
    for(auto& t : f2) for(int& k : t) if(k == off + j1) k = i1;
    EXPECT_NE(message(p2, f2).find("non-manifold vertex"), std::string::npos) << message(p2, f2);
  }
  // self-intersecting surface and bad metric through the public function
  {
    std::vector<P3> p2 = p;
    Faces f2 = f;
    const int off = int(p2.size());
    for(const auto& x : p) p2.push_back(x + P3(0.5, 0, 0));
    for(auto t : f) { for(int& k : t) k += off; f2.push_back(t); }
    SMesh sm = to_surface_mesh(p2, f2);
    const Uniform_3 metric{Eigen::Matrix3d::Identity()};
    try {
      PMP::anisotropic_remeshing(faces(sm), metric, sm);
      ADD_FAILURE() << "self-intersection accepted";
    } catch(const Invalid_input_error& e) {
      EXPECT_NE(std::string(e.what()).find("self-intersect"), std::string::npos) << e.what();
    }
  }
  {
    SMesh sm = to_surface_mesh(p, f);
    Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
    bad(0, 0) = std::nan("");
    const Uniform_3 metric{bad};
    try {
      PMP::anisotropic_remeshing(faces(sm), metric, sm);
      ADD_FAILURE() << "NaN metric accepted";
    } catch(const Invalid_input_error& e) {
      EXPECT_NE(std::string(e.what()).find("metric"), std::string::npos) << e.what();
    }
  }
}

namespace {
int run_surface_tool(const std::string& args)
{
  const std::string cmd = std::string(LCT_BIN_DIR) + "/lct_remesh_surface --quiet " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
} // namespace

TEST(SurfaceRemeshing_, ToolRemeshesFertilitySmallAndRejectsBadFiles)
{
  LCT_REQUIRE_TOOLS();
  const std::string data = std::string(LCT_DATA_DIR) + "/meshes/";
  const std::string out = ::testing::TempDir() + "lct_surface_tool";
  ASSERT_EQ(run_surface_tool("--reference " + data + "fertility_small.off --vertices 2000 -o " + out + ".off --report " +
                             out + ".json --metric-out " + out + ".sol --svg " + out + ".svg --view 0,0,1"), 0);
  std::ifstream js(out + ".json");
  ASSERT_TRUE(js.good());
  const std::string s((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  auto value = [&](const std::string& key, const std::string& sub) {
    std::size_t k = s.find("\"" + key + "\"");
    if(!sub.empty()) k = s.find("\"" + sub + "\"", k);
    return std::atof(s.c_str() + s.find(':', k) + 1);
  };
  const double nv = value("vertices", "");
  EXPECT_NEAR(nv, 2000., 100.);
  EXPECT_GT(value("xi", "min"), 0.3);
  EXPECT_GT(value("xi", "avg"), 0.85);
  EXPECT_GT(value("theta", "avg"), 48.);
  EXPECT_LT(value("hausdorff", ""), 0.02);
  EXPECT_TRUE(std::ifstream(out + ".off").good());
  EXPECT_TRUE(std::ifstream(out + ".sol").good());
  {
    std::ifstream svg(out + ".svg");
    const std::string pic((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    EXPECT_NE(pic.find("<svg"), std::string::npos);
    EXPECT_NE(pic.find("xi (metric quality)"), std::string::npos);
    EXPECT_GT(std::count(pic.begin(), pic.end(), '\n'), 1000) << "about half of 4000 triangles drawn";
  }
  {
    // the picture coloured by the distance to the reference (issue 16, item 1)
    ASSERT_EQ(run_surface_tool("--reference " + data + "fertility_small.off --vertices 1000 --colour-by distance --svg " + out +
                               "_d.svg --view 0,0,1"), 0);
    std::ifstream svg(out + "_d.svg");
    const std::string pic((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    EXPECT_NE(pic.find("log10(distance to the reference / diagonal)"), std::string::npos);
    EXPECT_GT(std::count(pic.begin(), pic.end(), '\n'), 500);
  }
  EXPECT_EQ(run_surface_tool("--reference " + data + "fertility_small.off --colour-by chi"), 2);
  EXPECT_EQ(run_surface_tool("--reference " + data + "fertility_small.off --view 0,0"), 2);
  EXPECT_EQ(run_surface_tool("--reference " + data + "fertility_small.off --view 0,0,0"), 2);
  // bad input: exit 2
  {
    std::ofstream bad(out + "_bad.off");
    bad << "OFF\n3 1 0\n0 0 0\n1 0 0\n";
  }
  EXPECT_EQ(run_surface_tool("--reference " + out + "_bad.off"), 2);
  EXPECT_EQ(run_surface_tool("--reference /nonexistent.off"), 2);
  EXPECT_EQ(run_surface_tool(""), 2);
  EXPECT_EQ(run_surface_tool("--reference " + data + "fertility_small.off --vertices -5"), 2);
  // out-of-range numbers (issue 16, item 3): refused before any work
  for(const char* opt : {"--tolerance -1", "--feature-angle 500", "--feature-angle -3", "--smoothing 1.5", "--iterations 2.5"})
    EXPECT_EQ(run_surface_tool("--reference " + data + "fertility_small.off " + opt), 2) << opt;
  // self-intersecting (the messages of these and the other bad inputs: ToolErrors.EveryRowOfTheManualTableOfBadInput)
  EXPECT_EQ(run_surface_tool("--reference " + data + "../bad_input/intersecting_tetrahedra.off"), 2);
}

TEST(SurfaceRemeshing_, PatchRemeshingKeepsTheRestAndThePatchBorder)
{
  // the cap z > 0.3 of a unit sphere is remeshed, finer; the other faces and
  // the cap's border stay exactly as they were, the result is one closed 2-manifold on the sphere
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<P3> p;
  Faces f;
  icosphere(3, 1., p, f);
  SMesh m = to_surface_mesh(p, f);
  std::vector<SMesh::Face_index> cap;
  std::set<std::array<double, 9>> outside; // the untouched faces, by coordinates
  std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> border;
  auto xyz = [&](SMesh::Vertex_index v) {
    const auto& q = m.point(v);
    return std::array<double, 3>{{q.x(), q.y(), q.z()}};
  };
  auto in_cap = [&](SMesh::Face_index fc) {
    double z = 0.;
    for(auto v : CGAL::vertices_around_face(m.halfedge(fc), m)) z += m.point(v).z() / 3.;
    return z > 0.3;
  };
  for(auto fc : m.faces()) {
    if(in_cap(fc)) { cap.push_back(fc); continue; }
    std::array<double, 9> k;
    int i = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(fc), m)) for(double c : xyz(v)) k[i++] = c;
    outside.insert(k);
  }
  for(auto fc : cap)
    for(auto h : CGAL::halfedges_around_face(m.halfedge(fc), m)) {
      const auto o = m.face(m.opposite(h));
      if(!in_cap(o)) border.insert({xyz(m.source(h)), xyz(m.target(h))});
    }
  ASSERT_GT(cap.size(), 50u);
  ASSERT_GT(border.size(), 10u);
  const std::size_t faces0 = m.number_of_faces();
  // geometric error control off: with a metric coarser than the tolerance allows, the error
  // splits and the metric collapses do not settle before the iteration cap (see the manual)
  const Uniform_3 metric{Eigen::Vector3d(400., 100., 400.).asDiagonal().toDenseMatrix()};
  const auto rc = PMP::anisotropic_remeshing(cap, metric, m, CGAL::LCT::parameters::geometric_tolerance(0.));
  EXPECT_NE(rc, CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_NE(m.number_of_faces(), faces0) << "the cap was not remeshed";
  std::size_t kept = 0, on_border = 0;
  for(auto fc : m.faces()) {
    std::array<double, 9> k;
    int i = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(fc), m)) for(double c : xyz(v)) k[i++] = c;
    kept += outside.count(k);
  }
  EXPECT_EQ(kept, outside.size()) << "a face outside the patch changed";
  for(auto h : m.halfedges()) on_border += border.count({xyz(m.source(h)), xyz(m.target(h))});
  EXPECT_EQ(on_border, border.size()) << "the patch border changed";
  // the new vertices are on the (polyhedral) sphere
  std::vector<P3> q;
  Faces qf;
  from_surface_mesh(m, q, qf);
  for(const auto& x : q) {
    EXPECT_LE(x.norm(), 1. + 1e-9);
    EXPECT_GT(x.norm(), 0.98);
  }
  // an empty range is an error
  std::vector<SMesh::Face_index> none;
  EXPECT_THROW(PMP::anisotropic_remeshing(none, metric, m), CGAL::LCT::Invalid_input_error);
}
