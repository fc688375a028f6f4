// `supportbench table`: the strategy comparison table (paper Table I) on scene sets.
//
// Without DIR it scores the built-in default set (generated once into a cache folder, see
// bench/dataset.h). Markdown on stdout; the --csv and --json files are written
// atomically before stdout, so a failed run prints nothing.
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/dataset.h"
#include "bench/scoring.h"
#include "bench/table_output.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/options.h"
#include "tools/supportbench/robot_table.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {

struct TableArgs {
  std::vector<std::string> dirs;
  std::string input = "auto";
  std::string gt = "direct";
  std::string strategies = "default";
  std::string csv_path;
  std::string json_path;
  std::string layout = "auto";
  double contact_margin_m = 0.01;
  double rs_min = 0.7;
  int threads = 0;
  std::string robot = "on";
  std::string by = "none";
  double grasp_force_limit_N = ManipulationOptions{}.grasp_force_limit_N;
  double load_threshold = ManipulationOptions{}.load_fraction_threshold;
  double approach_clearance_m = ManipulationOptions{}.approach_clearance_m;
};

// The default set's folder: the cached one, else generated (rendered and perceived) by the
// full binary's layer; a binary without it has the full one run this command.
std::string DefaultSet(const RunInfo& info, int threads, const HeavyLayers& layers) {
  if (std::optional<std::string> cached = FindDefaultSet(info)) return *cached;
  if (!layers.ensure_default_set) throw NeedsFullBinary("table (building the default set)");
  return layers.ensure_default_set(info, threads, !Quiet(layers));
}

void AddTableOptions(CLI::App& sub, TableArgs* args) {
  sub.add_option("dirs", args->dirs,
                 "Set folders (with scenes/) or scene folders; none = the built-in default set "
                 "(24 heaps, seeds 1000..1023, cached in $XDG_CACHE_HOME/supportbench/default-v2 "
                 "or $SUPPORTBENCH_DEFAULT_SET)");
  sub.add_option(
         "--input", args->input,
         "Shapes the extractor sees: oracle, perceived, both, or auto (both when every scene "
         "folder has perceived_scene.json, else oracle)")
      ->capture_default_str();
  sub.add_option("--gt", args->gt,
                 "Ground truth: direct, reduced (the paper's) or robust (direct edges that at "
                 "least 90 % of the removal ensemble find; contested pairs left out of FP and "
                 "FN; needs groundtruth.json written with --gt-ensemble)")
      ->capture_default_str();
  sub.add_option(
         "--strategies", args->strategies,
         "Comma-separated strategies, e.g. a0,a10N+UD,sea; 'paper' = the six, 'default' = the "
         "six, then sea and sea-certain")
      ->capture_default_str();
  sub.add_option("--csv", args->csv_path, "Also write one CSV row per input, scene and strategy");
  sub.add_option("--json", args->json_path, "Also write the summary and per-scene scores as JSON");
  sub.add_option("--layout", args->layout,
                 "Markdown layout: wide (paper Table I, a column per scene), compact (one row per "
                 "strategy), auto (wide up to 12 scenes)")
      ->capture_default_str();
  AddNumberOption(sub, "--contact-margin", &args->contact_margin_m,
                  "Contact margin delta_c in metres");
  AddNumberOption(sub, "--rs-min", &args->rs_min, "UD threshold r_s,min");
  AddThreadsOption(sub, &args->threads, "Worker threads (0 = all cores); output is the same");
  sub.add_option("--by", args->by,
                 "Also split every table by scene family (heap, groups), by recipe, or none")
      ->capture_default_str();
  AddGraspForceLimitOption(sub, &args->grasp_force_limit_N);
  AddLoadThresholdOption(sub, &args->load_threshold);
  AddApproachClearanceOption(sub, &args->approach_clearance_m);
  sub.add_option("--robot", args->robot,
                 "Robot scoring table (seeded lift/push tasks executed in simulation, cached in "
                 "SCENE_DIR/robot_runs.json): on or off")
      ->capture_default_str();
}

