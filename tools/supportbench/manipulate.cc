// `supportbench manipulate`: lift or push one object with the simulated robot, one-handed or
// with the safe bimanual strategy (Algorithm 1), and report what happened as JSON.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/extractor.h"
#include "robot/force_trace.h"
#include "robot/safe_manipulation.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"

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
};

// "x,y,z" -> vector; throws UsageError naming the text.
Eigen::Vector3d ParseVector(const std::string& text) {
  std::stringstream ss(text);
  Eigen::Vector3d v;
  char c1 = 0, c2 = 0;
  if (!(ss >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',' || !v.allFinite()) {
    throw UsageError("--direction: expected X,Y,Z, got \"" + text + "\"");
  }
  std::string rest;
  if (ss >> rest) throw UsageError("--direction: expected X,Y,Z, got \"" + text + "\"");
  return v;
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

}  // namespace

std::function<int()> ManipulateSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<ManipulateArgs>();
  sub.add_option("scene", args->scene_path, "Scene file (supportbench.scene JSON)")->required();
  sub.add_option("--action", args->action, "lift or push")->required();
  sub.add_option("--target", args->target, "Id of the object to lift or push")->required();
  sub.add_option("--from", args->from,
                 "Id of the object the target rests on (default: its supporter in the graph)");
  sub.add_option("--direction", args->direction, "Push direction X,Y,Z (horizontal part used)")
      ->capture_default_str();
  sub.add_option("--strategy", args->strategy, "Extraction strategy whose graph decides")
      ->capture_default_str();
  sub.add_option("--mode", args->mode,
                 "auto (the action check decides), safe (Algorithm 1) or naive (one hand)")
      ->capture_default_str();
  sub.add_option("--secure", args->secure,
                 "With --mode safe: id of the object Algorithm 1 secures (default: the graph's "
                 "first object at risk), as the robot table's 'safe:ID' runs do");
  sub.add_option("--f-max", args->f_max,
                 "Fall detection threshold F_max in filter units (1 unit = 1.5 N of wrist force)")
      ->capture_default_str();
  sub.add_option("--out", args->out_dir,
                 "Folder for force_trace.csv (t_s, raw_N, filtered_units) and force_trace.svg");
  return [args]() {
    // Flags first: bad values are usage errors (exit 2) before anything is simulated.
    ActionType action;
    ManipulationMode mode;
    Strategy strategy;
    ManipulationOptions options;
    Eigen::Vector3d direction;
    try {
      action = ParseActionType(args->action);
      mode = ParseManipulationMode(args->mode);
      strategy = Strategy::Parse(args->strategy);
      direction = ParseVector(args->direction);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    try {
      if (action == ActionType::kPush) HorizontalDirection(direction);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--direction '" + args->direction + "': " + e.what());
    }
    try {
      options.filter.F_max_units = args->f_max;
      options.Validate();
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    const Scene scene = ReadSceneFile(args->scene_path);
    const int target = scene.IndexOf(args->target);
    if (target < 0) {
      throw UsageError("--target '" + args->target + "': no object with that id in " +
                       args->scene_path);
    }
    if (scene.objects[target].is_static) {
      throw UsageError("--target '" + args->target + "': the object is static in " +
                       args->scene_path + " and cannot be moved");
    }

    // The strategy's graph decides; `from` defaults to the target's supporter in it.
    ExtractorOptions extractor;
    extractor.strategy = strategy;
    const SupportGraph graph = ExtractSupport(scene, extractor).graph;
    int from = -1;
    if (!args->from.empty()) {
      from = scene.IndexOf(args->from);
      if (from < 0) {
        throw InputError(args->scene_path + ": --from: no object with id \"" + args->from + "\"");
      }
      if (from == target) throw UsageError("--from and --target are both \"" + args->from + "\"");
    } else {
      from = DefaultFrom(graph, target);
      if (from < 0) {
        throw InputError(args->scene_path + ": target \"" + args->target + "\" rests on nothing " +
                         "in the " + strategy.Name() + " graph; pass --from");
      }
    }
    ManipulationTask task;
    task.action = action;
    task.target = target;
    task.from = from;
    task.direction_W = direction;
    if (!args->secure.empty()) {
      if (mode != ManipulationMode::kSafe) throw UsageError("--secure needs --mode safe");
      task.secure = scene.IndexOf(args->secure);
      if (task.secure < 0) {
        throw UsageError("--secure '" + args->secure + "': no object with that id in " +
                         args->scene_path);
      }
      if (scene.objects[task.secure].is_static || task.secure == target) {
        throw UsageError("--secure '" + args->secure + "': must be a dynamic object other than " +
                         "the target in " + args->scene_path);
      }
    } else if (mode == ManipulationMode::kSafe) {
      std::vector<bool> is_static;
      for (const Object& o : scene.objects) is_static.push_back(o.is_static);
      if (CheckAction(graph, action, target, from, is_static).objects_to_secure.empty()) {
        throw UsageError("--mode 'safe': the " + strategy.Name() + " graph names no object to " +
                         "secure for " + ActionTypeName(action) + " of '" + args->target +
                         "' (nothing may fall; use --mode auto or naive)");
      }
    }
    if (!args->out_dir.empty()) CreateOutputFolder(args->out_dir);  // exit 2 before simulating
    const ManipulationResult r = Manipulate(scene, graph, task, mode, options);

    // The report: decision, hands, sensor, graphs, success, then every object's outcome.
    nlohmann::ordered_json j;
    j["scene"] = scene.name;
    j["action"] = ActionTypeName(action);
    j["target"] = scene.objects[target].id;
    j["from"] = scene.objects[from].id;
    if (action == ActionType::kPush) {
      const Eigen::Vector3d d = HorizontalDirection(direction);
      j["direction"] = {d.x(), d.y(), d.z()};
    }
    j["strategy"] = strategy.Name();
    j["mode"] = ManipulationModeName(mode);
    j["action_check"] = ActionVerdictName(r.check.verdict);
    j["check_reasons"] = r.check.reasons;
    j["safe_strategy"] = r.safe_strategy;
    j["why"] = r.why;
    j["executed"] = r.executed;
    j["feasible"] = r.feasible;
    j["hands"] = {
        {"acting", r.simulated_s > 0 ? nlohmann::json(HandName(r.acting)) : nlohmann::json()},
        {"securing", r.securing ? nlohmann::json(HandName(*r.securing)) : nlohmann::json()}};
    j["secured_object"] = r.secured_object >= 0 ? nlohmann::json(scene.objects[r.secured_object].id)
                                                : nlohmann::json();
    std::vector<std::string> not_secured;
    for (int o : r.not_secured) not_secured.push_back(scene.objects[o].id);
    j["not_secured"] = not_secured;
    j["secure_pose"] = r.secure_how.empty() ? nlohmann::json() : nlohmann::json(r.secure_how);
    const bool sensed = r.securing && !r.trace.empty();
    j["peak_filtered_force_units"] =
        sensed ? Number(r.peak_filtered_force_units) : nlohmann::json();
    j["peak_filtered_force_N"] = sensed ? Number(r.peak_filtered_force_N) : nlohmann::json();
    j["F_max_units"] = options.filter.F_max_units;
    j["F_max_N"] = r.F_max_N;
    j["fall_detected"] = r.fall_detected;
    j["detection_time_s"] = r.detection_time_s >= 0 ? Number(r.detection_time_s) : nlohmann::json();
    j["action_start_s"] = r.action_start_s;
    j["graph_estimated"] = GraphJson(r.graph_estimated, strategy.Name());
    j["graph_new"] = GraphJson(r.graph_new, strategy.Name());
    j["graph_corrected"] = GraphJson(r.graph_corrected, strategy.Name());
    j["graph_after_action"] = GraphJson(r.graph_after_action, strategy.Name());
    j["action_succeeded"] = r.action_succeeded;
    nlohmann::ordered_json phases = nlohmann::ordered_json::array();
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

    // Traces and the Fig. 5 style plot.
    if (!args->out_dir.empty()) {
      const std::string csv = args->out_dir + "/force_trace.csv";
      const std::string svg = args->out_dir + "/force_trace.svg";
      WriteFileAtomic(csv, ForceTraceCsv(r.trace));
      WriteFileAtomic(svg, ForceTraceSvg(r.trace, options.filter.F_max_units,
                                         options.sensor.scale_N_per_unit, r.action_start_s,
                                         scene.name + ": " + ActionTypeName(action) + " " +
                                             scene.objects[target].id + ", securing hand " +
                                             (r.securing ? HandName(*r.securing) : "none")));
      j["outputs"] = {csv, svg};
    }
    nlohmann::ordered_json objects = nlohmann::ordered_json::object();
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
    j["objects"] = objects;
    std::cout << j.dump(2) << "\n";
    return 0;
  };
}

}  // namespace supportbench::cli
