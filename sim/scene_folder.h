// One scene folder of a generated set, written exactly as `supportbench generate` writes it:
//   groundtruth.json (direct), groundtruth_reduced.json, groundtruth_closure.json,
//   groundtruth_details.json, stats.json (sim/scene_stats.h), the rendered views if asked (depth/ label/ rgb/,
//   scene_camera.json, cloud.pcd; the sensor model seeded by the scene's seed), and
//   scene.json last, so that its presence marks the folder complete (resume).
#pragma once

#include <string>

#include "sim/pile.h"
#include "sim/render/outputs.h"

namespace supportbench {

// Every file is written atomically. `render` null (or with no views) renders nothing.
void WriteSceneFolder(const GeneratedPile& pile, const GroundTruthOptions& gt_options,
                      const RenderOptions* render, const std::string& scene_dir);

}  // namespace supportbench
