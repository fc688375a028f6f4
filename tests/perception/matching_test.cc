// Hungarian assignment against known optima and brute force; matching with gates; errors.
#include "perception/matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "tests/core/test_scenes.h"

namespace supportbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Total(const Eigen::MatrixXd& cost, const std::vector<int>& a) {
  double t = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] >= 0) t += cost(i, a[i]);
  }
  return t;
}

TEST(Hungarian, KnownOptimum3x3) {
  Eigen::MatrixXd cost(3, 3);
  cost << 4, 1, 3,  //
      2, 0, 5,      //
      3, 2, 2;
  // Optimum: 0->1, 1->0, 2->2, total 5 (greedy row minima would take 1->1 first).
  EXPECT_EQ(HungarianAssignment(cost), (std::vector<int>{1, 0, 2}));
}

TEST(Hungarian, Rectangular) {
  Eigen::MatrixXd wide(2, 3);
  wide << 5, 1, 9,  //
      1, 2, 9;
  EXPECT_EQ(HungarianAssignment(wide), (std::vector<int>{1, 0}));
  Eigen::MatrixXd tall = wide.transpose();  // 3 rows, 2 cols: row 2 stays unassigned
  EXPECT_EQ(HungarianAssignment(tall), (std::vector<int>{1, 0, -1}));
}

TEST(Hungarian, ForbiddenEntries) {
  Eigen::MatrixXd cost(3, 3);
  cost << 1, kInf, kInf,  //
      kInf, kInf, kInf,   //
      0.5, 3, kInf;
  // Row 1 has no admissible column; rows 0 and 2 compete for column 0 (2 -> 1 instead).
  EXPECT_EQ(HungarianAssignment(cost), (std::vector<int>{0, -1, 1}));
  Eigen::MatrixXd bad(1, 1);
  bad << std::nan("");
  EXPECT_THROW(HungarianAssignment(bad), std::invalid_argument);
  EXPECT_TRUE(HungarianAssignment(Eigen::MatrixXd(0, 3)).empty());
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 6);
    Eigen::MatrixXd cost(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) cost(i, j) = static_cast<double>(rng() % 1000) / 10;
    }
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    double best = kInf;
    do {
      best = std::min(best, Total(cost, perm));
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(Total(cost, HungarianAssignment(cost)), best, 1e-9) << "trial " << trial;
  }
}

using testing::MakeObject;

TEST(MatchObjects, GateAndIds) {
  Scene truth, perceived;
  Object table = MakeObject("table", Box{{1, 1, 0.1}}, {0, 0, -0.05});
  table.is_static = true;
  table.mass_kg = 0;
  truth.objects = {table, MakeObject("A", Box{{0.1, 0.1, 0.1}}, {0, 0, 0.05}),
                   MakeObject("B", Sphere{0.05}, {0.3, 0, 0.05}),
                   MakeObject("C", Box{{0.4, 0.1, 0.02}}, {-0.3, 0, 0.01})};
  Object ptable = table;
  ptable.id = "table";
  perceived.objects = {ptable, MakeObject("p0", Sphere{0.048}, {0.31, 0.0, 0.05}),   // B
                       MakeObject("p1", Box{{0.1, 0.1, 0.09}}, {0.0, 0.01, 0.045}),  // A
                       MakeObject("p2", Box{{0.1, 0.1, 0.1}}, {0.0, 0.5, 0.05}),     // nothing
                       // C's visible half: 9 cm from C's centre, but inside each other.
                       MakeObject("p3", Box{{0.22, 0.1, 0.02}}, {-0.39, 0, 0.01})};
  MatchResult m = MatchObjects(truth, perceived, {});
  ASSERT_EQ(m.pairs.size(), 3u);
  EXPECT_EQ(m.unmatched_perceived, (std::vector<int>{3}));
  EXPECT_TRUE(m.unmatched_true.empty());
  EXPECT_EQ(m.table_true_index, 0);
  Scene named = ApplyMatchIds(truth, perceived, m);
  EXPECT_EQ(named.objects[1].id, "B");
  EXPECT_EQ(named.objects[2].id, "A");
  EXPECT_EQ(named.objects[3].id, "unmatched_0");
  EXPECT_EQ(named.objects[4].id, "C");
  EXPECT_DOUBLE_EQ(m.matched_fraction(), 1.0);

  // Without the overlap gate, C stays unmatched.
  MatchOptions strict;
  strict.overlap_gate = false;
  m = MatchObjects(truth, perceived, strict);
  EXPECT_EQ(m.pairs.size(), 2u);
  EXPECT_EQ(m.unmatched_true.size(), 1u);
  EXPECT_EQ(truth.objects[m.unmatched_true[0]].id, "C");
}

TEST(FitErrors, SymmetryAware) {
  const Eigen::Quaterniond yaw90(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond yaw95(Eigen::AngleAxisd(95 * M_PI / 180, Eigen::Vector3d::UnitZ()));
  // A box turned by 90 deg with swapped extents is the same box.
  const Object t = MakeObject("t", Box{{0.2, 0.1, 0.05}}, {0, 0, 0});
  const Object p = MakeObject("p", Box{{0.1, 0.2, 0.05}}, {0.003, 0.004, 0}, yaw95);
  const FitErrors e = ComputeFitErrors(t, p);
  EXPECT_NEAR(e.centre_mm, 5, 1e-9);
  EXPECT_NEAR(e.extent_mm.maxCoeff(), 0, 1e-9);
  ASSERT_TRUE(e.orientation_deg.has_value());
  EXPECT_NEAR(*e.orientation_deg, 5, 1e-6);
  (void)yaw90;
  // A cylinder with its axis flipped.
  const Eigen::Quaterniond flip(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  const FitErrors c = ComputeFitErrors(MakeObject("t", Cylinder{0.05, 0.2}, {0, 0, 0}),
                                       MakeObject("p", Cylinder{0.05, 0.21}, {0, 0, 0}, flip));
  EXPECT_NEAR(*c.orientation_deg, 0, 1e-6);
  EXPECT_NEAR(c.extent_mm.maxCoeff(), 10, 1e-9);
  // Spheres have no orientation; mixed types neither.
  EXPECT_FALSE(ComputeFitErrors(MakeObject("t", Sphere{0.05}, {0, 0, 0}),
                                MakeObject("p", Sphere{0.05}, {0, 0, 0}, yaw95))
                   .orientation_deg.has_value());
  const FitErrors mixed = ComputeFitErrors(t, MakeObject("p", Cylinder{0.05, 0.2}, {0, 0, 0}));
  EXPECT_FALSE(mixed.same_type);
  EXPECT_FALSE(mixed.orientation_deg.has_value());
}

}  // namespace
}  // namespace supportbench
