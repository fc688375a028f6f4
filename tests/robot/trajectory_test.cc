// Minimum-jerk joint trajectories against the closed form q0 + (10 s^3 - 15 s^4 + 6 s^5) dq
// (s = (t - t0) / T): ends held, the velocity the derivative of the position (checked by finite
// differences), and Duration keeping every joint at or under its limit, the slowest at it.
#include "robot/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/expect_throws.h"

namespace supportbench {
namespace {

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v;
}

// Hand-worked blends: s = 1/4 gives 10/64 - 15/256 + 6/1024 = 106/1024; s = 1/2 gives 1/2.
TEST(MinJerkTrajectory, PositionFollowsTheQuinticBlend) {
  const Eigen::VectorXd q0 = Vec({0.5, -1.0, 2.0}), q1 = Vec({1.5, 1.0, 2.0});
  const MinJerkTrajectory traj(q0, q1, /*t0_s=*/2.0, /*duration_s=*/4.0);
  EXPECT_DOUBLE_EQ(traj.end_time_s(), 6.0);
  const Eigen::VectorXd dq = q1 - q0;
  const struct {
    double t_s, blend;
  } cases[] = {
      {2.0, 0.0}, {3.0, 106.0 / 1024.0}, {4.0, 0.5}, {5.0, 1 - 106.0 / 1024.0}, {6.0, 1.0}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.t_s);
    const Eigen::VectorXd q = traj.Position(c.t_s);
    ASSERT_EQ(q.size(), 3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(q(i), q0(i) + c.blend * dq(i), 1e-15);
  }
  // Held at the ends outside [t0, t0 + T].
  EXPECT_EQ(traj.Position(-100.0), q0);
  EXPECT_EQ(traj.Position(1.999), q0);
  EXPECT_EQ(traj.Position(6.001), q1);
  EXPECT_EQ(traj.Position(1e9), q1);
}

// The velocity is zero at and beyond both ends, 30 s^2 (1 - s)^2 dq / T inside (15/8 dq / T at
// the middle), and matches a central finite difference of the position everywhere inside.
TEST(MinJerkTrajectory, VelocityIsTheDerivativeOfPosition) {
  const Eigen::VectorXd q0 = Vec({0.0, 1.0}), q1 = Vec({-2.0, 4.0});
  const double T = 2.5;
  const MinJerkTrajectory traj(q0, q1, 1.0, T);
  for (double t : {-1.0, 1.0, 1.0 + T, 10.0}) {
    EXPECT_EQ(traj.Velocity(t), Eigen::VectorXd::Zero(2)) << t;
  }
  EXPECT_TRUE(traj.Velocity(2.25).isApprox(1.875 / T * (q1 - q0), 1e-14));
  const double h = 1e-6;
  for (int k = 1; k < 50; ++k) {
    const double t = 1.0 + T * k / 50.0;
    const Eigen::VectorXd numeric = (traj.Position(t + h) - traj.Position(t - h)) / (2 * h);
    const Eigen::VectorXd v = traj.Velocity(t);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(v(i), numeric(i), 1e-6) << "t " << t;
  }
}

// Duration: the joint with the largest |dq| / v_limit sets 15/8 |dq| / (fraction v_limit), and
// min_duration_s is a floor. By hand: joint 1 moves 2 rad at 1 rad/s (15/8 * 2 = 3.75 s),
// joint 0 moves 1 rad at 0.6 rad/s (3.125 s), joint 2 does not move.
TEST(MinJerkTrajectory, DurationFromTheSlowestJoint) {
  const Eigen::VectorXd q0 = Vec({0.0, 0.0, 1.0}), q1 = Vec({1.0, -2.0, 1.0});
  const Eigen::VectorXd limit = Vec({0.6, 1.0, 0.1});
  EXPECT_DOUBLE_EQ(MinJerkTrajectory::Duration(q0, q1, limit, 1.0, 0.0), 3.75);
  EXPECT_DOUBLE_EQ(MinJerkTrajectory::Duration(q0, q1, limit, 0.5, 0.0), 7.5);
  EXPECT_DOUBLE_EQ(MinJerkTrajectory::Duration(q0, q1, limit, 1.0, 10.0), 10.0);
  // No motion: the floor alone.
  EXPECT_DOUBLE_EQ(MinJerkTrajectory::Duration(q0, q0, limit, 1.0, 0.2), 0.2);
  // Joint 0 slower than joint 1: 1 rad at 0.2 rad/s gives 9.375 s.
  EXPECT_DOUBLE_EQ(MinJerkTrajectory::Duration(q0, q1, Vec({0.2, 1.0, 0.1}), 1.0, 0.0), 9.375);
}

// Seeded random moves timed by Duration: no joint's speed, sampled finely, exceeds its
// limit times the speed fraction, and the joint that sets the time reaches it (at the middle).
TEST(MinJerkTrajectory, TimedMovesKeepEveryJointUnderItsLimit) {
  std::mt19937 rng(11);
  auto u = [&] { return rng() / 4294967296.0; };  // [0, 1) from the raw draw
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q0(7), q1(7), limit(7);
    for (int i = 0; i < 7; ++i) {
      q0(i) = 6 * u() - 3;
      q1(i) = 6 * u() - 3;
      limit(i) = 0.2 + 2 * u();
    }
    const double fraction = 0.1 + 0.9 * u();
    const double T = MinJerkTrajectory::Duration(q0, q1, limit, fraction, 0.05);
    const MinJerkTrajectory traj(q0, q1, 0.0, T);
    double worst_ratio = 0;
    for (int k = 0; k <= 400; ++k) {
      const Eigen::VectorXd v = traj.Velocity(T * k / 400.0);
      for (int i = 0; i < 7; ++i) {
        worst_ratio = std::max(worst_ratio, std::abs(v(i)) / (fraction * limit(i)));
      }
    }
    EXPECT_LE(worst_ratio, 1 + 1e-12) << "trial " << trial;
    EXPECT_GT(worst_ratio, 1 - 1e-12) << "trial " << trial;  // k = 200 is the middle
  }
}

// Bad arguments name the value.
TEST(MinJerkTrajectory, RefusesBadArguments) {
  const Eigen::VectorXd a = Vec({0, 0}), b = Vec({1, 1, 1});
  EXPECT_THROWS_WITH(MinJerkTrajectory(a, b, 0, 1), std::invalid_argument, "q0 has 2 entries",
                     "q1 3");
  for (double T : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROWS_WITH(MinJerkTrajectory(a, a, 0, T), std::invalid_argument,
                       "duration_s = ", "must be > 0");
  }
  for (double f : {0.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROWS_WITH(MinJerkTrajectory::Duration(a, a, a, f, 1), std::invalid_argument,
                       "speed_fraction = ", "must be in (0, 1]");
  }
  EXPECT_NO_THROW(MinJerkTrajectory(a, a, 0, 1e-9));
  EXPECT_NO_THROW(MinJerkTrajectory::Duration(a, a, Vec({1, 1}), 1.0, 0));
}

}  // namespace
}  // namespace supportbench
