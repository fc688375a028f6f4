// `supportbench replay --seed S`: one pile regenerated exactly, with everything about it
// (scene, ground truth, images, graphs as DOT/SVG, report.html). See bench/replay.h.
#include "bench/replay.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/scoring.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/command.h"
#include "tools/supportbench/options.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {

struct ReplayArgs {
  std::uint64_t seed = 0;
  std::string out_dir;
  std::string objects = "5:15";
  std::string strategies = "default";
};

std::function<int()> Setup(CLI::App& sub) {
  auto args = std::make_shared<ReplayArgs>();
  sub.add_option("--seed", args->seed, "Seed of the pile (scene i of a generated set has S+i)")
      ->required();
  sub.add_option("--out", args->out_dir, "Output folder (default replay-SEED)");
  sub.add_option("--objects", args->objects,
                 "Dynamic objects, MIN:MAX or N; must match the generate run being replayed")
      ->capture_default_str();
  sub.add_option("--strategies", args->strategies, "Comma-separated strategies; 'paper' = six, 'default' = six + sea, sea-certain")
      ->capture_default_str();
  return [args]() {
    // Arguments, parsed as generate parses them.
    ReplayOptions options;
    options.seed = args->seed;
    options.out_dir =
        args->out_dir.empty() ? "replay-" + std::to_string(args->seed) : args->out_dir;
    ParseObjects(args->objects, &options.pile);
    try {
      options.strategies = ParseStrategyList(args->strategies);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    RunInfo info{
        "replay",
        {{"seed", args->seed}, {"objects", args->objects}, {"strategies", args->strategies}},
        kProjectVersion,
        kGitCommit};
    const ReplayResult result = RunReplay(options, info);
    for (const std::string& w : result.warnings) {
      std::cerr << "supportbench replay: warning: " << w << "\n";
    }
    std::cout << "supportbench replay: seed " << args->seed << ": " << result.files.size()
              << " files in " << options.out_dir << "; open " << options.out_dir
              << "/report.html\n";
    return 0;
  };
}

const bool kRegistered = RegisterCommand(
    {"replay", "Regenerate one pile from its seed with images, graphs and report.html", 70, Setup});

}  // namespace
}  // namespace supportbench::cli
