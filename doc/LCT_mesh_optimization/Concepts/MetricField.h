/*!
\ingroup PkgLCTConcepts
\cgalConcept

A metric field maps a point \f$ x \f$ of \f$ \mathbb{R}^d \f$ to a symmetric positive definite
\f$ d \times d \f$ tensor \f$ M(x) \f$, the Riemannian metric that encodes the desired sizes,
orientations and aspect ratios of the mesh elements: the metric length of a vector \f$ v \f$ at
\f$ x \f$ is \f$ \sqrt{v^T M(x)\, v} \f$, and the meshers aim at edges of metric length about the
target edge length \f$ L \f$ (1 by default) and at triangles that are equilateral in metric space.
The metric length of an edge \f$ pq \f$ is computed as \f$ \sqrt{(q-p)^T \frac{M(p)+M(q)}{2} (q-p)} \f$.

A model is passed by `const` reference to `CGAL::lct_optimize_mesh_2()`,
`CGAL::LCT::mesh_polygon_2()`, `CGAL::LCT::optimize_triangle_mesh_2()` and
`CGAL::LCT::compute_quality_report_2()`, and its `operator()` is called many times: once per
vertex and per trial position of the line search, at edge midpoints when splitting, and at
sample points when estimating a vertex count. It must return a finite symmetric positive
definite tensor at every point of the domain and of a small neighbourhood of it (trial positions
are inside the domain, but the final worst-element pass may probe a little outside it near the
boundary; such probes are skipped if the tensor is not positive definite). A NaN or
non-positive-definite tensor at a vertex, a boundary sample, an edge midpoint or a line-search
trial position makes the function throw `CGAL::LCT::Invalid_input_error` naming the point. The model must be copy constructible (`CGAL::LCT::Scaled_metric_field` stores
a copy, as the `number_of_vertices` named parameter does).

The 2D functions of this package require `dimension == 2`. The metric field classes are
templated on the dimension for the planned 3D meshers.

\cgalHasModel `CGAL::LCT::Uniform_metric_field<D>`
\cgalHasModel `CGAL::LCT::Hessian_metric_field<D, HessianFunctor>`
\cgalHasModel `CGAL::LCT::Functor_metric_field<D, F>`
\cgalHasModel `CGAL::LCT::Interpolated_metric_field_2`
\cgalHasModel `CGAL::LCT::Interpolated_metric_field_3`
\cgalHasModel `CGAL::LCT::Scaled_metric_field<MetricField>`
*/
class MetricField
{
public:
  /// \name Types
  /// @{

  /*!
  the dimension \f$ d \f$ of the ambient space (2 for the functions of this package).
  */
  static constexpr int dimension = unspecified_value;

  /*!
  the point type, `Eigen::Matrix<double, dimension, 1>`.
  */
  typedef unspecified_type Point;

  /*!
  the tensor type, `Eigen::Matrix<double, dimension, dimension>`.
  */
  typedef unspecified_type Tensor;

  /// @}

  /// \name Operations
  /// @{

  /*!
  returns the metric tensor \f$ M(x) \f$ at `x`, symmetric positive definite and finite.
  */
  Tensor operator()(const Point& x) const;

  /// @}
}; /* end MetricField */
