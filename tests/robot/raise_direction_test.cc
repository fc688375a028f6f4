// robot/raise_direction.h: straight up first, then 30 and 45 degree tilts toward the eight
// azimuths in order, unit vectors with the names PushDirectionName gives the azimuths.
#include "robot/raise_direction.h"

#include <gtest/gtest.h>

#include <cmath>

namespace supportbench {
namespace {

TEST(RaiseDirection, StraightUpThenTheTiltsTowardEightAzimuths) {
  const std::vector<RaiseDirection> raises = RaiseDirections();
  ASSERT_EQ(raises.size(), 17u);
  EXPECT_EQ(raises[0].u_W, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(raises[0].name, "raised straight up");
  EXPECT_EQ(raises[1].name, "raised 30 deg toward +x");
  EXPECT_EQ(raises[2].name, "raised 30 deg toward az45");
  EXPECT_EQ(raises[9].name, "raised 45 deg toward +x");
  EXPECT_EQ(raises[16].name, "raised 45 deg toward az315");
  for (std::size_t i = 1; i < raises.size(); ++i) {
    const Eigen::Vector3d& u = raises[i].u_W;
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
    const double tilt_deg = std::acos(u.z()) * 180 / M_PI;
    EXPECT_NEAR(tilt_deg, i <= 8 ? 30.0 : 45.0, 1e-9) << raises[i].name;
    const double azimuth_deg = std::atan2(u.y(), u.x()) * 180 / M_PI;
    EXPECT_NEAR(std::remainder(azimuth_deg - 45.0 * ((i - 1) % 8), 360.0), 0.0, 1e-9)
        << raises[i].name;
  }
}

}  // namespace
}  // namespace supportbench
