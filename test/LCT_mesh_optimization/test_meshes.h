// Test meshes and random draws shared by the test files.
#ifndef LCT_TEST_TEST_MESHES_H
#define LCT_TEST_TEST_MESHES_H

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace lct_test {

typedef Eigen::Vector3d P3;
typedef std::vector<std::array<int, 3>> Faces;

/// D independent draws of `dist`, the last coordinate drawn first. The order of evaluation of
/// function arguments is unspecified (`P3(U(g), U(g), U(g))` gave other meshes under clang than
/// under gcc); this is the order gcc used, that of the meshes the tests were written on.
template <int D, typename Distribution, typename Rng>
Eigen::Matrix<double, D, 1> random_vector(Distribution& dist, Rng& rng)
{
  Eigen::Matrix<double, D, 1> v;
  for(int i = D - 1; i >= 0; --i) v[i] = dist(rng);
  return v;
}

/// icosahedron subdivided `levels` times, projected on the sphere of radius R (outward oriented)
inline void icosphere(int levels, double R, std::vector<P3>& p, Faces& f)
{
  const double t = (1. + std::sqrt(5.)) / 2.;
  p = {P3(-1, t, 0), P3(1, t, 0), P3(-1, -t, 0), P3(1, -t, 0), P3(0, -1, t), P3(0, 1, t),
       P3(0, -1, -t), P3(0, 1, -t), P3(t, 0, -1), P3(t, 0, 1), P3(-t, 0, -1), P3(-t, 0, 1)};
  f = {{{0, 11, 5}}, {{0, 5, 1}}, {{0, 1, 7}}, {{0, 7, 10}}, {{0, 10, 11}}, {{1, 5, 9}}, {{5, 11, 4}},
       {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}}, {{3, 9, 4}}, {{3, 4, 2}}, {{3, 2, 6}}, {{3, 6, 8}},
       {{3, 8, 9}}, {{4, 9, 5}}, {{2, 4, 11}}, {{6, 2, 10}}, {{8, 6, 7}}, {{9, 8, 1}}};
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      p.push_back(0.5 * (p[a] + p[b]));
      return mid[key] = int(p.size()) - 1;
    };
    Faces g;
    for(const auto& tr : f) {
      const int a = m(tr[0], tr[1]), b = m(tr[1], tr[2]), c = m(tr[2], tr[0]);
      g.push_back({{tr[0], a, c}}); g.push_back({{tr[1], b, a}}); g.push_back({{tr[2], c, b}}); g.push_back({{a, b, c}});
    }
    f.swap(g);
  }
  for(auto& x : p) x = R * x.normalized();
}

} // namespace lct_test

#endif // LCT_TEST_TEST_MESHES_H
