// bench_volume: time and metric-space quality of the volume pipeline on the paper's Figs. 14, 15
// and 16, in the same run as its peers at about the same vertex count:
//  - TetGen's quality mesher (-pq1.414a, isotropic: it does not know the metric);
//  - CGAL's chain: make_mesh_3 with the metric's isotropic size det(M)^(-1/6) (edges, facets,
//    cells), then odt_optimize_mesh_3, perturb_mesh_3, exude_mesh_3;
//  - CGAL's tetrahedral_isotropic_remeshing of the make_mesh_3 result with the same size;
//  - the paper's "MMG3D-LCT" experiment (MMG3D is not in Debian): LCT relaxation with the vertex
//    count kept (relaxation_only) of TetGen's and of CGAL's chain meshes.
// Figures only; never a pass/fail test.
//
// Case fig14-subdomains: the Fig. 14 box cut at x = 0.6 into two subdomains (a
// Polyhedral_complex_mesh_domain_3 with its features), meshed by make_mesh_3 with an isotropic
// size, then lct_optimize_mesh_3; the peer is CGAL's chain at about the same vertex count, and its
// mesh relaxed by lct_optimize_mesh_3 with the vertex count kept.
//
//   bench_volume [--case fig14|fig15|fig16|fig14-subdomains] [--no-peers] [--data-dir DIR] [--dump DIR]
// (--dump: the peers' meshes as DIR/<case>_tetgen.mesh, DIR/<case>_cgal_chain.mesh, to relax them
// with lct_mesh_3 --initial ... --no-refine)

#include <CGAL/LCT/mesh_volume_3.h>
#include <CGAL/LCT/Paper_metric_fields_3.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/IO/Surface_mesh_input.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/lct_optimize_mesh_3.h> // tetrahedral_mesh_of
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Polyhedral_complex_mesh_domain_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/tetrahedral_remeshing.h>
#include <boost/functional/hash.hpp>
#include <unordered_set>

#include "bench_format.h"

#include <iostream>
#include <string>
#include <vector>

typedef Eigen::Vector3d P3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Polyhedron;
typedef CGAL::Polyhedral_mesh_domain_with_features_3<K, Polyhedron> Domain;
typedef CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type Mesh_tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Mesh_tr, Domain::Corner_index, Domain::Curve_index> C3t3;
typedef CGAL::Mesh_criteria_3<Mesh_tr> Criteria;
typedef CGAL::Triangulation_3<Mesh_tr::Geom_traits, Mesh_tr::Triangulation_data_structure> Remeshing_tr;
typedef CGAL::Mesh_polyhedron_3<K>::type Complex_polyhedron;
typedef CGAL::Polyhedral_complex_mesh_domain_3<K> Complex_domain;
typedef CGAL::Mesh_triangulation_3<Complex_domain, CGAL::Default, CGAL::Sequential_tag>::type Complex_tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Complex_tr, Complex_domain::Corner_index, Complex_domain::Curve_index> Complex_c3t3;

