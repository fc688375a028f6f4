// Where the robot stands for a scene. The robot is fixed to the floor in front of the table
// (DefaultRobotBasePose: its pedestal's front face flush with the near edge of a 1 m table);
// on a larger table, or with an object reaching past that edge, the same pose would put the
// pedestal, hip and torso inside the table or the heap. StandBehind moves the base straight
// back (along the way it faces) until the pedestal's front clears every object of the scene.
//
// Frames: W world (table top z = 0), B the robot's base_link (+x_B the way the robot faces).
#pragma once

#include <Eigen/Geometry>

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

}  // namespace supportbench
