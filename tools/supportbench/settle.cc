// `supportbench settle`: settles any scene (hand-built, or from another engine) in the same
// Bullet world as `generate`, so that `groundtruth` accepts it.
#include "sim/settle.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "bench/progress.h"
#include "core/deadline.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/options.h"

namespace supportbench::cli {
namespace {

struct SettleArgs {
  std::string scene_path;
  std::string out_path;
  double max_s = 5.0;
  int max_rounds = 4;
  double time_limit_s = 0;
  std::string report_path;
};

// Largest displacement of a dynamic object between the input and the settled scene.
std::string LargestMove(const Scene& before, const Scene& after) {
  double best_mm = 0;
  std::string who = "none";
  for (std::size_t i = 0; i < before.objects.size(); ++i) {
    if (before.objects[i].is_static) continue;
    const double mm = 1e3 * (after.objects[i].position_WB - before.objects[i].position_WB).norm();
    if (mm > best_mm) {
      best_mm = mm;
      who = before.objects[i].id;
    }
  }
  return fmt::format("{:.1f} mm ({})", best_mm, who);
}

// "supportbench settle: 2 of 12 objects moved more than 10 mm or turned more than 5 deg: a
// (31.2 mm, 2.0 deg), b (...)": every one of them, for --report.
std::string MovedLine(const Scene& before, const Scene& after, double move_mm, double move_deg) {
  const std::vector<ObjectMove> moved = MovedObjects(before, after, move_mm, move_deg);
  int dynamic = 0;
  for (const Object& o : before.objects) dynamic += o.is_static ? 0 : 1;
  std::string line = fmt::format(
      "supportbench settle: {} of {} objects moved more than {:g} mm or turned more than {:g} "
      "deg",
      moved.size(), dynamic, move_mm, move_deg);
  for (std::size_t k = 0; k < moved.size(); ++k) {
    line += fmt::format("{} {} ({:.1f} mm, {:.1f} deg)", k == 0 ? ":" : ",",
                        Excerpt(before.objects[moved[k].index].id, 80), moved[k].move_mm,
                        moved[k].turn_deg);
  }
  return line + "\n";
}

}  // namespace

std::function<int()> SettleSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<SettleArgs>();
  sub.add_option("scene", args->scene_path, "Scene file (supportbench.scene JSON)")->required();
  sub.add_option("--out", args->out_path, "Settled scene file (written only on success)")
      ->required();
  AddNumberOption(sub, "--max-s", &args->max_s, "Simulated seconds per settling round, at most");
  AddNumberOption(sub, "--rounds", &args->max_rounds,
                  "Settle, store and rest-check rounds before giving up");
  AddNumberOption(sub, "--time-limit", &args->time_limit_s,
                  "Stop after this many seconds (0 = none): exit 2 saying how many rounds "
                  "finished; nothing is written");
  sub.add_option("--report", args->report_path,
                 "Also write which objects moved more than 10 mm or turned more than 5 degrees "
                 "(JSON), also when the scene cannot settle; the list is on stderr too");
  return [args, &layers]() {
    // Flags first, then the scene; nothing is written unless the result is at rest.
    SettleOptions options;
    options.gt.deadline =
        ParseFlag("--time-limit", [&] { return Deadline::After(args->time_limit_s); });
    options.max_s = args->max_s;
    options.min_s = std::min(options.min_s, args->max_s);
    options.quiet_s = std::min(options.quiet_s, args->max_s);
    options.max_rounds = args->max_rounds;
    try {
      options.Validate();
    } catch (const std::invalid_argument& e) {
      throw UsageError(
          fmt::format("--max-s {} / --rounds {}: {}", args->max_s, args->max_rounds, e.what()));
    }
    if (args->out_path.empty()) throw UsageError("--out: must not be empty");
    CheckOutputPath(args->out_path, "--out");
    if (!args->report_path.empty()) CheckOutputPath(args->report_path, "--report");
    const Scene scene = ReadSceneFile(args->scene_path);
    // Progress in simulated milliseconds against the most a settle can take; off a terminal
    // a plain line every 10 s (ProgressEverySeconds).
    SettleResult result;
    try {
      Progress progress("ms simulated (at most; settle rounds and rest checks)",
                        std::lround(1e3 * SettleBound_s(options)), CommandProgress(layers));
      result = SettleToRest(scene, options,
                            [&progress](double s) { progress.Set(std::lround(1e3 * s)); });
    } catch (const DeadlineExceeded& e) {
      throw InputError(args->scene_path + ": stopped at --time-limit " +
                       SecondsText(args->time_limit_s) + " s after " + e.finished() +
                       "; nothing written");
    }
    // The report first: what moved is what a scene from another engine needs to know, and it
    // is written whether or not the scene settled.
    if (!args->report_path.empty()) {
      const GroundTruthOptions& gt = options.gt;
      WriteFileAtomic(args->report_path, SettleReportJson(scene, result, gt.move_mm, gt.move_deg));
      std::cerr << MovedLine(scene, result.scene, gt.move_mm, gt.move_deg);
    }
    if (result.status != SettleStatus::kSettled) {
      throw InputError(
          fmt::format("{}: cannot settle: {} after {} round(s), {:.2f} s simulated: {}",
                      args->scene_path, SettleStatusName(result.status), result.rounds,
                      result.simulated_s, OffenderList(scene, result.offenders)));
    }
    try {
      WriteSceneFile(result.scene, args->out_path);
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("--out: ") + e.what());
    }
    std::cerr << fmt::format(
        "supportbench settle: {} at rest after {} round(s), {:.2f} s simulated; largest move "
        "{}\n",
        args->out_path, result.rounds, result.simulated_s, LargestMove(scene, result.scene));
    return 0;
  };
}

}  // namespace supportbench::cli
