// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer targets (Debian's clang: -fsanitize=fuzzer,address,undefined), one executable for
// all of them (CGAL's headers are heavy): the target is chosen by --target=NAME, which libFuzzer
// ignores (flags starting with "--" are the user's).
//
//   medit_mesh  read_medit_mesh, then the 2D / volume mesh checks and a write-read round trip
//   medit_sol   read_medit_sol, the tensor conversion and a write-read round trip
//   gmsh        read_gmsh_msh (ASCII and binary, 2.2 and 4.1), then as medit_mesh
//   off obj ply stl  read_triangle_surface (CGAL's polygon-soup readers and the package's checks)
//   optimize_2  the 2D optimiser (sequential or parallel schedule): a star-shaped polygon meshed from its boundary, a perturbed grid
//               or raw arrays, with a metric of anisotropy up to 1e6 whose eigenvalues change by
//               up to 1e8 across one element
//   optimize_3  the volume optimiser: a perturbed Kuhn cube or raw arrays, same kind of metric
//
// A run passes when each input either gives a result or throws Invalid_input_error (the
// package's "bad input" error, File_format_error included). Any other exception, a crash, a
// sanitizer report, a hang (libFuzzer's -timeout) or a broken invariant (an output mesh with an
// inverted element, a round trip that changes the data) is a finding. Run them with
// test/LCT_mesh_optimization/fuzz/run_fuzzers.sh.

#include <CGAL/LCT/IO/Gmsh.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/IO/Surface_mesh_input.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/lct_optimize_mesh_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <fuzzer/FuzzedDataProvider.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface;
namespace LI = CGAL::LCT::internal;

std::string g_target;
std::string g_dir;

