// The planners' one-palm view of the kinematics' reach bound (Kinematics::OutOfReach): a
// cheap, conservative test of a palm pose, for planners that would otherwise spend an IK solve
// on a pose no arm posture reaches. "Out of reach" is certain; "may reach" only means that IK
// may succeed. There is one bound: this is the kinematics', asked for one palm, the other free.
//
// Frames: W world (the kinematics' X_WB places the root), P palm. Units: m.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "robot/kinematics.h"

namespace supportbench {

class ArmReach {
 public:
  // Holds a reference: the kinematics must outlive the test.
  explicit ArmReach(const Kinematics& kinematics) : kin_(&kinematics) {}

  // Whether the bound leaves palm pose X_WP of `hand` possible (the other palm free).
  bool MayReach(Hand hand, const Eigen::Isometry3d& X_WP) const {
    std::optional<Eigen::Isometry3d> X[2];
    X[static_cast<int>(hand)] = X_WP;
    return !kin_->OutOfReach(X[0], X[1]);
  }

  // How far (m) X_WP lies beyond the bound (Kinematics::ReachExcess_m): > 0 exactly when
  // MayReach is false, for messages.
  double Excess(Hand hand, const Eigen::Isometry3d& X_WP) const {
    return kin_->ReachExcess_m(hand, X_WP);
  }

 private:
  const Kinematics* kin_;
};

}  // namespace supportbench
