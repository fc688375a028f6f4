// The Execute stage's load-change signals (robot/execute.h PeakLoadChange_N): a step of the
// wrist force after the action starts reads as its size, whatever its direction; a change
// before the action is the baseline; nothing before or after the start reads 0. Along
// gravity (PeakLoadRiseDown_N) only a rise counts.
#include "robot/execute.h"

#include <gtest/gtest.h>

#include <vector>

namespace supportbench {
namespace {

// n samples of force f_S before `step` and f_S + delta from it on.
std::vector<WristSample> Steps(int n, int step, const Eigen::Vector3d& f_S,
                               const Eigen::Vector3d& delta) {
  std::vector<WristSample> out(n);
  for (int k = 0; k < n; ++k) out[k].force_S_N = k < step ? f_S : Eigen::Vector3d(f_S + delta);
  return out;
}

TEST(PeakLoadChange, StepAfterTheActionReadsItsSize) {
  const Eigen::Vector3d f(0, 0, 6.0);
  // A 1.9 N step sideways and down, 20 samples into a 60-sample action after 120 quiet ones.
  const auto samples = Steps(180, 140, f, Eigen::Vector3d(0.6, 0, 1.8));
  EXPECT_NEAR(PeakLoadChange_N(samples, 120, 11, 101), Eigen::Vector3d(0.6, 0, 1.8).norm(), 1e-12);
  // Fewer than v samples after the step: the median of the last v has not turned yet.
  const auto short_run = Steps(145, 140, f, Eigen::Vector3d(0, 0, 2));
  EXPECT_NEAR(PeakLoadChange_N(short_run, 120, 11, 101), 0.0, 1e-12);
}

TEST(PeakLoadChange, ChangesBeforeTheActionAreTheBaseline) {
  // The force moved 3 N before the action (the grip settling) and stayed: no load change.
  const auto samples = Steps(300, 50, Eigen::Vector3d(0, 0, 6), Eigen::Vector3d(0, 0, -3));
  EXPECT_NEAR(PeakLoadChange_N(samples, 200, 11, 101), 0.0, 1e-12);
  // Single outliers are medians away.
  auto spiky = Steps(300, 300, Eigen::Vector3d(0, 0, 6), Eigen::Vector3d::Zero());
  spiky[250].force_S_N.z() = 20;
  EXPECT_NEAR(PeakLoadChange_N(spiky, 200, 11, 101), 0.0, 1e-12);
}

TEST(PeakLoadChange, NothingBeforeOrAfterTheStartReadsZero) {
  const auto samples = Steps(50, 10, Eigen::Vector3d(0, 0, 6), Eigen::Vector3d(0, 0, 5));
  EXPECT_EQ(PeakLoadChange_N(samples, 0, 11, 101), 0.0);
  EXPECT_EQ(PeakLoadChange_N(samples, 50, 11, 101), 0.0);
  EXPECT_EQ(PeakLoadChange_N({}, 0, 11, 101), 0.0);
}

// n samples whose force along gravity is `before` until `step` and `after` from it on.
std::vector<WristSample> DownSteps(int n, int step, double before, double after) {
  std::vector<WristSample> out(n);
  for (int k = 0; k < n; ++k) out[k].force_down_N = k < step ? before : after;
  return out;
}

// Along gravity only a rise counts (the hand taking up load): a 2 N rise reads 2 N, a 2 N
// drop (the hand unloaded, e.g. S pushing up on a palm above it) reads 0.
TEST(PeakLoadRiseDown, OnlyARiseAlongGravityCounts) {
  EXPECT_NEAR(PeakLoadRiseDown_N(DownSteps(200, 150, 6.0, 8.0), 120, 11, 101), 2.0, 1e-12);
  EXPECT_NEAR(PeakLoadRiseDown_N(DownSteps(200, 150, 6.0, 4.0), 120, 11, 101), 0.0, 1e-12);
  // A change before the action is the baseline; nothing before or after the start reads 0.
  EXPECT_NEAR(PeakLoadRiseDown_N(DownSteps(300, 50, 6.0, 9.0), 200, 11, 101), 0.0, 1e-12);
  EXPECT_EQ(PeakLoadRiseDown_N(DownSteps(50, 10, 6.0, 9.0), 0, 11, 101), 0.0);
  EXPECT_EQ(PeakLoadRiseDown_N(DownSteps(50, 10, 6.0, 9.0), 50, 11, 101), 0.0);
}

}  // namespace
}  // namespace supportbench
