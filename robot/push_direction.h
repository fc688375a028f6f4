// Push directions by name, as the robot task list (bench/robot_executor.cc) writes them into
// run keys ("push:T:S:+x", "push:T:S:az22.5") and `manipulate --direction` reads them: the
// four axes "+x", "-x", "+y", "-y" of the world frame W, and any other horizontal direction
// as "az<degrees>", its azimuth counter-clockwise from +x_W toward +y_W in [0, 360).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace supportbench {

// A named horizontal unit direction in W.
struct PushDirection {
  std::string name;
  Eigen::Vector3d d_W = Eigen::Vector3d::UnitX();
};

// How many directions a push task may try: every 22.5 degrees.
inline constexpr int kPushDirectionCount = 16;

// The task list's directions in the order a push task tries them: the four axes in the order
// +x, -x, +y, -y from axis `first_axis` (0..3) on, cyclically; then the twelve others (the
// diagonals and the directions between) by their angle from that first axis, nearest first,
// counter-clockwise first on a tie. Axis directions are exact unit vectors.
// @throws std::invalid_argument when first_axis is not in 0..3.
std::vector<PushDirection> PushDirectionsFrom(int first_axis);

// The name of the horizontal direction of azimuth `azimuth_deg` (any finite angle, taken
// modulo 360): the axis name within 1e-9 degrees of an axis, else "az" and the azimuth in
// [0, 360) with up to 10 significant digits ("az45", "az22.5").
// @throws std::invalid_argument for a non-finite angle.
std::string PushDirectionName(double azimuth_deg);

// The unit direction a name gives (the inverse of PushDirectionName).
// @throws std::invalid_argument naming the value and what is expected.
Eigen::Vector3d ParsePushDirection(const std::string& name);

}  // namespace supportbench
