// bench_adapt_3: the 3D counterpart of the adaptive loop, without a solver (issue 14, item 5).
// The field is an analytic function with a sharp spherical front on the unit cube,
//   u = tanh(k (|x - c| - r)),  c = (0.5, 0.5, 0.5), r = 0.3, k = 25.
// Ours: from TetGen's coarse quality mesh of the cube, four steps of the loop lct_adapt runs
// (u at the vertices, recover_hessians, hessian_metrics for the L2 norm, gradation 1.8, size
// ratio at most 20, optimize_tetrahedral_mesh to the vertex count). The peer: TetGen's quality
// mesh (-pq1.414a, isotropic) with the same vertex count. Printed: the L2 interpolation error of
// u on each mesh (a 32-point rule per tetrahedron: the 4-point degree-2 rule on its 8 midpoint
// sub-tetrahedra), vertex counts, and times. A timed driver, never a test.
//
//   bench_adapt_3 [--counts 2000,8000,32000] [--steps 4]
#include <CGAL/lct_optimize_mesh_3.h>
#include <CGAL/LCT/Hessian_recovery.h>
#include <CGAL/LCT/Metric_operations.h>
#include <CGAL/LCT/Interpolated_metric_field.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/mesh_volume_3.h>
#include <CGAL/LCT/internal/tetgen_interface.h>
#include <CGAL/Real_timer.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef Eigen::Vector3d P3;
namespace lct = CGAL::LCT::parameters;

static double u_exact(const P3& x) { return std::tanh(25. * ((x - P3(0.5, 0.5, 0.5)).norm() - 0.3)); }

/// the L2 norm of u - (its P1 interpolant)
static double interpolation_error(const std::vector<P3>& p, const std::vector<std::array<int, 4>>& t)
{
  const double a = 0.5854101966249685, b = 0.1381966011250105;
  double e2 = 0;
  for(const auto& s : t) {
    const P3 v[4] = {p[s[0]], p[s[1]], p[s[2]], p[s[3]]};
    const double uv[4] = {u_exact(v[0]), u_exact(v[1]), u_exact(v[2]), u_exact(v[3])};
    // the 8 sub-tetrahedra of the midpoint subdivision, in barycentric coordinates
    auto mid = [](int i, int j) { Eigen::Vector4d m = Eigen::Vector4d::Zero(); m[i] += 0.5; m[j] += 0.5; return m; };
    const Eigen::Vector4d c[4] = {Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d(0, 1, 0, 0), Eigen::Vector4d(0, 0, 1, 0),
                                  Eigen::Vector4d(0, 0, 0, 1)};
    const Eigen::Vector4d m01 = mid(0, 1), m02 = mid(0, 2), m03 = mid(0, 3), m12 = mid(1, 2), m13 = mid(1, 3), m23 = mid(2, 3);
    const Eigen::Vector4d sub[8][4] = {{c[0], m01, m02, m03}, {c[1], m01, m12, m13}, {c[2], m02, m12, m23},
                                       {c[3], m03, m13, m23}, {m01, m02, m03, m13}, {m01, m02, m12, m13},
                                       {m02, m03, m13, m23}, {m02, m12, m13, m23}};
    const double vol = std::abs((v[1] - v[0]).dot((v[2] - v[0]).cross(v[3] - v[0]))) / 6.;
    for(const auto& st : sub)
      for(int q = 0; q < 4; ++q) {
        Eigen::Vector4d l = Eigen::Vector4d::Zero();
        for(int k = 0; k < 4; ++k) l += (k == q ? a : b) * st[k];
        P3 x = P3::Zero();
        double ui = 0;
        for(int k = 0; k < 4; ++k) { x += l[k] * v[k]; ui += l[k] * uv[k]; }
        const double d = u_exact(x) - ui;
        e2 += vol / 8. / 4. * d * d;
      }
  }
  return std::sqrt(e2);
}

int main(int argc, char** argv)
{
  std::vector<int> counts = {2000, 8000, 32000};
  int steps = 4;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--counts" && i + 1 < argc) {
      counts.clear();
      std::stringstream ss(argv[++i]);
      std::string item;
      while(std::getline(ss, item, ',')) counts.push_back(std::stoi(item));
    } else if(a == "--steps" && i + 1 < argc) steps = std::stoi(argv[++i]);
    else { std::cerr << "usage: bench_adapt_3 [--counts N1,N2,...] [--steps K]\n"; return 2; }
  }
  std::vector<P3> bp;
  std::vector<std::array<int, 3>> bf;
  CGAL::LCT::box_surface(P3(0, 0, 0), P3(1, 1, 1), 2, bp, bf);
  std::printf("u = tanh(25 (|x - c| - 0.3)) on the unit cube; L2 interpolation error\n");
  std::printf("| target | ours: vertices | ours: L2 error | ours: time | TetGen -pq1.414a: vertices | TetGen: L2 error | ratio |\n");
  std::printf("|--:|--:|--:|--:|--:|--:|--:|\n");
  for(int N : counts) {
    CGAL::Real_timer timer;
    timer.start();
    CGAL::LCT::Tetrahedral_mesh_3 mesh;
    CGAL::LCT::internal::tetgen_tetrahedralize_surface(bp, bf, mesh.points, mesh.tetrahedra, "q1.414a0.001");
    for(int s = 0; s < steps; ++s) {
      std::vector<double> u;
      for(const auto& x : mesh.points) u.push_back(u_exact(x));
      const auto H = CGAL::LCT::recover_hessians<3>(mesh.points, mesh.tetrahedra, u);
      const auto M = CGAL::LCT::hessian_metrics<3>(mesh.points, mesh.tetrahedra, H,
                                                   lct::target_complexity(N / 1.6).gradation(1.8).maximum_anisotropy(20.));
      const CGAL::LCT::Interpolated_metric_field_3 metric(mesh.points, mesh.tetrahedra, M,
                                                          CGAL::LCT::Interpolated_metric_field_3::LOG_EUCLIDEAN);
      CGAL::LCT::Tetrahedral_mesh_3 next;
      next.points = mesh.points;
      next.tetrahedra = mesh.tetrahedra;
      CGAL::LCT::optimize_tetrahedral_mesh(next, metric, lct::number_of_vertices(std::size_t(N)));
      mesh = next;
      std::fprintf(stderr, "  target %d, step %d: %zu vertices, %.1f s\n", N, s + 1, mesh.points.size(), timer.time());
    }
    const double ours_seconds = timer.time();
    const double ours_error = interpolation_error(mesh.points, mesh.tetrahedra);
    // TetGen's isotropic quality mesh with the same vertex count
    std::vector<P3> tp;
    std::vector<std::array<int, 4>> tt;
    double a = 1. / (5.5 * double(mesh.points.size()));
    for(int attempt = 0; attempt < 5; ++attempt) {
      CGAL::LCT::internal::tetgen_tetrahedralize_surface(bp, bf, tp, tt, "q1.414a" + std::to_string(a));
      const double ratio = double(tp.size()) / double(mesh.points.size());
      if(std::abs(ratio - 1.) < 0.05) break;
      a *= ratio;
    }
    const double tg_error = interpolation_error(tp, tt);
    std::printf("| %d | %zu | %.3e | %.1f s | %zu | %.3e | %.2f |\n", N, mesh.points.size(), ours_error, ours_seconds, tp.size(),
                tg_error, tg_error / ours_error);
    std::fflush(stdout);
  }
  return 0;
}
