// make_mesh_3, then lct_optimize_mesh_3 for an anisotropic metric (the way odt_optimize_mesh_3
// is called after CGAL's mesh generation). Domain: a polyhedral box with its sharp edges as
// features; metric: the paper's Fig. 14 metric (1/h^2 along x, 25 across) times 0.7.
#include <CGAL/lct_optimize_mesh_3.h>
#include <CGAL/LCT/mesh_volume_3.h> // box_surface
#include <CGAL/LCT/Paper_metric_fields_3.h>
#include <CGAL/LCT/Quality_report_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Polyhedron;
typedef CGAL::Polyhedral_mesh_domain_with_features_3<K, Polyhedron> Domain;
typedef CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Criteria;

static CGAL::LCT::Quality_report_3 report(const C3t3& c3t3, const CGAL::LCT::paper::Any_metric_field_3& metric)
{
  const CGAL::LCT::Tetrahedral_mesh_3 m = CGAL::LCT::tetrahedral_mesh_of(c3t3); // the cells in the complex
  return CGAL::LCT::compute_quality_report_3(m.points, m.tetrahedra, metric);
}

int main()
{
  // the box [0.1, 1.1]^3 as a polyhedron
  std::vector<Eigen::Vector3d> bp;
  std::vector<std::array<int, 3>> bf;
  CGAL::LCT::box_surface(Eigen::Vector3d(0.1, 0.1, 0.1), Eigen::Vector3d(1.1, 1.1, 1.1), 1, bp, bf);
  Polyhedron poly;
  std::vector<Polyhedron::Vertex_index> vi;
  for(const auto& p : bp) vi.push_back(poly.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for(const auto& f : bf) poly.add_face(vi[f[0]], vi[f[1]], vi[f[2]]);
  Domain domain(poly);
  domain.detect_features();

  // isotropic CGAL mesh
  Criteria criteria(CGAL::parameters::edge_size = 0.1, CGAL::parameters::facet_size = 0.1,
                    CGAL::parameters::facet_distance = 0.01, CGAL::parameters::cell_size = 0.1,
                    CGAL::parameters::cell_radius_edge_ratio = 3);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria);
  const CGAL::LCT::paper::Any_metric_field_3 metric = CGAL::LCT::paper::named_metric_3("fig14", 0.7);
  const CGAL::LCT::Quality_report_3 q0 = report(c3t3, metric);

  // anisotropic LCT optimisation: refine/relax for the metric, then the sliver pass
  const CGAL::Mesh_optimization_return_code rc =
    CGAL::lct_optimize_mesh_3(c3t3, domain, metric, CGAL::LCT::parameters::maximum_running_time(60.).sliver_bound(15.));
  const CGAL::LCT::Quality_report_3 q1 = report(c3t3, metric);
  std::cout << "make_mesh_3:         " << q0.vertices << " vertices, metric dihedral min/avg " << q0.theta.min << " / "
            << q0.theta.avg << ", slivers " << q0.slivers << "\n"
            << "lct_optimize_mesh_3: " << q1.vertices << " vertices, metric dihedral min/avg " << q1.theta.min << " / "
            << q1.theta.avg << ", slivers " << q1.slivers << " (return code " << int(rc) << ")\n"
            << "complex: " << c3t3.number_of_cells_in_complex() << " cells, " << c3t3.number_of_facets_in_complex()
            << " boundary facets, " << c3t3.number_of_edges_in_complex() << " feature edges, "
            << c3t3.number_of_vertices_in_complex() << " corners\n";
  return q1.theta.min > q0.theta.min ? 0 : 1;
}
