// The one definition of "moved" (sim/motion_thresholds.h) and how the ground truth's options
// feed it.
#include "sim/motion_thresholds.h"

#include <gtest/gtest.h>

#include "sim/groundtruth.h"

namespace supportbench {
namespace {

// Either criterion alone moves a body; exactly at a threshold it has not moved.
TEST(MotionThresholds, EitherCriterionStrictly) {
  const MotionThresholds t{0.01, 5.0};
  EXPECT_FALSE(t.Moved(0.0, 0.0));
  EXPECT_FALSE(t.Moved(0.01, 5.0));
  EXPECT_TRUE(t.Moved(0.0101, 0.0));
  EXPECT_TRUE(t.Moved(0.0, 5.01));
  EXPECT_FALSE(t.Moved(0.0099, 4.99));
}

// The ground truth's thresholds are in millimetres; motion() converts them to metres.
TEST(MotionThresholds, GroundTruthOptionsFeedIt) {
  GroundTruthOptions o;
  o.move_mm = 25.0;
  o.move_deg = 8.0;
  const MotionThresholds t = o.motion();
  EXPECT_DOUBLE_EQ(t.move_m, 0.025);
  EXPECT_DOUBLE_EQ(t.move_deg, 8.0);
  EXPECT_FALSE(t.Moved(0.02, 7.0));
  EXPECT_TRUE(t.Moved(0.026, 0.0));
  // The defaults are the robot's (robot/safe_manipulation.h moved_m, moved_deg).
  const MotionThresholds d = GroundTruthOptions{}.motion();
  EXPECT_DOUBLE_EQ(d.move_m, MotionThresholds{}.move_m);
  EXPECT_DOUBLE_EQ(d.move_deg, MotionThresholds{}.move_deg);
}

}  // namespace
}  // namespace supportbench
