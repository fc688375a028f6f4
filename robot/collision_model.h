// Whole-body collision checking of the robot with FCL, for planners that call it millions of
// times: every link's <collision> primitives (RobotDescription::collisions) at q, against the
// scene's objects (static ones such as the table and walls included), against the other arm and
// against the robot's own non-adjacent links, with an optional object carried by a link.
//
// Frames: W world, L a link frame, S a collision primitive, O an obstacle or attached object.
// Distances in metres. A bounding-sphere prefilter (sphere vs sphere, sphere vs an obstacle's
// bounding box) drops pairs that cannot come within their margin. FCL 0.7 has no contact
// margin: a pair with margin 0 is tested with `collide`; a pair with a margin (or when the
// distance is asked for) with the unsigned GJK `distance` < margin, which reads -1 for
// overlapping shapes (never the signed EPA of stack.md pitfall 11).
//
// Thread safety: the model is immutable after construction and SetObstacles; Check and the
// accessors are const and may run concurrently on one instance from several threads (they
// use FCL's geometry-level collide/distance on shared, never-modified geometries, and all
// per-call state lives on the stack). SetObstacles must not run concurrently with anything.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "robot/kinematics.h"
#include "robot/robot_description.h"

namespace supportbench {

// Settings fixed at construction.
struct CollisionModelOptions {
  // Self-collision pairs excluded besides adjacent ones (joined by one joint, links without
  // shapes skipped over): pairs in contact in every one of this many seeded random
  // configurations within the joint limits ("always touching"); 0 samples none.
  int always_touching_samples = 200;
  std::uint64_t seed = 1;
  // FCL distance tolerance (m); stack.md pitfall 4: the default 1e-6 reads cylinder distances
  // up to 0.2 mm high.
  double distance_tolerance_m = 1e-9;
  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

// An object carried by a robot link, e.g. a lifted target welded to the palm: checked against
// the scene (its own scene object is ignored, it is no longer there) and against every robot
// link but its carrier and the carrier's excluded partners.
struct AttachedObject {
  int link = -1;  // carrier: a collision link index (RobotCollisionModel::LinkIndex)
  Shape shape;
  Eigen::Isometry3d X_LO = Eigen::Isometry3d::Identity();  // object pose in the link frame
  int scene_index = -1;  // the scene object it is (ignored as an obstacle), -1 none
  // Obstacles it touches at the start (what it was lifted from, neighbours it leans on or
  // that lean on it): not checked, the contacts the action breaks are the simulation's to
  // judge.
  std::vector<int> allowed_obstacles;
  // Obstacles within the query's margin at the start but not touching: checked at zero margin
  // (the object may pass them closely, never hit them).
  std::vector<int> near_obstacles;
};

// A robot link that may touch an obstacle in this query (the acting hand and the target, the
// securing hand and S). `obstacle` -1 means every obstacle.
struct AllowedContact {
  int link = -1;
  int obstacle = -1;
};

// What one Check call asks for. Margins: a pair closer than its margin is in collision.
struct CollisionQuery {
  double margin_m = 0.005;         // robot links vs dynamic scene objects
  double static_margin_m = 0.005;  // robot links vs static objects (table, walls)
  // The hands vs static objects: they may come this close to the table (default: only
  // penetration counts, a palm may rest just above the table top).
  double hand_static_margin_m = 0.0;
  double self_margin_m = 0.0;  // between robot links (arm vs arm, self)
  bool check_obstacles = true;
  bool check_self = true;  // arm vs arm and non-adjacent links of one arm / torso
  std::vector<AllowedContact> allowed;
  std::vector<int> ignored_obstacles;  // scene indices not checked at all
  std::optional<AttachedObject> attached;
  // Off: stop at the first collision (what a validity checker wants). On: visit every pair
  // and report the smallest distance (0 for touching or penetrating pairs) and its pair.
  bool compute_distance = false;
};

// Two parties of a checked pair: a robot link (or the object it carries) and a scene object
// or another robot link.
struct CollisionPair {
  int link = -1;          // collision link index; the carrier when `attached` is set
  bool attached = false;  // the attached object, not the link itself, is the party
  int obstacle = -1;      // scene object index, or -1 for a robot-robot pair
  int other_link = -1;    // the other robot link of a self / arm-arm pair, or -1
};

// The outcome of one Check.
struct CollisionResult {
  bool free = true;
  // The first pair found within its margin (when not free).
  CollisionPair hit;
  // With compute_distance: the smallest distance over all checked pairs (0 when a pair
  // touches or penetrates; the margin is not subtracted) and the pair attaining it.
  double min_distance_m = std::numeric_limits<double>::infinity();
  CollisionPair closest;
};

class RobotCollisionModel {
 public:
  // Collision links and primitives from kinematics.description(), the robot at
  // kinematics.X_WB(); computes the self-collision pairs to check. Throws
  // std::invalid_argument for invalid options.
  RobotCollisionModel(const Kinematics& kinematics, const CollisionModelOptions& options = {});
  ~RobotCollisionModel();
  RobotCollisionModel(RobotCollisionModel&&) noexcept;
  RobotCollisionModel& operator=(RobotCollisionModel&&) noexcept;

  // The scene's objects become the obstacles, indexed as in scene.objects (static objects
  // checked with static_margin_m). Replaces earlier obstacles. Not thread-safe.
  void SetObstacles(const Scene& scene);
  int num_obstacles() const;

  // Collision state of the robot at q (size num_joints; not clamped). Throws
  // std::invalid_argument for a q of the wrong size or an invalid query.
  CollisionResult Check(const Eigen::VectorXd& q, const CollisionQuery& query = {}) const;
  bool IsFree(const Eigen::VectorXd& q, const CollisionQuery& query = {}) const {
    return Check(q, query).free;
  }

  // Collision links: the links with <collision> primitives, in RobotDescription::collisions
  // order. LinkIndex is -1 for a link without primitives or an unknown name.
  int num_links() const;
  int LinkIndex(const std::string& link) const;
  const std::string& LinkName(int link) const;
  int HandLink(Hand hand) const;  // the link carrying the hand box (the sensor's child)
  // Whether the pair (a, b) is checked for self-collision (false for a == b, adjacent and
  // always-touching pairs).
  bool SelfPairChecked(int a, int b) const;
  int num_self_pairs() const;  // pairs checked

  // World poses of every collision link at q (frames L, not the primitives).
  std::vector<Eigen::Isometry3d> LinkPoses(const Eigen::VectorXd& q) const;

  // "left_forearm vs box03", "left_hand vs right_hand", "object carried by right_hand vs
  // table"; `scene` names obstacles (null: "obstacle 3"). "none" for an empty pair.
  std::string Describe(const CollisionPair& pair, const Scene* scene = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace supportbench
