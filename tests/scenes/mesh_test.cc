// The primitive tessellation: closed, outward, centred, and close to the exact shapes.
#include "scenes/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

namespace supportbench {
namespace {

// Undirected edges by welded positions (seams and poles repeat vertices): a closed surface
// uses each edge exactly twice, once in each direction.
void ExpectClosedAndConsistent(const TriangleMesh& mesh) {
  using Key = std::tuple<double, double, double>;
  std::map<Key, int> weld;
  std::vector<int> id(mesh.p_B.size());
  for (std::size_t k = 0; k < mesh.p_B.size(); ++k) {
    const Eigen::Vector3d& p = mesh.p_B[k];
    // Rounded to 1e-12 m so that seam copies of one point weld.
    const Key key{std::round(p.x() * 1e12), std::round(p.y() * 1e12), std::round(p.z() * 1e12)};
    id[k] = weld.emplace(key, static_cast<int>(weld.size())).first->second;
  }
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const int a = id[mesh.triangles[t + e]], b = id[mesh.triangles[t + (e + 1) % 3]];
      if (a != b) ++directed[{a, b}];  // pole triangles of zero length edges are skipped
    }
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge used twice in one direction";
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "open edge";
  }
}

TEST(Mesh, BoxIsExact) {
  const TriangleMesh mesh = TessellateShape(Box{{0.3, 0.2, 0.1}});
  EXPECT_EQ(mesh.p_B.size(), 24u);
  EXPECT_EQ(mesh.triangle_count(), 12u);
  EXPECT_NEAR(MeshVolume(mesh), 0.006, 1e-15);
  ExpectClosedAndConsistent(mesh);
}

TEST(Mesh, RoundShapesAreInscribedAndOutward) {
  const Cylinder cyl{0.05, 0.2};
  const TriangleMesh c = TessellateShape(cyl);
  // An inscribed 64-gon: area ratio sin(2 pi / 64) 64 / (2 pi).
  const double ratio = std::sin(2 * M_PI / kRoundSegments) * kRoundSegments / (2 * M_PI);
  EXPECT_NEAR(MeshVolume(c), ratio * M_PI * 0.05 * 0.05 * 0.2, 1e-12);
  ExpectClosedAndConsistent(c);
  const TriangleMesh s = TessellateShape(Sphere{0.1});
  const double exact = 4.0 / 3 * M_PI * 1e-3;
  EXPECT_LT(MeshVolume(s), exact);
  EXPECT_GT(MeshVolume(s), 0.99 * exact);
  ExpectClosedAndConsistent(s);
  // Every vertex on the surface, every normal unit and outward.
  for (std::size_t k = 0; k < s.p_B.size(); ++k) {
    EXPECT_NEAR(s.p_B[k].norm(), 0.1, 1e-15);
    EXPECT_NEAR(s.n_B[k].norm(), 1, 1e-15);
    EXPECT_GT(s.n_B[k].dot(s.p_B[k]), 0);
  }
}

}  // namespace
}  // namespace supportbench
