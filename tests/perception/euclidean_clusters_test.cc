// EuclideanClusters (grid and union-find) against the definition: connected components of
// the graph "distance <= tolerance", found by brute force; and its ordering and size filter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/segmentation.h"

namespace supportbench {
namespace {

// Components by breadth-first search over all pairs: O(n^2), the definition itself.
std::vector<std::vector<int>> BruteForceClusters(const std::vector<Eigen::Vector3d>& p,
                                                 double tolerance, int min_size) {
  const int n = static_cast<int>(p.size());
  std::vector<int> component(n, -1);
  std::vector<std::vector<int>> out;
  for (int seed = 0; seed < n; ++seed) {
    if (component[seed] >= 0) continue;
    std::vector<int> members = {seed};
    component[seed] = seed;
    for (std::size_t k = 0; k < members.size(); ++k) {
      for (int j = 0; j < n; ++j) {
        if (component[j] < 0 && (p[members[k]] - p[j]).norm() <= tolerance) {
          component[j] = seed;
          members.push_back(j);
        }
      }
    }
    std::sort(members.begin(), members.end());
    if (static_cast<int>(members.size()) >= min_size) out.push_back(members);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return out;
}

TEST(EuclideanClusters, MatchesBruteForceOnRandomClouds) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    // Blobs of points around a few centres, some negative coordinates, mixed densities.
    std::uniform_real_distribution<double> centre(-0.3, 0.3), spread(0.005, 0.04);
    std::normal_distribution<double> unit(0, 1);
    std::vector<Eigen::Vector3d> p;
    const int blobs = 1 + trial % 5;
    for (int b = 0; b < blobs; ++b) {
      const Eigen::Vector3d c(centre(rng), centre(rng), centre(rng));
      const double s = spread(rng);
      for (int k = 0; k < 40 + 20 * b; ++k) {
        p.push_back(c + s * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      }
    }
    const double tolerance = 0.004 + 0.002 * (trial % 4);
    const int min_size = trial % 3 == 0 ? 1 : 5;
    EXPECT_EQ(EuclideanClusters(p, tolerance, min_size), BruteForceClusters(p, tolerance, min_size))
        << "trial " << trial;
  }
}

TEST(EuclideanClusters, ChainsAcrossCellsAndGapsSplit) {
  // A chain along x with 9 mm steps (tolerance 10 mm) crosses many grid cells and is one
  // cluster; a point 11 mm beyond its end is separate; so is a pair far away in -x, -y.
  std::vector<Eigen::Vector3d> p;
  for (int k = 0; k < 20; ++k) p.push_back({0.009 * k, 0.0001 * k, -0.0001 * k});
  p.push_back({0.009 * 19 + 0.011, 0.0019, -0.0019});
  p.push_back({-1.0, -1.0, 0.5});
  p.push_back({-1.0, -1.005, 0.5});
  const auto clusters = EuclideanClusters(p, 0.010, 1);
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[0].size(), 20u);
  EXPECT_EQ(clusters[1], (std::vector<int>{21, 22}));
  EXPECT_EQ(clusters[2], (std::vector<int>{20}));
  // The size filter drops the single point and the pair.
  EXPECT_EQ(EuclideanClusters(p, 0.010, 3).size(), 1u);
  EXPECT_TRUE(EuclideanClusters({}, 0.010, 1).empty());
}

TEST(EuclideanClusters, TiesOrderedByFirstIndex) {
  // Two clusters of two points: the one holding the smaller index comes first.
  const std::vector<Eigen::Vector3d> p = {{1, 0, 0}, {0, 0, 0}, {1.001, 0, 0}, {0.001, 0, 0}};
  const auto clusters = EuclideanClusters(p, 0.01, 1);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0], (std::vector<int>{0, 2}));
  EXPECT_EQ(clusters[1], (std::vector<int>{1, 3}));
}

TEST(EuclideanClusters, RejectsBadTolerancesAndPoints) {
  const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {0.001, 0, 0}};
  for (double tol : {0.0, -0.01, std::nan("")}) {
    EXPECT_THROW(EuclideanClusters(p, tol, 1), std::invalid_argument) << tol;
  }
  const std::vector<Eigen::Vector3d> bad = {{0, 0, 0}, {std::nan(""), 0, 0}};
  try {
    EuclideanClusters(bad, 0.01, 1);
    ADD_FAILURE() << "no error for a NaN point";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace supportbench
