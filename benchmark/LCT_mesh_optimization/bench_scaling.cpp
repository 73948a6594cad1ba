// bench_scaling: how the cost per vertex grows with the mesh size (issue 15). A timed driver
// printing tables, never pass/fail. See README.md in this directory.
//
//   bench_scaling [--pipeline 2d|volume|all] [--sizes quick|full] [--repeat N] [--scale S]
//                 [--threads LIST] [--svg FILE]
//
// 2D: lct_mesh_2's pipeline (the paper's Example I, mesh_polygon_2 from the boundary of the
// square) at metric scales 5.9 -> 5900, about 2 000 -> 2 000 000 vertices. Volumes:
// lct_mesh_3's pipeline (the paper's Fig. 15, mesh_volume_from_surface from the box's surface,
// TetGen's initial mesh) at metric scales 1 -> 2.52 (quick) or 1 -> 20 (full), about 6 000 ->
// 24 000 or -> 550 000 vertices. Each case reports
// the whole run (boundary, CDT, LCT loop, export), the optimizer and its relaxation sweeps, the
// quality report, vertex updates per second, the peak resident memory of the case and the time
// per vertex relative to the ~20k-vertex case. With --threads 1,2 each 2D case runs once per
// thread count (2 and more: the parallel schedule of number_of_threads) and the table gives the
// speed-up over the one-thread run of the same case, for the whole run and for the relaxation.
// Progress goes to stderr, tables to stdout.

#include "bench_format.h"
#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/Paper_metric_fields_2.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/mesh_volume_3.h>
#include <CGAL/LCT/Paper_metric_fields_3.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/lct_optimize_mesh_3.h>
#include <CGAL/LCT/IO/SVG.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <malloc.h>

namespace lint = CGAL::LCT::internal;
typedef Eigen::Vector2d P2;
typedef Eigen::Vector3d P3;
typedef std::array<int, 3> Tri;
typedef std::chrono::steady_clock Clock;

