// `supportbench manipulate`: lift or push one object with the simulated robot, one-handed or
// with the safe bimanual strategy (Algorithm 1), and report what happened as JSON
// ({"format": "supportbench.manipulation_report", "version": 1, ...}, keys sorted).
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/extractor.h"
#include "robot/force_trace.h"
#include "robot/push_direction.h"
#include "robot/safe_manipulation.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/robot_table.h"

namespace supportbench::cli {
namespace {

struct ManipulateArgs {
  std::string scene_path;
  std::string action;
  std::string target;
  std::string from;
  std::string direction = "1,0,0";
  std::string strategy = "a10N+UD";
  std::string mode = "auto";
  std::string secure;
  std::string out_dir;
  double f_max = 0.2;
  double planner_time_budget_s = PlannerOptions{}.time_budget_s;
  double grasp_force_limit_N = ManipulationOptions{}.grasp_force_limit_N;
  double load_threshold = ManipulationOptions{}.load_fraction_threshold;
  double approach_clearance_m = ManipulationOptions{}.approach_clearance_m;
};

// --direction components: only the direction counts, and beyond 1e6 its norm could
// overflow (1e300,1e300,0 did).
constexpr NumberRange<double> kDirectionComponentRange{-1e6, 1e6};

// --direction: X,Y,Z, or a direction name as the robot table's push keys spell it (+x, -x,
// +y, -y, az<degrees>; robot/push_direction.h).
Eigen::Vector3d PushDirectionFlag(const std::string& text) {
  if (text.find(',') != std::string::npos) {
    return ParseVectorFlag("--direction", text, kDirectionComponentRange);
  }
  try {
    return ParsePushDirection(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--direction " + QuotedValue(text) +
                     ": expected X,Y,Z (three numbers) or a direction name; " + e.what());
  }
}

// A graph as the JSON object of the graph file format.
nlohmann::json GraphJson(const SupportGraph& graph, const std::string& strategy) {
  GraphDocument doc;
  doc.graph = graph;
  doc.strategy = strategy;
  return nlohmann::json::parse(GraphToJson(doc));
}

// Finite doubles as numbers, others as null.
nlohmann::json Number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

// The flags parsed and checked: bad values are usage errors (exit 2) before anything is
// read or simulated.
struct ManipulateFlags {
  ActionType action;
  ManipulationMode mode;
  Strategy strategy;
  ManipulationOptions options;
  Eigen::Vector3d direction;
};

void AddManipulateOptions(CLI::App& sub, ManipulateArgs* args) {
  sub.add_option("scene", args->scene_path, "Scene file (supportbench.scene JSON)")->required();
  sub.add_option("--action", args->action, "lift or push")->required();
  sub.add_option("--target", args->target, "Id of the object to lift or push")->required();
  sub.add_option("--from", args->from,
                 "Id of the object the target rests on (default: its supporter in the graph)");
  sub.add_option("--direction", args->direction,
                 "Push direction X,Y,Z (horizontal part used), or a name as in the robot "
                 "table's push keys: +x, -x, +y, -y, az<degrees> (e.g. az22.5)")
      ->capture_default_str();
  sub.add_option("--strategy", args->strategy, "Extraction strategy whose graph decides")
      ->capture_default_str();
  sub.add_option("--mode", args->mode,
                 "auto (the action check decides), safe (Algorithm 1) or naive (one hand)")
      ->capture_default_str();
  sub.add_option("--secure", args->secure,
                 "With --mode safe: id of the object Algorithm 1 secures (default: the graph's "
                 "first object at risk), as the robot table's 'safe:ID' runs do");
  AddNumberOption(sub, "--f-max", &args->f_max,
                  "The paper's threshold F_max on the filtered wrist force, in filter units (1 "
                  "unit = 1.5 N): reported (detection time, the force trace's line); whether a "
                  "held S's support existed is decided by --load-threshold");
  AddNumberOption(sub, "--planner-time-budget", &args->planner_time_budget_s,
                  "Wall-clock safety budget of each OMPL transit in seconds (> 0; the plan is "
                  "bounded by an iteration count first, so results repeat)");
  AddGraspForceLimitOption(sub, &args->grasp_force_limit_N);
  AddLoadThresholdOption(sub, &args->load_threshold);
  AddApproachClearanceOption(sub, &args->approach_clearance_m);
  sub.add_option("--out", args->out_dir,
                 "Folder for force_trace.csv (t_s, raw_N, filtered_units) and force_trace.svg");
}

ManipulateFlags ParseFlags(const ManipulateArgs& args) {
  ManipulateFlags f;
  try {
    f.action = ParseActionType(args.action);
    f.mode = ParseManipulationMode(args.mode);
    f.strategy = Strategy::Parse(args.strategy);
    f.direction = PushDirectionFlag(args.direction);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  try {
    if (f.action == ActionType::kPush) HorizontalDirection(f.direction);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--direction " + QuotedValue(args.direction) + ": " + e.what());
  }
  f.options.grasp_force_limit_N = CheckedGraspForceLimit(args.grasp_force_limit_N);
  f.options.load_fraction_threshold = CheckedLoadThreshold(args.load_threshold);
  f.options.approach_clearance_m = CheckedApproachClearance(args.approach_clearance_m);
  try {
    f.options.filter.F_max_units = args.f_max;
    f.options.Validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  try {
    f.options.planner.time_budget_s = args.planner_time_budget_s;
    f.options.planner.Validate();
  } catch (const std::invalid_argument&) {
    throw UsageError("--planner-time-budget " +
                     QuotedValue(NumberText(args.planner_time_budget_s)) +
                     ": must be finite and > 0 (seconds)");
  }
  return f;
}

// The index of object `id`, named by `flag` ("--target"); a UsageError naming the flag, the
// id and the scene file when there is none.
int FlagObjectIndex(const Scene& scene, const std::string& flag, const std::string& id,
                    const std::string& scene_path) {
  const int index = scene.IndexOf(id);
  if (index < 0) {
    throw UsageError(flag + " '" + id + "': no object with that id in " + scene_path);
  }
  return index;
}

// The index of --target in the scene: it must exist and be dynamic.
int TargetIndex(const Scene& scene, const ManipulateArgs& args) {
  const int target = FlagObjectIndex(scene, "--target", args.target, args.scene_path);
  if (scene.objects[target].is_static) {
    throw UsageError("--target '" + args.target + "': the object is static in " + args.scene_path +
                     " and cannot be moved");
  }
  return target;
}

// The index of --from, or by default the target's supporter in the strategy's graph.
int FromIndex(const Scene& scene, const SupportGraph& graph, int target, const ManipulateArgs& args,
              const Strategy& strategy) {
  if (!args.from.empty()) {
    const int from = scene.IndexOf(args.from);
    if (from < 0) {
      throw InputError(args.scene_path + ": --from: no object with id \"" + args.from + "\"");
    }
    if (from == target) throw UsageError("--from and --target are both \"" + args.from + "\"");
    return from;
  }
  const int from = DefaultFrom(scene, graph, target);
  if (from < 0) {
    throw InputError(args.scene_path + ": target \"" + args.target + "\" rests on nothing " +
                     "in the " + strategy.Name() + " graph; pass --from");
  }
  return from;
}

// The object Algorithm 1 secures: --secure (safe mode only; a dynamic object other than the
// target), or by default the graph's choice, of which there must be one in safe mode.
void ResolveSecure(const Scene& scene, const SupportGraph& graph, const ManipulateArgs& args,
                   const ManipulateFlags& flags, ManipulationTask* task) {
  if (!args.secure.empty()) {
    if (flags.mode != ManipulationMode::kSafe) throw UsageError("--secure needs --mode safe");
    task->secure = FlagObjectIndex(scene, "--secure", args.secure, args.scene_path);
    if (scene.objects[task->secure].is_static || task->secure == task->target) {
      throw UsageError("--secure '" + args.secure + "': must be a dynamic object other than " +
                       "the target in " + args.scene_path);
    }
  } else if (flags.mode == ManipulationMode::kSafe) {
    if (CheckAction(graph, flags.action, task->target, task->from, scene.StaticMask())
            .objects_to_secure.empty()) {
      throw UsageError("--mode 'safe': the " + flags.strategy.Name() + " graph names no object " +
                       "to secure for " + ActionTypeName(flags.action) + " of '" + args.target +
                       "' (nothing may fall; use --mode auto or naive)");
    }
  }
}

// The task on `target` (TargetIndex), from the flags; `graph` is the strategy's graph.
ManipulationTask MakeTask(const Scene& scene, const SupportGraph& graph, int target,
                          const ManipulateArgs& args, const ManipulateFlags& flags) {
  ManipulationTask task;
  task.action = flags.action;
  task.target = target;
  task.from = FromIndex(scene, graph, task.target, args, flags.strategy);
  task.direction_W = flags.direction;
  ResolveSecure(scene, graph, args, flags, &task);
  return task;
}

// The decision part of the report: what was asked, what the check said, the hands, the
// sensor and the detection.
void AddDecision(const Scene& scene, const ManipulationTask& task, const ManipulateFlags& flags,
                 const ManipulationResult& r, nlohmann::json* report) {
  nlohmann::json& j = *report;
  j["scene"] = scene.name;
  j["action"] = ActionTypeName(flags.action);
  j["target"] = scene.objects[task.target].id;
  j["from"] = scene.objects[task.from].id;
  if (flags.action == ActionType::kPush) {
    const Eigen::Vector3d d = HorizontalDirection(flags.direction);
    j["direction"] = {d.x(), d.y(), d.z()};
  }
  j["strategy"] = flags.strategy.Name();
  j["mode"] = ManipulationModeName(flags.mode);
  j["action_check"] = ActionVerdictName(r.check.verdict);
  j["check_reasons"] = r.check.reasons;
  j["safe_strategy"] = r.safe_strategy;
  j["why"] = r.why;
  j["executed"] = r.executed;
  j["feasible"] = r.feasible;
  j["hands"] = {
      {"acting", r.simulated_s > 0 ? nlohmann::json(HandName(r.acting)) : nlohmann::json()},
      {"securing", r.securing ? nlohmann::json(HandName(*r.securing)) : nlohmann::json()}};
  j["secured_object"] =
      r.secured_object >= 0 ? nlohmann::json(scene.objects[r.secured_object].id) : nlohmann::json();
  std::vector<std::string> not_secured;
  for (int o : r.not_secured) not_secured.push_back(scene.objects[o].id);
  j["not_secured"] = not_secured;
  j["secure_pose"] = r.secure_how.empty() ? nlohmann::json() : nlohmann::json(r.secure_how);
  const bool sensed = r.securing && !r.sensor.trace.empty();
  j["peak_filtered_force_units"] =
      sensed ? Number(r.sensor.peak_filtered_force_units) : nlohmann::json();
  j["peak_filtered_force_N"] = sensed ? Number(r.sensor.peak_filtered_force_N) : nlohmann::json();
  j["F_max_units"] = flags.options.filter.F_max_units;
  j["F_max_N"] = r.sensor.F_max_N;
  j["S_weight_N"] = sensed ? Number(r.sensor.S_weight_N) : nlohmann::json();
  j["peak_load_change_N"] = sensed ? Number(r.sensor.peak_load_change_N) : nlohmann::json();
  j["peak_load_fraction"] = sensed ? Number(r.sensor.peak_load_fraction) : nlohmann::json();
  j["peak_load_down_N"] = sensed ? Number(r.sensor.peak_load_down_N) : nlohmann::json();
  j["peak_load_down_fraction"] =
      sensed ? Number(r.sensor.peak_load_down_fraction) : nlohmann::json();
  j["peak_load_support_N"] = sensed ? Number(r.sensor.peak_load_support_N) : nlohmann::json();
  j["peak_load_support_fraction"] =
      sensed ? Number(r.sensor.peak_load_support_fraction) : nlohmann::json();
  j["peak_load_off_push_N"] = sensed ? Number(r.sensor.peak_load_off_push_N) : nlohmann::json();
  j["peak_load_off_push_fraction"] =
      sensed ? Number(r.sensor.peak_load_off_push_fraction) : nlohmann::json();
  j["end_load_change_N"] = sensed ? Number(r.sensor.end_load_change_N) : nlohmann::json();
  j["end_load_fraction"] = sensed ? Number(r.sensor.end_load_fraction) : nlohmann::json();
  j["end_force_change_late_N"] =
      sensed ? Number(r.sensor.end_force_change_late_N) : nlohmann::json();
  j["end_torque_change_late_Nm"] =
      sensed ? Number(r.sensor.end_torque_change_late_Nm) : nlohmann::json();
  j["end_wrench_fraction"] = sensed ? Number(r.sensor.end_wrench_fraction) : nlohmann::json();
  j["end_expected_fraction"] = sensed ? Number(r.sensor.end_expected_fraction) : nlohmann::json();
  j["detection_fraction"] = sensed ? Number(r.sensor.detection_fraction) : nlohmann::json();
  const bool gripped = r.securing && r.executed;
  j["grasp_slip_m"] = gripped ? Number(r.grasp_slip_m) : nlohmann::json();
  j["grasp_slip_rad"] = gripped ? Number(r.grasp_slip_rad) : nlohmann::json();
  j["grasp_peak_demand_N"] = gripped ? Number(r.grasp_peak_demand_N) : nlohmann::json();
  j["grasp_peak_demand_Nm"] = gripped ? Number(r.grasp_peak_demand_Nm) : nlohmann::json();
  j["grasp_released_s"] =
      gripped && r.grasp_released_s >= 0 ? Number(r.grasp_released_s) : nlohmann::json();
  j["grasp_meet_distance_m"] = gripped ? Number(r.grasp_meet_distance_m) : nlohmann::json();
  j["secured_held"] = r.secured_held;
  j["load_fraction_threshold"] = flags.options.load_fraction_threshold;
  j["fall_detected"] = r.sensor.fall_detected;
  j["detection_time_s"] =
      r.sensor.detection_time_s >= 0 ? Number(r.sensor.detection_time_s) : nlohmann::json();
  j["action_start_s"] = r.action_start_s;
}

// The kind of an acting candidate, from its name (robot/motion_plan.h ActingCandidate::name):
// the words before its first parameter, i.e. before a word that starts with a digit or '('
// or is "yaw" or a push height "h+...", and before any ", " suffix (a tilted raise, an
// extraction). "top yaw 1.57" -> "top", "top offset (+0.02, 0) yaw 0" -> "top offset",
// "side 225.00 deg" -> "side", "push fingertips roll +90 h+0.02 lateral 0.00" -> "push
// fingertips roll +90".
std::string ActingCandidateKind(const std::string& name) {
  std::istringstream words(name.substr(0, name.find(", ")));
  std::string kind, w;
  while (words >> w) {
    const bool parameter = std::isdigit(static_cast<unsigned char>(w[0])) || w[0] == '(' ||
                           w == "yaw" || w.rfind("h+", 0) == 0;
    if (parameter) break;
    kind += (kind.empty() ? "" : " ") + w;
  }
  return kind;
}

// The acting candidate the plan used (null without a plan), where the robot stood (the stand
// it planned from, the first one when none planned; null when the task was refused before
// any planning) and the extraction of T from
// under a held S (null when none was tried): its name, kind, the via poses of its action,
// how many were planned, and its outcome ("executed", or the stage that stopped the plan).
void AddActingAndExtraction(const ManipulationResult& r, nlohmann::json* report) {
  nlohmann::json& j = *report;
  j["acting_candidate"] = r.acting_candidate.empty()
                              ? nlohmann::json()
                              : nlohmann::json{{"name", r.acting_candidate},
                                               {"kind", ActingCandidateKind(r.acting_candidate)}};
  // robot/base_placement.h Stands: the stand's name and its base position in W.
  j["stand"] =
      r.stand.empty()
          ? nlohmann::json()
          : nlohmann::json{{"name", r.stand},
                           {"p_WB_m",
                            {r.X_WB_stand.translation().x(), r.X_WB_stand.translation().y(),
                             r.X_WB_stand.translation().z()}}};
  if (r.extraction.empty()) {
    j["extraction"] = nlohmann::json();
    return;
  }
  const bool lift = r.extraction_action == ActionType::kLift;
  j["extraction"] = {
      {"name", r.extraction},
      {"action", ActionTypeName(r.extraction_action)},
      {"kind", lift ? "slide, then raise" : "another push direction"},
      {"via_poses", r.extraction_via_poses},
      {"tried", r.extractions_tried},
      {"outcome", r.extraction_planned && r.executed ? std::string("executed")
                                                     : "unreachable: " + r.unreachable_stage}};
}

// The four graphs, success, the motion phases and the time taken.
void AddGraphsAndMotion(const ManipulateFlags& flags, const ManipulationResult& r,
                        nlohmann::json* report) {
  nlohmann::json& j = *report;
  const std::string strategy = flags.strategy.Name();
  j["graph_estimated"] = GraphJson(r.graph_estimated, strategy);
  j["graph_new"] = GraphJson(r.graph_new, strategy);
  j["graph_corrected"] = GraphJson(r.graph_corrected, strategy);
  j["graph_after_action"] = GraphJson(r.graph_after_action, strategy);
  j["action_succeeded"] = r.action_succeeded;
  nlohmann::json phases = nlohmann::json::array();
  for (const MotionPhase& ph : r.phases) {
    phases.push_back({{"name", ph.name},
                      {"start_s", ph.start_s},
                      {"duration_s", ph.duration_s},
                      {"waypoints", ph.waypoints},
                      {"palm_path_m", ph.palm_path_m}});
  }
  j["phases"] = phases;
  j["simulated_s"] = r.simulated_s;
  j["wall_s"] = r.wall_s;
}

// OUT/force_trace.csv and the Fig. 5 style OUT/force_trace.svg; returns their paths.
std::vector<std::string> WriteTraces(const std::string& out_dir, const Scene& scene,
                                     const ManipulationTask& task, const ManipulateFlags& flags,
                                     const ManipulationResult& r) {
  const std::string csv = out_dir + "/force_trace.csv";
  const std::string svg = out_dir + "/force_trace.svg";
  WriteFileAtomic(csv, ForceTraceCsv(r.sensor.trace));
  WriteFileAtomic(svg, ForceTraceSvg(r.sensor.trace, flags.options.filter.F_max_units,
                                     flags.options.sensor.scale_N_per_unit, r.action_start_s,
                                     scene.name + ": " + ActionTypeName(flags.action) + " " +
                                         scene.objects[task.target].id + ", securing hand " +
                                         (r.securing ? HandName(*r.securing) : "none")));
  return {csv, svg};
}

// Every object's outcome, by id.
nlohmann::json ObjectsJson(const Scene& scene, const ManipulationResult& r) {
  nlohmann::json objects = nlohmann::json::object();
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectOutcome& o = r.objects[i];
    objects[scene.objects[i].id] = {{"displacement_m", o.displacement_m},
                                    {"rotation_deg", o.rotation_deg},
                                    {"drop_m", o.drop_m},
                                    {"moved", o.moved},
                                    {"fell", o.fell},
                                    {"robot_contact", o.robot_contact},
                                    {"touches", o.touches}};
  }
  return objects;
}

// The ids of the objects that fell in the run (`objects.ID.fell`), in scene order: whatever
// fell, into the securing hand or not; the robot table's outcome also weighs the ground truth.
std::vector<std::string> FallenIds(const Scene& scene, const ManipulationResult& r) {
  std::vector<std::string> ids;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (r.objects[i].fell) ids.push_back(scene.objects[i].id);
  }
  return ids;
}

}  // namespace

std::function<int()> ManipulateSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<ManipulateArgs>();
  AddManipulateOptions(sub, args.get());
  return [args]() {
    const ManipulateFlags flags = ParseFlags(*args);
    const Scene scene = ReadSceneFile(args->scene_path);
    const int target = TargetIndex(scene, *args);

    // The strategy's graph decides; `from` defaults to the target's supporter in it.
    ExtractorOptions extractor;
    extractor.strategy = flags.strategy;
    const SupportGraph graph = ExtractSupport(scene, extractor).graph;
    const ManipulationTask task = MakeTask(scene, graph, target, *args, flags);
    if (!args->out_dir.empty()) CreateOutputFolder(args->out_dir, "--out");  // exit 2 first
    const ManipulationResult r = Manipulate(scene, graph, task, flags.mode, flags.options);

    // The report: versioned JSON with sorted keys, as every output (decision, hands, sensor,
    // graphs, success, every object's outcome).
    nlohmann::json j;
    j["format"] = "supportbench.manipulation_report";
    j["version"] = 1;
    AddDecision(scene, task, flags, r, &j);
    AddActingAndExtraction(r, &j);
    AddGraphsAndMotion(flags, r, &j);
    if (!args->out_dir.empty()) j["outputs"] = WriteTraces(args->out_dir, scene, task, flags, r);
    j["objects"] = ObjectsJson(scene, r);
    j["fallen"] = FallenIds(scene, r);
    std::cout << j.dump(2) << "\n";
    return 0;
  };
}

}  // namespace supportbench::cli
