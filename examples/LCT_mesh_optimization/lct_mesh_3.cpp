// lct_mesh_3: anisotropic tetrahedral meshing by locally convex triangulation, from the command
// line: a box or a closed surface is tetrahedralised by TetGen (boundary vertices only), then
// refined and relaxed for the metric; or an existing tetrahedral mesh is optimised.
// Exit codes: 0 success, 1 internal failure, 2 bad input (the message names the problem).

#include "lct_tool_arguments.h"
#include <CGAL/LCT/mesh_volume_3.h>
#include <CGAL/LCT/version.h>
#include <CGAL/version.h>
#include <CGAL/LCT/Paper_metric_fields_3.h>
#include <CGAL/LCT/Interpolated_metric_field.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/IO/Gmsh.h>
#include <CGAL/LCT/IO/VTU.h>
#include <CGAL/LCT/IO/Surface_mesh_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface;
namespace lct = CGAL::LCT::parameters;
using CGAL::LCT::Invalid_input_error;

static void usage(std::ostream& os)
{
  os << "usage: lct_mesh_3 (--box X0,X1,Y0,Y1,Z0,Z1 | --surface FILE | --initial FILE.mesh) [options]\n"
        "  --box X0,X1,Y0,Y1,Z0,Z1   the box domain (default: the metric's box, or fig14's)\n"
        "  --surface FILE            closed triangle surface (OFF, OBJ, PLY, STL, .mesh, .msh): TetGen start mesh\n"
        "  --initial FILE.mesh       tetrahedral start mesh (Medit Tetrahedra, or Gmsh .msh tetrahedra with physical\n"
        "                            groups as references; the references are subdomains,\n"
        "                            the faces between two subdomains stay as internal interfaces)\n"
        "  --metric NAME             fig14 (default), fig15, fig16, fig1r (Fu et al. 2014, Section 4.3), or\n"
        "                            uniform (the identity: edges --target-edge-length long; box [0,1]^3)\n"
        "  --metric-tensor M11,M12,M22,M13,M23,M33  a constant SPD tensor (Medit's order; box [0,1]^3)\n"
        "  --metric-sol F.sol        metric tensors (m11 m12 m22 m13 m23 m33) at the vertices of\n"
        "  --metric-mesh F.mesh|.msh this background tetrahedral mesh, linearly interpolated\n"
        "                            (as written by MMG3D, Gmsh or --metric-out); instead of --metric\n"
        "  --metric-scale S          metric times S (more vertices: S^1.5 times)\n"
        "  --vertices N              aim at N vertices (the metric is scaled)\n"
        "  --target-edge-length L    target metric edge length (default 1.07: the paper's density)\n"
        "  --edge-length-ratio B     split above B*L, collapse below L/B (default 1.5)\n"
        "  --no-refine               pure relaxation (no split/collapse), vertex count kept\n"
        "  --feature-angle DEG       boundary edges sharper than DEG are feature curves (default 60)\n"
        "  --sliver-bound DEG        sliver pass on tets with a metric dihedral angle <= DEG (default 15, 0: none)\n"
        "  --tolerance EPS           how far boundary changes (collapses, flips) may move the boundary,\n"
        "                            relative to the bounding-box diagonal (default 3e-3)\n"
        "  --iterations K            maximum outer iterations\n"
        "  --time-limit S            seconds\n"
        "  --box-divisions N         box surface start grid, N segments per box edge (default 2)\n"
        "  -o OUT.mesh               output (Medit .mesh or Gmsh .msh (MSH 4.1) with Tetrahedra and boundary\n"
        "                            Triangles, or .vtu)\n"
        "  --report OUT.json         quality report (metric space)\n"
        "  --metric-out OUT.sol      metric tensors at the output vertices (m11 m12 m22 m13 m23 m33)\n"
        "  --quiet                   no progress output\n"
        "  --version                 print the version and exit\n";
}

struct Progress
{
  bool quiet = false;
  void after_iteration(const CGAL::LCT::Iteration_info& i) const
  {
    if(quiet) return;
    std::cerr << "  iteration " << i.iteration << ": " << i.vertices << " vertices, " << i.triangles << " tets, "
              << i.splits << " splits, " << i.collapses << " collapses, " << i.flips << " flips, " << i.moves
              << " moves, E = " << i.energy << ", " << i.seconds << " s" << lct_tool::time_left(i.seconds_left) << "\n";
  }
};

