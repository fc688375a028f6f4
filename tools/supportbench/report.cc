// `supportbench report DIR`: DIR/report.html with tables, P-R plots and the worst scenes.
#include "bench/report.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench/scoring.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/options.h"
#include "tools/supportbench/robot_table.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string dir;
  std::string input = "auto";
  std::string gt = "direct";
  std::string strategies = "default";
  std::string focus;
  int worst = 5;
  int threads = 0;
  std::string robot = "on";
  std::string out_path;  // empty: DIR/report.html
};

}  // namespace

std::function<int()> ReportSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<ReportArgs>();
  sub.add_option("dir", args->dir, "Set folder (with scenes/) or scene folder")->required();
  sub.add_option("--input", args->input,
                 "oracle, perceived, both, or auto (both if every scene was perceived)")
      ->capture_default_str();
  sub.add_option("--gt", args->gt, "direct or reduced")->capture_default_str();
  sub.add_option("--strategies", args->strategies,
                 "Comma-separated; 'paper' = the six, 'default' = six + sea, sea-certain")
      ->capture_default_str();
  sub.add_option("--focus", args->focus, "Strategy whose worst scenes are shown (default a10N+UD)");
  AddNumberOption(sub, "--worst", &args->worst, "Number of worst scenes shown",
                  NumberRange<int>{0, 1000});
  AddThreadsOption(sub, &args->threads, "Worker threads (0 = all cores)");
  sub.add_option("--robot", args->robot,
                 "Robot scoring tables and the detection ROC (as `table --robot`): on or off")
      ->capture_default_str();
  sub.add_option("--out", args->out_path,
                 "The page to write (default DIR/report.html); its pictures go to the folder "
                 "FILE-stem_files/ beside it, so a read-only or shared set can be reported on");
  return [args, &layers]() {
    // Arguments.
    TableOptions options;
    if (args->input != "auto") {
      options.inputs = ParseFlag("--input", [&] { return ParseInputKinds(args->input); });
    }
    options.strategies =
        ParseFlag("--strategies", [&] { return ParseStrategyList(args->strategies); });
    try {
      if (!args->focus.empty()) args->focus = Strategy::Parse(args->focus).Name();
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    if (args->gt != "direct" && args->gt != "reduced") {
      throw UsageError("--gt '" + args->gt + "': expected direct or reduced");
    }
    if (args->robot != "on" && args->robot != "off") {
      throw UsageError("--robot '" + args->robot + "': expected on or off");
    }
    options.gt = ParseGtMode(args->gt);
    options.threads = args->threads;
    ReportOptions report;
    std::string report_dir = args->dir;
    if (!args->out_path.empty()) {
      CheckOutputPath(args->out_path, "--out");  // exit 2 before any scoring
      const fs::path out(args->out_path);
      if (!out.has_filename())
        throw UsageError("--out '" + args->out_path + "': names a folder, not a file");
      report_dir = out.has_parent_path() ? out.parent_path().string() : ".";
      report.page_name = out.filename().string();
    }
    if (args->robot == "on") options.robot = MakeTableRobotExecutor();
    options.progress = MakeProgressFactory(CommandProgress(layers));

    // Score, then write the page.
    const std::vector<std::string> scene_dirs = ResolveSceneDirs({args->dir});
    if (args->input == "auto") options.inputs = AutoInputKinds(scene_dirs);
    const bool perceived = std::find(options.inputs.begin(), options.inputs.end(),
                                     InputKind::kPerceived) != options.inputs.end();
    if (perceived) CheckPerceived(scene_dirs, args->input);
    const std::vector<SceneData> scenes =
        LoadScenes(scene_dirs, options.gt, perceived, args->threads);
    const TableResult result = ScoreScenes(scenes, options);
    report.worst = args->worst;
    report.focus_strategy = args->focus;
    RunInfo info{"report", {{"dir", args->dir}}, kProjectVersion, kGitCommit};
    const std::string path = WriteSetReport(report_dir, scenes, result, report, info);
    std::cout << "supportbench report: " << scenes.size() << " scenes; wrote " << path << "\n";
    return 0;
  };
}

}  // namespace supportbench::cli
