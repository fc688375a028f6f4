// Scenes, tasks, the hand box and the robot as the Plan, securing-pose and Manipulate tests
// build them (motion_plan_test, secure_pose_test, safe_manipulation_test).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "robot/kinematics.h"
#include "robot/manipulation_geometry.h"
#include "robot/robot_description.h"
#include "robot/safe_manipulation.h"
#include "scenes/scene_io.h"
#include "tests/core/test_scenes.h"

namespace supportbench::testing {

// A bundled validation scene by name (SUPPORTBENCH_BUNDLED_SCENES_DIR/NAME.json).
inline Scene BundledScene(const std::string& name) {
  return ReadSceneFile(std::string(SUPPORTBENCH_BUNDLED_SCENES_DIR) + "/" + name + ".json");
}

// A static table named "table", size_x_m x size_y_m x thickness_m, centred on the z axis with
// its top at z = 0.
inline Object StaticTable(double size_x_m, double size_y_m, double thickness_m = 0.04) {
  return MakeObject("table", Box{Eigen::Vector3d(size_x_m, size_y_m, thickness_m)},
                    Eigen::Vector3d(0, 0, -thickness_m / 2), Eigen::Quaterniond::Identity(), true);
}

// The task of taking the object `target` off `from` (ids in scene): a lift, or a push along
// direction_W.
inline ManipulationTask TaskOf(const Scene& scene, ActionType action, const std::string& target,
                               const std::string& from,
                               const Eigen::Vector3d& direction_W = Eigen::Vector3d::UnitX()) {
  ManipulationTask task;
  task.action = action;
  task.target = scene.IndexOf(target);
  task.from = scene.IndexOf(from);
  task.direction_W = direction_W;
  return task;
}

// The hand box (14 x 9 x 3 cm, robot/manipulation_geometry.h), posed by HandBoxPose(X_WP).
inline Shape HandBoxShape() {
  return Box{Eigen::Vector3d(2 * manipulation::kHandHalfLength_m,
                             2 * manipulation::kHandHalfWidth_m, manipulation::kHandThickness_m)};
}

// The finger yaws (rad) at which the Plan stage tries its securing poses and top grasps (as
// kTopYaws in robot/motion_plan.cc).
inline std::vector<double> PlanFingerYaws() {
  return {0.0, 0.5, -0.5, 1.0, -1.0, M_PI / 2, -M_PI / 2};
}

// The robot of armar.urdf with its base at X_WB.
inline Kinematics RobotKinematics(const Eigen::Isometry3d& X_WB = DefaultRobotBasePose()) {
  return Kinematics(LoadRobotDescription(DefaultRobotUrdfPath()), X_WB);
}

}  // namespace supportbench::testing
