// bench_volume: time and metric-space quality of the volume pipeline on the paper's Figs. 14, 15
// and 16, next to TetGen's quality mesher (-pq, isotropic: it does not know the metric) at about
// the same vertex count, in the same run. Figures only; never a pass/fail test.
//
//   bench_volume [--case fig14|fig15|fig16] [--no-peers] [--data-dir DIR]

#include <CGAL/LCT/mesh_volume_3.h>
#include <CGAL/LCT/Paper_metric_fields_3.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/IO/Surface_mesh_input.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>

#include "bench_format.h"

#include <iostream>
#include <string>
#include <vector>

typedef Eigen::Vector3d P3;

namespace {

struct Row
{
  std::string name;
  std::size_t vertices = 0, tets = 0;
  double seconds = 0.;
  CGAL::LCT::Quality_report_3 q;
};

void print(const Row& r)
{

  std::cout << "  " << r.name << ": " << r.vertices << " v, " << r.tets << " tets, dihedral min/avg/dev "
            << fmt(r.q.theta.min, 1) << "/" << fmt(r.q.theta.avg, 1) << "/" << fmt(r.q.theta.dev, 1) << ", rho max/avg/dev "
            << fmt(r.q.rho.max, 2) << "/" << fmt(r.q.rho.avg, 3) << "/" << fmt(r.q.rho.dev, 3) << ", slivers " << r.q.slivers
            << ", " << fmt(r.seconds, 2) << " s\n";
}

void read_surface(const std::string& file, std::vector<P3>& pts, std::vector<std::array<int, 3>>& faces)
{
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> SM;
  SM sm;
  CGAL::LCT::IO::read_triangle_surface(file, sm);
  std::vector<int> id(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for(auto v : sm.vertices()) {
    id[v.idx()] = int(pts.size());
    pts.emplace_back(sm.point(v).x(), sm.point(v).y(), sm.point(v).z());
  }
  for(auto f : sm.faces()) {
    std::array<int, 3> t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[k++] = id[v.idx()];
    faces.push_back(t);
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::string only, data = LCT_SHARED_DATA_DIR;
  bool peers = true;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--case" && i + 1 < argc) only = argv[++i];
    else if(a == "--no-peers") peers = false;
    else if(a == "--data-dir" && i + 1 < argc) data = argv[++i];
    else { std::cerr << "usage: bench_volume [--case fig14|fig15|fig16] [--no-peers] [--data-dir DIR]\n"; return 2; }
  }
  try {
    for(const std::string name : {"fig14", "fig15", "fig16"}) {
      if(!only.empty() && only != name) continue;
      const CGAL::LCT::paper::Any_metric_field_3 metric = CGAL::LCT::paper::named_metric_3(name);
      std::vector<P3> pts;
      std::vector<std::array<int, 3>> faces;
      if(metric.ball) read_surface(data + "/meshes/icosphere_2562.off", pts, faces);
      else CGAL::LCT::box_surface(P3(metric.lo[0], metric.lo[1], metric.lo[2]), P3(metric.hi[0], metric.hi[1], metric.hi[2]), 2, pts, faces);
      std::cout << name << " (" << (metric.ball ? "icosphere_2562.off" : "box") << "):\n";
      Row lct;
      lct.name = "LCT (lct_mesh_3 --metric " + name + (metric.ball ? " --surface icosphere_2562.off" : "") + ")";
      CGAL::LCT::Tetrahedral_mesh_3 out;
      CGAL::LCT::Volume_statistics st;
      CGAL::Real_timer t;
      t.start();
      CGAL::LCT::mesh_volume_from_surface(pts, faces, metric, out, CGAL::LCT::parameters::default_values(), &st);
      lct.seconds = t.time();
      lct.q = CGAL::LCT::compute_quality_report_3(out.points, out.tetrahedra, metric);
      lct.vertices = lct.q.vertices;
      lct.tets = lct.q.tetrahedra;
      print(lct);
      std::cout << "    slivers before/after the sliver pass: " << st.tetrahedra.slivers_before << "/" << st.tetrahedra.slivers_after
                << ", relaxation " << fmt(st.optimizer.relaxation_seconds, 2) << " s and quality post-passes "
                << fmt(st.tetrahedra.post_seconds, 2) << " s of " << fmt(st.optimizer.seconds, 2) << " s\n";
      if(!peers) continue;
      // TetGen's isotropic quality mesher, maximum volume chosen for about our vertex count
      double vol = 0.;
      for(const auto& f : faces) vol += pts[f[0]].dot(pts[f[1]].cross(pts[f[2]])) / 6.;
      Row tg;
      double a = vol / (5.5 * double(lct.vertices));
      for(int attempt = 0; attempt < 3; ++attempt) {
        std::vector<P3> tp;
        std::vector<std::array<int, 4>> tt;
        CGAL::Real_timer tt_timer;
        tt_timer.start();
        CGAL::LCT::internal::tetgen_tetrahedralize_surface(pts, faces, tp, tt, "q1.414a" + std::to_string(a));
        tg.seconds = tt_timer.time();
        tg.q = CGAL::LCT::compute_quality_report_3(tp, tt, metric);
        tg.vertices = tg.q.vertices;
        tg.tets = tg.q.tetrahedra;
        const double ratio = double(tg.vertices) / double(lct.vertices);
        if(std::abs(ratio - 1.) < 0.1) break;
        a *= ratio;
      }
      tg.name = "TetGen -pq1.414a (isotropic, same vertex count)";
      print(tg);
      std::cout << "    ratios LCT/TetGen: time " << fmt(lct.seconds / tg.seconds, 1) << ", min dihedral "
                << fmt(lct.q.theta.min / std::max(1e-9, tg.q.theta.min), 2) << ", avg dihedral "
                << fmt(lct.q.theta.avg / tg.q.theta.avg, 2) << ", rho avg " << fmt(lct.q.rho.avg / tg.q.rho.avg, 2)
                << ", slivers " << lct.q.slivers << " vs " << tg.q.slivers << "\n";
    }
  } catch(const std::exception& e) {
    std::cerr << "bench_volume: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
