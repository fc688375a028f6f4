// Lift and push executed by the simulated robot in a scene's Bullet world, one-handed or with
// the safe bimanual strategy of the paper (§IV-B, Algorithm 1):
//
//   H_T, H_S = ChooseHands(H_R, H_L, T, S)          target right of the base -> right hand acts
//   p_S      = CalculateSecurePose(H_S, S)           palm up under S's overhang (or beside S)
//   p_T      = CalculateTargetPose(a, H_T, T)        grasp pose (lift) / contact pose (push)
//   p_pre,T  = CalculatePrepose(a, H_T, p_T)         6 cm above (lift) / 6 cm behind (push)
//   q_Body   = SolveBimanualIK(H_T, p_pre,T, H_S, p_S)   both arms and the hip at once
//   MoveBody(q_Body); FT = CreateFilteredForceTorqueSensor(H_S); ExecuteAction(a, p_T)
//   FT.MaxForceValue > F_max ? E_new = E u {(H_S, S)} : E_corr = E \ {(T, S)}
//
// The stages, each in its own file and returning its own type (robot/README.md):
//   Decide   robot/decide.h       refuse, one hand or Algorithm 1            -> Decision
//   Plan     robot/motion_plan.h  arm, palm poses, IK, collision-free paths  -> PlanStageResult
//            robot/secure_pose.h  the securing palm's pose                   -> SecurePose
//   Execute  robot/execute.h      the simulated run and the sensor           -> Execution
//   Assess   robot/assess.h       outcome per object, Algorithm 1's graphs   -> Assessment
// This header holds the task, the options and the result, and Manipulate, which runs them.
//
// The robot (robot_model.h, every link colliding) is added to a SimWorld built from the scene;
// joint motors track minimum-jerk joint paths from the Plan stage (robot/motion_plan.h):
// OMPL joint-space transits and straight Cartesian palm lines for the securing palm's way in,
// the approach and the action, every configuration checked against the whole body. Lift welds
// the target to the palm (btMultiBodyFixedConstraint) once the palm is at the grasp pose; the
// securing hand only ever touches S through contact forces. An unreachable pose makes the
// action infeasible (`feasible == false`, `why` says which pose); nothing is faked.
//
// Frames: W world (table top z = 0), B robot base, P palm (+z palm normal, +x fingers).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/actions.h"
#include "core/enum_names.h"
#include "core/geometry.h"
#include "core/graph.h"
#include "core/scene_correspondence.h"
#include "robot/kinematics.h"
#include "robot/median_filter.h"
#include "robot/motion_planner.h"
#include "robot/robot_description.h"
#include "robot/secure_pose.h"
#include "robot/wrist_sensor.h"
#include "sim/motion_thresholds.h"
#include "sim/world.h"

