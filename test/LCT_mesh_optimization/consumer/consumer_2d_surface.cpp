// Built against an installed LCT_mesh_optimization (find_package, CGAL::LCT): meshes a square
// for an anisotropic metric and remeshes a sphere for its curvature metric, then checks the results.
#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/Polygon_mesh_processing/anisotropic_remeshing.h>
#include <CGAL/LCT/Curvature_metric_field_3.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/Quality_report_surface.h>
#include <CGAL/LCT/version.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace lct = CGAL::LCT::parameters;

int main()
{
  std::cout << "LCT_mesh_optimization " << CGAL_LCT_VERSION << "\n";
  int failures = 0;
  { // 2D: the unit square, edges 0.05 long across x and 0.2 along y
    const std::vector<std::vector<Eigen::Vector2d>> loops = {
      {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)}};
    const auto metric = CGAL::LCT::make_functor_metric_field<2>(
      [](const Eigen::Vector2d&) { return Eigen::Matrix2d(Eigen::Vector2d(400., 25.).asDiagonal()); });
    std::vector<Eigen::Vector2d> points;
    std::vector<std::array<int, 3>> triangles;
    CGAL::LCT::mesh_polygon_2(loops, metric, points, triangles);
    const CGAL::LCT::Quality_report_2 q = CGAL::LCT::compute_quality_report_2(points, triangles, metric);
    std::cout << "2D: " << q.vertices << " vertices, xi min/avg " << q.xi.min << "/" << q.xi.avg << "\n";
    if(q.vertices < 50 || q.vertices > 400 || !(q.xi.min > 0.3)) { std::cerr << "2D result out of range\n"; ++failures; }
  }
  { // surface: a subdivided icosahedron (a sphere), remeshed to about 500 vertices
    Mesh sphere;
    CGAL::make_icosahedron(sphere, K::Point_3(0, 0, 0), 1.);
    CGAL::Subdivision_method_3::Loop_subdivision(sphere, CGAL::parameters::number_of_iterations(3));
    const CGAL::LCT::Curvature_metric_field_3 metric(sphere);
    CGAL::Polygon_mesh_processing::anisotropic_remeshing(faces(sphere), metric, sphere, lct::number_of_vertices(500));
    std::vector<Eigen::Vector3d> p;
    std::vector<std::array<int, 3>> f;
    CGAL::LCT::Curvature_metric_field_3::to_arrays(sphere, p, f);
    const auto r = CGAL::LCT::compute_quality_report_surface(p, f, metric, &metric.reference());
    std::cout << "surface: " << r.vertices << " vertices, xi min/avg " << r.xi.min << "/" << r.xi.avg << "\n";
    if(r.vertices < 400 || r.vertices > 600 || !(r.xi.min > 0.3) || !CGAL::is_valid_polygon_mesh(sphere)) {
      std::cerr << "surface result out of range\n";
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
