// lct_mesh_polygon_2: mesh a polygonal domain from its boundary with CGAL::LCT::mesh_polygon_2()
// for a user-given metric, then measure the result with compute_quality_report_2() and draw it
// with IO::write_svg_chi(). The domain is an L-shaped polygon with a square hole; the metric
// stretches the triangles along circles around the origin.

#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/IO/SVG.h>

#include <array>
#include <cmath>
#include <iostream>
#include <vector>

typedef Eigen::Vector2d Point;
typedef Eigen::Matrix2d Tensor;

namespace lct = CGAL::LCT::parameters;

int main()
{
  // First loop: the outer boundary; further loops: holes (any orientation).
  const std::vector<std::vector<Point>> loops = {
    {Point(0, 0), Point(2, 0), Point(2, 1), Point(1, 1), Point(1, 2), Point(0, 2)},
    {Point(0.3, 0.3), Point(0.7, 0.3), Point(0.7, 0.7), Point(0.3, 0.7)}};

  // M(x) = (1/h^2) (lambda^2 e e^T + t t^T), e the radial and t the tangential unit vector:
  // unit metric edges are h long along the circles and h/lambda across them.
  const double h = 0.08, lambda = 4.;
  auto circular = [h, lambda](const Point& x) {
    const double r = x.norm();
    const Point e = r > 1e-12 ? Point(x / r) : Point(1, 0);
    const Tensor M = (lambda * lambda - 1.) * e * e.transpose() + Tensor::Identity();
    return Tensor(M / (h * h));
  };
  const auto metric = CGAL::LCT::make_functor_metric_field<2>(circular);

  // Boundary split to unit metric length, CDT of the boundary vertices, then the alternating
  // LCT loop (split/collapse to [L/beta, beta L], Newton relaxation, energy flips).
  std::vector<Point> points;
  std::vector<std::array<int, 3>> triangles;
  const CGAL::Mesh_optimization_return_code rc =
    CGAL::LCT::mesh_polygon_2(loops, metric, points, triangles, lct::time_limit(10));

  // Quality measured in metric space: xi, theta, chi, r6, LCT energy.
  const CGAL::LCT::Quality_report_2 q = CGAL::LCT::compute_quality_report_2(points, triangles, metric);

  // Triangles coloured by their area quality chi (1 = optimal).
  std::vector<std::array<double, 2>> xy;
  for(const Point& p : points) xy.push_back({{p[0], p[1]}});
  CGAL::LCT::IO::Svg_options options;
  options.title = "L-shape with a hole, circular anisotropy";
  CGAL::LCT::IO::write_svg_chi("lct_mesh_polygon_2.svg", xy, triangles, q.triangle_chi, options);

  std::cout << "return code " << int(rc) << ", wrote lct_mesh_polygon_2.svg\n" << q.to_json();
  return 0;
}
