// bench_lct_2: timed 2D benchmark of the LCT pipeline against BAMG (ffbamg, and Gmsh's BAMG
// mesher), on the paper's Examples I-IV (Fu et al. 2014, Section 4.1). It prints figures, never
// pass/fail. See README.md in this directory for the columns and the peers' exact invocations.
//
//   bench_lct_2 [--example ex1|ex2a|ex3|ex4|all] [--no-peers] [--keep-temp]
//               [--ffbamg PATH] [--gmsh PATH] [--data-dir DIR]
//
// Progress goes to stderr, the tables to stdout. Everything runs on one thread; the peers run as
// child processes inside the run, on files in a fresh temporary directory.

#include "bench_format.h"
#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/Paper_metric_fields_2.h>
#include <CGAL/LCT/internal/return_code_name.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/version.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#ifndef LCT_DATA_DIR
#  define LCT_DATA_DIR ""
#endif

namespace fs = std::filesystem;
namespace lct = CGAL::LCT::parameters;
namespace lint = CGAL::LCT::internal;
typedef Eigen::Vector2d P2;
typedef std::array<int, 3> Tri;
typedef CGAL::LCT::paper::Any_metric_field_2 Metric;
typedef std::chrono::steady_clock Clock;

static double seconds_since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ============================================================================ examples

struct Example
{
  std::string name;     // metric name for CGAL::LCT::paper::named_metric_2
  std::string title;
  double scale;         // metric scale (the paper's), 1 when a vertex count is fixed
  std::size_t target;   // fixed vertex count, 0 = none (the metric decides)
};

static std::vector<Example> all_examples()
{
  return {{"ex1", "Example I: u = exp((x^2+y^2)/10), scale 5.9, [-5.5,5.5]^2", 5.9, 0},
          {"ex2a", "Example II(a): u = tanh(10(sin 5y - 2x)) + x^2 y + y^3, scale 2.7, [-5.5,5.5]^2", 2.7, 0},
          {"ex3", "Example III: circular anisotropy lambda in [1,10], 20000 vertices, [-100,100]^2", 1.0, 20000},
          {"ex4", "Example IV: u = exp(sin x + cos y), 2316 vertices, [-5.5,5.5]^2", 1.0, 2316}};
}

static std::vector<std::vector<P2>> square_loops(const Metric& m)
{
  return {{P2(m.xmin, m.ymin), P2(m.xmax, m.ymin), P2(m.xmax, m.ymax), P2(m.xmin, m.ymax)}};
}

// ============================================================================ results

struct Row
{
  std::string method;
  bool ok = false;
  std::string why;              // reason when !ok
  std::vector<std::string> notes;
  double seconds = 0;
  CGAL::LCT::Quality_report_2 q;
};

static std::vector<Tri> orient_ccw(const std::vector<P2>& p, std::vector<Tri> t)
{
  for(auto& x : t) {
    const P2 a = p[x[0]], b = p[x[1]], c = p[x[2]];
    if((b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0] < 0) std::swap(x[1], x[2]);
  }
  return t;
}

// drop vertices used by no triangle (a peer's file may list some), renumber
static void compact(std::vector<P2>& p, std::vector<Tri>& t)
{
  std::vector<int> id(p.size(), -1);
  std::vector<P2> q;
  for(auto& x : t)
    for(int& v : x) {
      if(id[v] < 0) { id[v] = int(q.size()); q.push_back(p[v]); }
      v = id[v];
    }
  p.swap(q);
}

static void evaluate(Row& r, const std::vector<P2>& p, const std::vector<Tri>& t, const Metric& metric)
{
  r.q = CGAL::LCT::compute_quality_report_2(p, orient_ccw(p, t), metric, metric.function);
  r.ok = true;
}

// ============================================================================ our pipeline

struct Our_statistics
{
  lint::Optimizer_statistics s;   // summed over the vertex-count attempts by run_optimizer
  CGAL::Mesh_optimization_return_code rc = CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR;
};

template <typename MF>
static void run_optimizer_summing(lint::Triangle_mesh_2& mesh, const MF& metric, const lint::Optimizer_options& o,
                                  std::size_t target, Our_statistics& st)
{
  st.rc = lint::run_optimizer(mesh, metric, o, target, &st.s);
}