static double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// ---------------------------------------------------------------- peak memory of one case
// Linux: writing 5 to /proc/self/clear_refs resets the peak resident set (VmHWM); freed memory is
// first handed back (malloc_trim) so that a case is not charged with its predecessor's.
static void reset_peak_memory()
{
  malloc_trim(0);
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
}
static double peak_memory_mb()
{
  std::ifstream f("/proc/self/status");
  std::string line;
  while(std::getline(f, line))
    if(line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.;
  return 0.;
}

struct Case_result
{
  std::string label;
  int threads = 1;
  std::size_t vertices = 0;
  double total = 0, optimizer = 0, relaxation = 0, report = 0, peak_mb = 0;
  std::size_t updates = 0;
  double quality_min = 0, quality_avg = 0; // 2D: xi; volumes: the dihedral angle (degrees)
  double angle_min = 0;                     // 2D: theta; volumes: slivers (dihedral < 15 degrees)
};

// ---------------------------------------------------------------- 2D
static Case_result run_2d(double scale, int threads)
{
  Case_result r;
  r.label = "ex1 scale " + fmt(scale, 1);
  r.threads = threads;
  const auto metric = CGAL::LCT::paper::named_metric_2("ex1", scale);
  const std::vector<std::vector<P2>> loops = {
    {P2(metric.xmin, metric.ymin), P2(metric.xmax, metric.ymin), P2(metric.xmax, metric.ymax), P2(metric.xmin, metric.ymax)}};
  reset_peak_memory();
  const auto t0 = Clock::now();
  const lint::Optimizer_options o = lint::options_from_np(CGAL::LCT::parameters::number_of_threads(threads));
  lint::Optimizer_statistics st;
  std::vector<P2> pts;
  std::vector<Tri> tris;
  {
    lint::Triangle_mesh_2 mesh;
    lint::build_initial_polygon_mesh(loops, metric, o.target_edge_length, 0, mesh, o.max_vertices);
    lint::run_optimizer(mesh, metric, o, 0, &st);
    lint::export_mesh(mesh, pts, tris);
  }
  r.total = seconds_since(t0);
  const auto t1 = Clock::now();
  const CGAL::LCT::Quality_report_2 q = CGAL::LCT::compute_quality_report_2(pts, tris, metric, metric.function, threads);
  r.report = seconds_since(t1);
  r.peak_mb = peak_memory_mb();
  r.vertices = pts.size();
  r.optimizer = st.seconds;
  r.relaxation = st.relaxation_seconds;
  r.updates = st.vertex_updates;
  r.quality_min = q.xi.min;
  r.quality_avg = q.xi.avg;
  r.angle_min = q.theta.min;
  return r;
}

// ---------------------------------------------------------------- volumes
static Case_result run_volume(double scale)
{
  Case_result r;
  r.label = "fig15 scale " + fmt(scale, 2);
  const CGAL::LCT::paper::Any_metric_field_3 metric = CGAL::LCT::paper::named_metric_3("fig15", scale);
  std::vector<P3> pts;
  std::vector<Tri> faces;
  CGAL::LCT::box_surface(P3(metric.lo[0], metric.lo[1], metric.lo[2]), P3(metric.hi[0], metric.hi[1], metric.hi[2]), 2, pts, faces);
  reset_peak_memory();
  const auto t0 = Clock::now();
  CGAL::LCT::Tetrahedral_mesh_3 out;
  CGAL::LCT::Volume_statistics st;
  CGAL::LCT::mesh_volume_from_surface(pts, faces, metric, out, CGAL::parameters::default_values(), &st);
  r.total = seconds_since(t0);
  const auto t1 = Clock::now();
  const CGAL::LCT::Quality_report_3 q = CGAL::LCT::compute_quality_report_3(out.points, out.tetrahedra, metric);
  r.report = seconds_since(t1);
  r.peak_mb = peak_memory_mb();
  r.vertices = out.points.size();
  r.optimizer = st.optimizer.seconds;
  r.relaxation = st.optimizer.relaxation_seconds;
  r.updates = st.optimizer.vertex_updates;
  r.quality_min = q.theta.min;
  r.quality_avg = q.theta.avg;
  r.angle_min = double(q.slivers);
  return r;
}

// ---------------------------------------------------------------- tables and plot
static void print_table(const std::string& title, const std::vector<Case_result>& rs, std::size_t reference,
                        bool volume = false)
{
  std::cout << "\n## " << title << "\n\n"
            << "| case | threads | vertices | whole run s | µs / vertex | vs " << (volume ? "first" : "~20k")
            << " | optimizer s | relaxation s | updates / s (relaxation) | report s | peak MB | bytes / vertex | "
            << (volume ? "dihedral min / avg | slivers" : "ξ min / avg | θ min") << " | speed-up whole / relaxation |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(const auto& r : rs) {
    const double pv = r.total / double(r.vertices);
    // the reference case with the same thread count
    double ref = 0.;
    for(const auto& x : rs)
      if(reference < rs.size() && x.label == rs[reference].label && x.threads == r.threads) ref = x.total / double(x.vertices);
    // the one-thread run of the same case
    const Case_result* one = nullptr;
    for(const auto& x : rs)
      if(x.label == r.label && x.threads == 1) one = &x;
    std::string speedup = "-";
    if(one && r.threads != 1 && r.total > 0 && r.relaxation > 0)
      speedup = fmt(one->total / r.total, 2) + " / " + fmt(one->relaxation / r.relaxation, 2);
    std::cout << "| " << r.label << " | " << r.threads << " | " << r.vertices << " | " << fmt(r.total, 2) << " | " << fmt(1e6 * pv, 1) << " | "
              << (ref > 0 ? fmt(pv / ref, 2) : std::string("-")) << " | " << fmt(r.optimizer, 2) << " | " << fmt(r.relaxation, 2)
              << " | " << fmt(r.relaxation > 0 ? double(r.updates) / r.relaxation : 0., 0) << " | " << fmt(r.report, 2) << " | "
              << fmt(r.peak_mb, 1) << " | " << fmt(r.peak_mb * 1048576. / double(r.vertices), 0) << " | "
              << fmt(r.quality_min, volume ? 1 : 3) << " / " << fmt(r.quality_avg, volume ? 1 : 3) << " | "
              << fmt(r.angle_min, volume ? 0 : 1) << " | " << speedup << " |\n";
  }
  std::cout.flush();
}

