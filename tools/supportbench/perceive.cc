// `supportbench perceive`: a generated scene folder's depth images back to primitive shapes.
#include "perception/perceive.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "perception/matching.h"
#include "perception/report.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/command.h"

namespace supportbench::cli {
namespace {

namespace fs = std::filesystem;

struct PerceiveArgs {
  std::string scene_dir;
  std::string segmentation = "pcl";
  std::string out_path;
  double gate_mm = 50;
  int threads = 0;
};

std::function<int()> Setup(CLI::App& sub) {
  auto args = std::make_shared<PerceiveArgs>();
  sub.add_option("scene_dir", args->scene_dir,
                 "Scene folder from `supportbench generate --views K` (scene_camera.json, "
                 "depth/, label/)")
      ->required();
  sub.add_option("--segmentation", args->segmentation,
                 "pcl (LCCP on supervoxels) or oracle (the label images)")
      ->capture_default_str();
  sub.add_option("--out", args->out_path,
                 "Perceived scene file (default SCENE_DIR/perceived_scene.json); "
                 "perception_report.json is written beside it");
  sub.add_option("--gate-mm", args->gate_mm,
                 "Matching gate on centroid distance in mm (pairs whose centroids lie in each "
                 "other's shape match too)")
      ->capture_default_str();
  sub.add_option("--threads", args->threads,
                 "Worker threads for normals and fitting (0 = all cores; the output is the "
                 "same for any count)")
      ->capture_default_str();
  return [args]() {
    // Flags first: a bad flag is a usage error (exit 2) before any file is read.
    PerceptionOptions options;
    MatchOptions match_options;
    try {
      options.segmentation = ParseSegmentationMethod(args->segmentation);
      if (args->threads < 0 || args->threads > 1024) {
        throw std::invalid_argument(
            fmt::format("--threads {}: must be in [0, 1024]", args->threads));
      }
      options.threads = args->threads;
      options.Validate();
      if (!(args->gate_mm > 0)) {
        throw std::invalid_argument(fmt::format("--gate-mm must be > 0, got {}", args->gate_mm));
      }
      match_options.gate_m = args->gate_mm / 1000;
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    if (!fs::is_directory(args->scene_dir)) {
      throw InputError(args->scene_dir + ": not a scene folder (no such directory)");
    }
    const std::string out_path = args->out_path.empty()
                                     ? (fs::path(args->scene_dir) / "perceived_scene.json").string()
                                     : args->out_path;
    const PerceivedFolder folder =
        PerceiveAndWrite(args->scene_dir, options, match_options, out_path);
    const PerceptionResult& result = folder.result;
    const Scene& named = folder.named;
    const std::optional<MatchResult>& match = folder.match;

    // One summary line.
    const int perceived = static_cast<int>(named.objects.size()) - 1;
    if (match) {
      const MatchSummary s = SummarizeMatch(*match);
      std::cout << fmt::format(
          "{}: {} segmentation, {} objects perceived, {}/{} true objects matched ({:.0f} %), "
          "mean centre error {:.1f} mm, extent error {:.1f} mm, {:.2f} s -> {}\n",
          named.name, SegmentationMethodName(options.segmentation), perceived, s.matched,
          s.true_objects, 100 * s.matched_fraction, s.mean_centre_mm, s.mean_extent_mm,
          result.seconds, out_path);
    } else {
      std::cout << fmt::format(
          "{}: {} segmentation, {} objects perceived (no scene.json to "
          "match), {:.2f} s -> {}\n",
          named.name, SegmentationMethodName(options.segmentation), perceived, result.seconds,
          out_path);
    }
    return 0;
  };
}

const bool kRegistered = RegisterCommand(
    {"perceive",
     "Fit primitive shapes to a scene folder's depth images; match them to the true scene "
     "(paper §III)",
     45, Setup});

}  // namespace
}  // namespace supportbench::cli
