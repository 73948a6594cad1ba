// bench_surface: timed benchmark of anisotropic surface remeshing. It compares our
// CGAL::Polygon_mesh_processing::anisotropic_remeshing (the pipeline of the lct_remesh_surface
// tool with --vertices N) with CGAL's own isotropic_remeshing aimed at the same vertex count, both
// in this process, on the surface meshes of data/meshes. It prints figures, never pass/fail. See README.md
// in this directory for the columns and the exact settings.
//
//   bench_surface [--case fertility|fandisk|rocker-arm|fertility_small] [--quick] [--no-peers]
//                 [--data-dir DIR]
//
// Progress goes to stderr, the tables to stdout. Everything runs on one thread.

#include "bench_format.h"
#include <CGAL/Polygon_mesh_processing/anisotropic_remeshing.h>
#include <CGAL/LCT/Curvature_metric_field_3.h>
#include <CGAL/LCT/internal/return_code_name.h>
#include <CGAL/LCT/Quality_report_surface.h>
#include <CGAL/LCT/IO/Surface_mesh_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Real_timer.h>
#include <CGAL/version.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef LCT_DATA_DIR
#  define LCT_DATA_DIR ""
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace lct = CGAL::LCT::parameters;
namespace fs = std::filesystem;
using CGAL::LCT::Invalid_input_error;

static const double feature_angle = 60.; // degrees, as lct_remesh_surface's default

// ============================================================================ cases

struct Case
{
  std::string name;   // file name without .off
  std::size_t target; // vertex count
  double tolerance = 0.; // geometric tolerance (relative to the diagonal), as lct_remesh_surface --tolerance
};

static std::vector<Case> default_cases() { return {{"fertility", 12480, 0.}, {"fandisk", 7950, 0.}, {"rocker-arm", 5550, 0.}}; }
static Case quick_case() { return {"fertility_small", 2500}; }

// ============================================================================ input (as lct_remesh_surface)

/// marks the features exactly as lct_remesh_surface does; returns their number
template <typename ECM>
static std::size_t mark_feature_edges(const Mesh& mesh, ECM& ecm)
{
  return CGAL::LCT::IO::mark_feature_edges(mesh, ecm, feature_angle);
}

template <typename ECM>
static std::size_t count_marked(const Mesh& mesh, const ECM& ecm)
{
  std::size_t n = 0;
  for(auto e : mesh.edges())
    if(ecm[e]) ++n;
  return n;
}

// ============================================================================ results

struct Row
{
  std::string method;
  bool ok = false;
  std::string why; // reason when !ok
  std::vector<std::string> notes;
  double seconds = 0;
  CGAL::LCT::Quality_report_surface q;
};


/// the report of `mesh` under our curvature metric of the original input, D_H against the input
static void evaluate(Row& r, Mesh& mesh, const CGAL::LCT::Curvature_metric_field_3& metric)
{
  mesh.collect_garbage();
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::Curvature_metric_field_3::to_arrays(mesh, p, f);
  r.q = CGAL::LCT::compute_quality_report_surface(p, f, metric, &metric.reference());
  r.ok = true;
}

// ============================================================================ ours

struct Recording_visitor
{
  std::shared_ptr<int> iterations = std::make_shared<int>(0);
  void after_iteration(const CGAL::LCT::Iteration_info&) const { ++*iterations; }
};

