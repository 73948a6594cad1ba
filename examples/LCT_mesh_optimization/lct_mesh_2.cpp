// lct_mesh_2: anisotropic 2D meshing by locally convex triangulation, from the command line.
// With no argument it runs the paper's Example I and writes lct_ex1.mesh, lct_ex1.svg, lct_ex1.json.
// Exit codes: 0 success, 1 internal failure, 2 bad input (the message names the problem).

#include "lct_tool_arguments.h"
#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/LCT/version.h>
#include <CGAL/version.h>
#include <CGAL/LCT/Paper_metric_fields_2.h>
#include <CGAL/LCT/Interpolated_metric_field_2.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/IO/Gmsh.h>
#include <CGAL/LCT/IO/SVG.h>
#include <CGAL/LCT/IO/VTU.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace lct = CGAL::LCT::parameters;
using CGAL::LCT::Invalid_input_error;
typedef Eigen::Vector2d P2;

static void usage(std::ostream& os)
{
  os << "usage: lct_mesh_2 [options]\n"
        "  domain:  --box XMIN,XMAX,YMIN,YMAX | --domain FILE.mesh (boundary = its Edges, holes allowed)\n"
        "           | --initial FILE.mesh (start from this triangulation)\n"
        "           | --evaluate FILE.mesh (only report the quality of this mesh under the metric)\n"
        "  metric:  --metric NAME (ex1 ex2a ex2b ex3 ex4 uniform) [--metric-scale S]\n"
        "           | --metric-tensor M11,M12,M22 (a constant SPD tensor, box [0,1]^2) [--metric-scale S]\n"
        "           | --metric-sol F.sol --metric-mesh F.mesh [--metric-scale S]\n"
        "  --no-refine             pure relaxation, vertex count kept\n"
        "  --vertices N            scale the metric to get about N vertices\n"
        "  --target-edge-length L  target metric edge length (default 1)\n"
        "  --edge-length-ratio B   split above B*L, collapse below L/B (default 1.3; the paper: 1.5)\n"
        "  --quality-guard Q       smallest xi a move may create (default 0.3, 0 = plain energy descent)\n"
        "  --iterations K          maximum outer iterations\n"
        "  --time-limit S          seconds\n"
        "  --threads N             1 (default): sequential; N >= 2 (0: every core): the parallel schedule,\n"
        "                          the same mesh for any N\n"
        "  --convergence C         relaxation stops when the largest metric moves average below C (default 0.02)\n"
        "  --valence-flip-tolerance T  energy cost allowed to valence flips (default 1, negative: none)\n"
        "  --min-quality-target Q  final worst-element pass below this xi (default 0.7, 0: none)\n"
        "  -o OUT.mesh  --svg OUT.svg  --png OUT.png  --vtu OUT.vtu  --report OUT.json\n"
        "  FILE.mesh, F.mesh, OUT.mesh: Medit .mesh, or Gmsh .msh (MSH 4.1 or 2.2 read, 4.1 written)\n"
        "  --quiet                 no progress output\n"
        "  --version               print the version and exit\n"
        "With no argument: Example I (--metric ex1 --metric-scale 5.9 on [-5.5,5.5]^2), writing\n"
        "lct_ex1.mesh, lct_ex1.svg and lct_ex1.json.\n";
}

struct Progress
{
  bool quiet = false;
  // the vertex count the metric asks for (0: unknown), filled once the domain is known: what
  // remains of the refinement
  std::shared_ptr<double> expected = std::make_shared<double>(0.);
  void after_iteration(const CGAL::LCT::Iteration_info& i) const
  {
    if(quiet) return;
    std::cerr << "  iteration " << i.iteration << ": " << i.vertices << " vertices";
    if(*expected > 0) std::cerr << " (of about " << std::llround(*expected) << ")";
    std::cerr << ", " << i.triangles
              << " triangles, +" << i.splits << " splits, -" << i.collapses << " collapses, " << i.flips
              << " flips, " << i.moves << " moves, energy " << i.energy << ", " << i.seconds << " s"
              << lct_tool::time_left(i.seconds_left) << "\n";
  }
};

