// The Plan stage of a manipulation (robot/safe_manipulation.h runs Decide -> Plan -> Execute ->
// Assess): which arm acts, where its palm goes (ranked grasp or push-contact candidates), the
// securing palm's pose, bimanual IK, whole-body collision checks (robot/collision_model.h) and
// OMPL joint-space transits (robot/motion_planner.h). Only the final approach, the securing
// palm's way in and the action itself are straight Cartesian palm lines; every configuration
// of every segment is checked against the scene, the other arm and the robot itself.
//
// Frames: W world, P palm (+z palm normal, +x fingers). Units SI.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/graph.h"
#include "robot/collision_model.h"
#include "robot/kinematics.h"
#include "robot/push_direction.h"
#include "robot/safe_manipulation.h"
#include "robot/secure_pose.h"

namespace supportbench {

// One candidate pose of the acting palm: at the target (grasp or push contact), its prepose
// and the action's end.
struct ActingCandidate {
  std::string name;  // "top yaw 0.50", "top offset (+0.02, 0) yaw 0", "side -x", "push palm h+0.01"
  Eigen::Isometry3d p_T = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d p_pre = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d p_end = Eigen::Isometry3d::Identity();
  // Palm poses the action passes through between p_T and p_end (robot/extraction.h: a lift
  // that slides T out from under a held S first); empty: a straight line.
  std::vector<Eigen::Isometry3d> p_via;
  double clearance_m = 0;  // the hand at p_T to the nearest object but T (ranking key)
  // The candidate's hand orientation family (a push's PushStyle; 0 for every lift): ranking
  // takes the best of every family before the second best of any, so that the few candidates
  // taken to IK differ in how the arm must turn, not only in clearance.
  int family = 0;
};

// The acting palm's candidates for `task`, best first: clear ones by clearance (largest
// first) within their family, the families interleaved (the best of each, then the second
// best of each, ...). A candidate is kept only if its hand box keeps approach_clearance_m
// from every object but T at the pose and along the approach from the prepose, and from
// every object but T and `rides_on_T` along the action (the raise or the push stroke), as the
// plan's checks demand. Lifts: palm down on T's top at its centre and at offsets within T's
// footprint, at several finger yaws; palm against a side face of a box or a cylinder's side
// (a side grasp); each raised straight up by lift_height_m or, when T's way up meets an
// object that does not ride on T (`rides_on_T`), at the first tilt (30 or 45 degrees from
// vertical, toward one of eight azimuths) whose way is clear, T rising lift_height_m either
// way (the candidate's name then says ", raised 30 deg toward az45"). Pushes: the palm
// against T's rear face at four heights and three lateral offsets, palm flat with the fingers
// across either way or down, fingertips first with the palm down or facing either side, or the
// hand's edge first (fingers down, the palm facing either side).
std::vector<ActingCandidate> ActingCandidates(const Scene& scene, const ManipulationTask& task,
                                              const ManipulationOptions& options,
                                              const std::vector<int>& rides_on_T = {});

// Whether T, pushed along the task's direction by push_distance_m, sweeps into an object that
// does not ride on T (`rides_on_T`: objects the push carries along, e.g. R(T)) and is not what
// T rests on. Returns the first such object's index, or -1.
int PushSweepObstacle(const Scene& scene, const ManipulationTask& task,
                      const std::vector<int>& rides_on_T, const ManipulationOptions& options);

// Whether T, lifted, hits an object that does not ride on T (`rides_on_T`) in every raise
// direction ActingCandidates tries (straight up, then tilted): T shrunk by 1 mm swept every
// 5 mm, at zero margin against objects within approach_clearance_m of T at rest and at that
// margin against the others. Returns the object straight up hits, or -1 when some raise is
// clear.
int LiftSweepObstacle(const Scene& scene, const ManipulationTask& task,
                      const std::vector<int>& rides_on_T, const ManipulationOptions& options);

// Whether the securing hand at securing pose p keeps margin_m from every object of `scene`
// but S (index S there): at its grasp pose, on the closing from its standoff pose X_WP to the
// grasp pose (every 5 mm), and along the straight way in from approach point `a` to X_WP.
bool SecurePoseClear(const Scene& scene, int S, const SecurePose& p, const Eigen::Vector3d& a,
                     double margin_m);

// Whether the securing hand at p's grasp pose keeps margin_m from the acting hand along
// candidate c's approach (p_pre to p_T) and from the acting hand and T along its action (T
// moved with the palm from p_T through p_via to p_end), every 5 mm: else the hands, or T and the
// securing hand, meet whatever the arms do, and the pair is not tried.
bool HandsApart(const Object& T, const ActingCandidate& c, const SecurePose& p, double margin_m);

// Joint waypoints of one motion, the palm path it moves (m, the longer of the two palms) and
// its speed cap.
struct Segment {
  std::string what;
  std::vector<Eigen::VectorXd> q;
  double palm_path_m = 0;
  double palm_speed_mps = 0.1;
};

// Why a task has no plan, by the furthest stage any candidate reached.
enum class PlanFailure {
  kNone,
  kNoClearPose,  // no grasp or contact pose (or securing pose) clear of the heap
  kNoIk,         // clear poses, but no collision-free IK solution for both palms
  kNoPlan,       // IK solutions, but no collision-free motion to them or along the action
};
const char* PlanFailureName(PlanFailure f);  // "no clear pose", "no IK", "no plan"

// Everything the Plan stage fixes before anything moves.
struct MotionPlan {
  Hand acting = Hand::kRight;
  Eigen::VectorXd q_ready;
  Eigen::Isometry3d X_ready[2];
  // Transits (the first may be skipped in simulation: options.start_above_pile), the
  // securing palm's way in, then from index `move_body` on the approach and the raise or push.
  std::vector<Segment> segments;
  int move_body = 0;
  // Segment 0 runs at transit height above the pile, from the ready pose (start_above_pile
  // may start the simulation at its end).
  bool first_segment_above_pile = false;
  std::string secure_how;
  // The securing palm's grasp pose (X_WP_grasp of the SecurePose taken; identity without S).
  Eigen::Isometry3d X_WP_secure = Eigen::Isometry3d::Identity();
  std::string acting_candidate;
  // Algorithm 1: the lines were planned backward from a posture at the contact (the key pose's
  // own posture led nowhere; robot/motion_plan.cc SecuredFromContact).
  bool planned_from_contact = false;
};

// What the Plan stage returns: a plan, or the failure with its stage and reason, and its cost.
struct PlanStageResult {
  std::optional<MotionPlan> plan;
  PlanFailure failure = PlanFailure::kNone;
  std::string why;
  double planning_s = 0;
  double planning_cpu_s = 0;  // the calling thread's CPU time of the same (not cached)
  int candidates_tried = 0;   // acting candidates that reached IK
  int transits_planned = 0;   // OMPL calls
  // Some attempt's key-pose IK reached its palm targets, collisions aside (false with a
  // `no IK` failure: every candidate was out of reach, and `why` says so).
  bool key_pose_reached = false;
  // The failure is the geometry of T and the heap alone (T's sweep blocked, or no acting hand
  // pose clear of the heap), found before any robot was asked: no place the robot stands at
  // changes it.
  bool geometry_only = false;
  // Every failed attempt in order, "<stage>: <why>" (candidate, securing pose, what failed).
  std::vector<std::string> attempts;
};

// Plans the task for the securing object S (-1: one hand). Hands: the side heuristic
// (ChooseHands) first, then the other arm. `rides_on_T`: objects that move with T (lifted
// along, or carried by a push; checked against nothing as T's load). The securing poses are
// chosen in `decision_scene`, the scene the decision source sees (e.g. perceived shapes, with
// its correspondence to `scene`; null: `scene`); everything is checked against `scene`.
// `extraction` (robot/extraction.h, lifts only; null: none): T slides out from under the held S
// before its raise, so the lift that the held S refuses is planned along the slide instead.
// Never throws for an unreachable task: that is a PlanFailure.
struct Extraction;
PlanStageResult PlanManipulation(const Kinematics& kin, const RobotCollisionModel& collision,
                                 const Scene& scene, const ManipulationTask& task, int S,
                                 const std::vector<int>& rides_on_T,
                                 const ManipulationOptions& options,
                                 const SeenScene* decision_scene = nullptr,
                                 const Extraction* extraction = nullptr);

// Whether an arm reaches the task's acting pose as a one-hand plan's acting checks demand,
// without the transits: for the side heuristic's arm, then the other, and the first candidates
// (at most as many as the plan takes to IK, in `candidates`' order, e.g. ActingCandidates'),
// a collision-free IK solution with the acting palm at the candidate's prepose and the other
// palm free (the plan's key pose), then the checked Cartesian approach to the contact and the
// action from there (the push stroke, or the raise with T carried). `collision` must hold
// `scene`'s obstacles. Returns "<hand> hand at <candidate>" for the first reached, or empty;
// *ik_solves (optional) counts the key-pose IK calls.
std::string ActingReach(const Kinematics& kin, const RobotCollisionModel& collision,
                        const Scene& scene, const ManipulationTask& task,
                        const std::vector<ActingCandidate>& candidates,
                        const std::vector<int>& rides_on_T, const ManipulationOptions& options,
                        int* ik_solves = nullptr);

// A push task's direction as the robot chooses it (the task list is "push T off S"; which way
// is the robot's choice): in PushDirectionsFrom(first_axis)'s order, the first direction whose
// acting path is clear (ActingPathClear: T's sweep free of objects that do not ride on T, and
// some push contact clear of the heap) and that an arm reaches (ActingReach, with the best
// candidate of each hand style, not the plan's ten); else the first clear one; else the
// seeded axis (the first of the order). The reach check's cost is capped: a direction whose
// candidates a cheap kinematic test (robot/arm_reach.h) proves out of reach of both arms costs
// no IK, and at most four directions get the IK check (beyond them: the first clear one). No
// reach is checked when the robot's ready pose is in collision with the scene (no plan could
// start). The choice's wall time counts as planning time of the task, once (the table adds it
// to the task's one-hand run).
struct PushDirectionChoice {
  PushDirection direction;
  bool clear = false;        // the chosen direction's acting path is clear
  bool reached = false;      // and an arm reaches it
  std::string reach;         // ActingReach's answer for the chosen direction ("" when not reached)
  int reach_checked = 0;     // clear directions whose reach was considered
  int reach_ik_checked = 0;  // of those, the ones checked with IK (at most four)
  double choice_s = 0;       // wall time (s)
};
PushDirectionChoice ChoosePushDirection(const Kinematics& kin, const RobotCollisionModel& collision,
                                        const Scene& scene, ManipulationTask task, int first_axis,
                                        const std::vector<int>& rides_on_T,
                                        const ManipulationOptions& options);

}  // namespace supportbench
