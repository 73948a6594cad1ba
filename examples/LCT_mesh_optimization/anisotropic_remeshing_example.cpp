// Anisotropic remeshing of a surface with the curvature metric of the input, keeping its sharp
// edges: CGAL::Polygon_mesh_processing::anisotropic_remeshing() on a Surface_mesh.
// usage: anisotropic_remeshing_example [FILE.off [N [OUT.off]]]   (default: fandisk.off, 7950)
//   anisotropic_remeshing_example data/meshes/fertility.off 12480 fertility_12k.off
#include <CGAL/Polygon_mesh_processing/anisotropic_remeshing.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/LCT/Curvature_metric_field_3.h>
#include <CGAL/LCT/Quality_report_surface.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace lct = CGAL::LCT::parameters;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(LCT_DATA_DIR) + "/meshes/fandisk.off";
  const std::size_t n = argc > 2 ? std::stoul(argv[2]) : 7950;
  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << file << "\n";
    return 2;
  }
  // the metric: curvature tensors of the input (the reference every vertex is projected onto)
  const CGAL::LCT::Curvature_metric_field_3 metric(mesh);
  // sharp edges (normals differing by 60 degrees or more) are kept as chains of edges
  auto ecm = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(mesh, 60., ecm);
  try {
    const CGAL::Mesh_optimization_return_code rc =
      PMP::anisotropic_remeshing(faces(mesh), metric, mesh, lct::number_of_vertices(n).edge_is_constrained_map(ecm));
    std::cout << "return code " << int(rc) << "\n";
  } catch(const CGAL::LCT::Invalid_input_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::Curvature_metric_field_3::to_arrays(mesh, p, f);
  const auto r = CGAL::LCT::compute_quality_report_surface(p, f, metric, &metric.reference());
  std::cout << r.vertices << " vertices: xi " << r.xi.min << "/" << r.xi.avg << ", theta " << r.theta.min << "/"
            << r.theta.avg << " deg, r6 " << r.r6 << ", Hausdorff " << r.hausdorff << " of the diagonal\n";
  if(argc > 3) CGAL::IO::write_polygon_mesh(argv[3], mesh, CGAL::parameters::stream_precision(17));
  return 0;
}
