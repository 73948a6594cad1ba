// lct_adapt: one step of the adaptive loop. Reads a mesh (2D triangles, 3D tetrahedra, or a
// triangle surface in 3D) and one or more P1 fields on it, recovers their Hessians (tangential
// on a surface), builds the metric (L^p at a target complexity, or L^inf for an error tolerance;
// size, anisotropy and gradation bounds; several fields intersected), remeshes the same domain
// with LCT (boundary, interfaces, feature lines, corners and references kept), and writes the new
// mesh, and if asked the metric and the fields on it.
//
//   lct_adapt --mesh m.mesh --field u.sol --complexity 2000 -o new.mesh --field-out u_new.sol
#include "lct_tool_arguments.h"
#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/lct_optimize_mesh_3.h>
#include <CGAL/LCT/Hessian_recovery.h>
#include <CGAL/LCT/Metric_operations.h>
#include <CGAL/LCT/Interpolated_metric_field.h>
#include <CGAL/LCT/Interpolated_surface_metric_field.h>
#include <CGAL/LCT/Quality_report_surface.h>
#include <CGAL/LCT/IO/Surface_mesh_input.h>
#include <CGAL/Polygon_mesh_processing/anisotropic_remeshing.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/IO/Gmsh.h>
#include <CGAL/LCT/version.h>
#include <CGAL/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace lct = CGAL::LCT::parameters;
using CGAL::LCT::Invalid_input_error;

static void usage(std::ostream& os)
{
  os << "usage: lct_adapt --mesh M.mesh --field U.sol [--field V.sol ...] (--complexity N | --vertices N | --error E)\n"
        "                 -o OUT.mesh [options]\n"
        "  --mesh M.mesh           the mesh the fields live on: 2D Triangles (Edges = boundary and interfaces, with\n"
        "                          their references), 3D Tetrahedra (Triangles = boundary faces with references), or\n"
        "                          a 3D surface: Triangles and no Tetrahedra (Edges = feature lines; edges between\n"
        "                          triangle references and creases of 60 degrees or more are feature lines too);\n"
        "                          Medit .mesh or Gmsh .msh\n"
        "  --field U.sol           Medit .sol, SolAtVertices with scalar fields (type 1; each one is a field), as\n"
        "                          written by FreeFem++'s savesol or MMG; several fields: their metrics are intersected\n"
        "  --complexity N          target complexity of the metric (integral of sqrt det M; about 1.15 N vertices in\n"
        "                          2D and on surfaces, 1.6 N in 3D)\n"
        "  --vertices N            aim at N vertices (the mesher scales the metric to hit it)\n"
        "  --error E               L^inf interpolation error tolerance (M = c_d/E |H|) instead of a complexity\n"
        "  --norm P                L^p norm of the interpolation error the metric is optimal for (default 2)\n"
        "  --hmin H  --hmax H      size bounds (default: none, the bounding-box diagonal)\n"
        "  --max-anisotropy A      largest ratio of the sizes along the principal directions (default: none)\n"
        "  --gradation G           metric-space gradation ratio (as MMG's -hgrad; default: none)\n"
        "  --hausdorff E           surfaces: the metric is intersected with the geometric one of chords sagging by\n"
        "                          E times the bounding-box diagonal (sizes sqrt(8 E diag / |k|) along the principal\n"
        "                          curvatures, as MMG's -hausd; default 1e-3, 0: none)\n"
        "  --time-limit S          seconds for the remeshing\n"
        "  -o OUT.mesh             the new mesh (Medit .mesh or Gmsh .msh)\n"
        "  --metric-out F.sol      the metric on the input mesh (SolAtVertices, symmetric tensors)\n"
        "  --metric-only           write the metric (--metric-out) and stop: no remeshing, no -o\n"
        "  --field-out F.sol       the fields interpolated linearly on the new mesh's vertices\n"
        "  --quiet                 no progress output;   --version   print the version and exit\n";
}

using lct_tool::parse_number;

struct Options
{
  std::string mesh, out, metric_out, field_out;
  std::vector<std::string> fields;
  double complexity = 0, error = 0, norm = 2, hmin = 0, hmax = 0, anisotropy = 0, gradation = 0, time_limit = 0;
  double hausdorff = 1e-3; // surfaces: the geometric metric's tolerance, relative to the diagonal (0: none)
  std::size_t vertices = 0;
  bool quiet = false, metric_only = false;
};

struct Progress
{
  bool quiet = false;
  void after_iteration(const CGAL::LCT::Iteration_info& i) const
  {
    if(quiet) return;
    std::cerr << "  iteration " << i.iteration << ": " << i.vertices << " vertices, +" << i.splits << " splits, -"
              << i.collapses << " collapses, " << i.flips << " flips, " << i.moves << " moves, " << i.seconds << " s"
              << lct_tool::time_left(i.seconds_left) << "\n";
  }
};

