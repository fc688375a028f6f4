// Where the securing palm goes (paper §IV-B, CalculateSecurePose) and where it grasps S: on
// S's top face when S leans (tilted past lean_deg), else palm up under the part of S's
// footprint that its supporters do not cover, on the side S would tip to, or, when nothing
// overhangs or there is no room under S, beside S on the face S would move toward. Each pose
// stands secure_gap_m off S; its grasp pose is the same palm closed along its normal to
// grasp_gap_m from S, where robot/execute.h holds S with a friction-limited constraint.
// Geometry only: no IK, no simulation; robot/motion_plan.h checks the poses and approaches
// against the whole body. The scene is the one the decision source sees.
//
// Frames: W world (table top z = 0, gravity -z_W), P palm (+z palm normal, +x fingers).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/ud.h"
#include "robot/robot_description.h"

namespace supportbench {

struct ManipulationOptions;  // robot/safe_manipulation.h

// Named parameters of CalculateSecurePose (metres unless stated).
struct SecurePoseConfig {
  double supporter_band_m = 0.01;  // an object whose top is this close to S's bottom supports S
  double grid_step_m = 0.004;      // grid over S's footprint for the covered centroid
  double balanced_m = 0.005;       // tip direction shorter than this: tip away from T
  double min_uncovered_fraction = 0.05;  // less overhang than this: stand beside S
  double edge_margin_m = 0.01;           // palm kept this far inside S and off the supporters' edge
  double clearance_m = 0.005;            // hand kept this far from every object but S
  double approach_step_m = 0.01;         // step when sliding the palm out from under S
  double approach_max_m = 0.6;           // longest slide out from under S
  double approach_outside_m = 0.02;      // approach point clears S's footprint by this
  double beside_floor_m = 0.01;          // palm beside S: its lower edge this far above z = 0
  double beside_approach_m = 0.08;       // approach point this far out from the beside pose
  double lean_deg = 10.0;  // S's most upward face tilted more than this: S leans, grasp its top
  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

// A securing pose: palm pose, the points the palm may approach it from (outside S at the same
// height, reached by a clear straight path; best first) and how it was chosen.
struct SecurePose {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  // The grasp: X_WP moved along its palm normal to grasp_gap_m from S.
  Eigen::Isometry3d X_WP_grasp = Eigen::Isometry3d::Identity();
  int secured = -1;  // scene index of S
  std::vector<Eigen::Vector3d> approaches_W;
  std::string how;  // "on top" / "under the overhang" / "beside"
};

// S's support situation: its footprint and its supporters' (objects other than T whose top
// lies within supporter_band_m of S's bottom), the centroids of the whole footprint (c_S) and
// of the covered part (c_cov), the unit tip direction u (from the covered part to S's
// centroid; when balanced, away from T) and the uncovered fraction of the footprint. Points
// are world x and y.
struct SupportOfS {
  Polygon2 foot_S;
  std::vector<Polygon2> supporters;
  double z_bottom_S = 0;
  Eigen::Vector2d c_S = Eigen::Vector2d::Zero(), c_cov = Eigen::Vector2d::Zero();
  Eigen::Vector2d u = Eigen::Vector2d::UnitY();
  double uncovered_fraction = 0;
};

// @pre secured and target are distinct scene indices.
SupportOfS AnalyseSupport(const Scene& scene, int secured, int target, const SecurePoseConfig& c);

// The palm up, secure_gap_m under S's overhang (fingers at finger_yaw_rad about z_W), with the
// approaches whose straight slide out from under S and descent from transit height are clear
// of every object but S; nothing when there is too little overhang, no room for the hand or
// no clear approach. Approaches are tried from the robot's side, from beyond the overhang and
// from the securing hand's side, in that order.
std::optional<SecurePose> UnderOverhang(const Scene& scene, int secured, const SupportOfS& a,
                                        Hand hand, double finger_yaw_rad,
                                        const ManipulationOptions& options);

// The palm beside S on the tip side u, facing S secure_gap_m from its extent, fingers
// horizontal (turned by finger_yaw_rad about the palm normal), the hand's lower edge (for
// that yaw) at least beside_floor_m above the table; one approach, beside_approach_m farther
// out along u.
SecurePose Beside(const Object& S, const Eigen::Vector2d& u, double finger_yaw_rad,
                  const ManipulationOptions& options);

// The palm down on S's most upward face (for a box; the top point of a cylinder or sphere,
// palm level), secure_gap_m above it, fingers at finger_yaw_rad about z_W projected onto the
// face; one approach beside_approach_m farther out along the face normal.
SecurePose TopGrasp(const Object& S, double finger_yaw_rad, const ManipulationOptions& options);

// TopGrasp for a leaning box: nothing when S is no box or its most upward face is tilted
// lean_deg or less from level.
std::optional<SecurePose> OnTop(const Object& S, double finger_yaw_rad,
                                const ManipulationOptions& options);

// TopGrasp moved within S's top face by a quarter of S's extent along each of the face's two
// axes, either way (4 poses, "on top, off centre"; none for a cylinder or sphere): a grasp of
// S's top where T or a neighbour covers its centre.
std::vector<SecurePose> TopGraspOffsets(const Object& S, double finger_yaw_rad,
                                        const ManipulationOptions& options);

// Beside(S, u, finger_yaw_rad) moved along S's side, horizontally across u, by a quarter and
// by half of S's extent that way, either way (4 poses, "beside, off centre"; shifts under
// 1 cm left out): a grasp of S nearer one end of its long axis where a
// neighbour stands beside its middle. The palm stays square to u; its grasp (WithGrasp)
// closes until it meets S there.
std::vector<SecurePose> BesideOffsets(const Object& S, const Eigen::Vector2d& u,
                                      double finger_yaw_rad, const ManipulationOptions& options);

// The pose with its grasp pose X_WP_grasp and S's index: the palm closed along its normal
// (towards S) by secure_gap_m - grasp_gap_m, as for a face it stands square to, but no
// farther than where the hand box first comes within grasp_gap_m of S and at least until it
// lies within 5 mm of S, wherever on the palm it meets S (a leaning S's surface may lie
// farther in than its extent at the palm's height; robot/execute.h's grip holds S where the
// hand meets it, up to 1 cm off). A hand that meets nothing within secure_gap_m + 5 cm of
// travel closes by the plain travel.
SecurePose WithGrasp(SecurePose pose, const Object& S, int secured,
                     const ManipulationOptions& options);

// CalculateSecurePose: OnTop when S leans, else UnderOverhang when there is room, else Beside
// on the tip side; the grasp pose and S's index filled in.
// `finger_yaw_rad` turns the fingers about z_W (0: fingers along +x_W).
SecurePose CalculateSecurePose(const Scene& scene, int secured, int target, Hand hand,
                               double finger_yaw_rad, const ManipulationOptions& options);

// The edge-on brace, for S boxed in where the 9 cm palm face cannot go: each Beside pose on
// the tip side u (centred, then BesideOffsets; per finger yaw in order) turned 90 degrees
// about its fingers, so that the hand's side face (3 cm by 14 cm) stands secure_gap_m off S
// where the palm face stood and the hand reaches back 9 cm along u, palm down unless the
// fingers are vertical, its lowest point at least beside_floor_m above the table; one approach
// beside_approach_m farther out along u. The grasp closes along -u (toward S) as WithGrasp
// closes along the palm normal; robot/execute.h's grip holds S where the side face meets it.
// A brace whose closed hand stays farther than 5 mm from S (its side face passes S's end, or
// S's side lies deeper than the closing reaches) braces nothing and is left out.
// "edge-on" / "edge-on, off centre"; grasp poses and S's index filled in.
std::vector<SecurePose> EdgeOnCandidates(const Scene& scene, int secured, int target,
                                         const std::vector<double>& yaws_rad,
                                         const ManipulationOptions& options);

// The securing poses the Plan stage tries, per finger yaw in order: the rule's pose
// (CalculateSecurePose), then, for reach, the other grasps of S that differ from it: palm
// down on its top (TopGrasp), under the overhang (when there is room), beside it on the tip
// side. After those of every yaw, for reach: on top off centre (TopGraspOffsets) at every
// yaw, then beside S on its other three sides (away from the tip side and across it) at
// every yaw, then beside S off centre along each of its four sides (BesideOffsets; the tip
// side first) at every yaw. Grasp poses and S's index filled in; a pose whose closed hand
// stays farther than 1 cm from S (the grip's reach, robot/execute.h) is left out.
std::vector<SecurePose> SecurePoseCandidates(const Scene& scene, int secured, int target, Hand hand,
                                             const std::vector<double>& yaws_rad,
                                             const ManipulationOptions& options);

}  // namespace supportbench