namespace supportbench {

// Which strategy executes the action.
enum class ManipulationMode {
  kAuto,   // CheckAction decides: refused -> not executed, allowed -> one hand, unsafe -> Alg. 1
  kSafe,   // always Algorithm 1 (needs an object to secure)
  kNaive,  // always one hand
};
inline constexpr EnumNames<ManipulationMode, 3> kManipulationModeNames{
    "mode",
    {{{ManipulationMode::kAuto, "auto"},
      {ManipulationMode::kSafe, "safe"},
      {ManipulationMode::kNaive, "naive"}}}};
inline const char* ManipulationModeName(ManipulationMode mode) {
  return kManipulationModeNames.Name(mode);
}
// "auto", "safe", "naive". @throws std::invalid_argument naming the value.
inline ManipulationMode ParseManipulationMode(const std::string& name) {
  return kManipulationModeNames.Parse(name);
}

// "hand_left" / "hand_right": the hand's node name in support graphs and touch lists.
std::string HandNodeName(Hand hand);

// What to do: lift `target` off `from` or push `target` on `from` along direction_W.
struct ManipulationTask {
  ActionType action = ActionType::kLift;
  int target = -1;                                         // scene index of T
  int from = -1;                                           // scene index of the object T rests on
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitX();  // push direction (horizontal part)
  // Object to secure in kSafe mode when the check names none (-1: take the check's first).
  int secure = -1;
};

// Settings of the execution. Defaults are the ones the validation scenes are tuned with.
struct ManipulationOptions {
  // Robot base pose: DefaultRobotBasePose(), x = -0.6 m behind the 1 m table centred at the
  // origin, facing +x (robot/README.md).
  Eigen::Isometry3d X_WB = DefaultRobotBasePose();
  WorldOptions world;
  WristSensorConfig sensor;
  MedianFilterConfig filter;
  IkOptions ik;
  // Action geometry (m).
  double lift_height_m = 0.10;       // raise after the grasp
  double lift_prepose_m = 0.06;      // prepose above the grasp pose
  double grasp_clearance_m = 0.002;  // palm above the target's top at the grasp pose
  double push_distance_m = 0.05;     // push travel of the target
  double push_prepose_m = 0.06;      // prepose behind the contact pose
  double push_clearance_m = 0.005;   // contact pose stops this short of the target's face
  double secure_gap_m = 0.025;       // securing palm below S (or beside it) on its way in
  SecurePoseConfig secure;
  // The securing grasp (robot/execute.h Run::Grasp): from secure_gap_m the securing palm
  // closes along its normal to grasp_gap_m from S and holds S with a friction-limited
  // constraint, at most grasp_friction * grasp_force_limit_N per constraint row (the impulse
  // per step is that times the time step), so an overloaded S slips out of the hand. The
  // default grip holds the heaviest heap object (2 kg, 19.6 N) at mu 0.8: 30 N x 0.8 = 24 N.
  double grasp_force_limit_N = 30.0;
  double grasp_friction = 0.8;
  double grasp_gap_m = 0.001;
  // Detection with a held S (robot/execute.h ReadSensor): S's support existed (T held it)
  // when the detection signal exceeds this. The signal is the larger of (1) the securing
  // wrist's wrench change that stays at the run's end (EndWrenchChange, against the median
  // over the last detection_baseline_s before the raise or push): force over S's weight or
  // torque over S's weight times the grip radius (4.5 cm); (2) the force change along the
  // load the decision source's scene expects the hand to take up if T was S's support
  // (ExpectedLoadFraction), over max(that load, expected_load_floor_fraction x S's weight).
  // S's weight and the expected load come from the scene the decision source sees. Chosen from the
  // ROC on calibration heaps of other seeds (robot/README.md: the most supports found with at most
  // 5 % false detections, then the fewest false ones, midway between neighbouring readings), never
  // on the reported sets.
  // 0.472: the rule on 4a8b63a's calibration (tools/choose_threshold.py; 460 runs, 73 supports).
  double load_fraction_threshold = 0.472;  // was 0.39 (6582545), 0.42 before
  double detection_baseline_s = 1.0;
  double expected_load_floor_fraction = 0.1;
  // Push height: the palm centre at least push_below_com_m below T's centre of mass, its lower
  // edge at least push_floor_m above T's lowest point (what T rests on); the floor wins.
  double push_below_com_m = 0.01;
  double push_floor_m = 0.012;
  // Clearance: every robot link keeps this far from every object (the acting hand from every
  // object but the target) in every planned configuration, else the task is unreachable.
  double approach_clearance_m = 0.005;
  // Joint-space transits (OMPL RRT-Connect, robot/motion_planner.h); seeded, so runs repeat.
  PlannerOptions planner;
  // Ready pose of both palms before the action (palm down, fingers +x), relative to X_WB.
  double ready_forward_m = 0.25;
  double ready_side_m = 0.30;
  // Also the transit height: palms move there before descending to poses below it.
  double ready_height_m = 0.30;
  // Start the simulation with the palms already at transit height above their first poses
  // (the end of the first MoveBody segment, planned and collision-checked from the ready pose
  // as usual) instead of simulating that free-space transit, which is a third of a run. Only
  // when every object's top lies transit_clearance_m below the transit height.
  bool start_above_pile = true;
  double transit_clearance_m = 0.05;
  // Motion: joint speed as a fraction of the velocity limits, Cartesian palm speed cap and the
  // spacing of IK waypoints along straight palm paths (robot/execute.h JointPath: each
  // minimum-jerk segment lasts the longer of what the two ask for at its peak).
  // Free-space transits (OMPL, palm_speed_mps) run at the arm's joint velocity limits
  // (speed_fraction 1) with a 0.5 m/s palm cap; at 0.7 and 0.25 m/s they took a third of
  // every run (robot/README.md, Execution time).
  // The acting palm's approach to the target (contact-free until its end, where the
  // minimum-jerk profile comes to rest) runs at approach_palm_speed_mps; the raise or push
  // itself at action_palm_speed_mps.
  double speed_fraction = 1.0;
  double palm_speed_mps = 0.5;
  double approach_palm_speed_mps = 0.1;
  double action_palm_speed_mps = 0.06;
  double waypoint_spacing_m = 0.01;
  // Random IK restarts per waypoint of a straight palm path (each waypoint is seeded by the
  // previous one; a restart far from it would jump anyway). Key poses use ik.max_restarts.
  int waypoint_ik_restarts = 2;
  // Phases (simulated s): settle before moving, hold after each move, observe after acting.
  // Observation ends early once every object has been at rest (below rest_speed_mps and
  // rest_deg_per_s) for rest_window_s, but never before min_observe_s.
  double settle_s = 0.25;
  double hold_s = 0.1;
  double observe_s = 2.0;
  double min_observe_s = 0.5;
  double rest_window_s = 0.3;
  double rest_speed_mps = 0.005;
  double rest_deg_per_s = 3.0;
  // The filter fills this many extra samples beyond w before the raise or push starts (the
  // sensor is switched on when the securing palm is in place; the acting palm's approach runs
  // meanwhile).
  int filter_warmup_extra = 5;
  // Outcome: an object moved if it moved more than this or turned more than this; contact
  // points closer than touch_distance_m count as touching.
  double moved_m = 0.01;
  double moved_deg = 5.0;
  double touch_distance_m = 0.002;
  // moved_m and moved_deg as the definition of "moved" the ground truth shares
  // (sim/motion_thresholds.h).
  MotionThresholds motion_thresholds() const { return {moved_m, moved_deg}; }
  // Lift succeeded if the target rose at least this fraction of lift_height_m; push if it
  // moved at least this fraction of push_distance_m along the direction.
  double success_fraction = 0.7;
  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

// One sample of the securing hand's sensor: time, force along gravity (N), filtered value in
// filter units (newtons / WristSensorConfig::scale_N_per_unit).
struct ForceTraceSample {
  double t_s = 0;
  double raw_N = 0;
  double filtered_units = 0;
};

// One sensor sample of the securing hand with S held, for diagnosis (robot/README.md, the
// detection signal): the measured wrist force (N) and torque (N m, about the sensor origin) in
// the sensor frame S and in the world W, where S's centre of mass is (W, m) and how far S has
// turned since the grip closed (deg), and whether the grip still holds S. Not cached.
struct HeldTraceSample {
  double t_s = 0;
  Eigen::Vector3d force_S_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_S_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WScm_m = Eigen::Vector3d::Zero();
  double S_turn_deg = 0;
  bool gripped = false;
};

// The securing hand's sensor after the run. The paper's filter: peak (filter units and
// newtons), when it first crossed F_max, and the trace. The load change, |median of the last
// filter.v force samples - median of the filter.w samples before the raise or push| (force
// vectors in the sensor frame, N), at its peak over the action and observation and at the
// run's end, each also as a fraction of S's weight (S_weight_N, from the scene the decision
// source sees), and the candidate signals tried on the calibration heaps (robot/README.md).
// The detection signal with a held S is detection_fraction (the wrench change at the end, or
// the change along the load the scene model expects, whichever is larger): fall_detected
// when it exceeds options.load_fraction_threshold. Without a sensor
// (one hand) everything is 0, nothing is detected (detection_time_s -1) and the trace is
// empty.
struct SensorReading {
  double peak_filtered_force_units = 0;
  double peak_filtered_force_N = 0;
  double F_max_N = 0;
  double S_weight_N = 0;
  double peak_load_change_N = 0;
  double peak_load_fraction = 0;
  // The same change along gravity alone (signed: positive when the hand takes up load, as
  // when it carries S's weight), at its peak, and as a fraction of S's weight.
  double peak_load_down_N = 0;
  double peak_load_down_fraction = 0;
  // Along the pull of T's support (LoadDirections::support_W), at its peak, and as a fraction.
  double peak_load_support_N = 0;
  double peak_load_support_fraction = 0;
  // The change less its share along a push (LoadDirections::push_W), at its peak, and as a
  // fraction; the plain change for a lift.
  double peak_load_off_push_N = 0;
  double peak_load_off_push_fraction = 0;
  // The change that stays: at the run's last sample (the heap at rest), N and fraction.
  double end_load_change_N = 0;
  double end_load_fraction = 0;
  // The detection signal (EndWrenchChange): the force (N) and torque (N m, about the sensor
  // origin) changes that stay at the end against the last detection_baseline_s before the
  // action, and max(force / S's weight, torque / (S's weight x grip radius)).
  double end_force_change_late_N = 0;
  double end_torque_change_late_Nm = 0;
  double end_wrench_fraction = 0;
  // The model part (ExpectedLoadFraction): the change along the pull the decision source's
  // scene expects of S once T is gone, over max(that load, expected_load_floor_fraction x
  // S's weight); and the detection signal, the larger of the two.
  double end_expected_fraction = 0;
  double detection_fraction = 0;
  // Candidate detection readings explored on calibration (robot/execute.cc ReadSensor names
  // them), each a dimensionless ratio.
  std::map<std::string, double> candidates;
  bool fall_detected = false;
  double detection_time_s = -1;
  std::vector<ForceTraceSample> trace;
  // Every sensor sample with the held S's pose (HeldTraceSample), for diagnosis only; the
  // first sample of the raise or push in it (the baseline ends there); the hand's force on S
  // that the decision source's scene expects once T is gone (robot/execute.h
  // ExpectedHandLoad: S alone, and the whole scene; W, N).
  std::vector<HeldTraceSample> held_trace;
  std::size_t action_sample = 0;
  Eigen::Vector3d expected_force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d expected_whole_force_W_N = Eigen::Vector3d::Zero();
};

// Where an object ended up.
struct ObjectOutcome {
  double displacement_m = 0;
  double rotation_deg = 0;
  double drop_m = 0;  // how far it went down along gravity (negative: it rose)
  bool moved = false;
  // Fell: dropped or tipped past the motion thresholds. An object carried along by a pushed
  // or lifted one moves without falling.
  bool fell = false;
  // A robot part touched it at some time during the run, other than the acting hand touching
  // the target and the securing hand touching the secured object.
  bool robot_contact = false;
  std::vector<std::string> touches;  // ids (scene ids, "hand_left", "hand_right"), sorted
};

// One planned or executed motion phase; joint_bound_s and palm_bound_s are the durations
// the joint velocity limits and the palm speed cap alone ask for (robot/execute.h JointPath:
// the phase lasts the longer of them, at least 0.3 s).
struct MotionPhase {
  std::string name;
  double start_s = 0;
  double duration_s = 0;
  int waypoints = 0;
  double palm_path_m = 0;
  double joint_bound_s = 0;
  double palm_bound_s = 0;
};

// The physics steps of one part of an executed run and their wall time (robot/execute.h
// Run::step_tally): part is a segment's name (its tracking and its hold), "settle",
// "sensor warm-up" or "observe"; parts in the order they ran, consecutive steps of one part
// in one entry. For profiling only: no outcome depends on it.
struct StepTally {
  std::string part;
  int steps = 0;
  double wall_s = 0;
};

struct ManipulationResult {
  // Decision.
  ActionCheck check;
  bool executed = false;       // false when refused or infeasible
  bool feasible = true;        // false: an IK target was unreachable (why says which)
  bool safe_strategy = false;  // Algorithm 1 was used
  std::string why;
  Hand acting = Hand::kRight;
  std::optional<Hand> securing;
  int secured_object = -1;
  std::vector<int> not_secured;  // further objects_to_secure that Algorithm 1 did not secure
  std::string secure_how;
  // The securing palm's grasp pose (identity without Algorithm 1 or a plan).
  Eigen::Isometry3d X_WP_secure = Eigen::Isometry3d::Identity();
  // The securing phase's cost (robot/execute.h Execution): every object's displacement from
  // its scene pose when the securing grasp had closed (m, scene order; empty without a
  // securing hand) and that time (simulated s).
  std::vector<double> securing_displacement_m;
  double securing_end_s = 0;
  // S is still in the securing hand's grip at the end (robot/execute.h Run::Grasp: the grip
  // point has not slid off S): the hand holds it, whatever S touches.
  bool secured_held = false;
  // The grip on S (robot/execute.h Run::Grasp): its slip (m of the grip point on S, rad), the
  // largest force (N) and torque (N m) its springs asked for, limits before clipping, and
  // when it let go of S (simulated s; -1: it held, or no grip).
  double grasp_slip_m = 0, grasp_slip_rad = 0;
  double grasp_peak_demand_N = 0, grasp_peak_demand_Nm = 0;
  double grasp_released_s = -1;
  double grasp_meet_distance_m = 0;  // hand box to S when the grip closed
  // The Plan stage: wall time, acting candidates taken to IK, the one executed, and for an
  // unreachable task the stage that failed ("no clear pose", "no IK", "no plan").
  double planning_s = 0;
  double planning_cpu_s = 0;  // the planning thread's CPU time of the same (not cached)
  int candidates_tried = 0;
  std::string acting_candidate;
  // Where the robot stood (robot/base_placement.h Stands): the stand's name and base pose, the
  // one it planned from (its name also ends acting_candidate, ", standing at the far side",
  // when it is not the first), or the first one when no stand planned.
  std::string stand;
  Eigen::Isometry3d X_WB_stand = Eigen::Isometry3d::Identity();
  // How T left a held S that the task's own motion would have moved it into
  // (robot/extraction.h Extraction::name; for an unreachable run the last one tried; empty:
  // the task's motion as given).
  std::string extraction;
  // The Plan stage's extractions (empty `extraction`: none tried): the kind of the one named
  // above (lift: a slide, then the raise; push: another push direction), the palm poses its
  // action passes through between p_T and the end (ExtractionVia_W: a lift's slide end),
  // how many were planned in turn, and whether the plan took it (then the run executed it).
  ActionType extraction_action = ActionType::kLift;
  int extraction_via_poses = 0;
  int extractions_tried = 0;
  bool extraction_planned = false;
  std::string unreachable_stage;
  std::vector<std::string> plan_attempts;  // every failed plan attempt, "<stage>: <why>"
  std::vector<MotionPhase> phases;
  std::vector<StepTally> step_tally;
  // The securing hand's wrist sensor (robot/execute.h SensorReading; all defaults without
  // Algorithm 1): the paper's filtered force in filter units and newtons against F_max_N, and
  // the load signals with a held S against S's weight in the decision source's scene;
  // sensor.fall_detected when the detection signal (SensorReading::detection_fraction)
  // exceeds load_fraction_threshold.
  SensorReading sensor;
  double action_start_s = 0;  // simulated time ExecuteAction started
  // Graphs: the estimate, Algorithm 1's G_new and G_corr, and G_new with the action's effects.
  SupportGraph graph_estimated, graph_new, graph_corrected, graph_after_action;
  // Outcome.
  bool action_succeeded = false;
  std::vector<ObjectOutcome> objects;  // scene order
  double simulated_s = 0;
  double wall_s = 0;
};

// ChooseHands: the acting hand is on the target's side of the robot base (right when the target
// lies right of the base, i.e. y_B < 0); the other hand secures. Returns {H_T, H_S}.
std::pair<Hand, Hand> ChooseHands(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WT);

// CalculateTargetPose: lift -> palm down on top of T (grasp_clearance_m above it); push -> palm
// facing along the direction, at T's face opposite the direction, at T's centre height (raised
// to keep the hand above T's supporter), push_clearance_m short of it.
Eigen::Isometry3d CalculateTargetPose(const Scene& scene, const ManipulationTask& task, Hand hand,
                                      double finger_yaw_rad, const ManipulationOptions& options);

// CalculatePrepose: lift -> lift_prepose_m above p_T; push -> push_prepose_m behind p_T.
Eigen::Isometry3d CalculatePrepose(const ManipulationTask& task, const Eigen::Isometry3d& X_WP_T,
                                   const ManipulationOptions& options);

// Unit horizontal push direction; throws std::invalid_argument for a (near) vertical one.
Eigen::Vector3d HorizontalDirection(const Eigen::Vector3d& direction_W);

// Runs the task on `scene` with the decisions `graph` (the strategy's estimate, nodes in scene
// order) implies: Decide, Plan (PlanManipulation), Execute, ReadSensor, AssessOutcome and
// UpdateGraphs. `decision_scene` is the scene the decision source sees (perceived shapes for
// a perceived strategy, with its correspondence to `scene`; null: `scene` itself): the
// securing pose is chosen in it and S's weight, the detection signal's scale, is read from it;
// the simulation and the collision checks run in `scene`. The robot's base is mobile: it
// stands at Stands(scene, options.X_WB) in turn (robot/base_placement.h: behind the table at
// StandBehind(scene, options.X_WB), moved back where the table or the heap reaches past the
// pedestal's front, then the far side, the left and the right side, each placed the same
// way), planning from the next one only while the task has no plan from those before and
// their failures depend on the robot (not T's blocked sweep or no hand pose clear of the
// heap); the task is executed from the first stand that plans. Throws std::invalid_argument for bad
// indices or options, a static or unknown target, a push direction without horizontal part,
// and kSafe with no object to secure (neither task.secure nor the check names one).
ManipulationResult Manipulate(const Scene& scene, const SupportGraph& graph,
                              const ManipulationTask& task, ManipulationMode mode,
                              const ManipulationOptions& options = {},
                              const SeenScene* decision_scene = nullptr);

// The control run of a scene: duration_s of simulated time in the world every task runs in,
// without the robot (standing at its ready pose it touches nothing). Returns per scene object
// the simulated time at which it first stood moved_m / moved_deg from its scene pose (checked
// every check_interval_s), or +infinity (static, or never within duration_s). A heap that
// passed the 2 s rest check can still creep over the 6-16 s a task lasts; what moves here is
// no robot's doing and no support hypothesis's.
std::vector<double> UnaidedMotionTimes(const Scene& scene, double duration_s,
                                       const ManipulationOptions& options = {},
                                       double check_interval_s = 0.1);

// Whether the acting hand has a candidate pose for the task (robot/motion_plan.h
// ActingCandidates: its hand at the target pose and the prepose keeps approach_clearance_m
// from everything but the target). Geometry only: no IK, no simulation.
// Also that T's swept volume is free of objects that do not ride on it (rides_on_T: what T
// supports, directly or through others, as the Plan stage reads it from its graph): along the
// push for pushes (PushSweepObstacle), along some raise direction for lifts
// (LiftSweepObstacle).
bool ActingPathClear(const Scene& scene, const ManipulationTask& task,
                     const ManipulationOptions& options = {},
                     const std::vector<int>& rides_on_T = {});

// The object T rests on in `graph` (on `scene`'s indices; nodes past its objects are hands,
// which UpdateGraphs appends): its first certain supporter that is an object, else its first
// supporter of any kind that is one; -1 when the graph has none.
int DefaultFrom(const Scene& scene, const SupportGraph& graph, int target);

}  // namespace supportbench
