#include "bench/scene_folder.h"

#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "sim/groundtruth.h"
#include "sim/scene_stats.h"

namespace supportbench {

void WriteSceneFolder(const GeneratedPile& pile, const GroundTruthOptions& gt_options,
                      const ViewWriter& write_views, const std::string& scene_dir) {
  WriteSceneFolder(pile, gt_options, Ensemble{}, write_views, scene_dir);
}

void WriteSceneFolder(const GeneratedPile& pile, const GroundTruthOptions& gt_options,
                      const Ensemble& ensemble, const ViewWriter& write_views,
                      const std::string& scene_dir) {
  const auto path = [&](const char* file) { return scene_dir + "/" + file; };
  // Ground truth in all modes, and the details behind it.
  const GroundTruth& gt = pile.gt;
  WriteFileAtomic(path(kGroundTruthDirectFile),
                  GroundTruthGraphJson(gt, GtMode::kDirect, ensemble));
  WriteFileAtomic(path(kGroundTruthReducedFile),
                  GroundTruthGraphJson(gt, GtMode::kReduced, ensemble));
  WriteFileAtomic(path(kGroundTruthClosureFile),
                  GroundTruthGraphJson(gt, GtMode::kClosure, ensemble));
  WriteFileAtomic(path(kGroundTruthDetailsFile), GroundTruthDetailsJson(gt, gt_options, ensemble));
  WriteFileAtomic(path(kSceneStatsFile), SceneStatsJson(GeneratedSceneStats(pile)));
  // Rendered views, when asked for.
  if (write_views) write_views(pile.scene, scene_dir);
  // The scene last: its presence marks the folder complete.
  WriteFileAtomic(path(kSceneFile), SceneToJson(pile.scene));
}

}  // namespace supportbench
