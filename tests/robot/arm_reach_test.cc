// The one-palm reach test (robot/arm_reach.h, the kinematics' bound): conservative (never rejects a
// palm pose some joint configuration reaches), and it rejects poses far beyond the arm.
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
      // The palm's pose pushed 0.5 m farther out from the base: Excess > 0 exactly when the
      // bound rules it out.
      Eigen::Isometry3d far = X;
      far.translation() += 0.5 * (X.translation() - kin_.X_WB().translation()).normalized();
      EXPECT_EQ(reach_.Excess(h, far) > 0, !reach_.MayReach(h, far)) << "sample " << k;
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