/// the scalar fields of the .sol files, each one value per vertex
static std::vector<std::vector<double>> read_fields(const Options& o, int dim, std::size_t nv)
{
  std::vector<std::vector<double>> fields;
  for(const auto& f : o.fields) {
    const CGAL::LCT::IO::Medit_sol s = CGAL::LCT::IO::read_medit_sol(f);
    if(s.dimension != dim)
      throw CGAL::LCT::File_format_error(f, 0, "solution of dimension " + std::to_string(s.dimension) + " for a " +
                                                  std::to_string(dim) + "D mesh");
    if(s.n_vertices != nv)
      throw CGAL::LCT::File_format_error(f, 0, std::to_string(s.n_vertices) + " values for the " + std::to_string(nv) +
                                                  " vertices of " + o.mesh);
    const int w = s.components_per_vertex();
    int col = 0;
    for(int t : s.types) {
      if(t == 1) {
        std::vector<double> u(nv);
        for(std::size_t v = 0; v < nv; ++v) u[v] = s.values[v * w + col];
        fields.push_back(u);
      }
      col += t == 1 ? 1 : t == 2 ? dim : dim * (dim + 1) / 2;
    }
  }
  if(fields.empty()) throw Invalid_input_error("no scalar field (type 1) in the --field files");
  return fields;
}

/// the metric at the input vertices: one per field, intersected, scaled back to the complexity
template <int D>
std::vector<Eigen::Matrix<double, D, D>> build_metric(const Options& o, const std::vector<Eigen::Matrix<double, D, 1>>& p,
                                                      const std::vector<std::array<int, D + 1>>& s,
                                                      const std::vector<std::vector<double>>& fields)
{
  typedef Eigen::Matrix<double, D, D> Mat;
  // the complexity asked of each field's metric (for --vertices, the mesher rescales afterwards)
  const double N = o.complexity > 0 ? o.complexity : o.vertices / (D == 2 ? 1.15 : 1.6);
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Matrix<double, D, 1> lo = p[0], hi = p[0];
  for(const auto& x : p) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  const double hmax = o.hmax > 0 ? o.hmax : (hi - lo).norm();
  const double aniso = o.anisotropy > 0 ? o.anisotropy : inf;
  const auto base = lct::minimum_size(o.hmin).maximum_size(hmax).maximum_anisotropy(aniso).norm_exponent(o.norm);
  std::vector<Mat> M;
  for(std::size_t f = 0; f < fields.size(); ++f) {
    const std::vector<Mat> H = CGAL::LCT::recover_hessians<D>(p, s, fields[f]);
    std::vector<Mat> Mf;
    // the gradation comes last, on the intersection
    if(o.error > 0) Mf = CGAL::LCT::hessian_metrics<D>(p, s, H, base.interpolation_error(o.error));
    else Mf = CGAL::LCT::hessian_metrics<D>(p, s, H, base.target_complexity(N));
    if(M.empty()) M = Mf;
    else
      for(std::size_t v = 0; v < M.size(); ++v) M[v] = CGAL::LCT::intersect_metrics<D>(M[v], Mf[v]);
  }
  if(o.error > 0) {
    if(o.gradation > 1) CGAL::LCT::grade_metrics<D, D + 1>(p, s, M, o.gradation);
    for(auto& m : M) m = CGAL::LCT::bound_metric<D>(m, o.hmin, hmax, aniso);
    return M;
  }
  if(fields.size() == 1 && !(o.gradation > 1)) return M;
  if(o.gradation > 1)
    return CGAL::LCT::scale_metrics_to_complexity<D>(
      p, s, M, lct::target_complexity(N).minimum_size(o.hmin).maximum_size(hmax).maximum_anisotropy(aniso).gradation(o.gradation));
  return CGAL::LCT::scale_metrics_to_complexity<D>(
    p, s, M, lct::target_complexity(N).minimum_size(o.hmin).maximum_size(hmax).maximum_anisotropy(aniso));
}

