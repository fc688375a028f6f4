// The directions a lift may raise T along, as the robot's plan (robot/motion_plan.cc
// LiftRaise) and T's extraction from under a held S (robot/extraction.cc) try them: the raise
// is a free parameter of "lift T off S", as the direction is of a push.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace supportbench {

// A raise direction: its upward unit vector in W and its name.
struct RaiseDirection {
  Eigen::Vector3d u_W = Eigen::Vector3d::UnitZ();
  std::string name;  // "raised straight up", "raised 30 deg toward az45"
};

// Straight up first, then tilted from vertical by 30 and by 45 degrees toward the azimuths 0,
// 45, ..., 315 degrees (PushDirectionName's names), in that order: 17 directions.
std::vector<RaiseDirection> RaiseDirections();

}  // namespace supportbench
