// lct_remesh_surface: anisotropic surface remeshing by locally convex triangulation, from the
// command line, with the curvature metric of the reference surface.
// Exit codes: 0 success, 1 internal failure, 2 bad input (the message names the problem).

#include "lct_tool_arguments.h"
#include <CGAL/Polygon_mesh_processing/anisotropic_remeshing.h>
#include <CGAL/LCT/version.h>
#include <CGAL/version.h>
#include <CGAL/LCT/Curvature_metric_field_3.h>
#include <CGAL/LCT/Quality_report_surface.h>
#include <CGAL/LCT/IO/Surface_render.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/IO/Gmsh.h>
#include <CGAL/LCT/IO/Surface_mesh_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace lct = CGAL::LCT::parameters;
using CGAL::LCT::Invalid_input_error;

static void usage(std::ostream& os)
{
  os << "usage: lct_remesh_surface --reference FILE [options]\n"
        "  --reference FILE        reference surface (OFF, OBJ, PLY, STL, .mesh, Gmsh .msh triangles); its\n"
        "                          curvature tensors give the metric, every vertex is projected onto it\n"
        "  --initial FILE          start mesh (default: the reference, simplified with --vertices)\n"
        "  --vertices N            output vertex count: below the start mesh's count it is simplified to N\n"
        "                          first (CGAL edge collapse); above it, the metric is scaled to reach N\n"
        "  --target-edge-length L  target metric edge length (default 1)\n"
        "  --edge-length-ratio B   split above B*L, collapse below L/B (default 1.3; the paper: 1.5)\n"
        "  --no-refine             pure relaxation (no split/collapse/error control), vertex count kept\n"
        "  --feature-angle DEG     edges whose normals differ by at least DEG are features (default 60, 0: none)\n"
        "  --iterations K          maximum outer iterations\n"
        "  --time-limit S          seconds\n"
        "  --tolerance EPS         geometric tolerance relative to the bounding-box diagonal (default 1e-4,\n"
        "                          but 0 (none) with --vertices: the error control adds vertices)\n"
        "  --convergence C         relaxation stops when the largest metric moves average below C (default 0.02)\n"
        "  --quality-guard Q       smallest xi a move may create (default 0.3, 0 = plain energy descent)\n"
        "  --valence-flip-tolerance T  energy cost allowed to valence flips (default 1, negative: none)\n"
        "  --min-quality-target Q  final worst-element pass below this xi (default 0.7, 0: none)\n"
        "  --smoothing K           curvature tensor smoothing iterations (default 2)\n"
        "  -o OUT                  output (.off, .obj, .ply, .stl, or .mesh / Gmsh .msh with feature Edges)\n"
        "  --report OUT.json       quality report (metric space) with the Hausdorff distance\n"
        "  --metric-out OUT.sol    metric tensors at the output vertices (m11 m12 m22 m13 m23 m33)\n"
        "  --svg OUT.svg, --png OUT.png  picture of the result, triangles coloured by xi (blue 0 .. red 1),\n"
        "                          feature edges in magenta (PNG through rsvg-convert; the SVG is kept)\n"
        "  --view X,Y,Z            direction towards the camera of the picture (default 1,0.7,1.3)\n"
        "  --colour-by xi|distance the picture's colour: xi (default), or the distance to the reference\n"
        "                          (log10 of distance / bounding-box diagonal, red at D_H, blue 100x below)\n"
        "  --quiet                 no progress output\n"
        "  --version               print the version and exit\n";
}

struct Progress
{
  bool quiet = false;
  void after_iteration(const CGAL::LCT::Iteration_info& i) const
  {
    if(quiet) return;
    std::cerr << "  iteration " << i.iteration << ": " << i.vertices << " vertices, +" << i.splits << " splits, -"
              << i.collapses << " collapses, " << i.flips << " flips, " << i.moves << " moves, " << i.seconds << " s"
              << lct_tool::time_left(i.seconds_left) << "\n";
  }
};

static bool ends_with(const std::string& s, const std::string& e)
{
  if(s.size() < e.size()) return false;
  for(std::size_t i = 0; i < e.size(); ++i)
    if(std::tolower(s[s.size() - e.size() + i]) != e[i]) return false;
  return true;
}