// a broken invariant: report and abort (libFuzzer saves the input)
#define LCT_FUZZ_CHECK(c)                                                                 \
  do {                                                                                    \
    if(!(c)) {                                                                            \
      std::fprintf(stderr, "lct_fuzz: invariant broken: %s (%s:%d)\n", #c, __FILE__, __LINE__); \
      std::abort();                                                                       \
    }                                                                                     \
  } while(0)

std::string temp_file(const char* ext)
{
  return g_dir + "/lct_fuzz_" + std::to_string(::getpid()) + ext;
}

std::string write_temp(const uint8_t* data, size_t size, const char* ext)
{
  const std::string f = temp_file(ext);
  std::ofstream out(f, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return f;
}

// the checks the tools make on a mesh they read
void check_read_mesh(const CGAL::LCT::IO::Medit_mesh& m)
{
  if(m.dimension == 2 && !m.triangles.empty()) {
    std::vector<Eigen::Vector2d> p;
    for(const auto& v : m.vertices) p.emplace_back(v[0], v[1]);
    LI::Triangle_mesh_2 mesh;
    try { LI::build_mesh_from_triangles(p, m.triangles, m.edges, mesh, m.corners); }
    catch(const CGAL::LCT::Invalid_input_error&) {}
  }
  if(m.dimension == 3 && !m.tetrahedra.empty()) {
    std::vector<Eigen::Vector3d> p;
    for(const auto& v : m.vertices) p.emplace_back(v[0], v[1], v[2]);
    LI::Volume_boundary_3 b;
    try { LI::tet_mesh_from_tetrahedra(p, m.tetrahedra, m.tetrahedron_refs, LI::defaults::feature_angle, b); }
    catch(const CGAL::LCT::Invalid_input_error&) {}
  }
}

void fuzz_mesh_file(const uint8_t* data, size_t size, const char* ext)
{
  const std::string f = write_temp(data, size, ext);
  CGAL::LCT::IO::Medit_mesh m;
  try { m = CGAL::LCT::IO::read_mesh_file(f); }
  catch(const CGAL::LCT::Invalid_input_error&) { return; }
  check_read_mesh(m);
  // what was read is written and read back unchanged (the Medit writer keeps every section)
  const std::string g = temp_file(".mesh");
  CGAL::LCT::IO::write_medit_mesh(g, m);
  const CGAL::LCT::IO::Medit_mesh r = CGAL::LCT::IO::read_medit_mesh(g);
  LCT_FUZZ_CHECK(r.dimension == m.dimension);
  LCT_FUZZ_CHECK(r.vertices.size() == m.vertices.size());
  LCT_FUZZ_CHECK(r.triangles == m.triangles && r.tetrahedra == m.tetrahedra && r.edges == m.edges);
}

void fuzz_sol_file(const uint8_t* data, size_t size)
{
  const std::string f = write_temp(data, size, ".sol");
  CGAL::LCT::IO::Medit_sol s;
  try { s = CGAL::LCT::IO::read_medit_sol(f); }
  catch(const CGAL::LCT::Invalid_input_error&) { return; }
  try {
    if(s.dimension == 2) CGAL::LCT::IO::sol_to_tensors_2(s);
    else CGAL::LCT::IO::sol_to_tensors_3(s);
  } catch(const CGAL::LCT::Invalid_input_error&) {}
  const std::string g = temp_file("_out.sol");
  CGAL::LCT::IO::write_medit_sol(g, s);
  const CGAL::LCT::IO::Medit_sol r = CGAL::LCT::IO::read_medit_sol(g);
  LCT_FUZZ_CHECK(r.dimension == s.dimension && r.types == s.types && r.n_vertices == s.n_vertices);
  LCT_FUZZ_CHECK(r.values.size() == s.values.size());
}

void fuzz_surface_file(const uint8_t* data, size_t size, const char* ext)
{
  const std::string f = write_temp(data, size, ext);
  Surface m;
  try { CGAL::LCT::IO::read_triangle_surface(f, m); }
  catch(const CGAL::LCT::Invalid_input_error&) { return; }
  LCT_FUZZ_CHECK(CGAL::is_valid_polygon_mesh(m));
  LCT_FUZZ_CHECK(CGAL::is_triangle_mesh(m));
}

// ---------------------------------------------------------------------------- hostile metrics
// M(x) = R diag(s 10^e_0(x), ..., s 10^e_{d-1}(x)) R^T with exponents affine in x: a base
// anisotropy up to 10^6 and gradients up to 40 decades per unit length (10^8 across an element
// of the meshes below); the scale s aims the mesh at a few dozen vertices, so that most inputs
// run in milliseconds. The optimisers get a time limit of 0.5 s (Fuzz_time_limit): the metrics
// that refine far beyond the aim run to it, and with 2 s these few inputs took most of the
// fuzzing time; the limit's own path (the loop stopped, the post-passes in the rest) is one that
// the targets are there to exercise.
constexpr double Fuzz_time_limit = 0.5; // seconds, per optimiser call

template <int D>
struct Hostile_metric
{
  typedef Eigen::Matrix<double, D, 1> P;
  typedef Eigen::Matrix<double, D, D> T;
  Eigen::Matrix<double, D, 1> e0;
  Eigen::Matrix<double, D, D> grad; // row i: gradient of exponent i
  Eigen::Matrix<double, D, D> R = Eigen::Matrix<double, D, D>::Identity();
  double twist = 0.;                // rotation angle per unit length (2D)
  double s = 1.;

  T operator()(const P& x) const
  {
    Eigen::Matrix<double, D, 1> e = e0 + grad * x;
    T L = T::Zero();
    for(int i = 0; i < D; ++i) L(i, i) = s * std::pow(10., std::max(-12., std::min(12., e[i])));
    T Q = R;
    if(D == 2 && twist != 0) {
      const double a = twist * x.sum();
      T r = T::Identity();
      r(0, 0) = std::cos(a); r(0, 1) = -std::sin(a); r(1, 0) = std::sin(a); r(1, 1) = std::cos(a);
      Q = r * R;
    }
    T M = Q * L * Q.transpose();
    return 0.5 * (M + M.transpose());
  }
};

template <int D>
Hostile_metric<D> hostile_metric(FuzzedDataProvider& fdp, int target_vertices)
{
  Hostile_metric<D> h;
  for(int i = 0; i < D; ++i) {
    h.e0[i] = fdp.ConsumeFloatingPointInRange<double>(0., 6.);
    for(int j = 0; j < D; ++j) h.grad(i, j) = fdp.ConsumeFloatingPointInRange<double>(-40., 40.);
  }
  if(fdp.ConsumeBool()) h.grad.setZero(); // constant anisotropic metrics too
  Eigen::Matrix<double, D, D> A;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) A(i, j) = fdp.ConsumeFloatingPointInRange<double>(-1., 1.);
  Eigen::HouseholderQR<Eigen::Matrix<double, D, D>> qr(A + 1e-3 * Eigen::Matrix<double, D, D>::Identity());
  h.R = qr.householderQ();
  if(D == 2) h.twist = fdp.ConsumeFloatingPointInRange<double>(-20., 20.);
  // the complexity of the unscaled metric over [0,1]^D by the midpoint rule, then the scale
  const int n = D == 2 ? 24 : 10;
  double c = 0.;
  const int total = D == 2 ? n * n : n * n * n;
  for(int k = 0; k < total; ++k) {
    Eigen::Matrix<double, D, 1> x;
    int r = k;
    for(int i = 0; i < D; ++i) { x[i] = (r % n + 0.5) / n; r /= n; }
    c += std::sqrt(std::max(0., h(x).determinant())) / total;
  }
  if(c > 0 && std::isfinite(c)) h.s = std::pow(double(target_vertices) / c, 2. / D);
  return h;
}

int fuzz_optimize_2(FuzzedDataProvider& fdp)
{
  const int mode = fdp.ConsumeIntegralInRange<int>(0, 2);
  std::vector<Eigen::Vector2d> pts;
  std::vector<std::array<int, 3>> tris;
  std::vector<std::vector<Eigen::Vector2d>> loops;
  if(mode == 0) { // a star-shaped polygon in [0,1]^2
    const int k = fdp.ConsumeIntegralInRange<int>(3, 12);
    std::vector<double> ang;
    for(int i = 0; i < k; ++i) ang.push_back(fdp.ConsumeFloatingPointInRange<double>(0., 2 * M_PI));
    std::sort(ang.begin(), ang.end());
    loops.emplace_back();
    for(int i = 0; i < k; ++i) {
      const double r = fdp.ConsumeFloatingPointInRange<double>(0.05, 0.5);
      loops[0].emplace_back(0.5 + r * std::cos(ang[i]), 0.5 + r * std::sin(ang[i]));
    }
  } else if(mode == 1) { // a perturbed n x n grid of [0,1]^2 (interior vertices moved)
    const int n = fdp.ConsumeIntegralInRange<int>(2, 5);
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i) {
        Eigen::Vector2d p(double(i) / n, double(j) / n);
        if(i > 0 && i < n && j > 0 && j < n)
          p += Eigen::Vector2d(fdp.ConsumeFloatingPointInRange<double>(-0.6, 0.6),
                               fdp.ConsumeFloatingPointInRange<double>(-0.6, 0.6)) / n;
        pts.push_back(p);
      }
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i) {
        const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        tris.push_back({{a, b, d}});
        tris.push_back({{a, d, c}});
      }
  } else { // raw arrays: the checks of the input
    const int n = fdp.ConsumeIntegralInRange<int>(0, 12), m = fdp.ConsumeIntegralInRange<int>(0, 16);
    for(int i = 0; i < n; ++i)
      pts.emplace_back(fdp.ConsumeIntegralInRange<int>(0, 16) / 16., fdp.ConsumeIntegralInRange<int>(0, 16) / 16.);
    for(int i = 0; i < m; ++i)
      tris.push_back({{fdp.ConsumeIntegralInRange<int>(-1, n), fdp.ConsumeIntegralInRange<int>(-1, n),
                       fdp.ConsumeIntegralInRange<int>(-1, n)}});
  }
  const int target = fdp.ConsumeIntegralInRange<int>(4, 40);
  const Hostile_metric<2> h = hostile_metric<2>(fdp, target);
  const auto metric = CGAL::LCT::make_functor_metric_field<2>(h);
  // the sequential or the parallel schedule (number_of_threads 2: block sweeps, flip rounds),
  // read last so that the older corpus inputs keep their meaning
  const int threads = fdp.ConsumeBool() ? 2 : 1;
  const auto np = CGAL::LCT::parameters::maximum_running_time(Fuzz_time_limit).number_of_iterations(4).number_of_threads(threads);
  std::vector<Eigen::Vector2d> out_p;
  std::vector<std::array<int, 3>> out_t;
  try {
    if(mode == 0) CGAL::LCT::mesh_polygon_2(loops, metric, out_p, out_t, np);
    else {
      out_p = pts;
      out_t = tris;
      CGAL::LCT::optimize_triangle_mesh_2(out_p, out_t, {}, metric, np);
    }
  } catch(const CGAL::LCT::Invalid_input_error&) { return 0; }
  // never an inverted or degenerate triangle
  for(const auto& t : out_t) {
    const Eigen::Vector2d u = out_p[t[1]] - out_p[t[0]], v = out_p[t[2]] - out_p[t[0]];
    LCT_FUZZ_CHECK(u.x() * v.y() - u.y() * v.x() > 0);
  }
  return 0;
}