namespace {

struct Row
{
  std::string name;
  std::size_t vertices = 0, tets = 0;
  double seconds = 0.;
  CGAL::LCT::Quality_report_3 q;
};

void print(const Row& r)
{

  std::cout << "  " << r.name << ": " << r.vertices << " v, " << r.tets << " tets, dihedral min/avg/dev "
            << fmt(r.q.theta.min, 1) << "/" << fmt(r.q.theta.avg, 1) << "/" << fmt(r.q.theta.dev, 1) << ", rho max/avg/dev "
            << fmt(r.q.rho.max, 2) << "/" << fmt(r.q.rho.avg, 3) << "/" << fmt(r.q.rho.dev, 3) << ", slivers " << r.q.slivers
            << ", " << fmt(r.seconds, 2) << " s\n";
}

void read_surface(const std::string& file, std::vector<P3>& pts, std::vector<std::array<int, 3>>& faces)
{
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> SM;
  SM sm;
  CGAL::LCT::IO::read_triangle_surface(file, sm);
  std::vector<int> id(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for(auto v : sm.vertices()) {
    id[v.idx()] = int(pts.size());
    pts.emplace_back(sm.point(v).x(), sm.point(v).y(), sm.point(v).z());
  }
  for(auto f : sm.faces()) {
    std::array<int, 3> t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[k++] = id[v.idx()];
    faces.push_back(t);
  }
}

// the isotropic size with the metric's vertex density: c det(M)^(-1/6) (c = 1: unit metric edges)
struct Metric_size
{
  typedef K::FT FT;
  const CGAL::LCT::paper::Any_metric_field_3* metric;
  double c;
  double operator()(const P3& p) const { return c * std::pow(metric->metric(p).determinant(), -1. / 6.); }
  template <typename Index>
  FT operator()(const K::Point_3& p, int, const Index&) const { return (*this)(P3(p.x(), p.y(), p.z())); }
};

Row row_of(const std::string& name, const CGAL::LCT::Tetrahedral_mesh_3& m, const CGAL::LCT::paper::Any_metric_field_3& metric,
           double seconds)
{
  Row r;
  r.name = name;
  r.q = CGAL::LCT::compute_quality_report_3(m.points, m.tetrahedra, metric);
  r.vertices = r.q.vertices;
  r.tets = r.q.tetrahedra;
  r.seconds = seconds;
  return r;
}

void print_ratios(const std::string& peer, const Row& lct, const Row& p)
{
  std::cout << "    ratios LCT/" << peer << ": time " << fmt(lct.seconds / std::max(1e-9, p.seconds), 2) << ", min dihedral "
            << fmt(lct.q.theta.min / std::max(1e-9, p.q.theta.min), 2) << ", avg dihedral " << fmt(lct.q.theta.avg / p.q.theta.avg, 2)
            << ", rho avg " << fmt(lct.q.rho.avg / p.q.rho.avg, 2) << ", slivers " << lct.q.slivers << " vs " << p.q.slivers << "\n";
}

void write_mesh(const std::string& file, const CGAL::LCT::Tetrahedral_mesh_3& m)
{
  CGAL::LCT::IO::Medit_mesh mm;
  mm.dimension = 3;
  for(const auto& p : m.points) mm.vertices.push_back({{p[0], p[1], p[2]}});
  mm.vertex_refs.assign(m.points.size(), 0);
  mm.tetrahedra = m.tetrahedra;
  mm.tetrahedron_refs.assign(m.tetrahedra.size(), 1);
  CGAL::LCT::IO::write_medit_mesh(file, mm);
}

// LCT relaxation of someone else's mesh, vertex count kept (the paper's "MMG3D-LCT")
void relax_row(const std::string& name, CGAL::LCT::Tetrahedral_mesh_3 m, const CGAL::LCT::paper::Any_metric_field_3& metric)
{
  CGAL::Real_timer t;
  t.start();
  CGAL::LCT::optimize_tetrahedral_mesh(m, metric, CGAL::LCT::parameters::relaxation_only(true));
  print(row_of(name, m, metric, t.time()));
}

// the faces of the box [lo, hi] (outwards) but its face x = lo.x (side 0) or x = hi.x (side 1)
Complex_polyhedron box_without_x_face(const P3& lo, const P3& hi, int side)
{
  std::vector<P3> pts;
  std::vector<std::array<int, 3>> tris;
  CGAL::LCT::internal::box_surface(lo, hi, 1, pts, tris);
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polys;
  for(const auto& p : pts) points.emplace_back(p[0], p[1], p[2]);
  for(const auto& t : tris) {
    const double x = (pts[t[0]][0] + pts[t[1]][0] + pts[t[2]][0]) / 3.;
    if(std::abs(x - (side ? hi[0] : lo[0])) < 1e-12) continue;
    polys.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  }
  Complex_polyhedron poly;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polys, poly);
  return poly;
}

Row complex_row(const std::string& name, const Complex_c3t3& c3t3, const CGAL::LCT::paper::Any_metric_field_3& metric, double seconds)
{
  std::size_t interface = 0;
  double off = 0.; // largest distance of an interface facet's vertex to the plane x = 0.6
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f)
    if(c3t3.is_in_complex(f->first) && c3t3.is_in_complex(f->first->neighbor(f->second))) {
      ++interface;
      for(int k = 1; k < 4; ++k) off = std::max(off, std::abs(f->first->vertex((f->second + k) % 4)->point().x() - 0.6));
    }
  return row_of(name + " [" + std::to_string(interface) + " interface facets, off the plane " + sci(off) + "]",
                CGAL::LCT::tetrahedral_mesh_of(c3t3), metric, seconds);
}

