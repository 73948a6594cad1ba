// Must NOT compile: a Constrained_Delaunay_triangulation_2 cannot hold the optimised mesh (which
// is not Delaunay), so the in-place lct_optimize_mesh_2 refuses it with a static_assert naming the
// overload with an output triangulation. Built by the test CompileFail.OptimizeCdtInPlace.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/Uniform_metric_field.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Constrained_Delaunay_triangulation_2<K> CDT;

int main()
{
  CDT cdt;
  CGAL::lct_optimize_mesh_2(cdt, CGAL::LCT::Uniform_metric_field<2>());
  return 0;
}
