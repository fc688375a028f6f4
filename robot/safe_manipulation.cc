#include "robot/safe_manipulation.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/check.h"
#include "core/contacts.h"
#include "robot/assess.h"
#include "robot/base_placement.h"
#include "robot/collision_model.h"
#include "robot/decide.h"
#include "robot/execute.h"
#include "robot/extraction.h"
#include "robot/kinematics.h"
#include "robot/manipulation_geometry.h"
#include "robot/motion_plan.h"
#include "robot/robot_description.h"

namespace supportbench {
namespace {

using namespace manipulation;  // NOLINT: the shared palm and extent helpers

// Input checks of Manipulate; throws std::invalid_argument naming the value. (kSafe with
// nothing to secure is Decide's to reject.)
void CheckInput(const Scene& scene, const SupportGraph& graph, const ManipulationTask& task,
                const ManipulationOptions& options) {
  options.Validate();
  CheckSceneIndex(scene, task.target, "target");
  CheckSceneIndex(scene, task.from, "from");
  if (scene.objects[task.target].is_static) {
    throw std::invalid_argument("Manipulate: target " + scene.objects[task.target].id +
                                " is static and cannot be moved");
  }
  if (task.secure >= 0) CheckSceneIndex(scene, task.secure, "secured object");
  if (graph.num_nodes() < static_cast<int>(scene.objects.size())) {
    throw std::invalid_argument("Manipulate: graph has " + std::to_string(graph.num_nodes()) +
                                " nodes for a scene of " + std::to_string(scene.objects.size()) +
                                " objects");
  }
  if (task.action == ActionType::kPush) HorizontalDirection(task.direction_W);
}

}  // namespace

std::string HandNodeName(Hand hand) { return std::string("hand_") + HandName(hand); }

void ManipulationOptions::Validate() const {
  const std::pair<const char*, double> positive[] = {
      {"ManipulationOptions: lift_height_m", lift_height_m},
      {"ManipulationOptions: lift_prepose_m", lift_prepose_m},
      {"ManipulationOptions: push_distance_m", push_distance_m},
      {"ManipulationOptions: push_prepose_m", push_prepose_m},
      {"ManipulationOptions: secure_gap_m", secure_gap_m},
      {"ManipulationOptions: grasp_force_limit_N", grasp_force_limit_N},
      {"ManipulationOptions: grasp_friction", grasp_friction},
      {"ManipulationOptions: grasp_gap_m", grasp_gap_m},
      {"ManipulationOptions: load_fraction_threshold", load_fraction_threshold},
      {"ManipulationOptions: detection_baseline_s", detection_baseline_s},
      {"ManipulationOptions: expected_load_floor_fraction", expected_load_floor_fraction},
      {"ManipulationOptions: ready_height_m", ready_height_m},
      {"ManipulationOptions: transit_clearance_m", transit_clearance_m},
      {"ManipulationOptions: palm_speed_mps", palm_speed_mps},
      {"ManipulationOptions: action_palm_speed_mps", action_palm_speed_mps},
      {"ManipulationOptions: approach_palm_speed_mps", approach_palm_speed_mps},
      {"ManipulationOptions: waypoint_spacing_m", waypoint_spacing_m},
      {"ManipulationOptions: moved_m", moved_m},
      {"ManipulationOptions: moved_deg", moved_deg},
      {"ManipulationOptions: touch_distance_m", touch_distance_m},
      {"ManipulationOptions: push_floor_m", push_floor_m},
      {"ManipulationOptions: approach_clearance_m", approach_clearance_m},
      {"ManipulationOptions: rest_window_s", rest_window_s},
      {"ManipulationOptions: rest_speed_mps", rest_speed_mps},
      {"ManipulationOptions: rest_deg_per_s", rest_deg_per_s}};
  for (const auto& [field, v] : positive) {
    ThrowUnless(v > 0 && std::isfinite(v), field, "finite and > 0", v);
  }
  ThrowUnless(grasp_gap_m < secure_gap_m, "ManipulationOptions: grasp_gap_m", "< secure_gap_m",
              grasp_gap_m);
  ThrowUnless(std::isfinite(push_below_com_m), "ManipulationOptions: push_below_com_m", "finite",
              push_below_com_m);
  ThrowUnless(speed_fraction > 0 && speed_fraction <= 1, "ManipulationOptions: speed_fraction",
              "in (0, 1]", speed_fraction);
  const std::pair<const char*, double> non_negative[] = {
      {"ManipulationOptions: settle_s", settle_s},
      {"ManipulationOptions: hold_s", hold_s},
      {"ManipulationOptions: observe_s", observe_s},
      {"ManipulationOptions: min_observe_s", min_observe_s}};
  for (const auto& [field, v] : non_negative) ThrowUnless(v >= 0, field, ">= 0", v);
  ThrowUnless(filter_warmup_extra >= 0, "ManipulationOptions: filter_warmup_extra", ">= 0",
              filter_warmup_extra);
  ThrowUnless(waypoint_ik_restarts >= 0, "ManipulationOptions: waypoint_ik_restarts", ">= 0",
              waypoint_ik_restarts);
  secure.Validate();
  sensor.Validate();
  filter.Validate();
  ik.Validate();
  planner.Validate();
}

std::pair<Hand, Hand> ChooseHands(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WT) {
  // Right of the base is -y in the base frame (the robot faces +x_B).
  const Eigen::Vector3d p_BT = X_WB.inverse() * p_WT;
  return p_BT.y() <= 0 ? std::make_pair(Hand::kRight, Hand::kLeft)
                       : std::make_pair(Hand::kLeft, Hand::kRight);
}

Eigen::Vector3d HorizontalDirection(const Eigen::Vector3d& direction_W) {
  const Eigen::Vector3d d(direction_W.x(), direction_W.y(), 0);
  if (!(d.norm() > 1e-6 * std::max(1.0, direction_W.norm())) || !direction_W.allFinite()) {
    throw std::invalid_argument("push direction " + Str(direction_W) + " has no horizontal part");
  }
  return d.normalized();
}

Eigen::Isometry3d CalculateTargetPose(const Scene& scene, const ManipulationTask& task,
                                      Hand /*hand*/, double finger_yaw_rad,
                                      const ManipulationOptions& options) {
  const Object& T = scene.objects[task.target];
  if (task.action == ActionType::kLift) {
    // Palm down on T's top, at T's horizontal centre.
    const Eigen::Vector3d p(T.position_WB.x(), T.position_WB.y(),
                            MaxZ(T) + options.grasp_clearance_m);
    return PalmFrame(p, -Eigen::Vector3d::UnitZ(), Yaw(finger_yaw_rad));
  }
  // Push: palm facing d against T's face opposite d, fingers horizontal (turned by the yaw),
  // below T's centre of mass unless that would bring the hand's lower edge down to what T
  // rests on.
  const Eigen::Vector3d d = HorizontalDirection(task.direction_W);
  Eigen::Vector3d p = T.position_WB - (Extent(T, -d) + options.push_clearance_m) * d;
  const double half_height = std::abs(std::cos(finger_yaw_rad)) * kHandHalfWidth_m +
                             std::abs(std::sin(finger_yaw_rad)) * kHandHalfLength_m;
  const double z_com = (T.X_WB() * T.p_BoBcm_B).z();
  p.z() = std::max(MinZ(T) + half_height + options.push_floor_m, z_com - options.push_below_com_m);
  return PalmFrame(p, d, Fingers(d, finger_yaw_rad));
}

Eigen::Isometry3d CalculatePrepose(const ManipulationTask& task, const Eigen::Isometry3d& X_WP_T,
                                   const ManipulationOptions& options) {
  Eigen::Isometry3d X = X_WP_T;
  if (task.action == ActionType::kLift) {
    X.translation().z() += options.lift_prepose_m;
  } else {
    X.translation() -= options.push_prepose_m * HorizontalDirection(task.direction_W);
  }
  return X;
}

int DefaultFrom(const Scene& scene, const SupportGraph& graph, int target) {
  int any = -1;
  for (int p : graph.Predecessors(target)) {
    if (p >= static_cast<int>(scene.objects.size())) continue;  // a hand
    if (graph.Kind(p, target) == EdgeKind::kCertain) return p;
    if (any < 0) any = p;
  }
  return any;
}

std::vector<double> UnaidedMotionTimes(const Scene& scene, double duration_s,
                                       const ManipulationOptions& options,
                                       double check_interval_s) {
  options.Validate();
  ThrowUnless(duration_s >= 0 && std::isfinite(duration_s), "UnaidedMotionTimes: duration_s",
              "finite and >= 0", duration_s);
  ThrowUnless(check_interval_s > 0 && std::isfinite(check_interval_s),
              "UnaidedMotionTimes: check_interval_s", "finite and > 0", check_interval_s);
  // The task runs' world without the robot (at its ready pose it touches nothing; only its
  // hands collide), every body kept awake as in Run.
  SimWorld sim(scene, options.world);
  for (int i = 0; i < sim.num_objects(); ++i) {
    if (sim.body(i)) sim.body(i)->setActivationState(DISABLE_DEACTIVATION);
  }
  const Eigen::Vector3d g_hat = scene.gravity_W.normalized();
  const int n = static_cast<int>(scene.objects.size());
  std::vector<double> out(n, std::numeric_limits<double>::infinity());
  double next_check_s = 0;
  while (sim.time_s() < duration_s - 1e-12) {
    sim.Step();
    if (sim.time_s() < next_check_s - 1e-12 && sim.time_s() < duration_s - 1e-12) continue;
    next_check_s = sim.time_s() + check_interval_s;
    for (int i = 0; i < n; ++i) {
      if (!sim.body(i) || scene.objects[i].is_static || std::isfinite(out[i])) continue;
      const ObjectOutcome o =
          MeasureMotion(scene.objects[i], sim.X_WB(i), g_hat, options.motion_thresholds());
      if (o.moved) out[i] = sim.time_s();
    }
  }
  return out;
}

bool ActingPathClear(const Scene& scene, const ManipulationTask& task,
                     const ManipulationOptions& options, const std::vector<int>& rides_on_T) {
  CheckSceneIndex(scene, task.target, "target");
  if (task.action == ActionType::kPush &&
      PushSweepObstacle(scene, task, rides_on_T, options) >= 0) {
    return false;
  }
  if (task.action == ActionType::kLift &&
      LiftSweepObstacle(scene, task, rides_on_T, options) >= 0) {
    return false;
  }
  return !ActingCandidates(scene, task, options, rides_on_T).empty();
}

namespace {

// Objects that move with T: everything T supports, directly or through others, in `graph`
// (hands and static objects excepted).
std::vector<int> RidesOn(const Scene& scene, const SupportGraph& graph, int target) {
  std::vector<int> out;
  const SupportGraph closure = graph.Closure();
  for (int j : closure.Successors(target)) {
    if (j < static_cast<int>(scene.objects.size()) && !scene.objects[j].is_static) out.push_back(j);
  }
  return out;
}

// What planning from one stand gave (PlanFromStand): the Plan stage's result of the last
// way tried (its plan, or its failure and reason) with the cost and the failed attempts of
// every way, the task as it will be executed, and the extraction tried last.
struct StandPlan {
  PlanStageResult planned;
  ManipulationTask executed;
  // Some way's failure depends on the robot (not PlanStageResult::geometry_only): another
  // stand may reach the task.
  bool robot_matters = false;
  std::string notes;  // appended to a failure's reason (the extractions found and tried)
  std::string extraction;
  ActionType extraction_action = ActionType::kLift;
  int extraction_via_poses = 0, extractions_tried = 0;
  bool extraction_planned = false;
};

// The Plan stage (PlanManipulation with the whole-body collision model of this scene) with the
// robot at kin.X_WB() for the secured object S (-1: one hand). The executed task is `task`, or
// with an extraction's push direction.
constexpr int kMaxExtractionsTried = 3;
StandPlan PlanFromStand(const Kinematics& kin, const Scene& scene, const SeenScene& seen,
                        const SupportGraph& graph, const ManipulationTask& task, int S,
                        const ManipulationOptions& options) {
  RobotCollisionModel collision(kin);
  collision.SetObstacles(scene);
  // A held S stays where the securing hand holds it: it does not ride on T, so neither T's
  // push nor the acting arm may pass through it.
  std::vector<int> rides = RidesOn(scene, graph, task.target);
  rides.erase(std::remove(rides.begin(), rides.end(), S), rides.end());
  // Where that rule refuses the task's motion, T leaves S another way (robot/extraction.h): a
  // lift slides T away from S before its raise, a push goes in a direction away from S; the
  // first kMaxExtractionsTried are planned in turn (none: the task's motion, refused).
  std::vector<std::optional<Extraction>> ways = {std::nullopt};
  std::string no_extraction;
  if (HeldSRefuses(scene, task, S, rides, options)) {
    const std::vector<Extraction> found =
        FindExtractions(scene, task, S, rides, options, kMaxExtractionsTried, &no_extraction);
    if (!found.empty()) ways.assign(found.begin(), found.end());
  }
  StandPlan out;
  double planning_s = 0, planning_cpu_s = 0;
  int candidates_tried = 0;
  std::vector<std::string> attempts;
  for (const std::optional<Extraction>& e : ways) {
    out.executed = task;
    if (e && e->action == ActionType::kPush) out.executed.direction_W = e->push_W;
    const Extraction* slide = e && e->action == ActionType::kLift ? &*e : nullptr;
    out.planned =
        PlanManipulation(kin, collision, scene, out.executed, S, rides, options, &seen, slide);
    planning_s += out.planned.planning_s;
    planning_cpu_s += out.planned.planning_cpu_s;
    candidates_tried += out.planned.candidates_tried;
    attempts.insert(attempts.end(), out.planned.attempts.begin(), out.planned.attempts.end());
    out.robot_matters = out.robot_matters || !out.planned.geometry_only;
    if (e) {
      out.extraction = e->name;
      out.extraction_action = e->action;
      out.extraction_via_poses = static_cast<int>(ExtractionVia_W(*e).size());
      out.extraction_planned = out.planned.plan.has_value();
      ++out.extractions_tried;
    }
    if (!out.planned.plan) continue;
    if (e && e->action == ActionType::kPush) out.planned.plan->acting_candidate += ", " + e->name;
    break;
  }
  out.planned.planning_s = planning_s;
  out.planned.planning_cpu_s = planning_cpu_s;
  out.planned.candidates_tried = candidates_tried;
  out.planned.attempts = std::move(attempts);
  if (!no_extraction.empty()) out.notes += "; " + no_extraction;
  if (ways.front()) {
    out.notes += " (with " + std::to_string(ways.size()) + " extraction" +
                 (ways.size() > 1 ? "s" : "") + " tried, the last: " + out.extraction + ")";
  }
  return out;
}

// Whether failure a got further than b: the later stage, then (no IK) a key pose reached.
bool FurtherThan(const PlanStageResult& a, const PlanStageResult& b) {
  if (a.failure != b.failure) return static_cast<int>(a.failure) > static_cast<int>(b.failure);
  return a.key_pose_reached && !b.key_pose_reached;
}

// The Plan stage from the stands in order (robot/base_placement.h Stands): the first, and the
// next ones only while every way's failure so far depends on the robot (arm reach, IK, motion,
// the robot in the heap), until one plans. Records cost, attempts (prefixed by their stand's
// name after the first) and the extraction in *r; a task no stand plans is infeasible, named
// by the furthest stage any stand reached (the first such stand's reason), and lists what each
// stand reached. *stand is the index of the stand planned from (0 without a plan).
std::optional<MotionPlan> Plan(const Scene& scene, const SeenScene& seen, const SupportGraph& graph,
                               const ManipulationTask& task, int S,
                               const std::vector<Stand>& stands, const ManipulationOptions& options,
                               ManipulationResult* r, ManipulationTask* executed, int* stand) {
  const RobotDescription description = LoadRobotDescription(DefaultRobotUrdfPath());
  std::vector<StandPlan> tried;
  for (const Stand& at : stands) {
    const int k = static_cast<int>(tried.size());
    if (k > 0 && !tried.back().robot_matters) break;
    ManipulationOptions placed = options;
    placed.X_WB = at.X_WB;
    tried.push_back(
        PlanFromStand(Kinematics(description, at.X_WB), scene, seen, graph, task, S, placed));
    const StandPlan& p = tried.back();
    r->planning_s += p.planned.planning_s;
    r->planning_cpu_s += p.planned.planning_cpu_s;
    r->candidates_tried += p.planned.candidates_tried;
    for (const std::string& a : p.planned.attempts) {
      r->plan_attempts.push_back(k == 0 ? a : at.name + ": " + a);
    }
    if (p.planned.plan) break;
  }
  // The stand to report: the one that planned, else the furthest failure.
  int best = 0;
  for (int k = 1; k < static_cast<int>(tried.size()); ++k) {
    if (tried[k].planned.plan || FurtherThan(tried[k].planned, tried[best].planned)) best = k;
  }
  StandPlan& p = tried[best];
  *stand = p.planned.plan ? best : 0;
  *executed = p.planned.plan ? p.executed : tried.front().executed;
  r->extraction = p.extraction;
  r->extraction_action = p.extraction_action;
  r->extraction_via_poses = p.extraction_via_poses;
  r->extraction_planned = p.extraction_planned;
  r->extractions_tried = p.extractions_tried;
  if (p.planned.plan) {
    if (best > 0) p.planned.plan->acting_candidate += ", standing at the " + stands[best].name;
    return std::move(p.planned.plan);
  }
  r->feasible = false;
  r->unreachable_stage = PlanFailureName(p.planned.failure);
  r->why += "; infeasible: unreachable: " + r->unreachable_stage + ": " + p.planned.why + p.notes;
  if (tried.size() > 1) {
    r->why += "; stands tried:";
    for (std::size_t k = 0; k < tried.size(); ++k) {
      r->why += std::string(k ? "," : "") + " " + stands[k].name + " " +
                PlanFailureName(tried[k].planned.failure);
    }
  }
  return std::nullopt;
}

// The decision's fields of the result; the hands are the side heuristic's until the plan
// picks the arm that reaches.
void Record(const Scene& scene, const ManipulationTask& task, const Decision& d,
            const ManipulationOptions& options, ManipulationResult* r) {
  r->check = d.check;
  r->why = d.why;
  r->feasible = d.feasible;
  r->safe_strategy = d.kind == Decision::Kind::kAlgorithm1;
  r->secured_object = d.secured;
  r->not_secured = d.not_secured;
  const auto hands = ChooseHands(options.X_WB, scene.objects[task.target].position_WB);
  r->acting = hands.first;
  if (d.secured >= 0) r->securing = hands.second;
}

// S's weight (N) as the decision source's scene `seen` gives it (0 when `seen` lacks it, so
// nothing is detected).
double SeenWeight_N(const SeenScene& seen, int S) {
  if (S < 0) return 0.0;
  const int i = seen.match.SeenOf(S);
  return i >= 0 ? seen.scene.objects[i].mass_kg * seen.scene.gravity_W.norm() : 0.0;
}

// The directions the load signals read along (robot/execute.h LoadDirections): from S toward
// T, against the normal of their separating plane in `seen` (zero when `seen` lacks either),
// and a push's direction.
LoadDirections SignalDirections(const SeenScene& seen, const ManipulationTask& task, int S) {
  LoadDirections out;
  if (task.action == ActionType::kPush) out.push_W = HorizontalDirection(task.direction_W);
  if (S < 0) return out;
  const int t = seen.match.SeenOf(task.target);
  const int s = seen.match.SeenOf(S);
  if (t < 0 || s < 0) return out;
  const Object& T_seen = seen.scene.objects[t];
  const Object& S_seen = seen.scene.objects[s];
  out.support_W = -ComputeSeparation(T_seen.shape, T_seen.X_WB(), S_seen.shape, S_seen.X_WB())
                       .normal_W.normalized();
  return out;
}

// Plan (from the stands in order), Execute, ReadSensor and AssessOutcome in one run of the
// scene's world with the robot where it planned from (the first stand without a plan); the
// securing pose and S's weight from `seen`; a push extraction's direction is the one
// executed, sensed along and assessed.
void RunStages(const Scene& scene, const SeenScene& seen, const SupportGraph& graph,
               const ManipulationTask& task, int S, const std::vector<Stand>& stands,
               const ManipulationOptions& options, ManipulationResult* r) {
  ManipulationTask executed = task;
  int stand = 0;
  const std::optional<MotionPlan> plan =
      Plan(scene, seen, graph, task, S, stands, options, r, &executed, &stand);
  ManipulationOptions placed = options;
  placed.X_WB = stands[stand].X_WB;
  r->stand = stands[stand].name;
  r->X_WB_stand = placed.X_WB;
  Run run(scene, placed);
  if (plan) {
    r->acting = plan->acting;
    const Hand H_S = plan->acting == Hand::kLeft ? Hand::kRight : Hand::kLeft;
    if (S >= 0) r->securing = H_S;
    r->acting_candidate = plan->acting_candidate;
    r->X_WP_secure = plan->X_WP_secure;
    Execution e = Execute(run, scene, *plan, executed, S, H_S, placed);
    r->executed = e.executed;
    r->phases = std::move(e.phases);
    r->action_start_s = e.action_start_s;
    r->secure_how = std::move(e.secure_how);
    r->securing_displacement_m = std::move(e.securing_displacement_m);
    r->securing_end_s = e.securing_end_s;
    r->secured_held = S >= 0 && run.grasped() == S;
    r->grasp_slip_m = run.grasp_slip_m();
    r->grasp_slip_rad = run.grasp_slip_rad();
    r->grasp_peak_demand_N = run.grasp_peak_demand_N();
    r->grasp_peak_demand_Nm = run.grasp_peak_demand_Nm();
    r->grasp_released_s = run.grasp_released_s();
    r->grasp_meet_distance_m = run.grasp_meet_distance_m();
  }
  r->step_tally = run.step_tally();
  r->sensor = ReadSensor(run, placed, SeenWeight_N(seen, S), SignalDirections(seen, executed, S),
                         ExpectHandLoad(run, seen, task.target, S));
  Assessment a =
      AssessOutcome(run, scene, executed, S, r->acting, r->securing, r->executed, placed);
  r->objects = std::move(a.objects);
  r->action_succeeded = a.action_succeeded;
  r->simulated_s = a.simulated_s;
}

// Manipulate with the robot's stands placed (stands; options.X_WB is the first one's pose);
// wall_s counts from wall_start.
ManipulationResult ManipulateAt(const Scene& scene, const SupportGraph& graph,
                                const ManipulationTask& task, ManipulationMode mode,
                                const std::vector<Stand>& stands,
                                const ManipulationOptions& options, const SeenScene* decision_scene,
                                std::chrono::steady_clock::time_point wall_start) {
  CheckInput(scene, graph, task, options);
  ManipulationResult r;
  r.objects.resize(scene.objects.size());
  r.sensor.F_max_N = options.filter.F_max_units * options.sensor.scale_N_per_unit;
  const Decision d = Decide(scene, graph, task, mode);
  Record(scene, task, d, options, &r);
  if (d.act()) {
    const SceneCorrespondence itself =
        decision_scene ? SceneCorrespondence{} : IdentityCorrespondence(scene);
    RunStages(scene, decision_scene ? *decision_scene : SeenScene{scene, itself}, graph, task,
              d.secured, stands, options, &r);
  }
  const Hand H_S = r.acting == Hand::kLeft ? Hand::kRight : Hand::kLeft;
  GraphUpdate g =
      UpdateGraphs(graph, task, d.secured, r.acting, H_S, r.executed, r.sensor.fall_detected);
  r.graph_estimated = graph;
  r.graph_new = std::move(g.graph_new);
  r.graph_corrected = std::move(g.graph_corrected);
  r.graph_after_action = std::move(g.graph_after_action);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace

ManipulationResult Manipulate(const Scene& scene, const SupportGraph& graph,
                              const ManipulationTask& task, ManipulationMode mode,
                              const ManipulationOptions& options, const SeenScene* decision_scene) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The robot stands where its body clears the table and the heap, behind the table first,
  // at another side only when the task is out of its reach from there (robot/base_placement.h).
  const std::vector<Stand> stands = Stands(scene, options.X_WB);
  ManipulationOptions placed = options;
  placed.X_WB = stands.front().X_WB;
  return ManipulateAt(scene, graph, task, mode, stands, placed, decision_scene, wall_start);
}

}  // namespace supportbench
