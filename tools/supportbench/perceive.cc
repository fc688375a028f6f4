// `supportbench perceive`: generated scene folders' depth images back to primitive shapes.
#include "perception/perceive.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/progress.h"
#include "bench/scoring.h"
#include "perception/matching.h"
#include "perception/report.h"
#include "scenes/image_io.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/options.h"

namespace supportbench::cli {
namespace {

namespace fs = std::filesystem;

struct PerceiveArgs {
  std::vector<std::string> dirs;
  std::string segmentation = "pcl";
  std::string out_path;
  double gate_mm = 50;
  int threads = 0;
  bool force = false;
};

// The scene folders named on the command line: a set folder (scenes/ and no
// scene_camera.json of its own) gives each of its complete scenes; anything else is taken
// as a scene folder and checked when it is perceived. A folder reached twice (`perceive A A`)
// is perceived once, with a warning.
std::vector<std::string> SceneFolders(const std::vector<std::string>& dirs, bool* any_set) {
  std::vector<std::string> out;
  *any_set = false;
  for (const std::string& d : dirs) {
    if (!InputExists(d)) throw InputError(d + ": not a scene folder (no such directory)");
    if (!InputIsFolder(d)) throw InputError(d + ": not a scene folder (not a directory)");
    if (InputIsFolder(d + "/" + kScenesDir) && !InputExists(d + "/" + kCameraFile)) {
      const std::vector<std::string> scenes = ResolveSceneDirs({d});
      out.insert(out.end(), scenes.begin(), scenes.end());
      *any_set = true;
    } else {
      out.push_back(d);
    }
  }
  std::vector<std::string> repeated;
  out = KeepFirstOfEach(out, &repeated);
  WarnRepeated("perceive", "perceived", repeated);
  return out;
}

// One line about one perceived scene.
std::string SummaryLine(const PerceivedFolder& folder, SegmentationMethod method,
                        const std::string& out_path) {
  const int perceived = static_cast<int>(folder.named.objects.size()) - 1;
  if (!folder.match) {
    return fmt::format(
        "{}: {} segmentation, {} objects perceived (no scene.json to match), "
        "{:.2f} s -> {}",
        folder.named.name, SegmentationMethodName(method), perceived, folder.result.seconds,
        out_path);
  }
  const MatchSummary s = SummarizeMatch(*folder.match);
  return fmt::format(
      "{}: {} segmentation, {} objects perceived, {}/{} true objects matched ({:.0f} %), "
      "mean centre error {:.1f} mm, extent error {:.1f} mm, {:.2f} s -> {}",
      folder.named.name, SegmentationMethodName(method), perceived, s.matched, s.true_objects,
      100 * s.matched_fraction, s.mean_centre_mm, s.mean_extent_mm, folder.result.seconds,
      out_path);
}

// The median depth reading of a view in metres, at its recorded depth_scale (0: no reading).
double MedianDepth_m(const RecordedCamera& camera, const Image16& depth) {
  std::vector<std::uint16_t> readings;
  for (std::uint16_t d : depth.pixels) {
    if (d != 0) readings.push_back(d);
  }
  if (readings.empty()) return 0;
  std::nth_element(readings.begin(), readings.begin() + readings.size() / 2, readings.end());
  return readings[readings.size() / 2] * camera.depth_scale / 1000.0;
}

// Valid input that makes no sense, said on stderr (the scene is still written): nothing was
// perceived, or a view's median depth is more than 30x nearer or farther than its camera is
// from the world origin, where the pile stands (a depth_scale in metres where millimetres are
// meant reads 1000x off).
std::vector<std::string> PlausibilityWarnings(const std::string& dir,
                                              const PerceivedFolder& folder) {
  std::vector<std::string> warnings;
  RenderedViews views;
  try {
    views = ReadRenderedViews(dir, /*with_labels=*/false);
  } catch (const std::exception&) {
    // Perception read them already; a folder changed meanwhile gets no depth check.
  }
  for (std::size_t k = 0; k < views.cameras.size() && k < views.depth_mm.size(); ++k) {
    const RecordedCamera& camera = views.cameras[k];
    const double distance_m = camera.view.X_WC.translation().norm();
    const double depth_m = MedianDepth_m(camera, views.depth_mm[k]);
    if (distance_m > 1e-6 && depth_m > 0 &&
        (depth_m > 30 * distance_m || 30 * depth_m < distance_m)) {
      warnings.push_back(fmt::format(
          "{}/{}: view {}: median depth {:.4g} m at depth_scale {:.6g}, but the camera is {:.3g} m "
          "from the world origin: is depth_scale off by 1000 (metres for millimetres)?",
          dir, kCameraFile, k, depth_m, camera.depth_scale, distance_m));
    }
  }
  if (folder.named.objects.size() <= 1) {
    warnings.push_back(dir + ": 0 objects perceived (" +
                       std::to_string(folder.result.num_points_registered) +
                       " depth readings); check the depth images and depth_scale");
  }
  return warnings;
}

// PlausibilityWarnings on stderr.
void PrintWarnings(const std::string& dir, const PerceivedFolder& folder) {
  for (const std::string& w : PlausibilityWarnings(dir, folder)) {
    std::cerr << "supportbench perceive: warning: " << w << "\n";
  }
}

void AddPerceiveOptions(CLI::App& sub, PerceiveArgs* args) {
  sub.add_option("dirs", args->dirs,
                 "Scene folders from `supportbench generate --views K` (scene_camera.json, "
                 "depth/, label/), or set folders (every scene in scenes/)")
      ->required();
  sub.add_option("--segmentation", args->segmentation,
                 "pcl (LCCP on supervoxels) or oracle (the label images)")
      ->capture_default_str();
  sub.add_option("--out", args->out_path,
                 "Perceived scene file for a single scene folder (default "
                 "SCENE_DIR/perceived_scene.json); perception_report.json is written beside it");
  AddNumberOption(sub, "--gate-mm", &args->gate_mm,
                  "Matching gate on centroid distance in mm (pairs whose centroids lie in each "
                  "other's shape match too)");
  AddThreadsOption(sub, &args->threads,
                   "Worker threads for normals and fitting (0 = all cores; the output is the "
                   "same for any count)");
  sub.add_flag("--force", args->force,
               "In set folders, perceive again the scenes that already have perceived_scene.json "
               "and perception_report.json from the same --segmentation and --gate-mm (default: "
               "skip them, so a re-run resumes; a single scene folder is always perceived)");
}

// The flags checked: a bad flag is a usage error (exit 2) before any file is read.
void ParseFlags(const PerceiveArgs& args, PerceptionOptions* options, MatchOptions* match) {
  options->segmentation =
      ParseFlag("--segmentation", [&] { return ParseSegmentationMethod(args.segmentation); });
  try {
    options->threads = args.threads;
    options->Validate();
    if (!(args.gate_mm > 0)) {
      throw std::invalid_argument(fmt::format("--gate-mm must be > 0, got {}", args.gate_mm));
    }
    match->gate_m = args.gate_mm / 1000;
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// Match counts summed over the scene folders of one run.
struct MatchTally {
  int matched = 0;
  int true_objects = 0;
};

// True if `dir` was perceived already: both files there, the report written with the same
// segmentation (and gate, if it records one); its match counts are added to `tally`. A
// report that cannot be read or is not of this form means: perceive again.
bool AlreadyPerceived(const std::string& dir, const PerceptionOptions& options, double gate_mm,
                      MatchTally* tally) {
  const fs::path report = fs::path(dir) / kPerceptionReportFile;
  if (!fs::exists(fs::path(dir) / kPerceivedSceneFile) || !fs::exists(report)) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadTextFile(report.string()));
    if (j.at("segmentation").get<std::string>() != SegmentationMethodName(options.segmentation)) {
      return false;
    }
    if (j.contains("match_gate_mm") &&
        std::abs(j["match_gate_mm"].get<double>() - gate_mm) > 1e-9) {
      return false;
    }
    const nlohmann::json counts = j.value("counts", nlohmann::json::object());
    const int m = counts.value("matched", 0), t = counts.value("true_objects", 0);
    tally->matched += m;
    tally->true_objects += t;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// Many scene folders: in order, with progress; set scenes already perceived are skipped
// (resume); a bad scene is reported and the others still run (exit 2 at the end, naming
// each; exit 1 if any failed for another reason than its input).
int PerceiveMany(const std::vector<std::string>& scenes, bool any_set, const PerceiveArgs& args,
                 const PerceptionOptions& options, const MatchOptions& match_options,
                 const HeavyLayers& layers) {
  int skipped = 0;
  MatchTally tally;
  double seconds = 0;
  std::vector<std::string> failed;
  bool internal_error = false;
  Progress progress("scenes perceived", static_cast<long>(scenes.size()), CommandProgress(layers));
  for (const std::string& dir : scenes) {
    if (any_set && !args.force && AlreadyPerceived(dir, options, args.gate_mm, &tally)) {
      ++skipped;
      progress.Skip();
      continue;
    }
    try {
      const std::string out_path = (fs::path(dir) / kPerceivedSceneFile).string();
      const PerceivedFolder folder = PerceiveAndWrite(dir, options, match_options, out_path);
      PrintWarnings(dir, folder);
      if (folder.match) {
        const MatchSummary s = SummarizeMatch(*folder.match);
        tally.matched += s.matched;
        tally.true_objects += s.true_objects;
      }
      seconds += folder.result.seconds;
    } catch (const InputError& e) {
      std::cerr << "\nsupportbench perceive: " << e.what() << "\n";
      failed.push_back(dir);
    } catch (const std::exception& e) {
      // Not the input's fault as far as we know: reported, the others still run, exit 1.
      std::cerr << "\nsupportbench perceive: " << dir << ": internal error: " << e.what() << "\n";
      failed.push_back(dir);
      internal_error = true;
    }
    progress.Tick();
  }
  progress.Done();  // the summary on its own line
  const int perceived = static_cast<int>(scenes.size()) - skipped - static_cast<int>(failed.size());
  std::cout << fmt::format(
      "{} scene folders: {} perceived ({} segmentation, {:.1f} s of perception), {} already "
      "perceived and skipped{}, {} failed; {}/{} true objects matched ({:.1f} %)\n",
      scenes.size(), perceived, SegmentationMethodName(options.segmentation), seconds, skipped,
      skipped > 0 ? " (--force to redo)" : "", failed.size(), tally.matched, tally.true_objects,
      tally.true_objects > 0 ? 100.0 * tally.matched / tally.true_objects : 0.0);
  if (!failed.empty()) {
    const std::string message = std::to_string(failed.size()) +
                                " scene folder(s) could not be perceived:\n  " +
                                ExcerptList(failed, 10, 200, "\n  ");
    if (internal_error) {
      std::cerr << "supportbench perceive: " << message << "\n";
      return 1;
    }
    throw InputError(message);
  }
  return 0;
}

}  // namespace

std::function<int()> PerceiveSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<PerceiveArgs>();
  AddPerceiveOptions(sub, args.get());
  return [args, &layers]() {
    PerceptionOptions options;
    MatchOptions match_options;
    ParseFlags(*args, &options, &match_options);
    bool any_set = false;
    const std::vector<std::string> scenes = SceneFolders(args->dirs, &any_set);
    if (!args->out_path.empty() && (scenes.size() != 1 || any_set)) {
      throw UsageError("--out names one file: give exactly one scene folder, not " +
                       std::to_string(scenes.size()) + (any_set ? " (from a set folder)" : ""));
    }

    // One scene folder: perceive it, whatever is there already.
    if (scenes.size() == 1 && !any_set) {
      const std::string out_path = args->out_path.empty()
                                       ? (fs::path(scenes[0]) / kPerceivedSceneFile).string()
                                       : args->out_path;
      CheckOutputPath(out_path, args->out_path.empty() ? "" : "--out");
      CheckOutputPath((fs::path(out_path).parent_path() / kPerceptionReportFile).string());
      const PerceivedFolder folder = PerceiveAndWrite(scenes[0], options, match_options, out_path);
      std::cout << SummaryLine(folder, options.segmentation, out_path) << "\n";
      PrintWarnings(scenes[0], folder);
      return 0;
    }
    return PerceiveMany(scenes, any_set, *args, options, match_options, layers);
  };
}

}  // namespace supportbench::cli
