// The PCL operations behind perception (perception/segmentation.h) on synthetic clouds:
// normals by PCA facing their camera, the support plane (tilt limit, inlier minimum, height),
// LCCP keeping apart two objects that do not touch, and its small-segment merge being
// independent of segment numbering. EuclideanClusters has its own test.
#include "perception/segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace supportbench {
namespace {

// A square grid of points on z = height, spacing step_m, centred on (cx, cy).
std::vector<Eigen::Vector3d> Grid(double cx, double cy, double half_m, double step_m,
                                  double height) {
  std::vector<Eigen::Vector3d> p;
  for (double x = -half_m; x <= half_m + 1e-12; x += step_m) {
    for (double y = -half_m; y <= half_m + 1e-12; y += step_m) {
      p.emplace_back(cx + x, cy + y, height);
    }
  }
  return p;
}

// The upper hemisphere of a sphere, about `count` points (Fibonacci spiral), with outward
// normals appended to n_W.
std::vector<Eigen::Vector3d> Dome(const Eigen::Vector3d& centre, double radius_m, int count,
                                  std::vector<Eigen::Vector3d>* n_W) {
  std::vector<Eigen::Vector3d> p;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1 - (i + 0.5) / count;  // (0, 1]: the upper half
    const double r = std::sqrt(1 - z * z);
    const Eigen::Vector3d d(r * std::cos(golden * i), r * std::sin(golden * i), z);
    p.push_back(centre + radius_m * d);
    n_W->push_back(d);
  }
  return p;
}

TEST(Segmentation, NormalsOfAPlaneFaceTheirCamera) {
  const std::vector<Eigen::Vector3d> p = Grid(0, 0, 0.05, 0.005, 0);
  const std::vector<Eigen::Vector3d> above(p.size(), Eigen::Vector3d(0.2, 0, 1));
  const std::vector<Eigen::Vector3d> below(p.size(), Eigen::Vector3d(0, 0, -1));
  const std::vector<Eigen::Vector3d> up = EstimateNormals(p, above, 0.015);
  const std::vector<Eigen::Vector3d> down = EstimateNormals(p, below, 0.015);
  ASSERT_EQ(up.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(up[i].z(), 1, 1e-6) << i;
    EXPECT_NEAR(down[i].z(), -1, 1e-6) << i;
  }
  EXPECT_TRUE(EstimateNormals({}, {}, 0.01).empty());
}

TEST(Segmentation, ALonePointGetsTheDirectionToItsCamera) {
  const std::vector<Eigen::Vector3d> n =
      EstimateNormals({Eigen::Vector3d(0, 0, 0)}, {Eigen::Vector3d(0, 3, 4)}, 0.01);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_TRUE(n[0].isApprox(Eigen::Vector3d(0, 0.6, 0.8), 1e-12)) << n[0].transpose();
}

TEST(Segmentation, SupportPlaneIsTheLevelTableUnderTheObjects) {
  std::vector<Eigen::Vector3d> p = Grid(0, 0, 0.2, 0.01, 0.02);
  const std::size_t table_points = p.size();
  for (const Eigen::Vector3d& q : Grid(0.05, 0, 0.03, 0.005, 0.08)) p.push_back(q);  // a box top
  const PlaneFit fit = FitSupportPlane(p, Eigen::Vector3d::UnitZ(), 10, 0.003, 200, 100);
  ASSERT_TRUE(fit.found);
  EXPECT_GT(fit.n_W.z(), 0.999);
  EXPECT_NEAR(fit.offset_m, 0.02, 1e-6);
  EXPECT_EQ(fit.inliers.size(), table_points);
  EXPECT_NEAR(fit.Height(Eigen::Vector3d(0, 0, 0.08)), 0.06, 1e-6);
  // Upside down, the normal still points along the given up.
  const PlaneFit flipped = FitSupportPlane(p, -Eigen::Vector3d::UnitZ(), 10, 0.003, 200, 100);
  ASSERT_TRUE(flipped.found);
  EXPECT_LT(flipped.n_W.z(), -0.999);
  EXPECT_NEAR(flipped.Height(Eigen::Vector3d(0, 0, 0.08)), -0.06, 1e-6);
}

TEST(Segmentation, NoSupportPlaneWhenTooFewOrTooTilted) {
  const std::vector<Eigen::Vector3d> small = Grid(0, 0, 0.02, 0.01, 0);  // 25 points
  EXPECT_FALSE(FitSupportPlane(small, Eigen::Vector3d::UnitZ(), 10, 0.003, 200, 100).found);
  // A wall (normal along x) is 90 degrees from up.
  std::vector<Eigen::Vector3d> wall;
  for (const Eigen::Vector3d& q : Grid(0, 0, 0.2, 0.01, 0)) wall.emplace_back(0, q.x(), q.y());
  EXPECT_FALSE(FitSupportPlane(wall, Eigen::Vector3d::UnitZ(), 10, 0.003, 200, 100).found);
}