static std::string stats_note(const Our_statistics& st, double seconds)
{
  std::ostringstream os;
  os << "vertex updates " << st.s.vertex_updates << " (" << std::fixed << std::setprecision(0)
     << (seconds > 0 ? double(st.s.vertex_updates) / seconds : 0.) << " /s), accepted moves " << st.s.accepted_moves
     << ", flips " << st.s.flips << ", splits " << st.s.splits << ", collapses " << st.s.collapses
     << ", outer iterations " << st.s.outer_iterations << ", relaxation sweeps " << st.s.relaxation_sweeps
     << ", relaxation " << std::setprecision(3) << st.s.relaxation_seconds << " s = " << std::setprecision(0)
     << (st.s.relaxation_seconds > 0 ? double(st.s.vertex_updates) / st.s.relaxation_seconds : 0.)
     << " vertex updates/s in relaxation";
  if(st.s.attempts > 1) os << ", vertex-count attempts " << st.s.attempts;
  os << ", optimizer " << std::setprecision(3) << st.s.seconds << " s, return code " << CGAL::LCT::internal::return_code_name(st.rc);
  return os.str();
}

// the whole pipeline of mesh_polygon_2 (boundary discretisation, CDT, LCT loop, export), timed
static Row run_ours(const Example& ex, const Metric& metric)
{
  Row r;
  r.method = "LCT (ours, from boundary)";
  try {
    const auto loops = square_loops(metric);
    const lint::Optimizer_options o = lint::options_from_np(lct::number_of_vertices(ex.target));
    Our_statistics st;
    std::vector<P2> pts;
    std::vector<Tri> tris;
    const auto t0 = Clock::now();
    lint::Triangle_mesh_2 mesh;
    lint::build_initial_polygon_mesh(loops, metric, o.target_edge_length, ex.target, mesh); // as mesh_polygon_2
    run_optimizer_summing(mesh, metric, o, ex.target, st);
    lint::export_mesh(mesh, pts, tris);
    r.seconds = seconds_since(t0);
    evaluate(r, pts, tris, metric);
    r.notes.push_back(stats_note(st, r.seconds));
  } catch(const std::exception& e) {
    r.why = std::string("failed: ") + e.what();
  }
  return r;
}

// relaxation of a given mesh with the vertex count kept (relaxation_only), timed
static Row run_relax_file(const std::string& file, const Metric& metric, Row* as_is)
{
  Row r;
  r.method = "BAMG file + LCT relax";
  if(as_is) as_is->method = "BAMG file (as is)";
  try {
    const auto m = CGAL::LCT::IO::read_medit_mesh(file);
    std::vector<P2> pts;
    for(const auto& v : m.vertices) pts.emplace_back(v[0], v[1]);
    std::vector<Tri> tris = m.triangles;
    if(as_is) {
      evaluate(*as_is, pts, tris, metric);
      as_is->notes.push_back(fs::path(file).filename().string() + " (precomputed, not timed)");
    }
    const lint::Optimizer_options o = lint::options_from_np(lct::relaxation_only(true));
    Our_statistics st;
    const auto t0 = Clock::now();
    lint::Triangle_mesh_2 mesh;
    lint::build_mesh_from_triangles(pts, tris, m.edges, mesh, m.corners);
    run_optimizer_summing(mesh, metric, o, 0, st);
    lint::export_mesh(mesh, pts, tris);
    r.seconds = seconds_since(t0);
    evaluate(r, pts, tris, metric);
    r.notes.push_back(stats_note(st, r.seconds));
  } catch(const std::exception& e) {
    r.why = std::string("failed: ") + e.what();
    if(as_is && !as_is->ok) as_is->why = r.why;
  }
  return r;
}

// ============================================================================ processes and files