// time per vertex against vertex count, log-log axes, one polyline per pipeline
static void write_plot(const std::string& file, const std::vector<std::pair<std::string, std::vector<Case_result>>>& series)
{
  const double W = 640, H = 420, x0 = 70, y0 = 30, x1 = W - 20, y1 = H - 50;
  double nmin = 1e300, nmax = 0, tmin = 1e300, tmax = 0;
  for(const auto& s : series)
    for(const auto& r : s.second) {
      const double pv = 1e6 * r.total / double(r.vertices);
      nmin = std::min(nmin, double(r.vertices)); nmax = std::max(nmax, double(r.vertices));
      tmin = std::min(tmin, pv); tmax = std::max(tmax, pv);
    }
  if(nmax <= 0) return;
  const double lx0 = std::floor(std::log10(nmin)), lx1 = std::ceil(std::log10(nmax));
  const double ly0 = std::floor(std::log10(tmin)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(tmax)));
  auto X = [&](double n) { return x0 + (std::log10(n) - lx0) / (lx1 - lx0) * (x1 - x0); };
  auto Y = [&](double t) { return y1 - (std::log10(t) - ly0) / (ly1 - ly0) * (y1 - y0); };
  std::ofstream f(file);
  f << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' font-family='sans-serif' font-size='12'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n";
  for(double e = lx0; e <= lx1; e += 1) {
    f << "<line x1='" << X(std::pow(10., e)) << "' y1='" << y0 << "' x2='" << X(std::pow(10., e)) << "' y2='" << y1 << "' stroke='#ddd'/>\n"
      << "<text x='" << X(std::pow(10., e)) << "' y='" << y1 + 16 << "' text-anchor='middle'>1e" << int(e) << "</text>\n";
  }
  for(double e = ly0; e <= ly1; e += 1) {
    f << "<line x1='" << x0 << "' y1='" << Y(std::pow(10., e)) << "' x2='" << x1 << "' y2='" << Y(std::pow(10., e)) << "' stroke='#ddd'/>\n"
      << "<text x='" << x0 - 6 << "' y='" << Y(std::pow(10., e)) + 4 << "' text-anchor='end'>" << std::pow(10., e) << "</text>\n";
  }
  f << "<text x='" << (x0 + x1) / 2 << "' y='" << H - 12 << "' text-anchor='middle'>output vertices</text>\n"
    << "<text x='16' y='" << (y0 + y1) / 2 << "' transform='rotate(-90 16 " << (y0 + y1) / 2
    << ")' text-anchor='middle'>whole run, µs per vertex</text>\n";
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  int k = 0;
  for(const auto& s : series) {
    const char* c = colours[k % 4];
    f << "<polyline fill='none' stroke='" << c << "' stroke-width='2' points='";
    for(const auto& r : s.second) f << X(double(r.vertices)) << "," << Y(1e6 * r.total / double(r.vertices)) << " ";
    f << "'/>\n";
    for(const auto& r : s.second)
      f << "<circle cx='" << X(double(r.vertices)) << "' cy='" << Y(1e6 * r.total / double(r.vertices)) << "' r='3' fill='" << c << "'/>\n";
    f << "<text x='" << x0 + 10 << "' y='" << y0 + 14 + 16 * k << "' fill='" << c << "'>" << s.first << "</text>\n";
    ++k;
  }
  f << "</svg>\n";
}

static void usage(std::ostream& os)
{
  os << "usage: bench_scaling [--pipeline 2d|volume|all] [--sizes quick|full] [--repeat N] [--scale S]\n"
        "                     [--threads LIST] [--svg FILE]\n"
        "  --pipeline P   2d (default), volume, or all\n"
        "  --sizes quick  2D up to ~200k vertices, volumes up to ~24k (default); full: up to ~2 million\n"
        "                 in 2D, ~550k in volumes (Fig. 15 at scale 20: about an hour)\n"
        "  --repeat N     run each case N times and keep the fastest (default 1)\n"
        "  --scale S      only the case at metric scale S (Example I in 2D, Fig. 15 in volumes)\n"
        "  --threads LIST 2D thread counts, e.g. 1,2 (default 1); 2 and more run the parallel schedule\n"
        "                 (volumes have none yet and run on one thread)\n"
        "  --svg FILE     plot of the time per vertex against the size (a PNG beside it when\n"
        "                 rsvg-convert or ImageMagick is installed)\n";
}

