// Built against an installed LCT_mesh_optimization (find_package, CGAL::LCT_volume): meshes the
// unit cube for an anisotropic metric (TetGen start mesh, LCT refinement), then checks the result.
#include <CGAL/LCT/mesh_volume_3.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <CGAL/LCT/Quality_report_3.h>

#include <iostream>

int main()
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> faces;
  CGAL::LCT::box_surface(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), 2, points, faces);
  const auto metric = CGAL::LCT::make_functor_metric_field<3>(
    [](const Eigen::Vector3d&) { return Eigen::Matrix3d(Eigen::Vector3d(100., 25., 25.).asDiagonal()); });
  CGAL::LCT::Tetrahedral_mesh_3 mesh;
  CGAL::LCT::mesh_volume_from_surface(points, faces, metric, mesh);
  const CGAL::LCT::Quality_report_3 q = CGAL::LCT::compute_quality_report_3(mesh.points, mesh.tetrahedra, metric, 15.);
  std::cout << "volume: " << q.vertices << " vertices, " << q.tetrahedra << " tets, dihedral min/avg " << q.theta.min
            << "/" << q.theta.avg << ", inverted " << q.inverted << "\n";
  if(q.vertices < 50 || q.inverted != 0 || !(q.theta.min > 10.)) { std::cerr << "volume result out of range\n"; return 1; }
  return 0;
}
