// The bench pieces that render (OSMesa) or perceive (PCL): rendered views of generated scene
// folders, perception of them with the defaults, the built-in default set, and pictures made
// by rendering. They form the target supportbench::bench_views, apart from supportbench::bench,
// so that a program that only scores, extracts or simulates never loads GL or PCL (the
// `supportbench` command runs the commands that need them in its full binary: see
// tools/supportbench/command.h).
#pragma once

#include <optional>
#include <string>

#include "bench/dataset.h"
#include "bench/draw.h"
#include "bench/scene_figures.h"
#include "bench/scene_folder.h"
#include "sim/ensemble.h"
#include "sim/pile.h"
#include "sim/render/outputs.h"

namespace supportbench {

// Renders `options` (validated here: std::invalid_argument names the field) into a scene
// folder, with the sensor model seeded by each scene's own seed. No views: an empty writer.
ViewWriter RenderedViewWriter(RenderOptions options);

// Writes the files of one generated scene exactly as `supportbench generate` does
// (WriteSceneFolder, the ground truth's confidences from a removal ensemble of
// `ensemble_members`, 0 for none, plus one member per engine of `other_engines`, as
// `generate --gt-engines`), with `render` the views of `generate --views 3 --noise on`.
void WriteGeneratedScene(const GeneratedPile& pile, const PileOptions& options,
                         const std::string& scene_dir, bool render = false,
                         int ensemble_members = kDefaultEnsembleMembers,
                         const std::vector<RemovalEngine>& other_engines = {});

// What `supportbench perceive SCENE_DIR` does with its defaults (PCL segmentation, 50 mm
// gate): perceive from depth and cameras, match to scene.json, write perceived_scene.json and
// perception_report.json. One scene at a time, so perception's thread safety is never assumed.
void PerceiveWithDefaults(const std::string& scene_dir);

// Returns the default set folder (bench/dataset.h), generating it first, rendered and
// perceived, if FindDefaultSet finds no usable cache (uncommitted edits are not detected:
// delete the folder to force regeneration). Generation goes to a marked temporary folder
// (kOwnedFolderMarker) renamed into place, so concurrent or killed runs never leave a half
// set; temporaries of killed runs on this machine are removed on the next call. The folder is
// replaced only if it is absent or carries the marker: a file or a folder this program did not
// create there is an InputError naming SUPPORTBENCH_DEFAULT_SET (when set) and the path, before
// any work, and is left untouched. A symlink there is followed (the set goes behind it).
// A scene whose perception fails stays usable for oracle input (a warning on stderr).
// Progress on stderr when `progress`.
std::string EnsureDefaultSet(const RunInfo& info, int threads, bool progress,
                             const DefaultSetSpec& spec = {});

// Colour render of view `view` of the default rig with each object's id drawn at the
// centre of its visible pixels; empty if the rig has no views.
std::optional<RgbImage> RenderIdsImage(const Scene& scene, int view = 0);

// View `view` of the default rig rendered noise-free (colour, depth in mm, labels), for
// figures of a scene folder that has no recorded views (ReadSceneView gave none); empty if the
// rig has no views.
std::optional<SceneView> RenderSceneView(const Scene& scene, int view = 0);

// The scene's view for figures: the folder's recorded view 0 if it has views, else rendered.
std::optional<SceneView> SceneViewOf(const std::string& scene_dir, const Scene& scene);

// The registered point cloud SCENE_DIR/cloud.pcd seen from view 0 of scene_camera.json, one
// pixel per point coloured by label as the renderer colours `scene` (nearest wins). Empty if
// the files are absent.
std::optional<RgbImage> PointCloudImage(const std::string& scene_dir, const Scene& scene);

}  // namespace supportbench