int main(int argc, char** argv)
{
  std::string pipeline = "2d", sizes = "quick", svg;
  int repeat = 1;
  double only_scale = 0;
  std::vector<int> thread_counts = {1};
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << "bench_scaling: " << a << " needs a value\n"; std::exit(2); }
      return argv[++i];
    };
    if(a == "--pipeline") pipeline = value();
    else if(a == "--sizes") sizes = value();
    else if(a == "--repeat") repeat = std::max(1, std::atoi(value().c_str()));
    else if(a == "--svg") svg = value();
    else if(a == "--scale") only_scale = std::atof(value().c_str());
    else if(a == "--threads") {
      thread_counts.clear();
      std::stringstream ss(value());
      std::string x;
      while(std::getline(ss, x, ',')) {
        const int t = std::atoi(x.c_str());
        if(t < 1) { std::cerr << "bench_scaling: --threads takes counts >= 1\n"; return 2; }
        thread_counts.push_back(t);
      }
      if(thread_counts.empty()) { std::cerr << "bench_scaling: --threads needs a list\n"; return 2; }
    }
    else if(a == "-h" || a == "--help") { usage(std::cout); return 0; }
    else { std::cerr << "bench_scaling: unknown option " << a << "\n"; usage(std::cerr); return 2; }
  }
  if(pipeline != "2d" && pipeline != "volume" && pipeline != "all") { std::cerr << "bench_scaling: unknown pipeline " << pipeline << "\n"; return 2; }
  if(sizes != "quick" && sizes != "full") { std::cerr << "bench_scaling: unknown sizes " << sizes << "\n"; return 2; }
  std::cout << "# bench_scaling (" << sizes << ", best of " << repeat << ", 2D threads";
  for(int t : thread_counts) std::cout << " " << t;
  std::cout << (lint::threads_available() ? "" : "; built without TBB: the parallel schedule on one thread") << ")\n";
  std::vector<std::pair<std::string, std::vector<Case_result>>> series;
  auto best_of = [&](auto run) {
    Case_result best;
    for(int k = 0; k < repeat; ++k) {
      Case_result r = run();
      if(k == 0 || r.total < best.total) best = r;
    }
    return best;
  };
  if(pipeline == "2d" || pipeline == "all") {
    std::vector<double> scales = {5.9, 18.66, 59, 186.6, 590};
    if(sizes == "full") { scales.push_back(1866); scales.push_back(5900); }
    if(only_scale > 0) scales = {only_scale};
    std::vector<Case_result> rs;
    for(double s : scales) {
      for(int t : thread_counts) {
        std::cerr << "bench_scaling: 2D, Example I at scale " << s << ", " << t << " thread(s)\n";
        rs.push_back(best_of([s, t] { return run_2d(s, t); }));
      }
    }
    print_table("2D: lct_mesh_2's pipeline on Example I (mesh_polygon_2 from the boundary)", rs, 2 * thread_counts.size());
    for(int t : thread_counts) { // one line per thread count in the plot
      std::vector<Case_result> rt;
      for(const auto& r : rs) if(r.threads == t) rt.push_back(r);
      series.emplace_back("2D, Example I, " + std::to_string(t) + (t == 1 ? " thread" : " threads"), rt);
    }
  }
  if(pipeline == "volume" || pipeline == "all") {
    std::vector<double> scales = {1, 1.59, 2.52};
    if(sizes == "full") for(double x : {4., 6.35, 10., 20.}) scales.push_back(x);
    if(only_scale > 0) scales = {only_scale};
    std::vector<Case_result> rs;
    for(double s : scales) {
      std::cerr << "bench_scaling: volume, Fig. 15 at scale " << s << "\n";
      rs.push_back(best_of([s] { return run_volume(s); }));
    }
    print_table("Volumes: lct_mesh_3's pipeline on Fig. 15 (mesh_volume_from_surface from the box's surface)", rs, 0, true);
    series.emplace_back("volumes, Fig. 15", rs);
  }
  if(!svg.empty()) {
    write_plot(svg, series);
    std::string png = svg;
    if(png.size() > 4 && png.substr(png.size() - 4) == ".svg") png = png.substr(0, png.size() - 4);
    png += ".png";
    if(CGAL::LCT::IO::svg_to_png(svg, png)) std::cout << "\nplot: " << svg << ", " << png << "\n";
    else std::cout << "\nplot: " << svg << " (no SVG converter for the PNG)\n";
  }
  return 0;
}