/// for each query point, the index of the closest of the given facets (segments in 2D,
/// triangles in 3D), through a uniform grid over the facets' boxes
template <int D>
std::vector<int> closest_facets(const std::vector<Eigen::Matrix<double, D, 1>>& p, const std::vector<std::array<int, D>>& facets,
                                const std::vector<Eigen::Matrix<double, D, 1>>& queries)
{
  typedef Eigen::Matrix<double, D, 1> P;
  std::vector<int> r(queries.size(), -1);
  if(facets.empty()) return r;
  // facets of dimension D-1 in R^D: the closest point by the simplex locator's face routine would
  // need D+1 vertices; a direct projection is short enough here
  auto dist2 = [&](const P& x, const std::array<int, D>& f) {
    if constexpr(D == 2) {
      const P a = p[f[0]], b = p[f[1]];
      const double t = std::max(0., std::min(1., (x - a).dot(b - a) / std::max(1e-300, (b - a).squaredNorm())));
      return (a + t * (b - a) - x).squaredNorm();
    } else {
      const P a = p[f[0]], b = p[f[1]], c = p[f[2]];
      Eigen::Matrix<double, 3, 2> E;
      E.col(0) = b - a; E.col(1) = c - a;
      const Eigen::Vector2d l = (E.transpose() * E).ldlt().solve(E.transpose() * (x - a));
      if(l[0] >= 0 && l[1] >= 0 && l[0] + l[1] <= 1) return (a + E * l - x).squaredNorm();
      double best = std::numeric_limits<double>::max();
      const P v[3] = {a, b, c};
      for(int k = 0; k < 3; ++k) {
        const P s = v[k], e = v[(k + 1) % 3];
        const double t = std::max(0., std::min(1., (x - s).dot(e - s) / std::max(1e-300, (e - s).squaredNorm())));
        best = std::min(best, (s + t * (e - s) - x).squaredNorm());
      }
      return best;
    }
  };
  P lo = p[facets[0][0]], hi = lo;
  for(const auto& f : facets) for(int k = 0; k < D; ++k) { lo = lo.cwiseMin(p[f[k]]); hi = hi.cwiseMax(p[f[k]]); }
  const P ext = (hi - lo).cwiseMax(P::Constant(1e-12 * std::max(1., (hi - lo).norm())));
  const double side = std::pow(ext.prod() / double(facets.size()), 1. / D) * 2;
  std::array<int, D> n;
  for(int k = 0; k < D; ++k) n[k] = std::max(1, std::min(1024, int(ext[k] / std::max(side, 1e-300))));
  auto cell = [&](const P& x, int k) { return std::max(0, std::min(n[k] - 1, int((x[k] - lo[k]) / ext[k] * n[k]))); };
  auto index = [&](const std::array<int, D>& c) { int i = 0; for(int k = D - 1; k >= 0; --k) i = i * n[k] + c[k]; return i; };
  int total = 1;
  for(int k = 0; k < D; ++k) total *= n[k];
  std::vector<std::vector<int>> grid(total);
  for(int f = 0; f < int(facets.size()); ++f) {
    P a = p[facets[f][0]], b = a;
    for(int k = 1; k < D; ++k) { a = a.cwiseMin(p[facets[f][k]]); b = b.cwiseMax(p[facets[f][k]]); }
    std::array<int, D> c0, c1, c;
    for(int k = 0; k < D; ++k) { c0[k] = cell(a, k); c1[k] = cell(b, k); }
    c = c0;
    while(true) {
      grid[index(c)].push_back(f);
      int k = 0;
      while(k < D && c[k] == c1[k]) { c[k] = c0[k]; ++k; }
      if(k == D) break;
      ++c[k];
    }
  }
  for(std::size_t q = 0; q < queries.size(); ++q) {
    std::array<int, D> c;
    for(int k = 0; k < D; ++k) c[k] = cell(queries[q], k);
    double best = std::numeric_limits<double>::max();
    const int rmax = *std::max_element(n.begin(), n.end());
    for(int rad = 0; rad <= rmax; ++rad) {
      // the facets in the shell of Chebyshev radius rad
      std::array<int, D> c0, c1, d;
      for(int k = 0; k < D; ++k) { c0[k] = std::max(0, c[k] - rad); c1[k] = std::min(n[k] - 1, c[k] + rad); }
      d = c0;
      while(true) {
        int cheb = 0;
        for(int k = 0; k < D; ++k) cheb = std::max(cheb, std::abs(d[k] - c[k]));
        if(cheb == rad)
          for(int f : grid[index(d)]) {
            const double e = dist2(queries[q], facets[f]);
            if(e < best) { best = e; r[q] = f; }
          }
        int k = 0;
        while(k < D && d[k] == c1[k]) { d[k] = c0[k]; ++k; }
        if(k == D) break;
        ++d[k];
      }
      // every facet beyond this shell is at least rad cells away
      double cellmin = std::numeric_limits<double>::max();
      for(int k = 0; k < D; ++k) cellmin = std::min(cellmin, ext[k] / n[k]);
      if(r[q] >= 0 && rad * cellmin > std::sqrt(best)) break;
    }
  }
  return r;
}

template <int D>
std::vector<Eigen::Matrix<double, D, 1>> points_of(const CGAL::LCT::IO::Medit_mesh& m)
{
  std::vector<Eigen::Matrix<double, D, 1>> p;
  for(const auto& v : m.vertices) {
    Eigen::Matrix<double, D, 1> x;
    for(int k = 0; k < D; ++k) x[k] = v[k];
    p.push_back(x);
  }
  return p;
}

/// the references of the new mesh's elements: each one takes that of the input element
/// containing its centroid
template <int D>
std::vector<int> element_refs(const std::vector<Eigen::Matrix<double, D, 1>>& p0, const std::vector<std::array<int, D + 1>>& s0,
                              const std::vector<int>& refs0, const std::vector<Eigen::Matrix<double, D, 1>>& p,
                              const std::vector<std::array<int, D + 1>>& s)
{
  if(refs0.size() != s0.size()) return std::vector<int>(s.size(), 0);
  std::vector<Eigen::Matrix<double, D, 1>> c;
  for(const auto& t : s) {
    Eigen::Matrix<double, D, 1> x = Eigen::Matrix<double, D, 1>::Zero();
    for(int k = 0; k <= D; ++k) x += p[t[k]];
    c.push_back(x / (D + 1));
  }
  const CGAL::LCT::internal::Simplex_locator<D> loc(p0, s0);
  std::vector<int> r;
  for(const auto& x : c) {
    int t;
    std::array<double, D + 1> b;
    loc.locate(x, t, b);
    r.push_back(refs0[t]);
  }
  return r;
}