// Fig. 14's metric on its box cut at x = 0.6 (two subdomains), after make_mesh_3
void subdomain_case(bool peers)
{
  const CGAL::LCT::paper::Any_metric_field_3 metric = CGAL::LCT::paper::named_metric_3("fig14");
  const double xs = 0.6;
  std::vector<Complex_polyhedron> patches = {box_without_x_face(P3(0.1, 0.1, 0.1), P3(xs, 1.1, 1.1), 1),
                                             box_without_x_face(P3(xs, 0.1, 0.1), P3(1.1, 1.1, 1.1), 0)};
  {
    std::vector<K::Point_3> points = {{xs, 0.1, 0.1}, {xs, 1.1, 0.1}, {xs, 1.1, 1.1}, {xs, 0.1, 1.1}};
    std::vector<std::vector<std::size_t>> polys = {{0, 1, 2}, {0, 2, 3}};
    patches.emplace_back();
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polys, patches.back());
  }
  // (subdomain on the side the faces' orientation makes positive, on the other side)
  const std::vector<std::pair<int, int>> sides = {{1, 0}, {2, 0}, {1, 2}};
  Complex_domain domain(patches.begin(), patches.end(), sides.begin(), sides.end());
  domain.detect_features();
  std::cout << "fig14-subdomains (box cut at x = 0.6, Polyhedral_complex_mesh_domain_3):\n";
  auto criteria_of = [](const auto& size) {
    return CGAL::Mesh_criteria_3<Complex_tr>(CGAL::parameters::edge_size = size, CGAL::parameters::facet_angle = 25,
                                             CGAL::parameters::facet_size = size, CGAL::parameters::facet_distance = 0.003,
                                             CGAL::parameters::cell_radius_edge_ratio = 3, CGAL::parameters::cell_size = size);
  };
  CGAL::Real_timer t;
  t.start();
  Complex_c3t3 c3t3 = CGAL::make_mesh_3<Complex_c3t3>(domain, criteria_of(0.1), CGAL::parameters::no_perturb(),
                                                      CGAL::parameters::no_exude());
  const double start_seconds = t.time();
  print(complex_row("start: make_mesh_3 (size 0.1, no optimiser)", c3t3, metric, start_seconds));
  t.reset();
  t.start();
  CGAL::lct_optimize_mesh_3(c3t3, domain, metric);
  const Row lct = complex_row("LCT: lct_optimize_mesh_3 of it", c3t3, metric, t.time());
  print(lct);
  if(!peers) return;
  Metric_size size{&metric, 1.};
  Complex_c3t3 chain;
  double mesh_seconds = 0.;
  for(int attempt = 0; attempt < 4; ++attempt) {
    CGAL::Real_timer mt;
    mt.start();
    chain = CGAL::make_mesh_3<Complex_c3t3>(domain, criteria_of(size), CGAL::parameters::no_perturb(), CGAL::parameters::no_exude());
    mesh_seconds = mt.time();
    const double ratio = double(chain.triangulation().number_of_vertices()) / double(lct.vertices);
    if(std::abs(ratio - 1.) < 0.1) break;
    size.c *= std::cbrt(ratio);
  }
  CGAL::Real_timer ot;
  ot.start();
  CGAL::odt_optimize_mesh_3(chain, domain, CGAL::parameters::time_limit = 30);
  CGAL::perturb_mesh_3(chain, domain, CGAL::parameters::time_limit = 30);
  CGAL::exude_mesh_3(chain, CGAL::parameters::time_limit = 30);
  const Row chain_row = complex_row("CGAL make_mesh_3 (size " + fmt(size.c, 2) + " det(M)^(-1/6)) + odt + perturb + exude", chain,
                                    metric, mesh_seconds + ot.time());
  print(chain_row);
  print_ratios("CGAL chain", lct, chain_row);
  t.reset();
  t.start();
  CGAL::lct_optimize_mesh_3(chain, domain, metric, CGAL::LCT::parameters::relaxation_only(true));
  print(complex_row("CGAL chain mesh + lct_optimize_mesh_3 relaxation (vertex count kept)", chain, metric, t.time()));
}

/// how far the boundary of `out` is from the input surface (pts, faces), relative to its
/// bounding-box diagonal (vertices; face centroids and edge midpoints), and its volume against
/// the input's
void print_boundary_fidelity(const std::vector<P3>& pts, const std::vector<std::array<int, 3>>& faces,
                             const CGAL::LCT::Tetrahedral_mesh_3& out)
{
  const CGAL::LCT::internal::Reference_surface input(pts, faces);
  P3 lo = pts[0], hi = pts[0];
  for(const P3& x : pts) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  const double diag = (hi - lo).norm();
  double dv = 0., df = 0.;
  auto d = [&](const P3& x) { return (input.project(x) - x).norm(); };
  for(const auto& t : out.boundary_faces) {
    for(int k = 0; k < 3; ++k) {
      dv = std::max(dv, d(out.points[t[k]]));
      df = std::max(df, d(0.5 * (out.points[t[k]] + out.points[t[(k + 1) % 3]])));
    }
    df = std::max(df, d((out.points[t[0]] + out.points[t[1]] + out.points[t[2]]) / 3.));
  }
  double v_in = 0., v_out = 0.;
  for(const auto& f : faces) v_in += pts[f[0]].dot(pts[f[1]].cross(pts[f[2]])) / 6.;
  for(const auto& t : out.tetrahedra)
    v_out += (out.points[t[1]] - out.points[t[0]]).dot((out.points[t[2]] - out.points[t[0]]).cross(out.points[t[3]] - out.points[t[0]])) / 6.;
  std::cout << "    boundary on the input surface: vertices within " << sci(dv / diag) << " of the diagonal, faces within "
            << sci(df / diag) << "; volume " << fmt(100. * (v_out - v_in) / v_in, 3) << "% of the input's\n";
}
} // namespace

