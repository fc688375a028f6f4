// The kinematic reach test (robot/arm_reach.h): conservative (never rejects a palm pose some
// joint configuration reaches), and it rejects poses far beyond the arm.
#include "robot/arm_reach.h"

#include <gtest/gtest.h>

#include <random>

namespace supportbench {
namespace {

class ArmReachTest : public ::testing::Test {
 protected:
  Kinematics kin_{LoadRobotDescription(DefaultRobotUrdfPath()), DefaultRobotBasePose()};
  ArmReach reach_{kin_};
};

// armar.urdf: the wrist point is the wrist centre, 3 + 1.5 + 7 cm behind the palm face along
// its normal and 1.5 cm off it; the arm is 0.30 + 0.30 m from shoulder to wrist centre.
TEST_F(ArmReachTest, ReadsTheArmFromTheUrdf) {
  for (Hand h : {Hand::kLeft, Hand::kRight}) {
    ASSERT_TRUE(reach_.applies(h));
    EXPECT_NEAR(reach_.length_m(h), 0.60, 1e-12);
    EXPECT_GT(reach_.slack_m(h), 0.0);
    EXPECT_LT(reach_.slack_m(h), 0.1);
    // The wrist centre is where the palm frame says it is, at any q.
    const Eigen::VectorXd q = kin_.description().MidRange();
    const std::string wrist = std::string(HandName(h)) + "_wrist_link3";
    EXPECT_LT((kin_.PalmPose(h, q) * reach_.p_PW(h) - kin_.LinkPose(wrist, q).translation()).norm(),
              1e-9);
  }
}

// Seeded random configurations within the limits: every palm pose they give passes (its
// excess is negative); poses far in front of the body, or far across it, fail.
TEST_F(ArmReachTest, NeverRejectsAReachedPoseAndRejectsFarOnes) {
  const RobotDescription& d = kin_.description();
  std::mt19937_64 gen(7);
  double worst = -1e9;
  for (int k = 0; k < 2000; ++k) {
    Eigen::VectorXd q = d.MidRange();
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;
      q[i] = d.lower[i] + u * (d.upper[i] - d.lower[i]);
    }
    for (Hand h : {Hand::kLeft, Hand::kRight}) {
      const Eigen::Isometry3d X = kin_.PalmPose(h, q);
      worst = std::max(worst, reach_.Excess(h, X));
      EXPECT_TRUE(reach_.MayReach(h, X)) << "sample " << k;
    }
  }
  EXPECT_LT(worst, 0.0);
  // 1.6 m in front of the base, on the table: beyond any arm.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = kin_.X_WB() * Eigen::Vector3d(1.6, 0, 0.1);
  for (Hand h : {Hand::kLeft, Hand::kRight}) {
    EXPECT_GT(reach_.Excess(h, X), 0.1);
    EXPECT_FALSE(reach_.MayReach(h, X));
  }
  // The left arm does not reach 1.2 m to the right of the body.
  X.translation() = kin_.X_WB() * Eigen::Vector3d(0.0, -1.3, 0.3);
  EXPECT_FALSE(reach_.MayReach(Hand::kLeft, X));
}

}  // namespace
}  // namespace supportbench
