// Forward and inverse kinematics of the robot on a KDL tree built from its URDF.
//
// Joint vectors q follow RobotDescription::joint_names (hip first, then the left arm, then the
// right arm for armar.urdf). Poses are in the world frame W: the robot's root link sits at X_WB.
// Palm frames P follow the URDF: origin at the palm surface centre, +z the outward normal.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "robot/robot_description.h"

namespace supportbench {

// Settings of the bimanual IK (damped least squares with joint-limit clamping and restarts).
struct IkOptions {
  // Convergence: both palms within these position (m) and rotation (rad) errors.
  double tolerance_m = 1e-4;
  double tolerance_rad = 1e-3;
  // Levenberg-Marquardt iterations per attempt and random restarts after the seeded attempt.
  int max_iterations = 150;
  int max_restarts = 20;
  // Largest joint step per iteration (rad), and the initial damping.
  double max_step_rad = 0.3;
  double initial_damping = 1e-2;
  // Seed of the restart generator (std::mt19937_64 raw draws).
  std::uint64_t seed = 1;
  // Whether the arms' shape bound is asked before the attempts when restarts are allowed
  // (SolveBimanual): it stops at once when the bound proves that no attempt could converge.
  // Off: every restart runs, as for a best-error probe.
  bool shape_bound = true;
  // Throws std::invalid_argument naming the offending value.
  void Validate() const;
};

// Outcome of an IK call. `success` is true only when both requested palms are within tolerance
// and q lies within the joint limits; otherwise `q` is the best attempt and `message` says why.
struct IkResult {
  bool success = false;
  Eigen::VectorXd q;
  // Remaining errors per hand (0 for a hand without a target).
  double position_error_m[2] = {0, 0};
  double rotation_error_rad[2] = {0, 0};
  int iterations = 0;  // summed over attempts
  int attempts = 0;
  // True when a bound proved that no joint values within the limits reach the targets (the
  // reach bound, or the arms' shapes): no start or restart could succeed.
  bool proven_unreachable = false;
  std::string message;
};

// Forward kinematics, Jacobians and IK of one robot at one base pose. The const methods are
// not safe to call concurrently on one instance: KDL's joints cache their last pose in mutable
// members. Use one instance per thread.
class Kinematics {
 public:
  // Builds the KDL tree from `description` (kept by value); the root link is placed at X_WB.
  Kinematics(RobotDescription description, const Eigen::Isometry3d& X_WB);
  ~Kinematics();
  Kinematics(Kinematics&&) noexcept;
  Kinematics& operator=(Kinematics&&) noexcept;

  const RobotDescription& description() const;
  const Eigen::Isometry3d& X_WB() const;
  int num_joints() const;

  // World pose of any URDF link's frame at q. Throws std::invalid_argument for an unknown link
  // or a q of the wrong size.
  Eigen::Isometry3d LinkPose(const std::string& link, const Eigen::VectorXd& q) const;
  // World pose of a palm frame X_WP at q.
  Eigen::Isometry3d PalmPose(Hand hand, const Eigen::VectorXd& q) const;
  // The palm's geometric Jacobian at q, the one the IK descends with: rows the palm origin's
  // linear velocity (m/s) then its angular velocity (rad/s), both in the world frame W;
  // columns the full q (zero for a joint not on the palm's chain). Throws
  // std::invalid_argument for a q of the wrong size.
  Eigen::Matrix<double, 6, Eigen::Dynamic> PalmJacobian_W(Hand hand,
                                                          const Eigen::VectorXd& q) const;

  // Whether no joint values within the limits place the palms at X_WP_left and X_WP_right
  // together (within the options' tolerances), by a conservative bound from the chains'
  // lengths alone: the last joint of each palm's chain (the wrist centre), fixed in the palm
  // frame, lies farther from the arm's first unshared joint (the shoulder) than the links
  // between them reach, wherever the shared joints (the hip) put the shoulders, sampled over
  // their limits with the sampling's slack added. True proves the palms unreachable; false
  // proves nothing (a pose out of the wrist's or the elbow's range, or too near the shoulder,
  // passes). A hand without a target is free.
  bool OutOfReach(const std::optional<Eigen::Isometry3d>& X_WP_left,
                  const std::optional<Eigen::Isometry3d>& X_WP_right,
                  const IkOptions& options = {}) const;
  // Whether the reach bound or the arms' shapes (the bound SolveBimanual tests before its
  // attempts; see there) prove that no joint values within the limits place the palms at
  // X_WP_left and X_WP_right together. True proves them unreachable; false proves nothing.
  bool OutOfRange(const std::optional<Eigen::Isometry3d>& X_WP_left,
                  const std::optional<Eigen::Isometry3d>& X_WP_right,
                  const IkOptions& options = {}) const;
  // The same bound for one palm, the other free, as a distance: how far (m) the palm's last
  // joint at X_WP lies beyond what its arm reaches from the nearest hip sample (slack and
  // tolerances included). > 0 proves X_WP unreachable (OutOfReach says true); <= 0 proves
  // nothing. Minus infinity for a robot the bound does not cover.
  double ReachExcess_m(Hand hand, const Eigen::Isometry3d& X_WP,
                       const IkOptions& options = {}) const;

  // Bimanual IK: joint values placing the left and right palms at X_WP_left and X_WP_right at
  // once, with the hip shared by both. A hand without a target is free. Starts from q_seed
  // (clamped into the limits), then from seeded random configurations. Palms that OutOfReach
  // rules out fail at once, with no attempt: their message says how far each lies beyond
  // reach, and position_error_m is that excess (a lower bound of any attempt's error).
  // When restarts may follow (options.max_restarts > 0, with options.shape_bound), the arms'
  // shapes are tested before any attempt: where each arm is a spherical shoulder, an elbow and
  // a two-joint wrist (armar.urdf), the wrist centre must lie within the elbow's range of a
  // shoulder position the hip allows, with the forearm where the wrist's pitch and roll limits
  // let it point and at the angle the elbow's triangle asks for. Targets that fail it stop
  // there, with no attempt (the clamped seed as q with its errors, proven_unreachable set): a
  // sound bound, so the outcome is the attempts' own (they would all fail), only sooner.
  IkResult SolveBimanual(const std::optional<Eigen::Isometry3d>& X_WP_left,
                         const std::optional<Eigen::Isometry3d>& X_WP_right,
                         const Eigen::VectorXd& q_seed, const IkOptions& options = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Position (m) and rotation (rad) distance between two poses.
double PositionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
double RotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace supportbench
