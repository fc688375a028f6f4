#include "bench/robot_runs_io.h"

#include <string>

#include "scenes/scene_io.h"

namespace supportbench {

nlohmann::json RunToJson(const RobotRun& r) {
  return {{"feasible", r.feasible},
          {"executed", r.executed},
          {"succeeded", r.succeeded},
          {"fall_detected", r.fall_detected},
          {"falls_caused", r.falls_caused},
          {"falls_caught", r.falls_caught},
          {"wall_s", r.wall_s}};
}

namespace {

// A non-negative count no larger than any scene holds objects (falls_caused, falls_caught).
int Count(const nlohmann::json& run, const char* key) {
  const nlohmann::json& v = run.at(key);
  if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1000000) {
    throw InputError(std::string("field \"") + key + "\" must be an integer in 0..1000000, got " +
                     Excerpt(v.dump()));
  }
  return static_cast<int>(v.get<long long>());
}

}  // namespace

RobotRun RunFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw InputError("a run must be an object, got " + Excerpt(j.dump()));
  RobotRun r;
  r.feasible = j.at("feasible").get<bool>();
  r.executed = j.at("executed").get<bool>();
  r.succeeded = j.at("succeeded").get<bool>();
  r.fall_detected = j.at("fall_detected").get<bool>();
  r.falls_caused = Count(j, "falls_caused");
  r.falls_caught = Count(j, "falls_caught");
  r.wall_s = j.value("wall_s", 0.0);
  return r;
}

// The document must be a robot_runs v1 object whose runs are all well formed; only then do
// commit and scene hash decide whether it is current.
std::optional<std::map<std::string, RobotRun>> ParseRobotRuns(const std::string& text,
                                                              const std::string& source,
                                                              const std::string& commit,
                                                              const std::string& scene_hash) {
  std::map<std::string, RobotRun> runs;
  bool current = false;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object() || j.value("format", "") != "supportbench.robot_runs" ||
        j.value("version", 0) != 1 || !j.at("runs").is_object()) {
      throw InputError("not a supportbench.robot_runs v1 document");
    }
    for (const auto& [key, run] : j.at("runs").items()) runs[key] = RunFromJson(run);
    current = j.value("commit", "") == commit && j.value("scene_hash", "") == scene_hash;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": " + Excerpt(e.what()));
  }
  if (!current) return std::nullopt;
  return runs;
}

}  // namespace supportbench