// The flags checked and turned into options (usage errors, exit 2, before anything is read);
// --robot on passes the simulated robot's executor in, off computes no robot table.
TableOptions ParseFlags(const TableArgs& args, TableLayout* layout) {
  TableOptions options;
  if (args.input != "auto") {
    options.inputs = ParseFlag("--input", [&] { return ParseInputKinds(args.input); });
  }
  options.strategies =
      ParseFlag("--strategies", [&] { return ParseStrategyList(args.strategies); });
  if (args.gt != "direct" && args.gt != "reduced" && args.gt != "robust") {
    throw UsageError("--gt '" + args.gt +
                     "': expected direct, reduced or robust (closure R is used by the closure "
                     "scores)");
  }
  // robust: the direct ground truth's confident edges, contested pairs left out.
  options.robust = args.gt == "robust";
  options.gt = options.robust ? GtMode::kDirect : ParseGtMode(args.gt);
  *layout = ParseFlag("--layout", [&] { return ParseTableLayout(args.layout); });
  options.extractor.contact_margin_m = args.contact_margin_m;
  options.extractor.rs_min = args.rs_min;
  try {
    options.extractor.Validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  options.threads = args.threads;
  options.by = ParseFlag("--by", [&] { return ParseSplitBy(args.by); });
  if (args.robot != "on" && args.robot != "off") {
    throw UsageError("--robot '" + args.robot + "': expected on or off");
  }
  const double grasp_force_limit_N = CheckedGraspForceLimit(args.grasp_force_limit_N);
  options.load_fraction_threshold = CheckedLoadThreshold(args.load_threshold);
  const double approach_clearance_m = CheckedApproachClearance(args.approach_clearance_m);
  if (args.robot == "on") {
    options.robot = MakeTableRobotExecutor(grasp_force_limit_N, options.load_fraction_threshold,
                                           approach_clearance_m);
  }
  return options;
}

// --input auto: perceived shapes too when perception ran on every scene (a note on stderr
// when it ran on some only).
std::vector<InputKind> AutoInputs(const std::vector<std::string>& scene_dirs) {
  std::size_t with = 0;
  std::vector<InputKind> inputs = AutoInputKinds(scene_dirs, &with);
  if (with > 0 && with < scene_dirs.size()) {
    std::cerr << "supportbench table: note: only " << with << " of " << scene_dirs.size()
              << " scenes have " << kPerceivedSceneFile
              << "; scoring oracle shapes only (use --input both to see which are missing)\n";
  }
  return inputs;
}

}  // namespace

std::function<int()> TableSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<TableArgs>();
  AddTableOptions(sub, args.get());
  return [args, &layers]() {
    TableLayout layout = TableLayout::kAuto;
    TableOptions options = ParseFlags(*args, &layout);
    options.progress = MakeProgressFactory(CommandProgress(layers));
    if (!args->csv_path.empty()) CheckOutputPath(args->csv_path, "--csv");
    if (!args->json_path.empty()) CheckOutputPath(args->json_path, "--json");

    // Scenes: the given folders, or the cached default set.
    RunInfo info{"table", nlohmann::json::object(), kProjectVersion, kGitCommit};
    std::vector<std::string> dirs = args->dirs;
    if (dirs.empty()) dirs.push_back(DefaultSet(info, args->threads, layers));
    std::vector<std::string> repeated;
    const std::vector<std::string> scene_dirs = ResolveSceneDirs(dirs, &repeated);
    WarnRepeated("table", "scored", repeated);
    if (args->input == "auto") options.inputs = AutoInputs(scene_dirs);
    const bool perceived = std::find(options.inputs.begin(), options.inputs.end(),
                                     InputKind::kPerceived) != options.inputs.end();
    if (perceived) CheckPerceived(scene_dirs, args->input);
    const std::vector<SceneData> scenes =
        LoadScenes(scene_dirs, options.gt, perceived, args->threads, options.robust);
    const TableResult result = ScoreScenes(scenes, options);

    // Files first, then stdout.
    if (!args->csv_path.empty()) WriteFileAtomic(args->csv_path, TableCsv(result));
    if (!args->json_path.empty()) WriteFileAtomic(args->json_path, TableJson(result));
    MarkdownOptions md;
    md.layout = layout;
    md.per_scene_hint = "Per-scene values: --csv FILE (or --layout wide).";
    md.robot_off_caption =
        "Robot scoring: off (`--robot off`; the default, `--robot on`, adds the robot tables).";
    std::cout << TableMarkdown(result, md);
    return 0;
  };
}

}  // namespace supportbench::cli