static std::string find_program(const std::string& name)
{
  if(name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : std::string();
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while(std::getline(ss, dir, ':')) {
    if(dir.empty()) continue;
    const std::string p = dir + "/" + name;
    if(access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p;
  }
  return std::string();
}

static std::string quote(const std::string& s)
{
  std::string r = "'";
  for(char c : s) r += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

static std::string tail_of(const std::string& file, std::size_t n = 600)
{
  std::ifstream is(file);
  std::string s((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  if(s.size() > n) s = "..." + s.substr(s.size() - n);
  for(char& c : s) if(c == '\n') c = ' ';
  return s;
}

// runs `args` (already quoted) in `dir`, stdout+stderr to dir/log; throws with the log's tail on failure
static void run_in(const std::string& dir, const std::string& args, const std::string& log)
{
  static const std::string timeout = find_program("timeout");
  const std::string cmd = "cd " + quote(dir) + " && " + (timeout.empty() ? "" : quote(timeout) + " 1200 ") + args +
                          " < /dev/null > " + quote(log) + " 2>&1";
  const int st = std::system(cmd.c_str());
  if(st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    std::ostringstream os;
    os << "command failed (status " << (WIFEXITED(st) ? WEXITSTATUS(st) : st) << "): " << args << " | log: " << tail_of(log);
    throw std::runtime_error(os.str());
  }
}

// first line of a command's output ("" on failure), run in `dir`
static std::string first_line_of(const std::string& dir, const std::string& args)
{
  const std::string log = dir + "/version.txt";
  const std::string cmd = "cd " + quote(dir) + " && " + args + " < /dev/null > " + quote(log) + " 2>&1";
  const int st = std::system(cmd.c_str());
  if(st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0) return std::string();
  std::ifstream is(log);
  std::string line;
  std::getline(is, line);
  return line;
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

static std::ofstream open_out(const std::string& f)
{
  std::ofstream os(f);
  if(!os) throw std::runtime_error("cannot write " + f);
  os.precision(17);
  return os;
}

// freefem/BAMG ".msh": "nv nt nbe", nv lines "x y ref", nt lines "i j k ref" (1-based), nbe edges
static void read_ff_msh(const std::string& f, std::vector<P2>& p, std::vector<Tri>* t)
{
  std::ifstream is(f);
  long nv = -1, nt = -1, ne = -1;
  if(!(is >> nv >> nt >> ne) || nv < 3 || nt < 1) throw std::runtime_error("cannot read " + f);
  p.resize(std::size_t(nv));
  for(auto& x : p) { int ref; if(!(is >> x[0] >> x[1] >> ref)) throw std::runtime_error("truncated " + f); }
  if(!t) return;
  t->resize(std::size_t(nt));
  for(auto& x : *t) {
    int ref;
    if(!(is >> x[0] >> x[1] >> x[2] >> ref)) throw std::runtime_error("truncated " + f);
    for(int& v : x) { if(v < 1 || v > nv) throw std::runtime_error("bad index in " + f); --v; }
  }
}

// Gmsh MSH 2.2 ASCII: $Nodes and the 3-node triangles (type 2) of $Elements
static void read_gmsh_msh2(const std::string& f, std::vector<P2>& p, std::vector<Tri>& t)
{
  std::ifstream is(f);
  std::string tok;
  std::map<long, int> id;
  p.clear(); t.clear();
  while(is >> tok) {
    if(tok == "$Nodes") {
      long n; is >> n;
      for(long i = 0; i < n; ++i) {
        long k; double x, y, z;
        if(!(is >> k >> x >> y >> z)) throw std::runtime_error("truncated $Nodes in " + f);
        id[k] = int(p.size());
        p.emplace_back(x, y);
      }
    } else if(tok == "$Elements") {
      long n; is >> n;
      std::string line;
      std::getline(is, line);
      for(long i = 0; i < n; ++i) {
        if(!std::getline(is, line)) throw std::runtime_error("truncated $Elements in " + f);
        std::istringstream ls(line);
        long k, type, ntags;
        ls >> k >> type >> ntags;
        for(long j = 0; j < ntags; ++j) { long tag; ls >> tag; }
        if(type != 2) continue;
        long a, b, c;
        if(!(ls >> a >> b >> c)) throw std::runtime_error("bad triangle in " + f);
        t.push_back({{id.at(a), id.at(b), id.at(c)}});
      }
    }
  }
  if(t.empty()) throw std::runtime_error("no triangle in " + f);
}

// ============================================================================ peers

struct Peer_mesh
{
  std::vector<P2> pts;
  std::vector<Tri> tris;
  double seconds = 0;       // wall clock of the whole peer run (processes, files)
  double own_seconds = -1;  // the time the peer reports for its own meshing, -1 = unknown
};

// sum of the numbers following `key` in a log (e.g. "Cpu time for meshing          : 0.26s")
static double sum_after(const std::string& log, const std::string& key, char sep)
{
  std::ifstream is(log);
  std::string line;
  double sum = 0;
  bool any = false;
  while(std::getline(is, line)) {
    const std::size_t k = line.find(key);
    if(k == std::string::npos) continue;
    const std::size_t c = line.find(sep, k + key.size());
    if(c == std::string::npos) continue;
    char* end = nullptr;
    const double v = std::strtod(line.c_str() + c + 1, &end);
    if(end != line.c_str() + c + 1) { sum += v; any = true; }
  }
  return any ? sum : -1;
}

static constexpr int bamg_passes = 3;

// ffbamg: initial mesh of the square from a BAMG geometry (uniform size h0 = side/100), then
// bamg_passes adaptations, each to the metric written at the vertices of the previous mesh
// (-M file.mtr, no metric smoothing -ratio 0). The whole sequence, metric files included, is timed.
static Peer_mesh run_ffbamg(const std::string& ffbamg, const Metric& metric, const std::string& dir)
{
  fs::create_directories(dir);
  Peer_mesh r;
  const double h0 = (metric.xmax - metric.xmin) / 100.;
  const auto t0 = Clock::now();
  {
    std::ofstream g = open_out(dir + "/square.geo");
    g << "MeshVersionFormatted 0\nDimension 2\nVertices 4\n"
      << metric.xmin << ' ' << metric.ymin << " 1\n" << metric.xmax << ' ' << metric.ymin << " 2\n"
      << metric.xmax << ' ' << metric.ymax << " 3\n" << metric.xmin << ' ' << metric.ymax << " 4\n"
      << "Edges 4\n1 2 1\n2 3 2\n3 4 3\n4 1 4\nhVertices\n" << h0 << ' ' << h0 << ' ' << h0 << ' ' << h0
      << "\nSubDomain 1\n2 1 1 1\nEnd\n";
  }
  const std::string exe = quote(ffbamg);
  run_in(dir, exe + " -g square.geo -o m0.mesh -omsh m0.msh -v 1", dir + "/log0.txt");
  std::vector<P2> p;
  for(int k = 1; k <= bamg_passes; ++k) {
    const std::string prev = "m" + std::to_string(k - 1), next = "m" + std::to_string(k);
    read_ff_msh(dir + "/" + prev + ".msh", p, nullptr);
    {
      // BAMG metric file: "nv 3", then m11 m12 m22 per vertex of the background mesh
      std::ofstream mt = open_out(dir + "/" + prev + ".mtr");
      mt << p.size() << " 3\n";
      for(const P2& x : p) {
        const Eigen::Matrix2d M = metric(x);
        mt << M(0, 0) << ' ' << 0.5 * (M(0, 1) + M(1, 0)) << ' ' << M(1, 1) << '\n';
      }
    }
    run_in(dir, exe + " -b " + prev + ".mesh -M " + prev + ".mtr -ratio 0 -nbv 200000 -o " + next + ".mesh -omsh " +
                  next + ".msh -v 1",
           dir + "/log" + std::to_string(k) + ".txt");
  }
  r.seconds = seconds_since(t0);
  r.own_seconds = 0;
  for(int k = 0; k <= bamg_passes; ++k) {
    // BAMG's own CPU time per run, without its file input/output
    // (the initial mesh from the geometry reports only "Cpu for meshing with io")
    const double c = sum_after(dir + "/log" + std::to_string(k) + ".txt",
                               k == 0 ? "Cpu for meshing with io" : "Cpu time for meshing  ", ':');
    if(c < 0) { r.own_seconds = -1; break; }
    r.own_seconds += c;
  }
  read_ff_msh(dir + "/m" + std::to_string(bamg_passes) + ".msh", r.pts, &r.tris);
  compact(r.pts, r.tris);
  return r;
}

// ---------------------------------------------------------------- Gmsh: the metric as MathEx text

static std::string num(double x)
{
  std::ostringstream os;
  os.precision(17);
  os << x;
  return "(" + os.str() + ")";
}

// M = s det(|H|)^(-1/4) |H|, |H| = Q|Lambda|Q^T + 1e-8 I, written without branches:
// |H| = (tr H * H + (|det H| - det H) I) / sqrt(tr^2 - 2 det + 2 |det|) + 1e-8 I
static std::array<std::string, 3> hessian_metric_expr(const std::string& hxx, const std::string& hxy,
                                                      const std::string& hyy, double s)
{
  const std::string a = "(" + hxx + ")", b = "(" + hxy + ")", c = "(" + hyy + ")";
  const std::string det = "(" + a + "*" + c + "-" + b + "^2)", tr = "(" + a + "+" + c + ")";
  const std::string S = "Sqrt(" + tr + "^2-2*" + det + "+2*Abs(" + det + "))";
  const std::string m11 = "((" + tr + "*" + a + "+Abs(" + det + ")-" + det + ")/" + S + "+1e-8)";
  const std::string m12 = "((" + tr + "*" + b + ")/" + S + ")";
  const std::string m22 = "((" + tr + "*" + c + "+Abs(" + det + ")-" + det + ")/" + S + "+1e-8)";
  const std::string f = "(" + num(s) + "*(" + m11 + "*" + m22 + "-" + m12 + "^2)^(-0.25))";
  return {{f + "*" + m11, f + "*" + m12, f + "*" + m22}};
}

// the metric of `name` at scale s, as MathEx expressions (Gmsh's MathEvalAniso field) M11, M12, M22
static std::array<std::string, 3> metric_expr(const std::string& name, double s)
{
  if(name == "ex1") {
    const std::string E = "Exp((x*x+y*y)/10)";
    return hessian_metric_expr("(0.2+x*x/25)*" + E, "x*y/25*" + E, "(0.2+y*y/25)*" + E, s);
  }
  if(name == "ex2a") {
    const std::string T = "Tanh(10*(Sin(5*y)-2*x))", S2 = "(1-" + T + "^2)";
    return hessian_metric_expr("-800*" + T + "*" + S2 + "+2*y", "40*" + T + "*" + S2 + "*50*Cos(5*y)+2*x",
                               "-2*" + T + "*" + S2 + "*(50*Cos(5*y))^2-250*" + S2 + "*Sin(5*y)+6*y", s);
  }
  if(name == "ex4") {
    const std::string U = "Exp(Sin(x)+Cos(y))";
    return hessian_metric_expr(U + "*(Cos(x)^2-Sin(x))", "(-1)*" + U + "*Cos(x)*Sin(y)", U + "*(Sin(y)^2-Cos(y))", s);
  }
  if(name == "ex3") {
    // M = (lambda^2 - 1) e e^T + I, e = x/|x|, lambda = 1 + 9 exp(-((r-50)/10)^2)
    const std::string L = "(1+9*Exp((-1)*(((Sqrt(x*x+y*y)-50)/10)^2)))", K = "(" + L + "^2-1)",
                      R = "(x*x+y*y+1e-300)";
    return {{num(s) + "*(" + K + "*x*x/" + R + "+1)", num(s) + "*(" + K + "*x*y/" + R + ")",
             num(s) + "*(" + K + "*y*y/" + R + "+1)"}};
  }
  throw std::runtime_error("no Gmsh expression for metric " + name);
}

// a .geo string literal; Gmsh 4.8's lexer rejects long strings ("String too long"): StrCat of pieces
static std::string geo_string(const std::string& s)
{
  if(s.size() <= 400) return "\"" + s + "\"";
  std::string r = "StrCat(";
  for(std::size_t i = 0; i < s.size(); i += 400) r += (i ? ", \"" : "\"") + s.substr(i, 400) + "\"";
  return r + ")";
}

// Gmsh: the square, background field MathEvalAniso = the exact metric, Mesh.Algorithm = 7 (BAMG:
// Gmsh meshes the square, then re-adapts with BAMG until the triangle count changes < 1%).
static Peer_mesh run_gmsh(const std::string& gmsh, const std::string& name, double scale, const Metric& metric,
                          const std::string& dir)
{
  fs::create_directories(dir);
  Peer_mesh r;
  const auto t0 = Clock::now();
  {
    const auto m = metric_expr(name, scale);
    std::ofstream g = open_out(dir + "/square.geo");
    g << "Point(1) = {" << metric.xmin << ", " << metric.ymin << ", 0, 1};\n"
      << "Point(2) = {" << metric.xmax << ", " << metric.ymin << ", 0, 1};\n"
      << "Point(3) = {" << metric.xmax << ", " << metric.ymax << ", 0, 1};\n"
      << "Point(4) = {" << metric.xmin << ", " << metric.ymax << ", 0, 1};\n"
      << "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      << "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n"
      << "Field[1] = MathEvalAniso;\n"
      << "Field[1].M11 = " << geo_string(m[0]) << ";\n"
      << "Field[1].M12 = " << geo_string(m[1]) << ";\n"
      << "Field[1].M22 = " << geo_string(m[2]) << ";\n"
      << "Field[1].M13 = \"0\"; Field[1].M23 = \"0\"; Field[1].M33 = \"1\";\n"
      << "Background Field = 1;\n"
      << "Mesh.MeshSizeFromPoints = 0;\nMesh.MeshSizeFromCurvature = 0;\nMesh.MeshSizeExtendFromBoundary = 0;\n"
      << "Mesh.Algorithm = 7;\nMesh.SmoothRatio = 0;\nMesh.AnisoMax = 1e6;\n";
  }
  run_in(dir, quote(gmsh) + " square.geo -2 -nt 1 -nopopup -format msh2 -o square.msh", dir + "/log.txt");
  r.seconds = seconds_since(t0);
  {
    // Gmsh's own wall time for meshing 1D + 2D (without reading the .geo or writing the mesh)
    const double a = sum_after(dir + "/log.txt", "Done meshing 1D (Wall", ' ');
    const double b = sum_after(dir + "/log.txt", "Done meshing 2D (Wall", ' ');
    r.own_seconds = (a >= 0 && b >= 0) ? a + b : -1;
  }
  read_gmsh_msh2(dir + "/square.msh", r.pts, r.tris);
  compact(r.pts, r.tris);
  return r;
}

// Runs a peer at the example's metric, or aimed at its vertex count: the metric is scaled by
// s0 = target / (integral estimate), then corrected by target / (vertices obtained) until within 2%
// (at most 4 runs). The row's time is the last run's; the calibration runs are reported in a note.
template <typename RunOnce>
static Row run_peer(const std::string& method, const Example& ex, const Metric& metric, const std::string& dir,
                    const char* own_time_what, RunOnce run_once)
{
  Row r;
  r.method = method;
  try {
    double s = ex.scale;
    if(ex.target > 0) {
      lint::Triangle_mesh_2 coarse;
      lint::build_mesh_from_polygon(square_loops(metric), CGAL::LCT::Uniform_metric_field<2>(Eigen::Matrix2d::Identity() * 1e-12),
                                    1., coarse);
      s = ex.scale * double(ex.target) / lint::estimate_vertex_count(coarse, metric, 1.);
    }
    Peer_mesh m;
    double total = 0;
    int runs = 0;
    std::ostringstream cal;
    for(;;) {
      std::cerr << "  " << method << ": run " << runs + 1 << " at metric scale " << s << " ... " << std::flush;
      m = run_once(s, dir + "/run" + std::to_string(runs + 1));
      ++runs;
      total += m.seconds;
      std::cerr << m.pts.size() << " vertices, " << m.seconds << " s\n";
      cal << (runs > 1 ? ", " : "") << "scale " << std::setprecision(5) << s << " -> " << m.pts.size();
      if(ex.target == 0) break;
      const double err = (double(m.pts.size()) - double(ex.target)) / double(ex.target);
      if(std::abs(err) <= 0.02 || runs == 4) break;
      s *= double(ex.target) / double(m.pts.size());
    }
    r.seconds = m.seconds;
    evaluate(r, m.pts, m.tris, metric);
    if(m.own_seconds >= 0) {
      std::ostringstream os;
      os << "meshing time the peer reports itself (" << own_time_what << "): " << std::setprecision(3) << m.own_seconds
         << " s of the " << m.seconds << " s";
      r.notes.push_back(os.str());
    }
    if(ex.target > 0) {
      std::ostringstream os;
      os << "aimed at " << ex.target << " vertices by scaling the metric: " << runs << " run(s) (" << cal.str()
         << "), all runs " << std::setprecision(3) << total << " s; row = last run";
      r.notes.push_back(os.str());
    }
  } catch(const std::exception& e) {
    r.why = std::string("failed: ") + e.what();
  }
  return r;
}

// ============================================================================ printing


static std::string ratio(double a, double b, int prec = 2)
{
  if(!(b != 0) || !std::isfinite(a / b)) return "-";
  return fmt(a / b, prec);
}

static void print_table(const Example& ex, const std::vector<Row>& rows)
{
  std::ostream& os = std::cout;
  os << "\n=== " << ex.title << "\n";
  os << std::left << std::setw(28) << "method" << std::right << std::setw(9) << "vertices" << std::setw(10) << "seconds"
     << std::setw(8) << "xi_min" << std::setw(8) << "xi_avg" << std::setw(8) << "th_min" << std::setw(8) << "th_avg"
     << std::setw(8) << "%<30" << std::setw(7) << "r6" << std::setw(11) << "ODT_err" << "\n";
  for(const Row& r : rows) {
    os << std::left << std::setw(28) << r.method << std::right;
    if(!r.ok) { os << "  " << r.why << "\n"; continue; }
    const bool timed = r.method != "BAMG file (as is)";
    os << std::setw(9) << r.q.vertices << std::setw(10) << (timed ? fmt(r.seconds, 3) : std::string("-"))
       << std::setw(8) << fmt(r.q.xi.min, 3) << std::setw(8) << fmt(r.q.xi.avg, 3) << std::setw(8)
       << fmt(r.q.theta.min, 1) << std::setw(8) << fmt(r.q.theta.avg, 1) << std::setw(8)
       << fmt(r.q.percent_theta_below_30, 2) << std::setw(7) << fmt(r.q.r6, 3) << std::setw(11)
       << (r.q.has_odt_error ? sci(r.q.odt_error) : std::string("-")) << "\n";
  }
  // ratios of our from-boundary row to each peer row
  const Row& o = rows.front();
  bool header = false;
  for(std::size_t i = 1; i < rows.size(); ++i) {
    const Row& p = rows[i];
    if(!o.ok || !p.ok || p.method.rfind("BAMG file", 0) == 0) continue;
    if(!header) {
      os << std::left << std::setw(28) << "  ratios ours/peer:" << std::right << std::setw(9) << "vertices" << std::setw(10) << "time" << std::setw(8) << "xi_min"
         << std::setw(8) << "xi_avg" << std::setw(8) << "th_min" << std::setw(8) << "th_avg" << std::setw(8) << ""
         << std::setw(7) << "r6" << std::setw(11) << "ODT_err" << "\n";
      header = true;
    }
    os << std::left << std::setw(28) << ("  vs " + p.method) << std::right << std::setw(9)
       << ratio(double(o.q.vertices), double(p.q.vertices)) << std::setw(10) << ratio(o.seconds, p.seconds, 3)
       << std::setw(8) << ratio(o.q.xi.min, p.q.xi.min) << std::setw(8) << ratio(o.q.xi.avg, p.q.xi.avg) << std::setw(8)
       << ratio(o.q.theta.min, p.q.theta.min) << std::setw(8) << ratio(o.q.theta.avg, p.q.theta.avg) << std::setw(8) << ""
       << std::setw(7) << ratio(o.q.r6, p.q.r6) << std::setw(11)
       << (o.q.has_odt_error ? ratio(o.q.odt_error, p.q.odt_error) : std::string("-")) << "\n";
  }
  // the relaxation row against the file it started from
  for(std::size_t i = 1; i + 1 < rows.size(); ++i)
    if(rows[i].method == "BAMG file (as is)" && rows[i + 1].ok && rows[i].ok) {
      const Row &a = rows[i + 1], &b = rows[i];
      os << std::left << std::setw(28) << "  relaxed / as is" << std::right << std::setw(9) << ratio(double(a.q.vertices), double(b.q.vertices))
         << std::setw(10) << "-" << std::setw(8) << ratio(a.q.xi.min, b.q.xi.min) << std::setw(8)
         << ratio(a.q.xi.avg, b.q.xi.avg) << std::setw(8) << ratio(a.q.theta.min, b.q.theta.min) << std::setw(8)
         << ratio(a.q.theta.avg, b.q.theta.avg) << std::setw(8) << "" << std::setw(7) << ratio(a.q.r6, b.q.r6)
         << std::setw(11) << (a.q.has_odt_error ? ratio(a.q.odt_error, b.q.odt_error) : std::string("-")) << "\n";
    }
  for(const Row& r : rows)
    for(const std::string& n : r.notes) os << "  [" << r.method << "] " << n << "\n";
}

// ============================================================================ main

static void usage(std::ostream& os)
{
  os << "usage: bench_lct_2 [--example ex1|ex2a|ex3|ex4|all] [--no-peers] [--keep-temp]\n"
        "                   [--ffbamg PATH] [--gmsh PATH] [--data-dir DIR]\n"
        "Times the LCT pipeline (from the square's boundary, one thread) on the paper's 2D Examples I-IV\n"
        "and compares it with BAMG run inside the benchmark (ffbamg, 3 adaptation passes; Gmsh's\n"
        "Mesh.Algorithm = 7). Prints figures, never pass/fail. Progress on stderr.\n"
        "  --data-dir DIR  the data directory (holds 2d/ex2a_bamg_1284.mesh); default: the build's\n"
        "                  LCT_DATA_DIR, else ../../../data from this source file\n";
}

int main(int argc, char** argv)
{
  std::string which = "all", ffbamg_name = "ffbamg", gmsh_name = "gmsh", data_dir = LCT_DATA_DIR;
  bool peers = true, keep = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << "bench_lct_2: " << a << " needs a value\n"; std::exit(2); }
      return argv[++i];
    };
    if(a == "--example") which = value();
    else if(a == "--no-peers") peers = false;
    else if(a == "--keep-temp") keep = true;
    else if(a == "--ffbamg") ffbamg_name = value();
    else if(a == "--gmsh") gmsh_name = value();
    else if(a == "--data-dir") data_dir = value();
    else if(a == "-h" || a == "--help") { usage(std::cout); return 0; }
    else { std::cerr << "bench_lct_2: unknown option '" << a << "'\n"; usage(std::cerr); return 2; }
  }
  std::vector<Example> examples;
  for(const Example& e : all_examples())
    if(which == "all" || which == e.name) examples.push_back(e);
  if(examples.empty()) { std::cerr << "bench_lct_2: unknown example '" << which << "' (ex1 ex2a ex3 ex4 all)\n"; return 2; }
  if(data_dir.empty()) {
    const fs::path src(__FILE__);
    if(src.is_absolute()) data_dir = (src.parent_path() / "../../../data").lexically_normal().string();
  }

  const std::string ffbamg = peers ? find_program(ffbamg_name) : std::string();
  const std::string gmsh = peers ? find_program(gmsh_name) : std::string();
  std::string tmp;
  if(peers) {
    std::string t = (fs::temp_directory_path() / "bench_lct_2.XXXXXX").string();
    if(!mkdtemp(&t[0])) { std::perror("bench_lct_2: mkdtemp"); return 1; }
    tmp = t;
  }

  std::cout << "bench_lct_2: LCT 2D pipeline vs BAMG (Fu et al. 2014, Section 4.1); CGAL " << CGAL_VERSION_STR
            << ", one thread, wall-clock seconds (std::chrono::steady_clock)\n";
  std::cout << "machine: " << cpu_model() << ", " << std::thread::hardware_concurrency() << " hardware threads\n";
  if(peers) {
    std::string fv, gv;
    if(!ffbamg.empty()) {
      fv = first_line_of(tmp, "dpkg-query -W -f '${Version}' freefem++");
      fv = fv.empty() ? std::string() : " (Debian freefem++ " + fv + ")";
    }
    if(!gmsh.empty()) {
      gv = first_line_of(tmp, quote(gmsh) + " --version");
      gv = gv.empty() ? std::string() : " (" + gv + ")";
    }
    std::cout << "peers: ffbamg " << (ffbamg.empty() ? std::string("not found") : ffbamg + fv) << ", gmsh "
              << (gmsh.empty() ? std::string("not found") : gmsh + gv) << "; temporary files in " << tmp
              << (keep ? " (kept)" : " (removed at exit)") << "\n";
  } else {
    std::cout << "peers: disabled (--no-peers)\n";
  }

  for(const Example& ex : examples) {
    std::cerr << "[" << ex.name << "] " << ex.title << "\n";
    const Metric metric = CGAL::LCT::paper::named_metric_2(ex.name, ex.scale);
    std::vector<Row> rows;
    std::cerr << "  LCT (ours) ... " << std::flush;
    rows.push_back(run_ours(ex, metric));
    std::cerr << (rows.back().ok ? std::to_string(rows.back().q.vertices) + " vertices, " + fmt(rows.back().seconds, 3) + " s"
                                 : rows.back().why) << "\n";
    if(peers) {
      const std::string dir = tmp + "/" + ex.name;
      if(ffbamg.empty()) {
        Row r; r.method = "ffbamg (3 passes)"; r.why = "skipped: ffbamg not found"; rows.push_back(r);
      } else {
        rows.push_back(run_peer("ffbamg (3 passes)", ex, metric, dir + "/ffbamg", "sum of its 'Cpu time for meshing'", [&](double s, const std::string& d) {
          return run_ffbamg(ffbamg, CGAL::LCT::paper::named_metric_2(ex.name, s), d);
        }));
      }
      if(gmsh.empty()) {
        Row r; r.method = "gmsh BAMG (Algorithm 7)"; r.why = "skipped: gmsh not found"; rows.push_back(r);
      } else {
        rows.push_back(run_peer("gmsh BAMG (Algorithm 7)", ex, metric, dir + "/gmsh", "its 'Done meshing 1D/2D' wall times", [&](double s, const std::string& d) {
          return run_gmsh(gmsh, ex.name, s, CGAL::LCT::paper::named_metric_2(ex.name, s), d);
        }));
      }
    }
    if(ex.name == "ex2a") {
      const std::string f = data_dir + "/2d/ex2a_bamg_1284.mesh";
      std::cerr << "  relaxing " << f << " ... " << std::flush;
      Row as_is;
      if(!fs::exists(f)) {
        as_is.method = "BAMG file (as is)";
        as_is.why = "skipped: " + f + " not found (--data-dir)";
        Row r; r.method = "BAMG file + LCT relax"; r.why = as_is.why;
        rows.push_back(as_is); rows.push_back(r);
      } else {
        Row r = run_relax_file(f, metric, &as_is);
        rows.push_back(as_is);
        rows.push_back(r);
      }
      std::cerr << (rows.back().ok ? fmt(rows.back().seconds, 3) + " s" : rows.back().why) << "\n";
    }
    print_table(ex, rows);
    std::cout.flush();
  }
  if(peers && !keep) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
  return 0;
}
