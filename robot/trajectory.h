// Joint-space trajectories for the motors: minimum-jerk moves from q0 to q1, timed so that no
// joint exceeds its velocity limit.
#pragma once

#include <Eigen/Core>

namespace supportbench {

class MinJerkTrajectory {
 public:
  // From q0 at t0_s to q1 over duration_s (> 0). Throws std::invalid_argument on size mismatch
  // or a non-positive duration.
  MinJerkTrajectory(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double t0_s,
                    double duration_s);

  // The shortest duration keeping every joint under velocity_limit (rad/s), scaled by
  // 1/speed_fraction (in (0, 1]), and at least min_duration_s.
  static double Duration(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                         const Eigen::VectorXd& velocity_limit, double speed_fraction,
                         double min_duration_s);

  // Position and velocity at time t_s (held at the ends outside [t0, t0 + duration]).
  Eigen::VectorXd Position(double t_s) const;
  Eigen::VectorXd Velocity(double t_s) const;
  double end_time_s() const { return t0_s_ + duration_s_; }

 private:
  Eigen::VectorXd q0_, q1_;
  double t0_s_, duration_s_;
};

}  // namespace supportbench
