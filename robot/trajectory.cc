#include "robot/trajectory.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace supportbench {

MinJerkTrajectory::MinJerkTrajectory(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                     double t0_s, double duration_s)
    : q0_(q0), q1_(q1), t0_s_(t0_s), duration_s_(duration_s) {
  if (q0.size() != q1.size()) {
    throw std::invalid_argument("MinJerkTrajectory: q0 has " + std::to_string(q0.size()) +
                                " entries, q1 " + std::to_string(q1.size()));
  }
  if (!(duration_s > 0)) {
    throw std::invalid_argument("MinJerkTrajectory: duration_s = " + std::to_string(duration_s) +
                                " must be > 0");
  }
}

double MinJerkTrajectory::Duration(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                   const Eigen::VectorXd& velocity_limit, double speed_fraction,
                                   double min_duration_s) {
  if (!(speed_fraction > 0 && speed_fraction <= 1)) {
    throw std::invalid_argument("MinJerkTrajectory: speed_fraction = " +
                                std::to_string(speed_fraction) + " must be in (0, 1]");
  }
  // A minimum-jerk move peaks at 1.875 times its mean velocity.
  double duration = min_duration_s;
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    duration =
        std::max(duration, 1.875 * std::abs(q1(i) - q0(i)) / (speed_fraction * velocity_limit(i)));
  }
  return duration;
}

Eigen::VectorXd MinJerkTrajectory::Position(double t_s) const {
  const double s = std::clamp((t_s - t0_s_) / duration_s_, 0.0, 1.0);
  const double blend = s * s * s * (10 - 15 * s + 6 * s * s);
  return q0_ + blend * (q1_ - q0_);
}

Eigen::VectorXd MinJerkTrajectory::Velocity(double t_s) const {
  const double s = (t_s - t0_s_) / duration_s_;
  if (s <= 0 || s >= 1) return Eigen::VectorXd::Zero(q0_.size());
  const double rate = 30 * s * s * (1 - s) * (1 - s) / duration_s_;
  return rate * (q1_ - q0_);
}

}  // namespace supportbench
