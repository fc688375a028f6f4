// Where the robot stands for a scene. The robot's base stands on the floor in front of the
// table (DefaultRobotBasePose: its pedestal's front face flush with the near edge of a 1 m
// table); on a larger table, or with an object reaching past that edge, the same pose would
// put the pedestal, hip and torso inside the table or the heap. StandBehind moves the base
// straight back (along the way it faces) until the pedestal's front clears every object of the
// scene. The base is mobile: Stands lists the table's four sides, each placed by StandBehind,
// in the order a task tries them (robot/safe_manipulation.h Manipulate).
//
// Frames: W world (table top z = 0), B the robot's base_link (+x_B the way the robot faces).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace supportbench {

// The pedestal's front face (armar.urdf's base_link box, 0.2 m deep) in front of the base
// origin, along +x_B.
inline constexpr double kPedestalFront_m = 0.1;

// X_WB, or X_WB moved back along -x_B by the least distance that leaves the plane of the
// pedestal's front face (kPedestalFront_m along +x_B) at or behind the nearest point of every
// object of `scene` that reaches up to the table-top plane or above (its highest point at
// z >= -1 cm: the table, what lies on it, walls; a floor below is left out). Never moves it
// forward. Geometry only: the objects' shapes at their poses (their support along -x_B).
Eigen::Isometry3d StandBehind(const Scene& scene, const Eigen::Isometry3d& X_WB);

// One place the robot may stand at for a task: its name and its base pose X_WB.
struct Stand {
  std::string name;  // "behind", "far side", "left side", "right side"
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

// How many places Stands lists.
inline constexpr int kStandCount = 4;

// The places the robot may stand at for `scene`, in the order a task tries them: X_WB's own
// side first ("behind": StandBehind(scene, X_WB), where the robot stood before it could move),
// then X_WB turned about the vertical axis through W's origin (the table's centre) by 180
// degrees ("far side": across the table, facing back), by -90 degrees ("left side": at the
// table's end on the left of the robot behind it) and by +90 degrees ("right side"), each moved
// back by StandBehind so the pedestal clears every object. Geometry only.
std::vector<Stand> Stands(const Scene& scene, const Eigen::Isometry3d& X_WB);

}  // namespace supportbench
