// lct_optimize_cdt_2: optimise a CGAL constrained Delaunay triangulation for an anisotropic
// metric with CGAL::lct_optimize_mesh_2(). The metric is the Hessian metric of the paper's
// Example I, u(x, y) = exp((x^2 + y^2) / 10), on the square [-5.5, 5.5]^2 with one interior
// constraint. The optimised mesh is not Delaunay, so it goes into a Constrained_triangulation_2
// (same data structure); the refined CDT is left as it was.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>

#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/Hessian_metric_field.h>

#include <cmath>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Triangulation_vertex_base_2<K> Vb;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb;   // gives faces is_in_domain()
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds> CDT;
typedef CGAL::Constrained_triangulation_2<K, Tds> CT;    // no Delaunay invariant: holds the result
typedef CDT::Point Point;

namespace lct = CGAL::LCT::parameters;

int main()
{
  // The domain: a square with an interior constraint (a slit that the mesh must keep).
  CDT cdt;
  const Point p[4] = {Point(-5.5, -5.5), Point(5.5, -5.5), Point(5.5, 5.5), Point(-5.5, 5.5)};
  for(int i = 0; i < 4; ++i) cdt.insert_constraint(p[i], p[(i + 1) % 4]);
  cdt.insert_constraint(Point(-3, 1), Point(3, 1));

  // An isotropic initial mesh; the mesher also marks the faces inside the square as in the domain.
  CGAL::refine_Delaunay_mesh_2(cdt, CGAL::Delaunay_mesh_size_criteria_2<CDT>(0.125, 1.5));
  std::cout << "initial mesh:   " << cdt.number_of_vertices() << " vertices\n";

  // The metric: det(M)^(-1/4) M with M the majorant of the Hessian of u (Eq. 1 of the paper).
  // Scaling the Hessian by c scales the normalised metric by sqrt(c), hence the vertex count
  // of a unit mesh by about sqrt(c) too.
  const double c = 4.;
  auto hessian = [c](const Eigen::Vector2d& q) {
    const double x = q[0], y = q[1], u = std::exp((x * x + y * y) / 10.);
    Eigen::Matrix2d H;
    H << 0.2 + x * x / 25., x * y / 25., x * y / 25., 0.2 + y * y / 25.;
    return Eigen::Matrix2d(c * u * H);
  };
  const auto metric = CGAL::LCT::make_hessian_metric_field<2>(hessian);

  // At most 20 outer iterations (edge-length regularisation + relaxation), beta = 1.5; the result
  // is written into ct.
  CT ct;
  const CGAL::Mesh_optimization_return_code rc =
    CGAL::lct_optimize_mesh_2(cdt, ct, metric, lct::number_of_iterations(20).edge_length_ratio(1.5));

  // Count what is in the domain now.
  std::size_t in_domain = 0, constrained = 0;
  for(auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f)
    if(f->is_in_domain()) ++in_domain;
  for(auto e = ct.finite_edges_begin(); e != ct.finite_edges_end(); ++e)
    if(ct.is_constrained(*e)) ++constrained;
  std::cout << "valid:          " << (ct.is_valid() ? "yes" : "no") << "\n";
  std::cout << "optimised mesh: " << ct.number_of_vertices() << " vertices, " << in_domain
            << " faces in the domain, " << constrained << " constrained edges\n"
            << "return code:    " << int(rc)
            << (rc == CGAL::CONVERGENCE_REACHED ? " (CONVERGENCE_REACHED)" : "") << "\n";
  return 0;
}