int fuzz_optimize_3(FuzzedDataProvider& fdp)
{
  const int mode = fdp.ConsumeIntegralInRange<int>(0, 1);
  CGAL::LCT::Tetrahedral_mesh_3 mesh;
  if(mode == 0) { // a perturbed Kuhn subdivision of [0,1]^3 into 6 n^3 tetrahedra
    const int n = fdp.ConsumeIntegralInRange<int>(1, 3);
    auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
    for(int k = 0; k <= n; ++k)
      for(int j = 0; j <= n; ++j)
        for(int i = 0; i <= n; ++i) {
          Eigen::Vector3d p(double(i) / n, double(j) / n, double(k) / n);
          if(i > 0 && i < n && j > 0 && j < n && k > 0 && k < n)
            for(int c = 0; c < 3; ++c) p[c] += fdp.ConsumeFloatingPointInRange<double>(-0.6, 0.6) / n;
          mesh.points.push_back(p);
        }
    static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for(int k = 0; k < n; ++k)
      for(int j = 0; j < n; ++j)
        for(int i = 0; i < n; ++i)
          for(const auto& pm : perm) { // the path 000 -> 111 along the axes in the order pm
            int c[3] = {0, 0, 0};
            std::array<int, 4> t;
            t[0] = id(i, j, k);
            for(int s = 0; s < 3; ++s) {
              c[pm[s]] = 1;
              t[s + 1] = id(i + c[0], j + c[1], k + c[2]);
            }
            mesh.tetrahedra.push_back(t);
          }
  } else { // raw arrays
    const int n = fdp.ConsumeIntegralInRange<int>(0, 10), m = fdp.ConsumeIntegralInRange<int>(0, 12);
    for(int i = 0; i < n; ++i)
      mesh.points.emplace_back(fdp.ConsumeIntegralInRange<int>(0, 8) / 8., fdp.ConsumeIntegralInRange<int>(0, 8) / 8.,
                               fdp.ConsumeIntegralInRange<int>(0, 8) / 8.);
    for(int i = 0; i < m; ++i) {
      std::array<int, 4> t;
      for(int& x : t) x = fdp.ConsumeIntegralInRange<int>(-1, n);
      mesh.tetrahedra.push_back(t);
    }
  }
  const int target = fdp.ConsumeIntegralInRange<int>(8, 60);
  const Hostile_metric<3> h = hostile_metric<3>(fdp, target);
  const auto metric = CGAL::LCT::make_functor_metric_field<3>(h);
  try {
    CGAL::LCT::optimize_tetrahedral_mesh(mesh, metric,
                                         CGAL::LCT::parameters::maximum_running_time(Fuzz_time_limit).number_of_iterations(4));
  } catch(const CGAL::LCT::Invalid_input_error&) { return 0; }
  for(const auto& t : mesh.tetrahedra) {
    const Eigen::Vector3d a = mesh.points[t[1]] - mesh.points[t[0]], b = mesh.points[t[2]] - mesh.points[t[0]],
                          c = mesh.points[t[3]] - mesh.points[t[0]];
    LCT_FUZZ_CHECK(a.dot(b.cross(c)) > 0);
  }
  return 0;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
  for(int i = 1; i < *argc; ++i)
    if(std::strncmp((*argv)[i], "--target=", 9) == 0) g_target = (*argv)[i] + 9;
  if(g_target.empty() && std::getenv("LCT_FUZZ_TARGET")) g_target = std::getenv("LCT_FUZZ_TARGET");
  static const char* known[] = {"medit_mesh", "medit_sol", "gmsh", "off", "obj", "ply", "stl", "optimize_2", "optimize_3"};
  bool ok = false;
  for(const char* k : known) ok = ok || g_target == k;
  if(!ok) {
    std::fprintf(stderr, "lct_fuzz: --target=NAME is required, NAME one of:");
    for(const char* k : known) std::fprintf(stderr, " %s", k);
    std::fprintf(stderr, "\n");
    std::exit(2);
  }
  g_dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : (std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if(g_target == "medit_mesh") fuzz_mesh_file(data, size, ".mesh");
  else if(g_target == "gmsh") fuzz_mesh_file(data, size, ".msh");
  else if(g_target == "medit_sol") fuzz_sol_file(data, size);
  else if(g_target == "off") fuzz_surface_file(data, size, ".off");
  else if(g_target == "obj") fuzz_surface_file(data, size, ".obj");
  else if(g_target == "ply") fuzz_surface_file(data, size, ".ply");
  else if(g_target == "stl") fuzz_surface_file(data, size, ".stl");
  else {
    FuzzedDataProvider fdp(data, size);
    if(g_target == "optimize_2") return fuzz_optimize_2(fdp);
    return fuzz_optimize_3(fdp);
  }
  return 0;
}
