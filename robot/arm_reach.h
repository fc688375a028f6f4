// A cheap, conservative kinematic reach test of a palm pose, for planners that would otherwise
// spend an IK solve (with restarts) on a pose no arm posture reaches: a negative answer is
// certain, a positive one only means "IK may succeed".
//
// The test is built from the URDF chain of each palm: the wrist point W (the origin of the
// chain's last movable joint's frame, fixed in the palm frame P since only fixed joints follow
// it) must lie within the arm's length L of the shoulder point S (the frame origin of the first
// joint the two palms do not share), L being the sum of the joint offsets from S to W (the
// triangle inequality: no posture stretches the arm farther). S moves only with the shared
// joints (the hip), so its positions are sampled on a grid over their limits, and the grid's
// gaps are covered by a slack (half a grid step times each shared joint's largest lever arm to
// S). A pose is out of reach when W is farther than L + slack from every grid sample of S.
//
// Frames: W world (the kinematics' X_WB places the root), P palm. Units: m.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/kinematics.h"

namespace supportbench {

class ArmReach {
 public:
  // Reads both palm chains of kinematics.description() and samples the shoulder points
  // (cost: grid^k forward kinematics per arm for k shared joints, ~1 ms on armar.urdf). A
  // description the test does not cover (more than 3 shared joints, a prismatic shared joint,
  // no joint between the shared ones and the palm) gets a test that never says "out of reach".
  explicit ArmReach(const Kinematics& kinematics);

  // How far (m) the wrist point of `hand` at palm pose X_WP lies beyond the arm's reach from
  // the nearest possible shoulder point, slack included: > 0 means no posture of the arm
  // reaches X_WP (positions only: orientation limits are left to the IK). Minus infinity
  // when the test does not apply.
  double Excess(Hand hand, const Eigen::Isometry3d& X_WP) const;
  bool MayReach(Hand hand, const Eigen::Isometry3d& X_WP) const { return Excess(hand, X_WP) <= 0; }

  // The wrist point in the palm frame, the arm length L and the grid slack of `hand`, for
  // tests and messages; applies() is false when the test never rejects.
  const Eigen::Vector3d& p_PW(Hand hand) const { return arm_[static_cast<int>(hand)].p_PW; }
  double length_m(Hand hand) const { return arm_[static_cast<int>(hand)].length_m; }
  double slack_m(Hand hand) const { return arm_[static_cast<int>(hand)].slack_m; }
  bool applies(Hand hand) const { return arm_[static_cast<int>(hand)].applies; }

 private:
  struct Arm {
    bool applies = false;
    Eigen::Vector3d p_PW = Eigen::Vector3d::Zero();
    double length_m = 0, slack_m = 0;
    std::vector<Eigen::Vector3d> p_WS;  // shoulder point samples
  };
  Arm arm_[2];
};

}  // namespace supportbench