/// lct_remesh_surface --reference FILE --vertices N, in-process: the curvature metric of the input
/// (smoothing 2), features at 60 degrees in an edge property map, anisotropic_remeshing with the
/// tool's default options. Timed like the tool: metric + features + remeshing (CGAL::Real_timer).
/// `metric` receives the metric field (also when the remeshing throws).
static Row run_ours(const Mesh& input, std::size_t N, double tolerance, std::unique_ptr<CGAL::LCT::Curvature_metric_field_3>& metric)
{
  Row r;
  r.method = "LCT (ours, anisotropic)";
  Mesh mesh = input;
  CGAL::Real_timer timer;
  timer.start();
  metric = std::make_unique<CGAL::LCT::Curvature_metric_field_3>(input, 2);
  const double t_metric = timer.time();
  try {
    auto ecm = mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
    const std::size_t n_in = mark_feature_edges(mesh, ecm);
    Recording_visitor vis;
    // the tool's defaults with --vertices N [--tolerance T]: L 1, beta 1.3, iterations 0 (automatic),
    // no time limit, convergence 0.02, quality guard 0.3, valence-flip tolerance 1, min quality 0.7
    const auto rc = PMP::anisotropic_remeshing(
      faces(mesh), *metric, mesh,
      lct::number_of_vertices(N).relaxation_only(false).target_edge_length(1.).edge_length_ratio(1.3)
        .geometric_tolerance(tolerance).number_of_iterations(0).maximum_running_time(0.)
        .convergence(0.02).quality_guard(0.3).valence_flip_tolerance(1.0).min_quality_target(0.7)
        .edge_is_constrained_map(ecm).visitor(vis));
    r.seconds = timer.time();
    timer.stop();
    const std::size_t n_out = count_marked(mesh, ecm);
    evaluate(r, mesh, *metric);
    std::ostringstream os;
    os << "metric (curvature tensors, smoothing 2) " << std::setprecision(3) << t_metric << " s of the " << r.seconds
       << " s; outer iterations " << *vis.iterations << "; feature edges " << n_in << " -> " << n_out
       << "; return code " << CGAL::LCT::internal::return_code_name(rc);
    r.notes.push_back(os.str());
  } catch(const std::exception& e) {
    r.why = std::string("failed: ") + e.what();
  }
  return r;
}

// ============================================================================ CGAL isotropic_remeshing

/// CGAL's isotropic_remeshing on a copy of the input, 3 iterations, features at 60 degrees
/// constrained (protect_constraints(false)); the target edge length L is aimed at N vertices:
/// L0 = sqrt(4 A / (sqrt(3) 2 N)) (closed mesh, F ~ 2V), then L <- L sqrt(V / N), then L <- L (V / N)^(1/k)
/// with k the exponent of V ~ L^-k measured between the last two runs, until V is within 2% of N
/// (at most 3 runs). The row is the last run; its time is that run's feature detection +
/// remeshing (copying the input is not timed).
static Row run_cgal(const Mesh& input, std::size_t N, const CGAL::LCT::Curvature_metric_field_3& metric)
{
  Row r;
  r.method = "CGAL isotropic_remeshing";
  try {
    const double area = CGAL::to_double(PMP::area(input));
    double L = std::sqrt(4. * area / (std::sqrt(3.) * 2. * double(N)));
    Mesh m;
    std::size_t n_in = 0, n_out = 0;
    double total = 0;
    int runs = 0;
    double prev_L = 0;
    std::size_t prev_V = 0;
    std::ostringstream cal;
    for(;;) {
      std::cerr << "  CGAL isotropic_remeshing: run " << runs + 1 << " at L = " << L << " ... " << std::flush;
      m = input;
      auto ecm = m.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
      CGAL::Real_timer timer;
      timer.start();
      n_in = mark_feature_edges(m, ecm);
      PMP::isotropic_remeshing(faces(m), L, m,
                               CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(ecm).protect_constraints(false));
      const double s = timer.time();
      timer.stop();
      n_out = count_marked(m, ecm);
      ++runs;
      total += s;
      r.seconds = s;
      const std::size_t V = m.number_of_vertices();
      std::cerr << V << " vertices, " << s << " s\n";
      cal << (runs > 1 ? ", " : "") << "L " << std::setprecision(5) << L << " -> " << V;
      const double err = (double(V) - double(N)) / double(N);
      if(std::abs(err) <= 0.02 || runs == 3) break;
      // V ~ L^-2 would give L <- L sqrt(V / N); from the third run on, the exponent measured
      // between the last two runs (log-log secant; CGAL's count is steeper than L^-2 locally)
      double k = 2.;
      if(prev_V > 0 && prev_V != V && prev_L != L) {
        const double kk = -std::log(double(V) / double(prev_V)) / std::log(L / prev_L);
        if(kk > 0.5 && kk < 8.) k = kk;
      }
      prev_L = L;
      prev_V = V;
      L *= std::pow(double(V) / double(N), 1. / k);
    }
    evaluate(r, m, metric);
    std::ostringstream os;
    os << "aimed at " << N << " vertices by the target edge length: " << runs << " run(s) (" << cal.str()
       << "), all runs " << std::setprecision(3) << total << " s; row = last run; feature edges " << n_in << " -> "
       << n_out;
    r.notes.push_back(os.str());
  } catch(const std::exception& e) {
    r.why = std::string("failed: ") + e.what();
  }
  return r;
}