int main(int argc, char** argv)
{
  std::string reference_file, initial_file, out_file, report_file, sol_file, svg_file, png_file;
  Eigen::Vector3d view(1.0, 0.7, 1.3);
  bool colour_by_distance = false;
  std::size_t vertices = 0;
  double L = 1., beta = 1.3, angle = 60., tol = -1., time_limit = 0.;
  double convergence = 0.02, guard = 0.3, valence_tol = 1.0, min_q = 0.7;
  int iterations = 0, smoothing = 2;
  bool refine = true, quiet = false;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if(i + 1 >= argc) throw Invalid_input_error("option " + a + " needs a value");
        return argv[++i];
      };
      auto number = [&](const std::string& s) { return lct_tool::parse_number(s, a); };
      if(a == "--reference") reference_file = next();
      else if(a == "--initial") initial_file = next();
      else if(a == "--vertices") vertices = std::size_t(lct_tool::parse_count(next(), a, 4));
      else if(a == "--target-edge-length") L = number(next());
      else if(a == "--edge-length-ratio") beta = number(next());
      else if(a == "--no-refine") refine = false;
      else if(a == "--feature-angle") {
        angle = number(next());
        if(!(angle >= 0 && angle <= 180)) throw Invalid_input_error("--feature-angle must be in [0, 180] degrees");
      }
      else if(a == "--iterations") iterations = int(lct_tool::parse_count(next(), a, 0, 2147483647));
      else if(a == "--time-limit") time_limit = number(next());
      else if(a == "--convergence") convergence = number(next());
      else if(a == "--quality-guard") guard = number(next());
      else if(a == "--valence-flip-tolerance") valence_tol = number(next());
      else if(a == "--min-quality-target") min_q = number(next());
      else if(a == "--tolerance") {
        tol = number(next());
        if(!(tol >= 0)) throw Invalid_input_error("--tolerance must be >= 0");
      }
      else if(a == "--smoothing") smoothing = int(lct_tool::parse_count(next(), a, 0, 1000));
      else if(a == "-o") out_file = next();
      else if(a == "--report") report_file = next();
      else if(a == "--metric-out") sol_file = next();
      else if(a == "--svg") svg_file = next();
      else if(a == "--png") png_file = next();
      else if(a == "--colour-by") {
        const std::string c = next();
        if(c == "distance") colour_by_distance = true;
        else if(c == "xi") colour_by_distance = false;
        else throw Invalid_input_error("--colour-by expects xi or distance, got '" + c + "'");
      }
      else if(a == "--view") {
        const std::string v = next();
        std::size_t c1 = v.find(','), c2 = c1 == std::string::npos ? c1 : v.find(',', c1 + 1);
        if(c2 == std::string::npos) throw Invalid_input_error("--view needs X,Y,Z");
        view = Eigen::Vector3d(number(v.substr(0, c1)), number(v.substr(c1 + 1, c2 - c1 - 1)), number(v.substr(c2 + 1)));
        if(!(view.norm() > 0)) throw Invalid_input_error("--view: a zero direction");
      }
      else if(a == "--quiet") quiet = true;
      else if(a == "-h" || a == "--help") { usage(std::cout); return 0; }
      else if(a == "--version") {
        std::cout << "lct_remesh_surface (LCT_mesh_optimization) " CGAL_LCT_VERSION ", CGAL " CGAL_VERSION_STR "\n";
        return 0;
      }
      else throw Invalid_input_error("unknown option " + a);
    }
    if(reference_file.empty()) { usage(std::cerr); throw Invalid_input_error("--reference FILE is required"); }

    Mesh reference, mesh;
    CGAL::LCT::IO::read_triangle_surface(reference_file, reference);
    if(!initial_file.empty()) CGAL::LCT::IO::read_triangle_surface(initial_file, mesh);
    else mesh = reference;
    if(!quiet) std::cerr << "reference " << reference_file << ": " << reference.number_of_vertices() << " vertices; start mesh "
                         << mesh.number_of_vertices() << " vertices\n";
    CGAL::Real_timer timer;
    timer.start();
    const CGAL::LCT::Curvature_metric_field_3 metric(reference, smoothing);
    const double t_metric = timer.time();
    auto ecm = mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
    CGAL::LCT::IO::mark_feature_edges(mesh, ecm, angle);
    std::size_t n_features_in = 0;
    for(auto e : mesh.edges()) if(ecm[e]) ++n_features_in;
    Progress progress;
    progress.quiet = quiet;
    const auto rc = PMP::anisotropic_remeshing(
      faces(mesh), metric, mesh,
      lct::number_of_vertices(vertices).relaxation_only(!refine).target_edge_length(L).edge_length_ratio(beta)
        .geometric_tolerance(tol >= 0 ? tol : (vertices > 0 ? 0. : 1e-4)).number_of_iterations(iterations).maximum_running_time(time_limit)
        .convergence(convergence).quality_guard(guard).valence_flip_tolerance(valence_tol).min_quality_target(min_q)
        .edge_is_constrained_map(ecm).visitor(progress));
    const double seconds = timer.time();
    std::size_t n_features_out = 0;
    for(auto e : mesh.edges()) if(ecm[e]) ++n_features_out;

    std::vector<Eigen::Vector3d> p;
    std::vector<std::array<int, 3>> f;
    CGAL::LCT::Curvature_metric_field_3::to_arrays(mesh, p, f);
    const CGAL::LCT::Quality_report_surface r =
      CGAL::LCT::compute_quality_report_surface(p, f, metric, &metric.reference());
    std::cout << "lct_remesh_surface: " << r.vertices << " vertices, " << r.triangles << " triangles in " << seconds
              << " s (metric " << t_metric << " s; return code " << int(rc) << ")\n"
              << "  xi    min/avg/dev " << r.xi.min << " / " << r.xi.avg << " / " << r.xi.dev << "\n"
              << "  theta min/avg/dev " << r.theta.min << " / " << r.theta.avg << " / " << r.theta.dev << " deg, "
              << r.percent_theta_below_30 << "% below 30 deg\n"
              << "  chi   min/avg/dev " << r.chi.min << " / " << r.chi.avg << " / " << r.chi.dev << "\n"
              << "  r6 " << r.r6 << ", D_H " << r.hausdorff << " (mesh->ref " << r.mesh_to_reference << ", ref->mesh "
              << r.reference_to_mesh << "), feature edges " << n_features_in << " -> " << n_features_out << "\n";
    if(!f.empty()) {
      const auto& t = f[r.worst_triangle];
      const Eigen::Vector3d c = (p[t[0]] + p[t[1]] + p[t[2]]) / 3.;
      std::cout << "  worst triangle: xi " << r.xi.min << " at (" << c[0] << ", " << c[1] << ", " << c[2] << "); D_H reached at ("
                << r.hausdorff_location[0] << ", " << r.hausdorff_location[1] << ", " << r.hausdorff_location[2] << ")\n";
    }
    if(!svg_file.empty() || !png_file.empty()) {
      CGAL::LCT::IO::Surface_render_options ro;
      ro.view = view;
      ro.title = "xi (metric quality)";
      std::vector<double> values = r.triangle_xi;
      if(colour_by_distance) {
        // per triangle, the larger one-sided distance it carries; red at D_H, blue two decades below
        values = CGAL::LCT::triangle_distances_to_reference(p, f, metric.reference());
        std::vector<double> sorted = values;
        std::sort(sorted.begin(), sorted.end());
        if(!sorted.empty())
          std::cout << "  distance to the reference per triangle (/ diagonal): median " << sorted[sorted.size() / 2]
                    << ", 99% below " << sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)] << ", 99.9% below "
                    << sorted[std::min(sorted.size() - 1, sorted.size() * 999 / 1000)] << ", max " << sorted.back() << "\n";
        for(double& x : values) x = std::log10(std::max(x, 1e-16));
        ro.value_max = values.empty() ? 0. : *std::max_element(values.begin(), values.end());
        ro.value_min = ro.value_max - 2.;
        ro.title = "log10(distance to the reference / diagonal)";
      }
      std::vector<int> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1); // as to_arrays()
      int k = 0;
      for(auto v : mesh.vertices()) index[v.idx()] = k++;
      for(auto e : mesh.edges())
        if(ecm[e]) ro.feature_edges.push_back({index[mesh.vertex(e, 0).idx()], index[mesh.vertex(e, 1).idx()]});
      if(!svg_file.empty()) CGAL::LCT::IO::write_surface_svg(svg_file, p, f, values, ro);
      if(!png_file.empty()) CGAL::LCT::IO::write_surface_png(png_file, p, f, values, ro);
    }
    if(!report_file.empty()) {
      std::ofstream os(report_file);
      if(!os) throw Invalid_input_error("cannot write " + report_file);
      std::string js = r.to_json();
      const std::size_t k = js.rfind('}');
      std::ostringstream extra;
      extra << ",\n  \"seconds\": " << seconds << ",\n  \"return_code\": " << int(rc) << ",\n  \"feature_edges_in\": "
            << n_features_in << ",\n  \"feature_edges_out\": " << n_features_out << "\n";
      std::string head = js.substr(0, k);
      while(!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
      os << head << extra.str() << "}\n";
    }
    if(!out_file.empty()) {
      if(ends_with(out_file, ".mesh") || ends_with(out_file, ".msh")) {
        CGAL::LCT::IO::Medit_mesh mm;
        mm.dimension = 3;
        for(const auto& x : p) mm.vertices.push_back({{x[0], x[1], x[2]}});
        mm.vertex_refs.assign(p.size(), 0);
        mm.triangles = f;
        mm.triangle_refs.assign(f.size(), 0);
        for(auto e : mesh.edges())
          if(ecm[e]) { mm.edges.push_back({{int(mesh.vertex(e, 0)), int(mesh.vertex(e, 1))}}); mm.edge_refs.push_back(1); }
        CGAL::LCT::IO::write_mesh_file(out_file, mm);
      } else if(!CGAL::IO::write_polygon_mesh(out_file, mesh, CGAL::parameters::stream_precision(17))) {
        throw Invalid_input_error("cannot write " + out_file);
      }
    }
    if(!sol_file.empty()) {
      std::vector<std::array<double, 9>> T;
      for(const auto& x : p) {
        const Eigen::Matrix3d M = metric(x);
        T.push_back({{M(0, 0), M(0, 1), M(0, 2), M(1, 0), M(1, 1), M(1, 2), M(2, 0), M(2, 1), M(2, 2)}});
      }
      CGAL::LCT::IO::write_medit_sol(sol_file, CGAL::LCT::IO::tensors_to_sol_3(T));
    }
  } catch(const Invalid_input_error& e) {
    std::cerr << "lct_remesh_surface: error: " << e.what() << "\n";
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "lct_remesh_surface: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
