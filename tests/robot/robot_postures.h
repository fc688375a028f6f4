// Joint configurations of armar.urdf shared by the robot tests.
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>

#include "core/random.h"
#include "robot/robot_description.h"

namespace supportbench::testing {

// Every joint uniform within its limits (portable draws, core/random.h).
inline Eigen::VectorXd RandomQ(const RobotDescription& d, std::mt19937_64& rng) {
  Eigen::VectorXd q(d.num_joints());
  for (int i = 0; i < d.num_joints(); ++i) q(i) = UniformIn(rng, d.lower(i), d.upper(i));
  return q;
}

// A "ready" posture: hip upright, forearms forward over the table edge (within the limits).
inline Eigen::VectorXd Ready(const RobotDescription& d) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(d.num_joints());
  for (const char* side : {"left", "right"}) {
    q(d.JointIndex(std::string(side) + "_shoulder_pitch")) = -0.6;
    q(d.JointIndex(std::string(side) + "_elbow")) = -1.2;
  }
  q(d.JointIndex("hip_pitch")) = 0.3;
  return d.Clamp(q);
}

}  // namespace supportbench::testing
