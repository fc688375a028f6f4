// `supportbench replay --seed S`: one pile regenerated exactly, with everything about it
// (scene, ground truth, images, graphs as DOT/SVG, report.html). See bench/replay.h.
#include "bench/replay.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bench/scoring.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/options.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {

struct ReplayArgs {
  std::uint64_t seed = 0;
  std::string out_dir;
  std::string family = "heap";
  double heap_fill = HeapOptions{}.fill;  // drop region = summed footprint / fill
  std::optional<std::string> objects;     // unset: the family's default
  std::string strategies = "default";
  EnsembleFlags ensemble_flags;
};

}  // namespace

std::function<int()> ReplaySetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<ReplayArgs>();
  AddSeedOption(sub, "--seed", &args->seed, "Seed of the pile (scene i of a generated set has S+i)")
      ->required()
      ->default_str("");
  sub.add_option("--out", args->out_dir, "Output folder (default replay-SEED)");
  sub.add_option("--family", args->family,
                 "Scene family: heap, groups or mixed; must match the generate run being replayed")
      ->capture_default_str();
  AddOptionalText(sub, "--objects", &args->objects,
                  "Dynamic objects, MIN:MAX or N (default: the family's, as in generate); must "
                  "match the generate run being replayed");
  AddNumberOption(sub, "--heap-fill", &args->heap_fill,
                  "Heap packing: the drop region's area is the objects' summed footprint / "
                  "FILL (0.2 to 10; larger is a taller, denser heap); must match the generate "
                  "run being replayed");
  sub.add_option("--strategies", args->strategies,
                 "Comma-separated strategies; 'paper' = the six, 'default' = six + sea, "
                 "sea-certain")
      ->capture_default_str();
  AddEnsembleOptions(sub, &args->ensemble_flags);
  return [args, &layers]() {
    // Arguments, parsed as generate parses them.
    ReplayOptions options;
    options.seed = args->seed;
    options.out_dir =
        args->out_dir.empty() ? "replay-" + std::to_string(args->seed) : args->out_dir;
    ParseFamilyAndObjects(args->family, args->objects, args->heap_fill, &options.pile);
    options.ensemble_members = args->ensemble_flags.Resolve();
    options.ensemble_engines = ResolveGtEnginesFlag(args->ensemble_flags.engines, "bullet");
    if (!options.ensemble_engines.empty()) RouteMujocoMessagesToStderr();
    options.strategies =
        ParseFlag("--strategies", [&] { return ParseStrategyList(args->strategies); });
    options.progress = MakeProgressFactory(CommandProgress(layers));
    RunInfo info{"replay",
                 {{"seed", args->seed},
                  {"family", FamilyChoiceName(options.pile.family)},
                  {"objects", std::to_string(options.pile.min_objects) + ":" +
                                  std::to_string(options.pile.max_objects)},
                  {"heap_fill", args->heap_fill},
                  {"gt_ensemble", options.ensemble_members},
                  {"strategies", args->strategies}},
                 kProjectVersion,
                 kGitCommit};
    // --gt-engines when it adds engines, as generate records it.
    if (!options.ensemble_engines.empty()) {
      std::string engines = "bullet";
      for (const RemovalEngine& e : options.ensemble_engines) engines += "," + e.name;
      info.arguments["gt_engines"] = engines;
    }
    CheckOutputFolder(options.out_dir, "--out");
    CreateOutputFolder(options.out_dir + "/graphs");  // an unusable --out is exit 2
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

}  // namespace supportbench::cli