// ============================================================================ printing

static void print_header(std::ostream& os, const char* first)
{
  os << std::left << std::setw(28) << first << std::right << std::setw(9) << "vertices" << std::setw(10) << "seconds"
     << std::setw(8) << "xi_min" << std::setw(8) << "xi_avg" << std::setw(8) << "th_min" << std::setw(8) << "th_avg"
     << std::setw(8) << "%<30" << std::setw(7) << "r6" << std::setw(11) << "D_H" << "\n";
}

static void print_table(const std::string& title, const std::vector<Row>& rows)
{
  std::ostream& os = std::cout;
  os << "\n=== " << title << "\n";
  print_header(os, "method");
  for(const Row& r : rows) {
    os << std::left << std::setw(28) << r.method << std::right;
    if(!r.ok) { os << "  " << r.why << "\n"; continue; }
    os << std::setw(9) << r.q.vertices << std::setw(10) << fmt(r.seconds, 3) << std::setw(8) << fmt(r.q.xi.min, 3)
       << std::setw(8) << fmt(r.q.xi.avg, 3) << std::setw(8) << fmt(r.q.theta.min, 1) << std::setw(8)
       << fmt(r.q.theta.avg, 1) << std::setw(8) << fmt(r.q.percent_theta_below_30, 2) << std::setw(7)
       << fmt(r.q.r6, 3) << std::setw(11) << sci(r.q.hausdorff) << "\n";
  }
  if(rows.size() == 2 && rows[0].ok && rows[1].ok) {
    const Row &o = rows[0], &p = rows[1];
    auto ratio = [](double a, double b, int prec) {
      return (b != 0 && std::isfinite(a / b)) ? fmt(a / b, prec) : std::string("-");
    };
    auto diff = [](double a, double b, int prec) {
      std::ostringstream s;
      s << std::showpos << std::fixed << std::setprecision(prec) << (a - b);
      return s.str();
    };
    os << std::left << std::setw(28) << "  ours/CGAL, ours-CGAL:" << std::right << std::setw(9)
       << ratio(double(o.q.vertices), double(p.q.vertices), 3) << std::setw(10) << ratio(o.seconds, p.seconds, 2)
       << std::setw(8) << diff(o.q.xi.min, p.q.xi.min, 3) << std::setw(8) << diff(o.q.xi.avg, p.q.xi.avg, 3)
       << std::setw(8) << diff(o.q.theta.min, p.q.theta.min, 1) << std::setw(8) << diff(o.q.theta.avg, p.q.theta.avg, 1)
       << std::setw(8) << diff(o.q.percent_theta_below_30, p.q.percent_theta_below_30, 2) << std::setw(7)
       << diff(o.q.r6, p.q.r6, 3) << std::setw(11) << ratio(o.q.hausdorff, p.q.hausdorff, 2) << "\n";
    os << "  (vertices, seconds, D_H: ratio ours/CGAL; xi, theta, %<30, r6: difference ours - CGAL)\n";
  }
  for(const Row& r : rows)
    for(const std::string& n : r.notes) os << "  [" << r.method << "] " << n << "\n";
}

static std::string cpu_model()
{
  std::ifstream is("/proc/cpuinfo");
  std::string line;
  while(std::getline(is, line))
    if(line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      std::string m = line.substr(line.find(':') + 1);
      while(!m.empty() && m.front() == ' ') m.erase(m.begin());
      return m;
    }
  return "unknown CPU";
}

// ============================================================================ main

static void usage(std::ostream& os)
{
  os << "usage: bench_surface [--case fertility|fandisk|rocker-arm|fertility_small] [--quick] [--no-peers]\n"
        "                     [--data-dir DIR] [--tolerance T]\n"
        "Times our anisotropic_remeshing (the pipeline of lct_remesh_surface --vertices N) against CGAL's\n"
        "isotropic_remeshing aimed at the same vertex count, on the surface meshes of data/meshes; both meshes are\n"
        "evaluated under our curvature metric of the input. Prints figures, never pass/fail. Progress on stderr.\n"
        "  (default)        fertility N=12480, fandisk N=7950, rocker-arm N=5550\n"
        "  --case NAME      one of them (or fertility_small, N=2500)\n"
        "  --quick          only fertility_small N=2500 (a smoke run)\n"
        "  --no-peers       skip CGAL's isotropic_remeshing\n"
        "  --tolerance T    our geometric tolerance for every case (relative to the diagonal; default 0,\n"
        "                   as lct_remesh_surface --vertices N)\n"
        "  --data-dir DIR   the data directory (holds meshes/); default: the build's LCT_DATA_DIR,\n"
        "                   else ../../../data from this source file\n";
}

