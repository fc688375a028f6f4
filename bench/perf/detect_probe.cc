// What the securing wrist read, run by run: a debug harness for the detection signal (issue 26).
// Re-runs every executed Algorithm 1 run of a scored set's robot_runs.json caches whose one-hand
// run executed too (true shapes, the direct ground truth deciding, default ManipulationOptions,
// as `table --input oracle` runs them), checks the detection signal against the cache, and
// writes one JSON document: per run the label (S fell in the one-hand run), how S was held, what
// became of S and of the grip, the readings and every sensor sample with S's pose
// (SensorReading::held_trace; the candidates include the torque about the grip point). Written
// after every scene. Nothing in the product reads it.
//
//   bench_detect_probe SET_DIR OUT.json [--scene NAME]
//
// Perceived decisions ("@perceived" keys) are skipped. Single-threaded: run it with `nice`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/perf/probe_robot.h"
#include "bench/scoring_io.h"
#include "robot/safe_manipulation.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// One sample as a flat row: t, force_S, torque_S, force_W, torque_W, S's centre, turn, gripped.
Json Row(const HeldTraceSample& s) {
  Json r = Json::array({s.t_s});
  for (const Eigen::Vector3d* v :
       {&s.force_S_N, &s.torque_S_Nm, &s.force_W_N, &s.torque_W_Nm, &s.p_WScm_m}) {
    for (int a = 0; a < 3; ++a) r.push_back((*v)[a]);
  }
  r.push_back(s.S_turn_deg);
  r.push_back(s.gripped ? 1 : 0);
  return r;
}

// The object's outcome in a run: displacement, rotation, drop, fell.
Json OutcomeOf(const ManipulationResult& r, int i) {
  if (i < 0 || i >= static_cast<int>(r.objects.size())) return nullptr;
  const ObjectOutcome& o = r.objects[i];
  return {{"displacement_m", o.displacement_m},
          {"rotation_deg", o.rotation_deg},
          {"drop_m", o.drop_m},
          {"fell", o.fell},
          {"touches", o.touches}};
}

// Re-runs one Algorithm 1 run; the record of it.
Json Probe(const SceneData& data, const std::string& key, const Json& cached, bool fell) {
  const std::size_t bar = key.rfind('|');
  ManipulationTask task = probe::TaskOf(data.truth, key.substr(0, bar));
  task.secure = data.truth.IndexOf(key.substr(bar + 1 + 5));
  const ManipulationResult r =
      Manipulate(data.truth, data.gt_direct, task, ManipulationMode::kSafe, ManipulationOptions{});
  const double cached_signal = cached.value("detection_fraction", -1.0);
  const bool same = std::abs(cached_signal - r.sensor.detection_fraction) <=
                    1e-12 * std::max(1.0, std::abs(cached_signal));
  if (!same) {
    std::fprintf(stderr, "  differs from the cache: %s %s: detection %.6g vs %.6g\n",
                 data.label.c_str(), key.c_str(), r.sensor.detection_fraction, cached_signal);
  }
  const Object& S = data.truth.objects[task.secure];
  Json phases = Json::array();
  for (const MotionPhase& p : r.phases) phases.push_back({p.name, p.start_s, p.duration_s});
  Json samples = Json::array();
  for (const HeldTraceSample& s : r.sensor.held_trace) samples.push_back(Row(s));
  return {{"scene", data.label},
          {"key", key},
          {"fell_one_hand", fell},
          {"same_as_cache", same},
          {"outcome", cached.value("outcome", "")},
          {"fallen", cached.value("fallen", Json::array())},
          {"action", task.action == ActionType::kPush ? "push" : "lift"},
          {"S", S.id},
          {"S_mass_kg", S.mass_kg},
          {"S_weight_N", r.sensor.S_weight_N},
          {"secure_how", r.secure_how},
          {"acting_candidate", r.acting_candidate},
          {"extraction", r.extraction},
          {"secured_held", r.secured_held},
          {"grasp_slip_m", r.grasp_slip_m},
          {"grasp_slip_rad", r.grasp_slip_rad},
          {"grasp_peak_demand_N", r.grasp_peak_demand_N},
          {"grasp_released_s", r.grasp_released_s},
          {"grasp_meet_distance_m", r.grasp_meet_distance_m},
          {"S_outcome", OutcomeOf(r, task.secure)},
          {"T_outcome", OutcomeOf(r, task.target)},
          {"detection_fraction", r.sensor.detection_fraction},
          {"end_wrench_fraction", r.sensor.end_wrench_fraction},
          {"end_expected_fraction", r.sensor.end_expected_fraction},
          {"candidates", r.sensor.candidates},
          {"expected_force_W_N", Vec(r.sensor.expected_force_W_N)},
          {"expected_whole_force_W_N", Vec(r.sensor.expected_whole_force_W_N)},
          {"action_sample", r.sensor.action_sample},
          {"phases", phases},
          {"samples", samples}};
}

int Main(int argc, char** argv) {
  if (argc < 3 || (argc != 3 && argc != 5)) {
    std::fprintf(stderr, "usage: %s SET_DIR OUT.json [--scene NAME]\n", argv[0]);
    return 2;
  }
  const fs::path set = argv[1];
  std::string only;
  if (argc == 5) {
    if (std::string(argv[3]) != "--scene") {
      std::fprintf(stderr, "unknown flag '%s'\n", argv[3]);
      return 2;
    }
    only = argv[4];
  }
  if (!fs::is_directory(set / "scenes")) {
    std::fprintf(stderr, "%s: no scenes/ folder\n", set.c_str());
    return 2;
  }
  Json out = {{"set", set.string()}, {"runs", Json::array()}};
  for (const fs::path& dir : probe::SceneDirs(set, only)) {
    const SceneData data = LoadScene(dir.string(), GtMode::kDirect, false);
    const Json runs = Json::parse(ReadTextFile((dir / "robot_runs.json").string()))["runs"];
    for (const auto& [key, r] : runs.items()) {
      const std::size_t bar = key.rfind('|');
      if (bar == std::string::npos || key.compare(bar + 1, 5, "safe:") != 0 ||
          key.find("@perceived") != std::string::npos || !r.value("safe", false)) {
        continue;
      }
      const std::string outcome = r.value("outcome", "");
      if (outcome == "unreachable" || outcome == "error" || outcome == "refused") continue;
      const std::string naive_key = key.substr(0, bar) + "|naive";
      if (!runs.contains(naive_key)) continue;
      const Json& naive = runs[naive_key];
      const std::string n_out = naive.value("outcome", "");
      if (n_out == "unreachable" || n_out == "error" || n_out == "refused") continue;
      const std::vector<std::string> fallen = naive.value("fallen", std::vector<std::string>{});
      const std::string S = key.substr(bar + 1 + 5);
      const bool fell = std::find(fallen.begin(), fallen.end(), S) != fallen.end();
      out["runs"].push_back(Probe(data, key, r, fell));
      std::fprintf(stderr, "%s %s fell=%d\n", data.label.c_str(), key.c_str(), fell ? 1 : 0);
    }
    // Written after every scene, so a probe stopped early leaves the scenes it finished.
    WriteFileAtomic(argv[2], out.dump() + "\n");
  }
  WriteFileAtomic(argv[2], out.dump() + "\n");
  return 0;
}

}  // namespace
}  // namespace supportbench

int main(int argc, char** argv) { return supportbench::Main(argc, argv); }
