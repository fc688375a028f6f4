// One scene folder of a generated set, written exactly as `supportbench generate` writes it:
//   groundtruth.json (direct), groundtruth_reduced.json, groundtruth_closure.json,
//   groundtruth_details.json, stats.json (sim/scene_stats.h), the rendered views if a writer is
//   given (depth/ label/ rgb/, scene_camera.json, cloud.pcd: bench/views.h makes the OSMesa one),
//   and scene.json last, so that its presence marks the folder complete (resume).
#pragma once

#include <functional>
#include <string>

#include "sim/ensemble.h"
#include "sim/pile.h"

namespace supportbench {

// Writes the rendered views of `scene` into `scene_dir` (RenderedViewWriter in bench/views.h:
// the sensor model seeded by the scene's own seed). Empty: the folder has no views.
using ViewWriter = std::function<void(const Scene& scene, const std::string& scene_dir)>;

// Every file is written atomically. With a non-empty `ensemble` (sim/ensemble.h) the three
// graph files carry its confidences and the details its members and flips.
void WriteSceneFolder(const GeneratedPile& pile, const GroundTruthOptions& gt_options,
                      const Ensemble& ensemble, const ViewWriter& write_views,
                      const std::string& scene_dir);
// The same without an ensemble (the files of earlier versions).
void WriteSceneFolder(const GeneratedPile& pile, const GroundTruthOptions& gt_options,
                      const ViewWriter& write_views, const std::string& scene_dir);

}  // namespace supportbench
