#include "bench/scene_folder.h"

#include "scenes/scene_io.h"
#include "sim/groundtruth.h"
#include "sim/scene_stats.h"

namespace supportbench {

void WriteSceneFolder(const GeneratedPile& pile, const GroundTruthOptions& gt_options,
                      const ViewWriter& write_views, const std::string& scene_dir) {
  // Ground truth in all modes, and the details behind it.
  WriteFileAtomic(scene_dir + "/groundtruth.json", GroundTruthGraphJson(pile.gt, GtMode::kDirect));
  WriteFileAtomic(scene_dir + "/groundtruth_reduced.json",
                  GroundTruthGraphJson(pile.gt, GtMode::kReduced));
  WriteFileAtomic(scene_dir + "/groundtruth_closure.json",
                  GroundTruthGraphJson(pile.gt, GtMode::kClosure));
  WriteFileAtomic(scene_dir + "/groundtruth_details.json",
                  GroundTruthDetailsJson(pile.gt, gt_options));
  WriteFileAtomic(scene_dir + "/stats.json", SceneStatsJson(GeneratedSceneStats(pile)));
  // Rendered views, when asked for.
  if (write_views) write_views(pile.scene, scene_dir);
  // The scene last: its presence marks the folder complete.
  WriteFileAtomic(scene_dir + "/scene.json", SceneToJson(pile.scene));
}

}  // namespace supportbench
