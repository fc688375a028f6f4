// Push direction names and the task list's order of directions (robot/push_direction.h).
#include "robot/push_direction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace supportbench {
namespace {

// The four axes come first, in today's cyclic order from the seeded one, as exact unit
// vectors, so a task clear along an axis keeps its key and direction.
TEST(PushDirection, AxesFirstInTheSeededCyclicOrder) {
  const char* names[] = {"+x", "-x", "+y", "-y"};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
  for (int first = 0; first < 4; ++first) {
    const std::vector<PushDirection> d = PushDirectionsFrom(first);
    ASSERT_EQ(d.size(), static_cast<std::size_t>(kPushDirectionCount));
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(d[k].name, names[(first + k) % 4]);
      EXPECT_EQ(d[k].d_W, axes[(first + k) % 4]);  // exact
    }
  }
}

// Then the twelve others, nearest to the first axis first, counter-clockwise on ties; all 16
// distinct horizontal unit vectors 22.5 degrees apart.
TEST(PushDirection, OthersByAngleFromTheFirstAxis) {
  const std::vector<PushDirection> d = PushDirectionsFrom(2);  // +y, azimuth 90
  const char* expected[] = {"az112.5", "az67.5",  "az135", "az45",  "az157.5", "az22.5",
                            "az202.5", "az337.5", "az225", "az315", "az247.5", "az292.5"};
  for (int k = 0; k < 12; ++k) EXPECT_EQ(d[4 + k].name, expected[k]) << k;
  std::set<std::string> names;
  for (const PushDirection& p : d) {
    names.insert(p.name);
    EXPECT_NEAR(p.d_W.norm(), 1.0, 1e-15) << p.name;
    EXPECT_EQ(p.d_W.z(), 0.0) << p.name;
    EXPECT_TRUE(ParsePushDirection(p.name).isApprox(p.d_W, 1e-15)) << p.name;
  }
  EXPECT_EQ(names.size(), d.size());
  EXPECT_NEAR(d[4].d_W.dot(Eigen::Vector3d::UnitY()), std::cos(22.5 * M_PI / 180), 1e-15);
  EXPECT_THROW(PushDirectionsFrom(4), std::invalid_argument);
  EXPECT_THROW(PushDirectionsFrom(-1), std::invalid_argument);
}

TEST(PushDirection, NamesRoundTrip) {
  EXPECT_EQ(PushDirectionName(0), "+x");
  EXPECT_EQ(PushDirectionName(360), "+x");
  EXPECT_EQ(PushDirectionName(-90), "-y");
  EXPECT_EQ(PushDirectionName(180), "-x");
  EXPECT_EQ(PushDirectionName(45), "az45");
  EXPECT_EQ(PushDirectionName(-22.5), "az337.5");
  EXPECT_EQ(PushDirectionName(1e-12), "+x");
  EXPECT_THROW(PushDirectionName(NAN), std::invalid_argument);
  EXPECT_EQ(ParsePushDirection("-y"), -Eigen::Vector3d::UnitY());
  EXPECT_EQ(ParsePushDirection("az90"), Eigen::Vector3d::UnitY());
  EXPECT_TRUE(ParsePushDirection("az135").isApprox(Eigen::Vector3d(-1, 1, 0).normalized(), 1e-15));
}

// A bad name throws, naming the value and what is expected.
TEST(PushDirection, BadNamesThrowNamingTheValue) {
  for (const char* bad : {"", "x", "+z", "az", "az.", "az360", "az-1", "az+5", "az1e2", "az 5",
                          "aznan", "azinf", "az1.2.3", "AZ45", "az0x10", "+x "}) {
    try {
      ParsePushDirection(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("\"") + bad + "\""), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("az<degrees>"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace supportbench