static std::vector<double> parse_list(const std::string& s, std::size_t n, const char* what)
{
  std::vector<double> v;
  std::stringstream ss(s);
  std::string tok;
  while(std::getline(ss, tok, ',')) v.push_back(lct_tool::parse_number(tok, what));
  if(v.size() != n) throw Invalid_input_error(std::string(what) + " needs " + std::to_string(n) + " comma-separated numbers");
  return v;
}

using lct_tool::parse_number;

int main(int argc, char** argv)
{
  std::string box, surface_file, initial_file, metric_name = "fig14", out_file, report_file, sol_file,
              metric_sol, metric_mesh, metric_tensor;
  bool metric_named = false;
  double metric_scale = 1., target_edge_length = 1.07, edge_length_ratio = 1.5, feature_angle = 60., sliver_bound = 15.;
  double time_limit = 0., tolerance = 3e-3;
  long vertices = 0, iterations = 0, box_div = 2;
  bool refine = true, quiet = false;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if(i + 1 >= argc) throw Invalid_input_error("option " + a + " needs a value");
        return argv[++i];
      };
      if(a == "--box") box = next();
      else if(a == "--surface") surface_file = next();
      else if(a == "--initial") initial_file = next();
      else if(a == "--metric") { metric_name = next(); metric_named = true; }
      else if(a == "--metric-sol") metric_sol = next();
      else if(a == "--metric-tensor") metric_tensor = next();
      else if(a == "--metric-mesh") metric_mesh = next();
      else if(a == "--metric-scale") metric_scale = parse_number(next(), "--metric-scale");
      else if(a == "--vertices") vertices = lct_tool::parse_count(next(), a, 0);
      else if(a == "--target-edge-length") target_edge_length = parse_number(next(), "--target-edge-length");
      else if(a == "--edge-length-ratio") edge_length_ratio = parse_number(next(), "--edge-length-ratio");
      else if(a == "--no-refine") refine = false;
      else if(a == "--feature-angle") feature_angle = parse_number(next(), "--feature-angle");
      else if(a == "--sliver-bound") sliver_bound = parse_number(next(), "--sliver-bound");
      else if(a == "--tolerance") tolerance = parse_number(next(), "--tolerance");
      else if(a == "--iterations") iterations = lct_tool::parse_count(next(), a, 0, 2147483647);
      else if(a == "--time-limit") time_limit = parse_number(next(), "--time-limit");
      else if(a == "--box-divisions") box_div = lct_tool::parse_count(next(), a, 1, 200);
      else if(a == "-o") out_file = next();
      else if(a == "--report") report_file = next();
      else if(a == "--metric-out") sol_file = next();
      else if(a == "--quiet") quiet = true;
      else if(a == "-h" || a == "--help") { usage(std::cout); return 0; }
      else if(a == "--version") {
        std::cout << "lct_mesh_3 (LCT_mesh_optimization) " CGAL_LCT_VERSION ", CGAL " CGAL_VERSION_STR "\n";
        return 0;
      }
      else throw Invalid_input_error("unknown option " + a);
    }
    if(int(!box.empty()) + int(!surface_file.empty()) + int(!initial_file.empty()) > 1)
      throw Invalid_input_error("give one of --box, --surface, --initial");
    if(vertices < 0) throw Invalid_input_error("--vertices must be positive");
    if(iterations < 0) throw Invalid_input_error("--iterations must be >= 0");
    if(box_div < 1 || box_div > 200) throw Invalid_input_error("--box-divisions must be in [1, 200]");
    if(!refine && initial_file.empty() && surface_file.empty())
      throw Invalid_input_error("--no-refine keeps the vertex count: it needs --initial (a box start mesh has only its corners)");
    if(metric_sol.empty() != metric_mesh.empty()) throw Invalid_input_error("--metric-sol and --metric-mesh must be given together");
    if(int(!metric_sol.empty()) + int(metric_named) + int(!metric_tensor.empty()) > 1)
      throw Invalid_input_error("give one of --metric, --metric-tensor and --metric-sol/--metric-mesh");
    CGAL::LCT::paper::Any_metric_field_3 metric;
    if(!metric_sol.empty()) {
      if(!(metric_scale > 0) || !std::isfinite(metric_scale)) throw Invalid_input_error("--metric-scale must be positive and finite");
      auto bg = std::make_shared<CGAL::LCT::Interpolated_metric_field_3>(
        CGAL::LCT::Interpolated_metric_field_3::from_medit(CGAL::LCT::IO::read_mesh_file(metric_mesh), metric_mesh, metric_sol));
      metric.metric = [bg, metric_scale](const Eigen::Vector3d& p) { return Eigen::Matrix3d(metric_scale * (*bg)(p)); };
      const auto bb = bg->bounding_box();
      for(int k = 0; k < 3; ++k) { metric.lo[k] = bb[2 * k]; metric.hi[k] = bb[2 * k + 1]; }
      metric_name = metric_sol;
      if(!quiet) std::cerr << "lct_mesh_3: metric interpolated from " << metric_sol << " on " << metric_mesh << "\n";
    } else if(!metric_tensor.empty()) {
      if(!(metric_scale > 0) || !std::isfinite(metric_scale)) throw Invalid_input_error("--metric-scale must be positive and finite");
      const std::vector<double> c = parse_list(metric_tensor, 6, "--metric-tensor");
      Eigen::Matrix3d M;
      M << c[0], c[1], c[3], c[1], c[2], c[4], c[3], c[4], c[5];
      const CGAL::LCT::Uniform_metric_field<3> constant(Eigen::Matrix3d(metric_scale * M)); // throws if not SPD
      metric.metric = [constant](const Eigen::Vector3d& p) { return constant(p); };
      metric_name = "tensor " + metric_tensor;
    } else {
      metric = CGAL::LCT::paper::named_metric_3(metric_name, metric_scale);
    }

    Progress progress;
    progress.quiet = quiet;
    const auto np = lct::number_of_vertices(std::size_t(vertices))
                      .target_edge_length(target_edge_length)
                      .edge_length_ratio(edge_length_ratio)
                      .relaxation_only(!refine)
                      .feature_angle(feature_angle)
                      .sliver_bound(sliver_bound)
                      .geometric_tolerance(tolerance)
                      .maximum_running_time(time_limit)
                      .number_of_iterations(int(iterations))
                      .visitor(progress);
    CGAL::LCT::Tetrahedral_mesh_3 mesh;
    CGAL::LCT::Volume_statistics stats;
    CGAL::Real_timer timer;
    timer.start();
    CGAL::Mesh_optimization_return_code rc;
    if(!initial_file.empty()) {
      const CGAL::LCT::IO::Medit_mesh mm = CGAL::LCT::IO::read_mesh_file(initial_file);
      if(mm.tetrahedra.empty()) throw Invalid_input_error(initial_file + ": no Tetrahedra section");
      for(const auto& v : mm.vertices) mesh.points.emplace_back(v[0], v[1], v[2]);
      mesh.tetrahedra = mm.tetrahedra;
      mesh.subdomains = mm.tetrahedron_refs;
      if(!quiet) std::cerr << "lct_mesh_3: " << mesh.points.size() << " vertices, " << mesh.tetrahedra.size() << " tets from " << initial_file << "\n";
      rc = CGAL::LCT::optimize_tetrahedral_mesh(mesh, metric, np, &stats);
    } else {
      std::vector<Eigen::Vector3d> pts;
      std::vector<std::array<int, 3>> faces;
      if(!surface_file.empty()) {
        Surface sm;
        CGAL::LCT::IO::read_triangle_surface(surface_file, sm);
        std::vector<int> id(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
        for(auto v : sm.vertices()) {
          id[v.idx()] = int(pts.size());
          const auto& p = sm.point(v);
          pts.emplace_back(p.x(), p.y(), p.z());
        }
        for(auto f : sm.faces()) {
          std::array<int, 3> t;
          int k = 0;
          for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[k++] = id[v.idx()];
          faces.push_back(t);
        }
      } else {
        Eigen::Vector3d lo(metric.lo[0], metric.lo[1], metric.lo[2]), hi(metric.hi[0], metric.hi[1], metric.hi[2]);
        if(!box.empty()) {
          const std::vector<double> b = parse_list(box, 6, "--box");
          lo = Eigen::Vector3d(b[0], b[2], b[4]);
          hi = Eigen::Vector3d(b[1], b[3], b[5]);
        } else if(metric.ball) {
          throw Invalid_input_error("metric " + metric_name + " is defined on the unit ball: give --surface (a sphere mesh)");
        }
        CGAL::LCT::box_surface(lo, hi, int(box_div), pts, faces);
      }
      if(!quiet) std::cerr << "lct_mesh_3: boundary surface with " << pts.size() << " vertices, " << faces.size() << " triangles\n";
      rc = CGAL::LCT::mesh_volume_from_surface(pts, faces, metric, mesh, np, &stats);
    }
    const double seconds = timer.time();
    const CGAL::LCT::Quality_report_3 q = CGAL::LCT::compute_quality_report_3(mesh.points, mesh.tetrahedra, metric, sliver_bound > 0 ? sliver_bound : 15.);
    const auto& ts = stats.tetrahedra;
    std::cout << "lct_mesh_3: " << q.vertices << " vertices, " << q.tetrahedra << " tets in " << seconds << " s ("
              << stats.optimizer.outer_iterations << " iterations, return code " << int(rc) << ")\n"
              << "  dihedral min/avg/dev " << q.theta.min << " / " << q.theta.avg << " / " << q.theta.dev << " deg\n"
              << "  radius-edge max/avg/dev " << q.rho.max << " / " << q.rho.avg << " / " << q.rho.dev << "\n"
              << "  metric edge length min/avg/max " << q.edge_length.min << " / " << q.edge_length.avg << " / " << q.edge_length.max << "\n"
              << "  slivers (<= " << q.sliver_bound << " deg): " << q.slivers << " (before the sliver pass: " << ts.slivers_before
              << "; flips " << ts.sliver_flips << ", collapses " << ts.sliver_collapses << ", perturbations "
              << ts.sliver_perturbations << ", removals " << ts.sliver_removals << ")\n"
              << "  inverted: " << q.inverted << ", E_LCT " << q.lct_energy << "; " << ts.flips_23 << " 2-3 flips, " << ts.edge_removals << " edge removals, " << ts.flips_22 << " 2-2 flips (" << ts.flip_passes << " flip passes over " << ts.flip_candidates << " tets)\n";
    if(stats.optimizer.vertex_bound_reached)
      std::cerr << "lct_mesh_3: warning: the refinement stopped at maximum_number_of_vertices; the mesh is coarser than the metric asks\n";
    if(rc == CGAL::TIME_LIMIT_REACHED && !quiet)
      std::cerr << "lct_mesh_3: the time limit was reached (the quality passes ran in the time kept for them)\n";
    if(!q.tet_theta.empty()) {
      const auto& t = mesh.tetrahedra[q.worst_tetrahedron];
      const Eigen::Vector3d c = (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]] + mesh.points[t[3]]) / 4.;
      std::cout << "  worst tetrahedron (dihedral " << q.tet_theta[q.worst_tetrahedron] << " deg) at (" << c[0] << ", " << c[1]
                << ", " << c[2] << ")\n";
    }
    if(!out_file.empty()) {
      if(CGAL::LCT::IO::internal::medit_ends_with_ci(out_file, ".vtu")) {
        std::vector<std::array<double, 3>> P;
        for(const auto& p : mesh.points) P.push_back({{p[0], p[1], p[2]}});
        std::vector<std::vector<int>> cells;
        for(const auto& t : mesh.tetrahedra) cells.push_back({t[0], t[1], t[2], t[3]});
        CGAL::LCT::IO::write_vtu(out_file, P, cells, {{"min_dihedral", q.tet_theta}, {"radius_edge", q.tet_rho}});
      } else {
        CGAL::LCT::IO::Medit_mesh mm;
        mm.dimension = 3;
        for(const auto& p : mesh.points) { mm.vertices.push_back({{p[0], p[1], p[2]}}); mm.vertex_refs.push_back(0); }
        mm.tetrahedra = mesh.tetrahedra;
        mm.tetrahedron_refs = mesh.subdomains;
        mm.triangles = mesh.boundary_faces;
        for(int p : mesh.boundary_patches) mm.triangle_refs.push_back(p + 1);
        CGAL::LCT::IO::write_mesh_file(out_file, mm);
      }
    }
    if(!sol_file.empty()) {
      std::vector<std::array<double, 9>> T;
      for(const auto& M : mesh.tensors) {
        std::array<double, 9> a;
        for(int i = 0; i < 9; ++i) a[i] = M(i / 3, i % 3);
        T.push_back(a);
      }
      CGAL::LCT::IO::write_medit_sol(sol_file, CGAL::LCT::IO::tensors_to_sol_3(T));
    }
    if(!report_file.empty()) {
      std::ofstream os(report_file);
      if(!os) throw Invalid_input_error("cannot write " + report_file);
      os << q.to_json();
    }
  } catch(const Invalid_input_error& e) {
    std::cerr << "lct_mesh_3: error: " << e.what() << "\n";
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "lct_mesh_3: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
