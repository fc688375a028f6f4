#include "bench/robot_runs_io.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "scenes/scene_io.h"

namespace supportbench {

std::string RobotDecisionName(const RobotDecision& decision, const Scene& scene) {
  switch (decision.kind) {
    case RobotDecision::Kind::kRefused:
      return "refused";
    case RobotDecision::Kind::kOneHand:
      return "naive";
    case RobotDecision::Kind::kAlgorithm1:
      break;
  }
  const int n = static_cast<int>(scene.objects.size());
  if (decision.secured < 0 || decision.secured >= n) {
    throw std::invalid_argument("RobotDecision: secured index must be within a scene of " +
                                std::to_string(n) + " objects, got " +
                                std::to_string(decision.secured));
  }
  return "safe:" + scene.objects[decision.secured].id + (decision.perceived ? "@perceived" : "");
}

std::string RunKey(const std::string& task_key, const RobotDecision& decision, const Scene& scene) {
  return task_key + "|" + RobotDecisionName(decision, scene);
}

nlohmann::json RunToJson(const RobotRun& r) {
  return {{"outcome", RobotOutcomeName(r.outcome)},
          {"message", r.message},
          {"safe", r.safe},
          {"fall_detected", r.fall_detected},
          {"peak_filtered_force_N", r.peak_filtered_force_N},
          {"secured_moved", r.secured_moved},
          {"peak_load_fraction", r.peak_load_fraction},
          {"peak_load_down_fraction", r.peak_load_down_fraction},
          {"peak_load_support_fraction", r.peak_load_support_fraction},
          {"peak_load_off_push_fraction", r.peak_load_off_push_fraction},
          {"end_load_fraction", r.end_load_fraction},
          {"detection_fraction", r.detection_fraction},
          {"candidates", r.candidates},
          {"fallen", r.fallen},
          {"objects_fallen", r.objects_fallen},
          {"falls_caught", r.falls_caught},
          {"collateral", r.collateral},
          {"simulated_s", r.simulated_s},
          {"moved_at_s", r.moved_at_s},
          {"wall_s", r.wall_s},
          {"planning_s", r.planning_s},
          {"candidates_tried", r.candidates_tried},
          {"acting_candidate", r.acting_candidate},
          {"extraction", r.extraction},
          {"unreachable_stage", r.unreachable_stage},
          {"plan_attempts", r.plan_attempts},
          {"disturbance_m", r.disturbance_m},
          {"securing_disturbance_m", r.securing_disturbance_m}};
}

namespace {

// A non-negative count no larger than any scene holds objects (objects_fallen, falls_caught).
int Count(const nlohmann::json& run, const char* key) {
  const nlohmann::json& v = run.at(key);
  if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1000000) {
    throw InputError(std::string("field \"") + key + "\" must be an integer in 0..1000000, got " +
                     Excerpt(v.dump()));
  }
  return static_cast<int>(v.get<long long>());
}

// A finite number (forces in N, seconds).
double Finite(const nlohmann::json& run, const char* key) {
  const nlohmann::json& v = run.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw InputError(std::string("field \"") + key + "\" must be a finite number, got " +
                     Excerpt(v.dump()));
  }
  return v.get<double>();
}

}  // namespace

