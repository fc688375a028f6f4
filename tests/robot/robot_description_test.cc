// Loading URDFs: the bundled robot, and errors that name the file and the element.
#include "robot/robot_description.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <utility>

namespace supportbench {
namespace {

std::string LoadError(const std::string& xml) {
  try {
    ParseRobotDescription(xml, "inline.urdf");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A two-link arm with the named frames, with `extra` spliced into the robot element.
std::string Urdf(const std::string& joint_limit, const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="mini">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>)" +
         joint_limit + R"(</joint>
  <link name="ft_left"/><link name="ft_right"/><link name="palm_left"/><link name="palm_right"/>
  <joint name="a" type="fixed"><parent link="arm"/><child link="ft_left"/></joint>
  <joint name="b" type="fixed"><parent link="arm"/><child link="ft_right"/></joint>
  <joint name="c" type="fixed"><parent link="ft_left"/><child link="palm_left"/></joint>
  <joint name="d" type="fixed"><parent link="ft_right"/><child link="palm_right"/></joint>
)" + extra +
         "</robot>\n";
}

TEST(RobotDescription, LoadsTheBundledRobot) {
  const RobotDescription d = LoadRobotDescription(DefaultRobotUrdfPath());
  EXPECT_EQ(d.num_joints(), 16);
  EXPECT_EQ(d.urdf->getName(), "armar");
  EXPECT_EQ(d.JointIndex("right_wrist_roll"), 15);
  EXPECT_EQ(d.JointIndex("left_ft_joint"), -1);  // fixed joints are not in q
  for (int i = 0; i < d.num_joints(); ++i) {
    EXPECT_LT(d.lower(i), d.upper(i)) << d.joint_names[i];
    EXPECT_GT(d.effort(i), 0) << d.joint_names[i];
    EXPECT_GT(d.velocity(i), 0) << d.joint_names[i];
  }
  // Link lengths: upper arm and forearm 0.30 m.
  EXPECT_DOUBLE_EQ(d.urdf->getJoint("left_elbow")->parent_to_joint_origin_transform.position.z,
                   -0.30);
}

TEST(RobotDescription, TheEnvironmentOverridesTheDirectory) {
  setenv("SUPPORTBENCH_ROBOT_DIR", "/some/where", 1);
  EXPECT_EQ(DefaultRobotUrdfPath(), "/some/where/armar.urdf");
  unsetenv("SUPPORTBENCH_ROBOT_DIR");
  EXPECT_NE(DefaultRobotUrdfPath(), "/some/where/armar.urdf");
}

TEST(RobotDescription, ParsesAMinimalRobot) {
  const RobotDescription d = ParseRobotDescription(
      Urdf(R"(<limit lower="-1" upper="1" effort="10" velocity="1"/>)"), "inline.urdf");
  ASSERT_EQ(d.num_joints(), 1);
  EXPECT_EQ(d.joint_names[0], "shoulder");
  EXPECT_EQ(d.source, "inline.urdf");
}

TEST(RobotDescription, ErrorsNameTheFileAndTheElement) {
  EXPECT_NE(LoadError("<robot").find("URDF 'inline.urdf': parse error"), std::string::npos);
  // urdfdom's own message names the joint.
  const std::string no_limit = LoadError(Urdf(""));
  EXPECT_NE(no_limit.find("inline.urdf"), std::string::npos) << no_limit;
  EXPECT_NE(no_limit.find("shoulder"), std::string::npos) << no_limit;
  const std::string inverted =
      LoadError(Urdf(R"(<limit lower="1" upper="-1" effort="10" velocity="1"/>)"));
  EXPECT_NE(inverted.find("joint 'shoulder': <limit lower=\"1.000000\" upper=\"-1.000000\">"),
            std::string::npos)
      << inverted;
  const std::string lazy =
      LoadError(Urdf(R"(<limit lower="-1" upper="1" effort="0" velocity="1"/>)"));
  EXPECT_NE(lazy.find("joint 'shoulder': <limit effort=\"0.000000\""), std::string::npos) << lazy;
  const std::string no_palm = LoadError(R"(<robot name="x"><link name="base"/></robot>)");
  EXPECT_NE(no_palm.find("missing link 'palm_left'"), std::string::npos) << no_palm;
  const std::string bad_link =
      LoadError(Urdf(R"(<limit lower="-1" upper="1" effort="10" velocity="1"/>)",
                     R"(<link name="junk"><inertial><mass value="oops"/></inertial></link>)"));
  EXPECT_NE(bad_link.find("junk"), std::string::npos) << bad_link;

  try {
    LoadRobotDescription("/no/such/robot.urdf");
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'/no/such/robot.urdf': cannot open"), std::string::npos)
        << e.what();
  }
}

// The robot file follows the project's file rule: a folder, a FIFO (which would block a
// plain read forever) or a device is refused by name, without reading.
TEST(RobotDescription, OnlyRegularFilesAreRead) {
  const std::string dir = ::testing::TempDir() + "robot_description_special";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string fifo = dir + "/robot.urdf";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& [path, what] : {std::pair<std::string, std::string>{dir, "is a directory"},
                                   {fifo, "FIFO"},
                                   {"/dev/zero", "character device"}}) {
    try {
      LoadRobotDescription(path);
      ADD_FAILURE() << path << ": expected a throw";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("'" + path + "'"), std::string::npos) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  }
  std::filesystem::remove_all(dir);
}

// Every arm link, the hip, the torso and the pedestal carry collision primitives, read into
// value types with their poses in the link frame.
TEST(RobotDescription, ReadsTheCollisionShapes) {
  const RobotDescription d = LoadRobotDescription(DefaultRobotUrdfPath());
  for (const char* link : {"base_link", "hip_link", "torso_link", "left_shoulder_link1",
                           "left_upper_arm", "left_forearm", "left_wrist_link1", "ft_left",
                           "left_hand", "right_upper_arm", "right_hand"}) {
    EXPECT_NE(d.CollisionShapes(link), nullptr) << link;
  }
  EXPECT_EQ(d.CollisionShapes("palm_left"), nullptr);
  EXPECT_EQ(d.CollisionShapes("left_wrist_link2"), nullptr);
  EXPECT_EQ(d.collisions.size(), 15u);
  EXPECT_EQ(d.collisions.front().link, "base_link");  // depth-first from the root
  // The hand box as it was: 0.03 x 0.09 x 0.14 m, 7 cm below the hand frame.
  const std::vector<CollisionShape>& hand = *d.CollisionShapes("right_hand");
  ASSERT_EQ(hand.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<Box>(hand[0].shape));
  EXPECT_TRUE(std::get<Box>(hand[0].shape).size.isApprox(Eigen::Vector3d(0.03, 0.09, 0.14)));
  EXPECT_TRUE(hand[0].X_LS.translation().isApprox(Eigen::Vector3d(0, 0, -0.07)));
  // The upper arm: a cylinder along its z axis and the elbow sphere at the elbow (0.30 m).
  const std::vector<CollisionShape>& upper = *d.CollisionShapes("left_upper_arm");
  ASSERT_EQ(upper.size(), 2u);
  ASSERT_TRUE(std::holds_alternative<Cylinder>(upper[0].shape));
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(upper[0].shape).radius, 0.04);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(upper[0].shape).height, 0.28);
  ASSERT_TRUE(std::holds_alternative<Sphere>(upper[1].shape));
  EXPECT_DOUBLE_EQ(upper[1].X_LS.translation().z(), -0.30);
}