int main(int argc, char** argv)
{
  std::string only, data = LCT_DATA_DIR, dump;
  bool peers = true;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--case" && i + 1 < argc) only = argv[++i];
    else if(a == "--no-peers") peers = false;
    else if(a == "--data-dir" && i + 1 < argc) data = argv[++i];
    else if(a == "--dump" && i + 1 < argc) dump = argv[++i];
    else { std::cerr << "usage: bench_volume [--case fig14|fig15|fig16|fig14-subdomains] [--no-peers] [--data-dir DIR] [--dump DIR]\n"; return 2; }
  }
  try {
    for(const std::string name : {"fig14", "fig15", "fig16"}) {
      if(!only.empty() && only != name) continue;
      const CGAL::LCT::paper::Any_metric_field_3 metric = CGAL::LCT::paper::named_metric_3(name);
      std::vector<P3> pts;
      std::vector<std::array<int, 3>> faces;
      if(metric.ball) read_surface(data + "/meshes/icosphere_2562.off", pts, faces);
      else CGAL::LCT::box_surface(P3(metric.lo[0], metric.lo[1], metric.lo[2]), P3(metric.hi[0], metric.hi[1], metric.hi[2]), 2, pts, faces);
      std::cout << name << " (" << (metric.ball ? "icosphere_2562.off" : "box") << "):\n";
      Row lct;
      lct.name = "LCT (lct_mesh_3 --metric " + name + (metric.ball ? " --surface icosphere_2562.off" : "") + ")";
      CGAL::LCT::Tetrahedral_mesh_3 out;
      CGAL::LCT::Volume_statistics st;
      CGAL::Real_timer t;
      t.start();
      CGAL::LCT::mesh_volume_from_surface(pts, faces, metric, out, CGAL::LCT::parameters::default_values(), &st);
      lct.seconds = t.time();
      lct.q = CGAL::LCT::compute_quality_report_3(out.points, out.tetrahedra, metric);
      lct.vertices = lct.q.vertices;
      lct.tets = lct.q.tetrahedra;
      print(lct);
      std::cout << "    slivers before/after the sliver pass: " << st.tetrahedra.slivers_before << "/" << st.tetrahedra.slivers_after
                << ", relaxation " << fmt(st.optimizer.relaxation_seconds, 2) << " s and quality post-passes "
                << fmt(st.tetrahedra.post_seconds, 2) << " s of " << fmt(st.optimizer.seconds, 2) << " s, "
                << fmt(1000. * lct.seconds / double(lct.vertices), 2) << " ms per vertex\n";
      if(metric.ball) print_boundary_fidelity(pts, faces, out);
      if(!peers) continue;
      // TetGen's isotropic quality mesher, maximum volume chosen for about our vertex count
      double vol = 0.;
      for(const auto& f : faces) vol += pts[f[0]].dot(pts[f[1]].cross(pts[f[2]])) / 6.;
      Row tg;
      CGAL::LCT::Tetrahedral_mesh_3 tetgen_mesh;
      double a = vol / (5.5 * double(lct.vertices));
      for(int attempt = 0; attempt < 4; ++attempt) {
        std::vector<P3>& tp = tetgen_mesh.points;
        std::vector<std::array<int, 4>>& tt = tetgen_mesh.tetrahedra;
        CGAL::Real_timer tt_timer;
        tt_timer.start();
        CGAL::LCT::internal::tetgen_tetrahedralize_surface(pts, faces, tp, tt, "q1.414a" + std::to_string(a));
        tg.seconds = tt_timer.time();
        tg.q = CGAL::LCT::compute_quality_report_3(tp, tt, metric);
        tg.vertices = tg.q.vertices;
        tg.tets = tg.q.tetrahedra;
        const double ratio = double(tg.vertices) / double(lct.vertices);
        if(std::abs(ratio - 1.) < 0.1) break;
        a *= ratio;
      }
      tg.name = "TetGen -pq1.414a (isotropic, same vertex count)";
      print(tg);
      print_ratios("TetGen", lct, tg);

      // CGAL's chain with the metric's isotropic size, c chosen for about our vertex count
      Polyhedron poly;
      std::vector<Polyhedron::Vertex_index> vi;
      for(const auto& p : pts) vi.push_back(poly.add_vertex(K::Point_3(p[0], p[1], p[2])));
      for(const auto& f : faces) poly.add_face(vi[f[0]], vi[f[1]], vi[f[2]]);
      Domain domain(poly);
      domain.detect_features();
      Metric_size size{&metric, 1.};
      const double diag = (P3(metric.hi[0], metric.hi[1], metric.hi[2]) - P3(metric.lo[0], metric.lo[1], metric.lo[2])).norm();
      C3t3 c3t3;
      double mesh_seconds = 0.;
      for(int attempt = 0; attempt < 4; ++attempt) {
        Criteria criteria(CGAL::parameters::edge_size = size, CGAL::parameters::facet_angle = 25, CGAL::parameters::facet_size = size,
                          CGAL::parameters::facet_distance = 2e-3 * diag, CGAL::parameters::cell_radius_edge_ratio = 3,
                          CGAL::parameters::cell_size = size);
        CGAL::Real_timer mt;
        mt.start();
        c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, CGAL::parameters::no_perturb(), CGAL::parameters::no_exude());
        mesh_seconds = mt.time();
        const double ratio = double(c3t3.triangulation().number_of_vertices()) / double(lct.vertices);
        if(std::abs(ratio - 1.) < 0.1) break;
        size.c *= std::cbrt(ratio);
      }
      const Row mm = row_of("CGAL make_mesh_3 (size " + fmt(size.c, 2) + " det(M)^(-1/6), no optimiser)",
                            CGAL::LCT::tetrahedral_mesh_of(c3t3), metric, mesh_seconds);
      print(mm);
      // tetrahedral_isotropic_remeshing of that mesh (its 1D features constrained), same size
      {
        typedef std::pair<Remeshing_tr::Vertex_handle, Remeshing_tr::Vertex_handle> Edge_vv;
        C3t3 copy = c3t3;
        std::unordered_set<Edge_vv, boost::hash<Edge_vv>> constraints;
        Remeshing_tr tr = CGAL::convert_to_triangulation_3(std::move(copy));
        for(auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e) {
          const auto u = e->first->vertex(e->second), v = e->first->vertex(e->third);
          if(u->in_dimension() <= 1 && v->in_dimension() <= 1) constraints.insert(u < v ? Edge_vv(u, v) : Edge_vv(v, u));
        }
        CGAL::Real_timer rt;
        rt.start();
        CGAL::tetrahedral_isotropic_remeshing(tr, [&](const Remeshing_tr::Point& p) { return size(P3(p.x(), p.y(), p.z())); },
                                              CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(
                                                CGAL::make_boolean_property_map(constraints)));
        const Row tr_row = row_of("CGAL tetrahedral_isotropic_remeshing (3 iterations, same size)", CGAL::LCT::tetrahedral_mesh_of(tr),
                                  metric, mesh_seconds + rt.time());
        print(tr_row);
        print_ratios("tetrahedral_remeshing", lct, tr_row);
      }
      CGAL::Real_timer ot;
      ot.start();
      CGAL::odt_optimize_mesh_3(c3t3, domain, CGAL::parameters::time_limit = 30);
      CGAL::perturb_mesh_3(c3t3, domain, CGAL::parameters::time_limit = 30);
      CGAL::exude_mesh_3(c3t3, CGAL::parameters::time_limit = 30);
      const CGAL::LCT::Tetrahedral_mesh_3 chain_mesh = CGAL::LCT::tetrahedral_mesh_of(c3t3);
      const Row chain = row_of("CGAL make_mesh_3 + odt + perturb + exude", chain_mesh, metric, mesh_seconds + ot.time());
      print(chain);
      print_ratios("CGAL chain", lct, chain);
      if(!dump.empty()) {
        write_mesh(dump + "/" + name + "_tetgen.mesh", tetgen_mesh);
        write_mesh(dump + "/" + name + "_cgal_chain.mesh", chain_mesh);
      }
      // the "MMG3D-LCT" experiment on the two peers' meshes
      relax_row("TetGen mesh + LCT relaxation (vertex count kept)", tetgen_mesh, metric);
      relax_row("CGAL chain mesh + LCT relaxation (vertex count kept)", chain_mesh, metric);
    }
    if(only.empty() || only == "fig14-subdomains") subdomain_case(peers);
  } catch(const std::exception& e) {
    std::cerr << "bench_volume: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