static std::vector<double> parse_list(const std::string& s, std::size_t n, const std::string& opt)
{
  std::vector<double> r;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, ',')) r.push_back(lct_tool::parse_number(item, opt));
  if(r.size() != n) throw Invalid_input_error(opt + " expects " + std::to_string(n) + " comma-separated numbers");
  return r;
}

using lct_tool::parse_number;

// boundary loops from the Edges of a Medit mesh: every vertex must have exactly two edges
static std::vector<std::vector<P2>> loops_from_edges(const CGAL::LCT::IO::Medit_mesh& m, const std::string& file)
{
  if(m.edges.empty()) throw CGAL::LCT::File_format_error(file, 0, "no Edges section: the domain boundary is missing");
  std::map<int, std::vector<int>> adj;
  for(const auto& e : m.edges) {
    if(e[0] == e[1]) throw CGAL::LCT::File_format_error(file, 0, "edge with identical end points " + std::to_string(e[0] + 1));
    adj[e[0]].push_back(e[1]);
    adj[e[1]].push_back(e[0]);
  }
  for(const auto& kv : adj)
    if(kv.second.size() != 2)
      throw CGAL::LCT::File_format_error(file, 0, "open or branching boundary: vertex " + std::to_string(kv.first + 1) +
                                                    " has " + std::to_string(kv.second.size()) + " boundary edges (2 expected)");
  std::vector<std::vector<P2>> loops;
  std::map<int, bool> seen;
  for(const auto& kv : adj) {
    if(seen[kv.first]) continue;
    std::vector<P2> loop;
    int prev = -1, cur = kv.first;
    while(!seen[cur]) {
      seen[cur] = true;
      loop.emplace_back(m.vertices[cur][0], m.vertices[cur][1]);
      const auto& nb = adj[cur];
      const int nxt = nb[0] != prev ? nb[0] : nb[1];
      prev = cur;
      cur = nxt;
    }
    loops.push_back(loop);
  }
  // the loop with the largest bounding box first (outer boundary)
  std::sort(loops.begin(), loops.end(), [](const std::vector<P2>& a, const std::vector<P2>& b) {
    return std::abs(CGAL::LCT::internal::loop_area(a)) > std::abs(CGAL::LCT::internal::loop_area(b));
  });
  return loops;
}

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  const bool defaults = args.empty();
  std::string metric_name = "ex1", metric_tensor, sol_file, sol_mesh, domain_file, initial_file, out_mesh, svg, png, vtu, report;
  double scale = 1.;
  bool metric_named = false, scale_given = false, refine = true, quiet = false, have_box = false, evaluate_only = false;
  std::size_t vertices = 0;
  double L = 1., beta = 1.3, guard = 0.3, time_limit = 0., convergence = 0.02, valence_tol = 1., min_quality = 0.7;
  int iterations = 0, threads = 1;
  std::vector<double> box;
  try {
    for(std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= args.size()) throw Invalid_input_error("option " + a + " needs a value");
        return args[++i];
      };
      if(a == "-h" || a == "--help") { usage(std::cout); return 0; }
      else if(a == "--version") {
        std::cout << "lct_mesh_2 (LCT_mesh_optimization) " CGAL_LCT_VERSION ", CGAL " CGAL_VERSION_STR "\n";
        return 0;
      }
      else if(a == "--box") { box = parse_list(value(), 4, a); have_box = true; }
      else if(a == "--domain") domain_file = value();
      else if(a == "--initial") initial_file = value();
      else if(a == "--evaluate") { initial_file = value(); evaluate_only = true; }
      else if(a == "--metric") { metric_name = value(); metric_named = true; }
      else if(a == "--metric-tensor") metric_tensor = value();
      else if(a == "--metric-scale") { scale = parse_number(value(), a); scale_given = true; }
      else if(a == "--metric-sol") sol_file = value();
      else if(a == "--metric-mesh") sol_mesh = value();
      else if(a == "--no-refine") refine = false;
      else if(a == "--vertices") {
        vertices = std::size_t(lct_tool::parse_count(value(), a, 3));
      }
      else if(a == "--target-edge-length") L = parse_number(value(), a);
      else if(a == "--edge-length-ratio") beta = parse_number(value(), a);
      else if(a == "--quality-guard") guard = parse_number(value(), a);
      else if(a == "--iterations") {
        iterations = int(lct_tool::parse_count(value(), a, 0, 2147483647));
      }
      else if(a == "--time-limit") time_limit = parse_number(value(), a);
      else if(a == "--threads") threads = int(lct_tool::parse_count(value(), a, 0, 1024));
      else if(a == "--convergence") convergence = parse_number(value(), a);
      else if(a == "--valence-flip-tolerance") valence_tol = parse_number(value(), a);
      else if(a == "--min-quality-target") min_quality = parse_number(value(), a);
      else if(a == "-o") out_mesh = value();
      else if(a == "--svg") svg = value();
      else if(a == "--png") png = value();
      else if(a == "--vtu") vtu = value();
      else if(a == "--report") report = value();
      else if(a == "--quiet") quiet = true;
      else throw Invalid_input_error("unknown option '" + a + "' (see --help)");
    }
    if(defaults) {
      metric_name = "ex1"; scale = 5.9; scale_given = true;
      out_mesh = "lct_ex1.mesh"; svg = "lct_ex1.svg"; report = "lct_ex1.json";
      std::cerr << "lct_mesh_2: no arguments, running Example I (--metric ex1 --metric-scale 5.9)\n";
    }
    if(!sol_file.empty() != !sol_mesh.empty())
      throw Invalid_input_error("--metric-sol and --metric-mesh must be given together");
    if(int(metric_named) + int(!metric_tensor.empty()) + int(!sol_file.empty()) > 1)
      throw Invalid_input_error("give one of --metric, --metric-tensor and --metric-sol/--metric-mesh");
    if(int(!domain_file.empty()) + int(!initial_file.empty()) + int(have_box) > 1)
      throw Invalid_input_error("give only one of --box, --domain and --initial");
    if(vertices > 0 && !refine) throw Invalid_input_error("--vertices cannot be combined with --no-refine");
    if(vertices > 0 && scale_given) throw Invalid_input_error("--vertices and --metric-scale are exclusive");
    if(!(scale > 0)) throw Invalid_input_error("--metric-scale must be positive");

    // metric
    CGAL::LCT::paper::Any_metric_field_2 metric;
    if(!sol_file.empty()) {
      auto bg = std::make_shared<CGAL::LCT::Interpolated_metric_field_2>(
        CGAL::LCT::Interpolated_metric_field_2::from_medit(CGAL::LCT::IO::read_mesh_file(sol_mesh), sol_mesh, sol_file));
      metric.metric = [bg, scale](const P2& p) { return Eigen::Matrix2d(scale * (*bg)(p)); };
      const auto bb = bg->bounding_box();
      metric.xmin = bb[0]; metric.xmax = bb[1]; metric.ymin = bb[2]; metric.ymax = bb[3];
    } else if(!metric_tensor.empty()) {
      const std::vector<double> c = parse_list(metric_tensor, 3, "--metric-tensor");
      Eigen::Matrix2d M;
      M << c[0], c[1], c[1], c[2];
      const CGAL::LCT::Uniform_metric_field<2> constant(Eigen::Matrix2d(scale * M)); // throws if not SPD
      metric.metric = [constant](const P2& p) { return constant(p); };
      metric.xmin = metric.ymin = 0; metric.xmax = metric.ymax = 1;
    } else {
      metric = CGAL::LCT::paper::named_metric_2(metric_name, scale);
    }
    // domain
    std::vector<P2> pts;
    std::vector<std::array<int, 3>> tris;
    Progress progress{quiet};
    auto np = lct::target_edge_length(L).edge_length_ratio(beta).relaxation_only(!refine).quality_guard(guard)
                .maximum_running_time(time_limit).number_of_iterations(std::size_t(iterations))
                .number_of_vertices(vertices).convergence(convergence).valence_flip_tolerance(valence_tol)
                .min_quality_target(min_quality).number_of_threads(threads).visitor(progress);
    const auto t0 = std::chrono::steady_clock::now();
    CGAL::Mesh_optimization_return_code rc;
    if(!initial_file.empty()) {
      const auto m = CGAL::LCT::IO::read_mesh_file(initial_file);
      if(m.dimension != 2) throw CGAL::LCT::File_format_error(initial_file, 0, "not a 2D mesh (Dimension 2 expected)");
      if(m.triangles.empty()) throw CGAL::LCT::File_format_error(initial_file, 0, "no Triangles: --initial needs a triangulation");
      for(const auto& p : m.vertices) pts.emplace_back(p[0], p[1]);
      tris = m.triangles;
      std::vector<std::array<int, 2>> cons;
      for(std::size_t k = 0; k < m.edges.size(); ++k) cons.push_back(m.edges[k]);
      if(!quiet) std::cerr << "lct_mesh_2: relaxing " << initial_file << " (" << pts.size() << " vertices, "
                           << tris.size() << " triangles)" << (refine ? "" : ", vertex count kept") << "\n";
      try {
        if(evaluate_only) {
          // quality of the given mesh as it is (for comparisons with other meshers)
          for(const auto& t : tris)
            for(int k = 0; k < 3; ++k)
              if(t[k] < 0 || t[k] >= int(pts.size())) throw Invalid_input_error("triangle vertex index out of range");
          for(auto& t : tris)
            if(CGAL::LCT::internal::signed_volume<2>({{pts[t[0]], pts[t[1]], pts[t[2]]}}) < 0) std::swap(t[1], t[2]);
          rc = CGAL::MESH_OPTIMIZATION_UNKNOWN_ERROR;
        } else
        rc = CGAL::LCT::optimize_triangle_mesh_2(pts, tris, cons, metric, np, m.corners);
      } catch(const CGAL::LCT::File_format_error&) { throw; }
      catch(const Invalid_input_error& e) { throw Invalid_input_error(initial_file + ": " + e.what()); }
    } else {
      std::vector<std::vector<P2>> loops;
      if(!domain_file.empty()) {
        loops = loops_from_edges(CGAL::LCT::IO::read_mesh_file(domain_file), domain_file);
      } else {
        if(!have_box) box = {metric.xmin, metric.xmax, metric.ymin, metric.ymax};
        if(!(box[1] > box[0]) || !(box[3] > box[2]))
          throw Invalid_input_error("--box: empty or zero-area box (need XMIN < XMAX and YMIN < YMAX)");
        loops = {{P2(box[0], box[2]), P2(box[1], box[2]), P2(box[1], box[3]), P2(box[0], box[3])}};
      }
      if(!quiet && refine) {
        // the vertex count to expect: the target, or the metric's integral over the domain (as for
        // --vertices); an invalid domain is left to mesh_polygon_2's own error
        try {
          if(vertices > 0) *progress.expected = double(vertices);
          else *progress.expected = CGAL::LCT::internal::estimate_polygon_vertex_count(loops, metric, L, 20000);
        } catch(const std::exception&) { *progress.expected = 0; }
      }
      if(!quiet) {
        std::cerr << "lct_mesh_2: meshing from the boundary (" << loops.size() << " loop(s))";
        if(*progress.expected > 0) std::cerr << ", about " << std::llround(*progress.expected) << " vertices expected";
        std::cerr << "\n";
      }
      rc = CGAL::LCT::mesh_polygon_2(loops, metric, pts, tris, np);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // report
    const auto q = CGAL::LCT::compute_quality_report_2(pts, tris, metric, metric.function, threads);
    std::cerr << "lct_mesh_2: " << q.vertices << " vertices, " << q.triangles << " triangles in " << seconds
              << " s (return code " << int(rc) << ")\n"
              << "  xi    min/avg/dev " << q.xi.min << " / " << q.xi.avg << " / " << q.xi.dev << "\n"
              << "  theta min/avg/dev " << q.theta.min << " / " << q.theta.avg << " / " << q.theta.dev << " deg, "
              << q.percent_theta_below_30 << "% below 30 deg\n"
              << "  chi   min/avg/dev " << q.chi.min << " / " << q.chi.avg << " / " << q.chi.dev << "\n"
              << "  r6 " << q.r6 << ", E_LCT " << q.lct_energy;
    if(q.has_odt_error) std::cerr << ", ODT error " << q.odt_error << ", E_max " << q.odt_error_max;
    std::cerr << "\n";
    if(!tris.empty()) {
      // where the worst elements sit
      std::vector<std::size_t> order(tris.size());
      for(std::size_t k = 0; k < order.size(); ++k) order[k] = k;
      const std::size_t nw = std::min<std::size_t>(5, order.size());
      std::partial_sort(order.begin(), order.begin() + nw, order.end(),
                        [&](std::size_t x, std::size_t y) { return q.triangle_xi[x] < q.triangle_xi[y]; });
      std::cerr << "  worst triangles (xi, theta, centroid):";
      for(std::size_t k = 0; k < nw; ++k) {
        const auto& t = tris[order[k]];
        const P2 c = (pts[t[0]] + pts[t[1]] + pts[t[2]]) / 3.;
        std::cerr << " [" << q.triangle_xi[order[k]] << ", " << q.triangle_theta[order[k]] << ", (" << c[0] << ", " << c[1] << ")]";
      }
      std::cerr << "\n";
    }
    if(!report.empty()) {
      std::ofstream os(report);
      if(!os) throw CGAL::LCT::File_format_error(report, 0, "cannot open for writing");
      std::string j = q.to_json();
      j.insert(j.rfind("\n}"), ",\n  \"seconds\": " + std::to_string(seconds) + ",\n  \"return_code\": " + std::to_string(int(rc)));
      os << j;
    }
    if(!out_mesh.empty()) {
      CGAL::LCT::IO::Medit_mesh m;
      m.dimension = 2;
      for(const auto& p : pts) { m.vertices.push_back({{p[0], p[1], 0.}}); m.vertex_refs.push_back(0); }
      m.triangles = tris;
      m.triangle_refs.assign(tris.size(), 0);
      // boundary edges
      std::map<std::pair<int, int>, int> cnt;
      for(const auto& t : tris)
        for(int k = 0; k < 3; ++k) cnt[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}]++;
      for(const auto& kv : cnt)
        if(kv.second == 1) { m.edges.push_back({{kv.first.first, kv.first.second}}); m.edge_refs.push_back(1); }
      CGAL::LCT::IO::write_mesh_file(out_mesh, m);
    }
    if(!svg.empty() || !png.empty()) {
      std::vector<std::array<double, 2>> p2;
      for(const auto& p : pts) p2.push_back({{p[0], p[1]}});
      CGAL::LCT::IO::Svg_options so;
      std::ostringstream title;
      title.precision(3);
      title << q.vertices << " vertices, xi " << q.xi.min << "/" << q.xi.avg << ", theta " << q.theta.min << "/"
            << q.theta.avg << " deg, r6 " << q.r6;
      so.title = title.str();
      const std::string s = svg.empty() ? png + ".svg" : svg;
      CGAL::LCT::IO::write_svg_chi(s, p2, tris, q.triangle_chi, so);
      if(!png.empty() && !CGAL::LCT::IO::svg_to_png(s, png))
        std::cerr << "lct_mesh_2: warning: no SVG rasteriser (rsvg-convert or convert) found, " << png << " not written\n";
    }
    if(!vtu.empty()) {
      std::vector<std::array<double, 3>> p3;
      for(const auto& p : pts) p3.push_back({{p[0], p[1], 0.}});
      std::vector<std::vector<int>> cells;
      for(const auto& t : tris) cells.push_back({t[0], t[1], t[2]});
      CGAL::LCT::IO::write_vtu(vtu, p3, cells, {{"xi", q.triangle_xi}, {"theta", q.triangle_theta}, {"chi", q.triangle_chi}});
    }
    return 0;
  } catch(const Invalid_input_error& e) {
    std::cerr << "lct_mesh_2: error: " << e.what() << "\n";
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "lct_mesh_2: internal error: " << e.what() << "\n";
    return 1;
  }
}