RobotRun RunFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw InputError("a run must be an object, got " + Excerpt(j.dump()));
  RobotRun r;
  try {
    r.outcome = ParseRobotOutcome(j.at("outcome").get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("field \"outcome\": ") + Excerpt(e.what()));
  }
  r.message = j.at("message").get<std::string>();
  r.safe = j.at("safe").get<bool>();
  r.fall_detected = j.at("fall_detected").get<bool>();
  r.peak_filtered_force_N = Finite(j, "peak_filtered_force_N");
  r.secured_moved = j.at("secured_moved").get<bool>();
  r.peak_load_fraction = Finite(j, "peak_load_fraction");
  r.peak_load_down_fraction =
      j.contains("peak_load_down_fraction") ? Finite(j, "peak_load_down_fraction") : 0.0;
  r.peak_load_support_fraction =
      j.contains("peak_load_support_fraction") ? Finite(j, "peak_load_support_fraction") : 0.0;
  r.peak_load_off_push_fraction =
      j.contains("peak_load_off_push_fraction") ? Finite(j, "peak_load_off_push_fraction") : 0.0;
  r.end_load_fraction = j.contains("end_load_fraction") ? Finite(j, "end_load_fraction") : 0.0;
  r.detection_fraction = j.contains("detection_fraction") ? Finite(j, "detection_fraction") : 0.0;
  if (j.contains("candidates")) {
    const nlohmann::json& c = j.at("candidates");
    if (!c.is_object()) {
      throw InputError("field \"candidates\" must be an object, got " + Excerpt(c.dump()));
    }
    for (const auto& [name, v] : c.items()) r.candidates[name] = Finite(c, name.c_str());
  }
  r.fallen = j.at("fallen").get<std::vector<std::string>>();
  r.objects_fallen = Count(j, "objects_fallen");
  r.falls_caught = Count(j, "falls_caught");
  r.collateral = j.at("collateral").get<std::vector<std::string>>();
  r.wall_s = j.contains("wall_s") ? Finite(j, "wall_s") : 0.0;
  r.simulated_s = j.contains("simulated_s") ? Finite(j, "simulated_s") : 0.0;
  r.planning_s = j.contains("planning_s") ? Finite(j, "planning_s") : 0.0;
  r.disturbance_m = j.contains("disturbance_m") ? Finite(j, "disturbance_m") : 0.0;
  r.securing_disturbance_m =
      j.contains("securing_disturbance_m") ? Finite(j, "securing_disturbance_m") : 0.0;
  r.candidates_tried = j.contains("candidates_tried") ? Count(j, "candidates_tried") : 0;
  if (j.contains("acting_candidate"))
    r.acting_candidate = j.at("acting_candidate").get<std::string>();
  if (j.contains("extraction")) r.extraction = j.at("extraction").get<std::string>();
  if (j.contains("plan_attempts")) {
    r.plan_attempts = j.at("plan_attempts").get<std::vector<std::string>>();
  }
  if (j.contains("unreachable_stage")) {
    r.unreachable_stage = j.at("unreachable_stage").get<std::string>();
  }
  if (j.contains("moved_at_s")) {
    const nlohmann::json& m = j.at("moved_at_s");
    if (!m.is_object()) {
      throw InputError("field \"moved_at_s\" must be an object, got " + Excerpt(m.dump()));
    }
    for (const auto& [id, t] : m.items()) r.moved_at_s[id] = Finite(m, id.c_str());
  }
  return r;
}

std::uint64_t RobotRunsHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string SceneFileHash(const std::string& scene_json_text) {
  return std::to_string(RobotRunsHash(scene_json_text));
}

namespace {

constexpr const char* kRobotRunsFormat = "supportbench.robot_runs";

// One "tasks" entry: a kept task carries "hazard", a dropped one what is known of it.
nlohmann::json TaskToJson(const RobotTaskRecord& t) {
  nlohmann::json j = {{"key", t.key}, {"kind", t.kind}, {"kept", t.kept}};
  if (t.kept) {
    j["hazard"] = t.hazard;
    return j;
  }
  if (t.one_hand_outcome) j["one_hand_outcome"] = RobotOutcomeName(*t.one_hand_outcome);
  if (!t.message.empty()) j["message"] = t.message;
  if (!t.reason.empty()) j["reason"] = t.reason;
  return j;
}

// Inverse of TaskToJson; throws InputError or a nlohmann::json::exception.
RobotTaskRecord TaskFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw InputError("a task must be an object, got " + Excerpt(j.dump()));
  RobotTaskRecord t;
  t.key = j.at("key").get<std::string>();
  t.kind = j.at("kind").get<std::string>();
  t.kept = j.at("kept").get<bool>();
  if (t.kept) {
    t.hazard = j.at("hazard").get<bool>();
    return t;
  }
  if (j.contains("one_hand_outcome")) {
    try {
      t.one_hand_outcome = ParseRobotOutcome(j.at("one_hand_outcome").get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("field \"one_hand_outcome\": ") + Excerpt(e.what()));
    }
  }
  if (j.contains("message")) t.message = j.at("message").get<std::string>();
  if (j.contains("reason")) t.reason = j.at("reason").get<std::string>();
  return t;
}