template <int D>
std::vector<Eigen::Matrix<double, D, 1>> facet_centroids(const std::vector<Eigen::Matrix<double, D, 1>>& p,
                                                         const std::vector<std::array<int, D>>& f)
{
  std::vector<Eigen::Matrix<double, D, 1>> c;
  for(const auto& e : f) {
    Eigen::Matrix<double, D, 1> x = Eigen::Matrix<double, D, 1>::Zero();
    for(int k = 0; k < D; ++k) x += p[e[k]];
    c.push_back(x / D);
  }
  return c;
}

static void write_fields(const std::string& file, int dim, const std::vector<std::vector<double>>& f)
{
  CGAL::LCT::IO::Medit_sol s;
  s.dimension = dim;
  s.types.assign(f.size(), 1);
  s.n_vertices = f[0].size();
  for(std::size_t v = 0; v < s.n_vertices; ++v)
    for(const auto& u : f) s.values.push_back(u[v]);
  CGAL::LCT::IO::write_medit_sol(file, s);
}

static int write_metric_2(const std::string& file, const std::vector<Eigen::Matrix2d>& M)
{
  std::vector<std::array<double, 4>> T;
  for(const auto& x : M) T.push_back({{x(0, 0), x(0, 1), x(1, 0), x(1, 1)}});
  CGAL::LCT::IO::write_medit_sol(file, CGAL::LCT::IO::tensors_to_sol_2(T));
  return 0;
}

static int write_metric_3(const std::string& file, const std::vector<Eigen::Matrix3d>& M)
{
  std::vector<std::array<double, 9>> T;
  for(const auto& x : M) T.push_back({{x(0, 0), x(0, 1), x(0, 2), x(1, 0), x(1, 1), x(1, 2), x(2, 0), x(2, 1), x(2, 2)}});
  CGAL::LCT::IO::write_medit_sol(file, CGAL::LCT::IO::tensors_to_sol_3(T));
  return 0;
}

