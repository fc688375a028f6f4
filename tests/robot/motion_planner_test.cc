// The OMPL joint-space planner: paths around obstacles whose every motion is valid, the same
// path for the same seed whatever ran before, failures as outcomes, bad options as errors.
#include "robot/motion_planner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/expect_throws.h"

namespace supportbench {
namespace {

using ::testing::HasSubstr;

Eigen::VectorXd V(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

// A wall across the plane at |q0| < 0.1, open only above q1 = 0.8: the straight line from
// (-1, 0) to (1, 0) is blocked and every path must climb over q1 = 0.8.
bool OutsideWall(const Eigen::VectorXd& q) { return !(std::abs(q[0]) < 0.1 && q[1] < 0.8); }

// Every consecutive motion of the path is valid at a step finer than the planner's.
void ExpectValidPath(const PlanResult& r, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                     const ValidityCheck& valid) {
  ASSERT_TRUE(r.solved) << r.why;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_TRUE(r.path.front().isApprox(start));
  EXPECT_TRUE(r.path.back().isApprox(goal));
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_TRUE(MotionValid(r.path[i - 1], r.path[i], valid, 0.005)) << "segment " << i;
  }
}

TEST(MotionPlanner, AFreeStraightLineIsTakenDirectly) {
  const PlanResult r = PlanJointPath(V({-1, 0}), V({1, 0}), V({-2, -2}), V({2, 2}),
                                     [](const Eigen::VectorXd&) { return true; });
  ASSERT_TRUE(r.solved);
  EXPECT_TRUE(r.direct);
  EXPECT_EQ(r.path.size(), 2u);
  EXPECT_EQ(r.iterations, 0);
}

TEST(MotionPlanner, GoesAroundAWallWithEveryMotionValid) {
  const Eigen::VectorXd start = V({-1, 0}), goal = V({1, 0});
  const PlanResult r = PlanJointPath(start, goal, V({-2, -2}), V({2, 2}), OutsideWall);
  ExpectValidPath(r, start, goal, OutsideWall);
  EXPECT_FALSE(r.direct);
  EXPECT_GT(r.iterations, 0);
  // The path crosses q0 = 0 only above the wall's top.
  bool over = false;
  for (const Eigen::VectorXd& q : r.path) over = over || q[1] >= 0.8;
  EXPECT_TRUE(over);
  // Shortcutting leaves few waypoints: over the wall's corner and down.
  EXPECT_LE(r.path.size(), 6u);
}

TEST(MotionPlanner, TheSameSeedGivesTheSamePathWhateverRanBefore) {
  const Eigen::VectorXd start = V({-1, 0}), goal = V({1, 0});
  PlannerOptions options;
  options.seed = 42;
  const PlanResult first = PlanJointPath(start, goal, V({-2, -2}), V({2, 2}), OutsideWall, options);
  // Other plans in between, with other seeds, in 7 dimensions.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    PlannerOptions other;
    other.seed = seed;
    Eigen::VectorXd s7 = Eigen::VectorXd::Constant(7, -1), g7 = Eigen::VectorXd::Constant(7, 1);
    PlanJointPath(
        s7, g7, Eigen::VectorXd::Constant(7, -2), Eigen::VectorXd::Constant(7, 2),
        [](const Eigen::VectorXd& q) { return q.norm() > 0.5; }, other);
  }
  const PlanResult again = PlanJointPath(start, goal, V({-2, -2}), V({2, 2}), OutsideWall, options);
  ASSERT_TRUE(first.solved && again.solved);
  ASSERT_EQ(first.path.size(), again.path.size());
  for (std::size_t i = 0; i < first.path.size(); ++i) {
    EXPECT_EQ(first.path[i], again.path[i]) << "waypoint " << i;  // bit for bit
  }
  EXPECT_EQ(first.iterations, again.iterations);
  EXPECT_EQ(first.validity_checks, again.validity_checks);
}

TEST(MotionPlanner, SevenJointsAroundABall) {
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(7, -1);
  const Eigen::VectorXd goal = Eigen::VectorXd::Constant(7, 1);
  auto valid = [](const Eigen::VectorXd& q) { return q.norm() > 1.0; };
  const PlanResult r = PlanJointPath(start, goal, Eigen::VectorXd::Constant(7, -3),
                                     Eigen::VectorXd::Constant(7, 3), valid);
  ExpectValidPath(r, start, goal, valid);
}

TEST(MotionPlanner, FailuresAreOutcomes) {
  const Eigen::VectorXd lo = V({-2, -2}), hi = V({2, 2});
  const PlanResult start_blocked = PlanJointPath(V({0, 0}), V({1, 0}), lo, hi, OutsideWall);
  EXPECT_FALSE(start_blocked.solved);
  EXPECT_EQ(start_blocked.why, "start in collision");
  const PlanResult goal_blocked = PlanJointPath(V({1, 0}), V({0, 0}), lo, hi, OutsideWall);
  EXPECT_EQ(goal_blocked.why, "goal in collision");
  // The goal sits inside a closed ring: no path exists, the iteration budget ends the search.
  auto ring = [](const Eigen::VectorXd& q) { return std::abs(q.norm() - 0.5) > 0.05; };
  PlannerOptions options;
  options.max_iterations = 300;
  const PlanResult enclosed = PlanJointPath(V({-1.5, 0}), V({0, 0}), lo, hi, ring, options);
  EXPECT_FALSE(enclosed.solved);
  EXPECT_TRUE(enclosed.path.empty());
  EXPECT_EQ(enclosed.iterations, 300);
  EXPECT_FALSE(enclosed.stopped_by_time);
  EXPECT_THAT(enclosed.why, HasSubstr("no plan within 300 iterations"));
}

TEST(MotionPlanner, BadOptionsAndInputsAreErrors) {
  const Eigen::VectorXd lo = V({-2, -2}), hi = V({2, 2});
  auto free = [](const Eigen::VectorXd&) { return true; };
  for (double budget : {0.0, -1.0, std::nan("")}) {
    PlannerOptions options;
    options.time_budget_s = budget;
    EXPECT_THROWS_WITH(PlanJointPath(V({0, 0}), V({1, 1}), lo, hi, free, options),
                       std::invalid_argument, "PlannerOptions: time_budget_s");
  }
  EXPECT_THROWS_WITH(PlanJointPath(V({0, 0}), V({1, 1, 1}), lo, hi, free), std::invalid_argument,
                     "PlanJointPath: sizes");
  EXPECT_THROWS_WITH(PlanJointPath(V({0, 0}), V({1, 1}), hi, lo, free), std::invalid_argument,
                     "bounds of joint 0");
}

}  // namespace
}  // namespace supportbench