// The control run's moved_at_s, which the file repeats as "moving_unaided_s" (empty without
// a control run).
std::map<std::string, double> MovingUnaided(const std::map<std::string, RobotRun>& runs) {
  const auto it = runs.find(kControlRunKey);
  return it == runs.end() ? std::map<std::string, double>{} : it->second.moved_at_s;
}

// The body of a current document: runs, tasks, and "moving_unaided_s", which must repeat the
// control run. Throws InputError or a nlohmann::json::exception.
void ParseBody(const nlohmann::json& j, RobotRunsFile* file) {
  if (!j.contains("runs") || !j.at("runs").is_object()) {
    throw InputError("field \"runs\" must be an object");
  }
  for (const auto& [key, run] : j.at("runs").items()) file->runs[key] = RunFromJson(run);
  if (!j.contains("tasks") || !j.at("tasks").is_array()) {
    throw InputError("field \"tasks\" must be an array");
  }
  for (const nlohmann::json& t : j.at("tasks")) file->tasks.push_back(TaskFromJson(t));
  const nlohmann::json unaided = j.value("moving_unaided_s", nlohmann::json());
  if (unaided != nlohmann::json(MovingUnaided(file->runs))) {
    throw InputError("field \"moving_unaided_s\" must repeat the moved_at_s of run \"" +
                     std::string(kControlRunKey) + "\", got " + Excerpt(unaided.dump()));
  }
}

}  // namespace

std::string RobotRunsToJson(const RobotRunsFile& file) {
  nlohmann::json j;
  j["format"] = kRobotRunsFormat;
  j["version"] = kRobotRunsVersion;
  j["commit"] = file.commit;
  j["scene_hash"] = file.scene_hash;
  j["runs"] = nlohmann::json::object();
  for (const auto& [key, run] : file.runs) j["runs"][key] = RunToJson(run);
  j["tasks"] = nlohmann::json::array();
  for (const RobotTaskRecord& t : file.tasks) j["tasks"].push_back(TaskToJson(t));
  j["moving_unaided_s"] = MovingUnaided(file.runs);
  return j.dump(1) + "\n";
}

void WriteRobotRuns(const std::string& path, const RobotRunsFile& file) {
  WriteFileAtomic(path, RobotRunsToJson(file));
}

// The document must be a robot_runs object; only a document of this version must be well
// formed throughout, and then commit and scene hash decide whether it is current.
std::optional<RobotRunsFile> ParseRobotRuns(const std::string& text, const std::string& source,
                                            const std::string& commit,
                                            const std::string& scene_hash) {
  RobotRunsFile file;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object() || j.value("format", "") != kRobotRunsFormat || !j.contains("version") ||
        !j.at("version").is_number_integer()) {
      throw InputError("not a supportbench.robot_runs document");
    }
    if (j.at("version").get<long long>() != kRobotRunsVersion) return std::nullopt;  // older
    ParseBody(j, &file);
    file.commit = j.value("commit", "");
    file.scene_hash = j.value("scene_hash", "");
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": " + Excerpt(e.what()));
  }
  if (file.commit != commit || file.scene_hash != scene_hash) return std::nullopt;
  return file;
}

std::optional<RobotRunsFile> ReadRobotRuns(const std::string& path, const std::string& commit,
                                           const std::string& scene_hash) {
  if (!InputExists(path)) return std::nullopt;
  return ParseRobotRuns(ReadTextFile(path), path, commit, scene_hash);
}

}  // namespace supportbench