int main(int argc, char** argv)
{
  std::string which, data_dir = LCT_DATA_DIR;
  bool peers = true, quick = false;
  double tolerance = -1.;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << "bench_surface: " << a << " needs a value\n"; std::exit(2); }
      return argv[++i];
    };
    if(a == "--case") which = value();
    else if(a == "--quick") quick = true;
    else if(a == "--no-peers") peers = false;
    else if(a == "--data-dir") data_dir = value();
    else if(a == "--tolerance") {
      const std::string v = value();
      char* end = nullptr;
      tolerance = std::strtod(v.c_str(), &end);
      if(end == v.c_str() || *end != 0 || !(tolerance >= 0)) { std::cerr << "bench_surface: --tolerance needs a number >= 0\n"; return 2; }
    }
    else if(a == "-h" || a == "--help") { usage(std::cout); return 0; }
    else { std::cerr << "bench_surface: unknown option '" << a << "'\n"; usage(std::cerr); return 2; }
  }
  std::vector<Case> cases;
  if(quick) cases.push_back(quick_case());
  else if(which.empty()) cases = default_cases();
  else {
    std::vector<Case> all = default_cases();
    all.push_back(quick_case());
    for(const Case& c : all)
      if(c.name == which) cases.push_back(c);
    if(cases.empty()) {
      std::cerr << "bench_surface: unknown case '" << which << "' (fertility fandisk rocker-arm fertility_small)\n";
      return 2;
    }
  }
  if(tolerance >= 0)
    for(Case& c : cases) c.tolerance = tolerance;
  if(data_dir.empty()) {
    const fs::path src(__FILE__);
    if(src.is_absolute()) data_dir = (src.parent_path() / "../../../data").lexically_normal().string();
  }

  std::cout << "bench_surface: anisotropic surface remeshing, LCT (ours) vs CGAL isotropic_remeshing at the same vertex count; CGAL "
            << CGAL_VERSION_STR << ", one thread, wall-clock seconds (CGAL::Real_timer)\n";
  std::cout << "machine: " << cpu_model() << ", " << std::thread::hardware_concurrency() << " hardware threads\n";
  std::cout << "metric for both rows: our curvature metric of the original input (smoothing 2); D_H: Hausdorff distance to the input / bbox diagonal\n";
  if(!peers) std::cout << "peers: disabled (--no-peers)\n";

  for(const Case& c : cases) {
    const std::string file = data_dir + "/meshes/" + c.name + ".off";
    std::ostringstream title;
    title << c.name << ".off, " << c.target << " vertices";
    std::cerr << "[" << c.name << "] " << file << "\n";
    std::vector<Row> rows;
    Mesh input;
    try {
      CGAL::LCT::IO::read_triangle_surface(file, input);
    } catch(const std::exception& e) {
      Row r; r.method = "(input)"; r.why = std::string("failed: ") + e.what();
      print_table(title.str(), {r});
      continue;
    }
    title << " (input " << input.number_of_vertices() << " vertices, " << input.number_of_faces() << " triangles)";
    std::unique_ptr<CGAL::LCT::Curvature_metric_field_3> metric;
    std::cerr << "  LCT (ours) ... " << std::flush;
    try {
      rows.push_back(run_ours(input, c.target, c.tolerance, metric));
    } catch(const std::exception& e) { // the metric itself failed: nothing can be evaluated
      Row r; r.method = "LCT (ours, anisotropic)"; r.why = std::string("failed (curvature metric): ") + e.what();
      print_table(title.str(), {r});
      continue;
    }
    std::cerr << (rows.back().ok ? std::to_string(rows.back().q.vertices) + " vertices, " + fmt(rows.back().seconds, 3) + " s"
                                 : rows.back().why) << "\n";
    if(peers) rows.push_back(run_cgal(input, c.target, *metric));
    print_table(title.str(), rows);
    std::cout.flush();
  }
  return 0;
}
