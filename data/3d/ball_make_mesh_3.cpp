// make_mesh_3 of the unit ball (implicit), written as Medit: a start mesh with slivers, as CGAL makes them
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/make_mesh_3.h>
#include <fstream>
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Labeled_mesh_domain_3<K> Domain;
typedef CGAL::Mesh_triangulation_3<Domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Criteria;
double ball(const K::Point_3& p) { return p.x() * p.x() + p.y() * p.y() + p.z() * p.z() - 1.; }
int main(int, char** argv)
{
  namespace params = CGAL::parameters;
  CGAL::get_default_random() = CGAL::Random(7);
  Domain domain = Domain::create_implicit_mesh_domain(ball, K::Sphere_3(CGAL::ORIGIN, 4.), params::relative_error_bound = 1e-8);
  Criteria criteria(params::facet_angle = 25, params::facet_size = 0.35, params::facet_distance = 0.02,
                    params::cell_radius_edge_ratio = 3, params::cell_size = 0.35);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  std::ofstream out(argv[1]);
  CGAL::IO::output_to_medit(out, c3t3);
}
