#include "robot/raise_direction.h"

#include <cmath>

#include "robot/push_direction.h"

namespace supportbench {

std::vector<RaiseDirection> RaiseDirections() {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<RaiseDirection> out = {{Eigen::Vector3d::UnitZ(), "raised straight up"}};
  for (const double tilt_deg : {30.0, 45.0}) {
    for (int k = 0; k < 8; ++k) {
      const double tilt = tilt_deg * kPi / 180, azimuth = k * kPi / 4;
      out.push_back({Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                     std::sin(tilt) * std::sin(azimuth), std::cos(tilt)),
                     "raised " + std::to_string(static_cast<int>(tilt_deg)) + " deg toward " +
                         PushDirectionName(k * 45.0)});
    }
  }
  return out;
}

}  // namespace supportbench