TEST(Segmentation, LccpKeepsApartObjectsThatDoNotTouch) {
  std::vector<Eigen::Vector3d> n;
  std::vector<Eigen::Vector3d> p = Dome(Eigen::Vector3d(-0.06, 0, 0), 0.03, 1500, &n);
  const std::size_t first = p.size();
  for (const Eigen::Vector3d& q : Dome(Eigen::Vector3d(0.06, 0, 0), 0.03, 1500, &n)) {
    p.push_back(q);
  }
  const std::vector<std::vector<int>> segments = SegmentLccp(p, n, LccpOptions{});
  ASSERT_GE(segments.size(), 2u);
  std::set<int> seen;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (s > 0) {
      EXPECT_LE(segments[s].size(), segments[s - 1].size());  // largest first
    }
    bool left = false, right = false;
    for (int i : segments[s]) {
      ASSERT_GE(i, 0);
      ASSERT_LT(i, static_cast<int>(p.size()));
      EXPECT_TRUE(seen.insert(i).second) << "point " << i << " in two segments";
      (static_cast<std::size_t>(i) < first ? left : right) = true;
    }
    EXPECT_FALSE(left && right) << "segment " << s << " holds points of both domes";
  }
  // Most points are in some segment.
  EXPECT_GT(seen.size(), p.size() / 2);
}

// A chain of supervoxels 1..10 in segments A = {1..5}, b = {6}, c = {7, 8}, D = {9, 10}
// (numbers as LCCP might give them), plus a lone small segment e = {11}.
std::map<std::uint32_t, std::uint32_t> ChainSegments(std::uint32_t a, std::uint32_t b,
                                                     std::uint32_t c, std::uint32_t d,
                                                     std::uint32_t e) {
  std::map<std::uint32_t, std::uint32_t> s;
  for (std::uint32_t v = 1; v <= 5; ++v) s[v] = a;
  s[6] = b;
  s[7] = s[8] = c;
  s[9] = s[10] = d;
  s[11] = e;
  return s;
}

std::multimap<std::uint32_t, std::uint32_t> ChainAdjacency() {
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  for (std::uint32_t v = 1; v < 10; ++v) {
    adjacency.insert({v, v + 1});
    adjacency.insert({v + 1, v});
  }
  return adjacency;
}

TEST(Segmentation, SmallSegmentsJoinTheirLargestNeighbourFewestFirst) {
  // Small: at most 2 supervoxels. b (1) goes first and joins A (5 > 2); then c (2) and D (2)
  // tie on size, c has the smaller name (7) and joins A (6 > 2); D then joins A. e has no
  // neighbour and stays.
  const auto merged = MergeSmallSegments(ChainSegments(1, 2, 3, 4, 5), ChainAdjacency(), 2);
  for (std::uint32_t v = 1; v <= 10; ++v) EXPECT_EQ(merged.at(v), 1u) << "supervoxel " << v;
  EXPECT_EQ(merged.at(11), 11u);
  // Nothing is small: every segment keeps its name (its smallest supervoxel).
  const auto kept = MergeSmallSegments(ChainSegments(1, 2, 3, 4, 5), ChainAdjacency(), 0);
  EXPECT_EQ(kept.at(6), 6u);
  EXPECT_EQ(kept.at(8), 7u);
  EXPECT_EQ(kept.at(10), 9u);
}

TEST(Segmentation, SmallSegmentMergeTieGoesToTheSmallerName) {
  // b = {6} between c' = {4, 5} and D = {7, 8}, both of 2: b joins the smaller name (4);
  // nothing else is small at size 1.
  std::map<std::uint32_t, std::uint32_t> s = {{4, 1}, {5, 1}, {6, 2}, {7, 3}, {8, 3}};
  const auto merged = MergeSmallSegments(s, ChainAdjacency(), 1);
  EXPECT_EQ(merged.at(6), 4u);
  EXPECT_EQ(merged.at(7), 7u);
}

// The regression: LCCP numbers segments in the order it meets them in a graph ordered by
// heap address, which changed from run to run. The merge must not depend on the numbers.
TEST(Segmentation, SmallSegmentMergeIgnoresSegmentNumbering) {
  const auto reference = MergeSmallSegments(ChainSegments(1, 2, 3, 4, 5), ChainAdjacency(), 2);
  const std::vector<std::array<std::uint32_t, 5>> numberings = {
      {5, 4, 3, 2, 1}, {9, 1, 7, 3, 2}, {2, 9, 1, 4, 3}, {100, 7, 8, 6, 1}};
  for (const auto& k : numberings) {
    EXPECT_EQ(MergeSmallSegments(ChainSegments(k[0], k[1], k[2], k[3], k[4]), ChainAdjacency(), 2),
              reference);
    EXPECT_EQ(MergeSmallSegments(ChainSegments(k[0], k[1], k[2], k[3], k[4]), ChainAdjacency(), 1),
              MergeSmallSegments(ChainSegments(1, 2, 3, 4, 5), ChainAdjacency(), 1));
  }
}

}  // namespace
}  // namespace supportbench