// A robot without collision shapes, a mesh or a non-positive size is refused, naming the file,
// the link and the value.
TEST(RobotDescription, CollisionErrorsNameTheFileLinkAndValue) {
  std::string xml = Urdf(R"(<limit lower="-1" upper="1" effort="10" velocity="1"/>)");
  const std::string sphere =
      R"(<collision><geometry><sphere radius="0.05"/></geometry></collision>)";
  const auto with = [&](const std::string& collision) {
    std::string out = xml;
    out.replace(out.find(sphere), sphere.size(), collision);
    return out;
  };
  const std::string none = LoadError(with(""));
  EXPECT_NE(none.find("URDF 'inline.urdf': no link has a <collision> shape"), std::string::npos)
      << none;
  const std::string mesh =
      LoadError(with(R"(<collision><geometry><mesh filename="arm.stl"/></geometry></collision>)"));
  EXPECT_NE(mesh.find("link 'arm': <collision> geometry must be a box, cylinder or sphere (got a "
                      "mesh)"),
            std::string::npos)
      << mesh;
  const std::string flat = LoadError(
      with(R"(<collision><geometry><cylinder radius="0" length="0.1"/></geometry></collision>)"));
  EXPECT_NE(flat.find("inline.urdf"), std::string::npos) << flat;
  EXPECT_NE(flat.find("arm"), std::string::npos) << flat;
}

}  // namespace
}  // namespace supportbench