static int run_2(const Options& o, const CGAL::LCT::IO::Medit_mesh& m)
{
  typedef Eigen::Vector2d P2;
  typedef Eigen::Matrix2d M2;
  if(m.triangles.empty()) throw CGAL::LCT::File_format_error(o.mesh, 0, "no Triangles: a 2D mesh is needed");
  const std::vector<P2> p0 = points_of<2>(m);
  {
    // the mesh is checked (degenerate, inverted, non-manifold) before the Hessians are recovered on it
    CGAL::LCT::internal::Triangle_mesh_2 check;
    CGAL::LCT::internal::build_mesh_from_triangles(p0, m.triangles, {}, check);
  }
  const auto fields = read_fields(o, 2, p0.size());
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<M2> M = build_metric<2>(o, p0, m.triangles, fields);
  if(o.metric_only) return write_metric_2(o.metric_out, M);
  const CGAL::LCT::Interpolated_metric_field_2 metric(p0, m.triangles, M, CGAL::LCT::Interpolated_metric_field_2::LOG_EUCLIDEAN);
  // corners: the input's, and the vertices where the constrained edges branch, end or change reference
  std::map<int, std::set<int>> refs_at;
  std::map<int, int> degree;
  for(std::size_t e = 0; e < m.edges.size(); ++e)
    for(int k = 0; k < 2; ++k) {
      ++degree[m.edges[e][k]];
      refs_at[m.edges[e][k]].insert(e < m.edge_refs.size() ? m.edge_refs[e] : 0);
    }
  std::vector<int> corners = m.corners;
  corners.insert(corners.end(), m.required_vertices.begin(), m.required_vertices.end());
  for(const auto& d : degree)
    if(d.second != 2 || refs_at[d.first].size() > 1) corners.push_back(d.first);
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  if(m.edges.empty() && !o.quiet)
    std::cerr << "lct_adapt: warning: " << o.mesh << " has no Edges; the boundary is found from the triangles, with reference 1\n";

  std::vector<P2> p = p0;
  std::vector<std::array<int, 3>> t = m.triangles;
  std::vector<std::array<int, 2>> cons = m.edges, cons_out;
  if(cons.empty()) { // the boundary edges of the triangulation
    std::map<std::pair<int, int>, int> cnt;
    for(const auto& tr : t)
      for(int k = 0; k < 3; ++k) ++cnt[{std::min(tr[k], tr[(k + 1) % 3]), std::max(tr[k], tr[(k + 1) % 3])}];
    for(const auto& kv : cnt) if(kv.second == 1) cons.push_back({{kv.first.first, kv.first.second}});
  }
  const auto np = lct::number_of_vertices(o.vertices).maximum_running_time(o.time_limit).visitor(Progress{o.quiet});
  const CGAL::Mesh_optimization_return_code rc = CGAL::LCT::optimize_triangle_mesh_2(p, t, cons, metric, np, corners, &cons_out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  CGAL::LCT::IO::Medit_mesh out;
  out.dimension = 2;
  for(const auto& x : p) out.vertices.push_back({{x[0], x[1], 0.}});
  out.vertex_refs.assign(p.size(), 0);
  out.triangles = t;
  out.triangle_refs = element_refs<2>(p0, m.triangles, m.triangle_refs, p, t);
  out.edges = cons_out;
  const auto near = closest_facets<2>(p0, cons, facet_centroids<2>(p, cons_out));
  for(std::size_t e = 0; e < cons_out.size(); ++e) {
    const int r = near[e] >= 0 && std::size_t(near[e]) < m.edge_refs.size() ? m.edge_refs[near[e]] : 1;
    out.edge_refs.push_back(r);
    for(int k = 0; k < 2; ++k) out.vertex_refs[cons_out[e][k]] = r;
  }
  for(int c : corners) // the corners are kept: the output vertex at the same place
    for(std::size_t v = 0; v < p.size(); ++v)
      if((p[v] - p0[c]).norm() == 0) { out.corners.push_back(int(v)); break; }
  CGAL::LCT::IO::write_mesh_file(o.out, out);
  if(!o.metric_out.empty()) write_metric_2(o.metric_out, M);
  if(!o.field_out.empty()) {
    std::vector<std::vector<double>> f;
    for(const auto& u : fields) f.push_back(CGAL::LCT::transfer_field<2>(p0, m.triangles, u, p));
    write_fields(o.field_out, 2, f);
  }
  const auto q = CGAL::LCT::compute_quality_report_2(p, t, metric);
  std::cerr << "lct_adapt: " << q.vertices << " vertices, " << q.triangles << " triangles in " << seconds
            << " s (return code " << int(rc) << ", metric complexity "
            << CGAL::LCT::metric_complexity<2>(p0, m.triangles, M) << ")\n"
            << "  xi    min/avg " << q.xi.min << " / " << q.xi.avg << "\n"
            << "  theta min/avg " << q.theta.min << " / " << q.theta.avg << " deg, " << q.percent_theta_below_30
            << "% below 30 deg\n";
  return 0;
}

static int run_3(const Options& o, const CGAL::LCT::IO::Medit_mesh& m)
{
  typedef Eigen::Vector3d P3;
  typedef Eigen::Matrix3d M3;
  if(m.tetrahedra.empty()) throw CGAL::LCT::File_format_error(o.mesh, 0, "no Tetrahedra: a 3D mesh is needed");
  const std::vector<P3> p0 = points_of<3>(m);
  CGAL::LCT::internal::validate_tetrahedra(p0, m.tetrahedra); // before the Hessians are recovered on it
  const auto fields = read_fields(o, 3, p0.size());
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<M3> M = build_metric<3>(o, p0, m.tetrahedra, fields);
  if(o.metric_only) return write_metric_3(o.metric_out, M);
  const CGAL::LCT::Interpolated_metric_field_3 metric(p0, m.tetrahedra, M, CGAL::LCT::Interpolated_metric_field_3::LOG_EUCLIDEAN);
  CGAL::LCT::Tetrahedral_mesh_3 mesh;
  mesh.points = p0;
  mesh.tetrahedra = m.tetrahedra;
  mesh.subdomains = m.tetrahedron_refs;
  const auto np = lct::number_of_vertices(o.vertices).maximum_running_time(o.time_limit).visitor(Progress{o.quiet});
  const CGAL::Mesh_optimization_return_code rc = CGAL::LCT::optimize_tetrahedral_mesh(mesh, metric, np);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  CGAL::LCT::IO::Medit_mesh out;
  out.dimension = 3;
  for(const auto& x : mesh.points) out.vertices.push_back({{x[0], x[1], x[2]}});
  out.vertex_refs.assign(mesh.points.size(), 0);
  out.tetrahedra = mesh.tetrahedra;
  out.tetrahedron_refs = mesh.subdomains.empty() ? std::vector<int>(mesh.tetrahedra.size(), 1) : mesh.subdomains;
  out.triangles = mesh.boundary_faces;
  // boundary face references: the input's boundary face closest to each new face's centroid
  // (the input's patches otherwise)
  const auto near = closest_facets<3>(p0, m.triangles, facet_centroids<3>(mesh.points, mesh.boundary_faces));
  for(std::size_t f = 0; f < mesh.boundary_faces.size(); ++f) {
    const int r = near[f] >= 0 && std::size_t(near[f]) < m.triangle_refs.size() ? m.triangle_refs[near[f]]
                                                                                 : mesh.boundary_patches[f] + 1;
    out.triangle_refs.push_back(r);
    for(int k = 0; k < 3; ++k) out.vertex_refs[mesh.boundary_faces[f][k]] = r;
  }
  CGAL::LCT::IO::write_mesh_file(o.out, out);
  if(!o.metric_out.empty()) write_metric_3(o.metric_out, M);
  if(!o.field_out.empty()) {
    std::vector<std::vector<double>> f;
    for(const auto& u : fields) f.push_back(CGAL::LCT::transfer_field<3>(p0, m.tetrahedra, u, mesh.points));
    write_fields(o.field_out, 3, f);
  }
  const auto q = CGAL::LCT::compute_quality_report_3(mesh.points, mesh.tetrahedra, metric);
  std::cerr << "lct_adapt: " << q.vertices << " vertices, " << q.tetrahedra << " tetrahedra in " << seconds
            << " s (return code " << int(rc) << ", metric complexity "
            << CGAL::LCT::metric_complexity<3>(p0, m.tetrahedra, M) << ")\n"
            << "  dihedral min/avg " << q.theta.min << " / " << q.theta.avg << " deg, " << q.slivers << " slivers\n";
  return 0;
}

/// the metric at the vertices of a triangle surface: as build_metric, in each vertex's tangent
/// frame (surface_hessian_metrics; several fields intersected there, then scaled back)
static std::vector<Eigen::Matrix3d> build_surface_metric(const Options& o, const std::vector<Eigen::Vector3d>& p,
                                                         const std::vector<std::array<int, 3>>& t,
                                                         const std::vector<std::vector<double>>& fields)
{
  namespace in = CGAL::LCT::internal;
  const double N = o.complexity > 0 ? o.complexity : o.vertices / 1.15;
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = p[0], hi = p[0];
  for(const auto& x : p) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  const double hmax = o.hmax > 0 ? o.hmax : (hi - lo).norm();
  const double aniso = o.anisotropy > 0 ? o.anisotropy : inf;
  const auto base = lct::minimum_size(o.hmin).maximum_size(hmax).maximum_anisotropy(aniso).norm_exponent(o.norm);
  auto one_field = [&](const std::vector<double>& u, bool graded) {
    const auto H = CGAL::LCT::recover_surface_hessians(p, t, u);
    if(o.error > 0)
      return graded ? CGAL::LCT::surface_hessian_metrics(p, t, H, base.interpolation_error(o.error).gradation(o.gradation))
                    : CGAL::LCT::surface_hessian_metrics(p, t, H, base.interpolation_error(o.error));
    return graded ? CGAL::LCT::surface_hessian_metrics(p, t, H, base.target_complexity(N).gradation(o.gradation))
                  : CGAL::LCT::surface_hessian_metrics(p, t, H, base.target_complexity(N));
  };
  if(fields.size() == 1) return one_field(fields[0], o.gradation > 1);
  // several fields: each one's metric in the tangent frames, intersected, then bounded, graded
  // and (for a complexity) scaled back to it, as the 2D and 3D steps do
  const auto F = in::surface_frames(p, t);
  std::vector<Eigen::Matrix2d> M;
  for(const auto& u : fields) {
    const auto Mf = one_field(u, false);
    for(std::size_t v = 0; v < p.size(); ++v) {
      const Eigen::Matrix2d m = F[v].transpose() * Mf[v] * F[v];
      if(M.size() < p.size()) M.push_back(m);
      else M[v] = CGAL::LCT::intersect_metrics<2>(M[v], m);
    }
  }
  const std::string who = "lct_adapt";
  const in::Metric_bounds bounds(o.gradation > 1 ? base.gradation(o.gradation) : base, p, who);
  if(o.error > 0) bounds.apply<2, 3>(p, o.gradation > 1 ? in::simplex_edges<3>(t) : std::vector<std::array<int, 2>>(), F, M);
  else M = in::scale_to_complexity_in_frames<2, 3, 3>(p, t, M, F, N, bounds, who);
  std::vector<Eigen::Matrix3d> R(p.size());
  for(std::size_t v = 0; v < p.size(); ++v) R[v] = F[v] * M[v] * F[v].transpose();
  return R;
}

/// the metric of a surface intersected with its geometric metric (as MMG's -hausd): sizes
/// h_i = sqrt(8 eps / |k_i|) along the principal directions, for which a chord sags by eps
/// (the absolute tolerance: `hausdorff` times the bounding-box diagonal)
static std::vector<Eigen::Matrix3d> with_geometric_metric(const std::vector<Eigen::Vector3d>& p, const std::vector<std::array<int, 3>>& t,
                                                          std::vector<Eigen::Matrix3d> M, double hausdorff)
{
  namespace in = CGAL::LCT::internal;
  if(!(hausdorff > 0)) return M;
  Eigen::Vector3d lo = p[0], hi = p[0];
  for(const auto& x : p) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  const double eps = hausdorff * (hi - lo).norm();
  const auto curv = in::estimate_curvature_tensors(p, t, 2);
  const auto F = in::surface_frames(p, t);
  for(std::size_t v = 0; v < p.size(); ++v) {
    const Eigen::Matrix2d g = F[v].transpose() * in::curvature_metric(curv[v], 1e-4) * F[v] / (8. * eps);
    const Eigen::Matrix2d m = F[v].transpose() * M[v] * F[v];
    if(!g.allFinite()) continue; // a vertex whose curvature could not be estimated keeps its metric
    M[v] = F[v] * CGAL::LCT::intersect_metrics<2>(m, g) * F[v].transpose();
  }
  return M;
}

/// a triangle surface: its features (the input's Edges, the borders between triangle references,
/// creases of 60 degrees or more) and corners (Corners, RequiredVertices) are kept; vertices stay
/// on the input surface, the tensors are interpolated at the closest point
static int run_surface(const Options& o, const CGAL::LCT::IO::Medit_mesh& m)
{
  typedef Eigen::Vector3d P3;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Surface_mesh<K::Point_3> Mesh;
  const std::vector<P3> p0 = points_of<3>(m);
  {
    // the surface is checked (non-manifold, inconsistently oriented, degenerate) before the
    // Hessians are recovered on it; every vertex must be on a triangle (the fields are per vertex)
    std::vector<char> used(p0.size(), 0);
    for(const auto& tr : m.triangles)
      for(int v : tr) if(v >= 0 && std::size_t(v) < p0.size()) used[v] = 1;
    for(std::size_t v = 0; v < p0.size(); ++v)
      if(!used[v]) throw Invalid_input_error("vertex " + std::to_string(v + 1) + " is on no triangle of the surface");
    CGAL::LCT::internal::Triangle_mesh<3> check;
    CGAL::LCT::internal::build_surface_mesh(p0, m.triangles, {}, {}, check);
  }
  const auto fields = read_fields(o, 3, p0.size());
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Eigen::Matrix3d> M =
    with_geometric_metric(p0, m.triangles, build_surface_metric(o, p0, m.triangles, fields), o.hausdorff);
  if(o.metric_only) return write_metric_3(o.metric_out, M);
  const CGAL::LCT::Interpolated_surface_metric_field metric(p0, m.triangles, M);

  Mesh mesh;
  std::vector<Mesh::Vertex_index> vid;
  for(const auto& x : p0) vid.push_back(mesh.add_vertex(K::Point_3(x[0], x[1], x[2])));
  for(const auto& tr : m.triangles)
    if(mesh.add_face(vid[tr[0]], vid[tr[1]], vid[tr[2]]) == Mesh::null_face())
      throw Invalid_input_error("the triangles do not form an oriented 2-manifold");
  auto ecm = mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  auto vcm = mesh.add_property_map<Mesh::Vertex_index, bool>("v:corner", false).first;
  CGAL::LCT::IO::mark_feature_edges(mesh, ecm, 60.);
  for(const auto& e : m.edges) {
    const auto h = mesh.halfedge(vid[e[0]], vid[e[1]]);
    if(h == Mesh::null_halfedge())
      throw Invalid_input_error("edge (" + std::to_string(e[0] + 1) + ", " + std::to_string(e[1] + 1) + ") is no edge of a triangle");
    ecm[mesh.edge(h)] = true;
  }
  if(m.triangle_refs.size() == m.triangles.size())
    for(auto e : mesh.edges()) {
      const auto h = mesh.halfedge(e);
      if(mesh.is_border(e)) continue;
      if(m.triangle_refs[std::size_t(mesh.face(h))] != m.triangle_refs[std::size_t(mesh.face(mesh.opposite(h)))]) ecm[e] = true;
    }
  std::vector<int> corners = m.corners;
  corners.insert(corners.end(), m.required_vertices.begin(), m.required_vertices.end());
  for(int c : corners) vcm[vid[c]] = true;
  const auto np = lct::number_of_vertices(o.vertices).maximum_running_time(o.time_limit).visitor(Progress{o.quiet})
                    .edge_is_constrained_map(ecm).vertex_is_constrained_map(vcm);
  const CGAL::Mesh_optimization_return_code rc = CGAL::Polygon_mesh_processing::anisotropic_remeshing(faces(mesh), metric, mesh, np);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<P3> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::Curvature_metric_field_3::to_arrays(mesh, p, f);
  std::map<Mesh::Vertex_index, int> id;
  for(auto v : mesh.vertices()) { const int i = int(id.size()); id[v] = i; }
  CGAL::LCT::IO::Medit_mesh out;
  out.dimension = 3;
  for(const auto& x : p) out.vertices.push_back({{x[0], x[1], x[2]}});
  out.vertex_refs.assign(p.size(), 0);
  out.triangles = f;
  // triangle references: the input triangle closest to each new triangle's centroid
  const auto& ref = metric.reference();
  for(const auto& tr : f) {
    const int k = ref.locate((p[tr[0]] + p[tr[1]] + p[tr[2]]) / 3.).face;
    const int in = ref.input_face(k);
    out.triangle_refs.push_back(m.triangle_refs.size() == m.triangles.size() ? m.triangle_refs[std::size_t(in)] : 0);
  }
  // feature lines as Edges, with the reference of the closest input edge (1 where the input had none)
  std::vector<std::array<int, 3>> in_edges; // the input's Edges as flat triangles, for closest_facets
  for(const auto& e : m.edges) in_edges.push_back({{e[0], e[1], e[1]}});
  for(auto e : mesh.edges())
    if(ecm[e]) out.edges.push_back({{id[mesh.vertex(e, 0)], id[mesh.vertex(e, 1)]}});
  std::vector<P3> mids;
  for(const auto& e : out.edges) mids.push_back((p[e[0]] + p[e[1]]) / 2.);
  const auto near = in_edges.empty() ? std::vector<int>(mids.size(), -1) : closest_facets<3>(p0, in_edges, mids);
  for(std::size_t e = 0; e < out.edges.size(); ++e)
    out.edge_refs.push_back(near[e] >= 0 && std::size_t(near[e]) < m.edge_refs.size() ? m.edge_refs[near[e]] : 1);
  for(int c : corners) // the corners are kept: the output vertex at the same place
    for(std::size_t v = 0; v < p.size(); ++v)
      if((p[v] - p0[c]).norm() == 0) { out.corners.push_back(int(v)); break; }
  CGAL::LCT::IO::write_mesh_file(o.out, out);
  if(!o.metric_out.empty()) write_metric_3(o.metric_out, M);
  if(!o.field_out.empty()) {
    std::vector<std::vector<double>> fo;
    for(const auto& u : fields) {
      std::vector<double> uo;
      for(const auto& x : p) uo.push_back(metric.interpolate(u, x));
      fo.push_back(uo);
    }
    write_fields(o.field_out, 3, fo);
  }
  const auto q = CGAL::LCT::compute_quality_report_surface(p, f, metric, &ref);
  std::cerr << "lct_adapt: " << q.vertices << " vertices, " << q.triangles << " triangles on the surface in " << seconds
            << " s (return code " << int(rc) << ")\n"
            << "  xi    min/avg " << q.xi.min << " / " << q.xi.avg << "\n"
            << "  theta min/avg " << q.theta.min << " / " << q.theta.avg << " deg, " << q.percent_theta_below_30
            << "% below 30 deg; D_H " << q.hausdorff << " of the diagonal\n";
  return 0;
}

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  Options o;
  try {
    if(args.empty()) { usage(std::cerr); return 2; }
    for(std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= args.size()) throw Invalid_input_error("option " + a + " needs a value");
        return args[++i];
      };
      auto positive = [&](const char* what) {
        const double v = parse_number(value(), a);
        if(!(v > 0)) throw Invalid_input_error(a + " must be positive" + what);
        return v;
      };
      if(a == "-h" || a == "--help") { usage(std::cout); return 0; }
      else if(a == "--version") {
        std::cout << "lct_adapt (LCT_mesh_optimization) " CGAL_LCT_VERSION ", CGAL " CGAL_VERSION_STR "\n";
        return 0;
      }
      else if(a == "--mesh") o.mesh = value();
      else if(a == "--field") o.fields.push_back(value());
      else if(a == "--complexity") o.complexity = positive("");
      else if(a == "--vertices") {
        o.vertices = std::size_t(lct_tool::parse_count(value(), a, 4));
      }
      else if(a == "--error") o.error = positive("");
      else if(a == "--norm") {
        o.norm = parse_number(value(), a);
        if(!(o.norm >= 1)) throw Invalid_input_error("--norm must be at least 1");
      }
      else if(a == "--hmin") o.hmin = positive("");
      else if(a == "--hmax") o.hmax = positive("");
      else if(a == "--max-anisotropy") {
        o.anisotropy = parse_number(value(), a);
        if(!(o.anisotropy >= 1)) throw Invalid_input_error("--max-anisotropy must be at least 1");
      }
      else if(a == "--gradation") {
        o.gradation = parse_number(value(), a);
        if(!(o.gradation > 1)) throw Invalid_input_error("--gradation must be greater than 1");
      }
      else if(a == "--time-limit") o.time_limit = positive("");
      else if(a == "--hausdorff") {
        o.hausdorff = parse_number(value(), a);
        if(!(o.hausdorff >= 0 && o.hausdorff < 1)) throw Invalid_input_error("--hausdorff must be in [0, 1)");
      }
      else if(a == "-o") o.out = value();
      else if(a == "--metric-out") o.metric_out = value();
      else if(a == "--field-out") o.field_out = value();
      else if(a == "--quiet") o.quiet = true;
      else if(a == "--metric-only") o.metric_only = true;
      else throw Invalid_input_error("unknown option '" + a + "' (see --help)");
    }
    if(o.mesh.empty()) throw Invalid_input_error("--mesh is required");
    if(o.fields.empty()) throw Invalid_input_error("--field is required (one or more)");
    if(o.metric_only ? o.metric_out.empty() : o.out.empty())
      throw Invalid_input_error(o.metric_only ? "--metric-only needs --metric-out" : "-o is required");
    if(o.metric_only && o.vertices > 0) throw Invalid_input_error("--metric-only takes --complexity or --error, not --vertices");
    if(int(o.complexity > 0) + int(o.vertices > 0) + int(o.error > 0) != 1)
      throw Invalid_input_error("give exactly one of --complexity, --vertices and --error");
    if(o.hmin > 0 && o.hmax > 0 && !(o.hmin < o.hmax)) throw Invalid_input_error("--hmin must be smaller than --hmax");
    const CGAL::LCT::IO::Medit_mesh m = CGAL::LCT::IO::read_mesh_file(o.mesh);
    if(!o.quiet)
      std::cerr << "lct_adapt: " << o.mesh << ": " << m.vertices.size() << " vertices, " << o.fields.size()
                << " field file(s)\n";
    try {
      if(m.dimension == 2) return run_2(o, m);
      return m.tetrahedra.empty() && !m.triangles.empty() ? run_surface(o, m) : run_3(o, m);
    } catch(const CGAL::LCT::File_format_error&) { throw; }
    catch(const Invalid_input_error& e) { throw Invalid_input_error(o.mesh + ": " + e.what()); }
  } catch(const Invalid_input_error& e) {
    std::cerr << "lct_adapt: error: " << e.what() << "\n";
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "lct_adapt: internal error: " << e.what() << "\n";
    return 1;
  }
}
