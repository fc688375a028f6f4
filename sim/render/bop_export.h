// Export of a scene set (SET/scenes/NNNNNN/ with rendered views) as a BOP dataset, in the
// BOP-scenewise format of the BOP toolkit (docs/bop_datasets_format.md; this project's
// summary: docs/export.md):
//   OUT/camera.json                      the set's one camera (cx, cy, depth_scale, fx, fy,
//                                        height, width)
//   OUT/models/obj_OBJID.ply             one model per distinct primitive (type and exact
//                                        dimensions), ASCII PLY, mm, with vertex normals
//   OUT/models/models_info.json          per obj_id: diameter, min_x/y/z, size_x/y/z (mm)
//   OUT/SPLIT/SCENEID/scene_camera.json  per image: cam_K, cam_R_w2c, cam_t_w2c (mm), depth_scale
//   OUT/SPLIT/SCENEID/scene_gt.json      per image: [{obj_id, cam_R_m2c, cam_t_m2c (mm)}]
//   OUT/SPLIT/SCENEID/scene_gt_info.json per image: [{bbox_obj, bbox_visib, px_count_all,
//                                        px_count_valid, px_count_visib, visib_fract}]
//   OUT/SPLIT/SCENEID/{rgb,depth}/IMID.png            the set's images, byte for byte
//   OUT/SPLIT/SCENEID/{mask,mask_visib}/IMID_GTID.png 8-bit, 255 on the silhouette
// Ids: SCENEID is the scene folder's number, IMID the view index (both from 0), GTID the
// annotation's index in scene_gt's list for that image (from 0), OBJID from 1 in order of
// first appearance. Annotated: every dynamic object in every image (static objects, the
// table, are background). scene_gt_info and the masks follow the toolkit's calc_gt_info.py
// and calc_gt_masks.py: the model rendered alone in the ground-truth pose (on a 3x canvas
// when it is cut by the image border, for px_count_all and bbox_obj), visible where its
// distance from the camera is at most visib_delta_mm behind the depth image's, or where the
// depth image has no reading ("bop19" mode).
#pragma once

#include <functional>
#include <string>

namespace supportbench {

struct BopExportOptions {
  std::string split = "test";  // the split folder: train, val or test, optionally _TYPE
  double visib_delta_mm = 15;  // the toolkit's tolerance of the visibility test
  // Throws std::invalid_argument naming the field and value if not usable.
  void Validate() const;
};

struct BopExportSummary {
  int scenes = 0;
  int images = 0;
  int annotations = 0;  // object instances over all images
  int models = 0;
};

// Writes the BOP dataset of the set at set_dir into out_dir. out_dir must be absent, an
// empty folder or an earlier export (it carries kOwnedFolderMarker); its parent must exist.
// Everything is written into a private temporary folder beside out_dir, which then replaces
// it in one rename. Throws InputError naming file, field and value for a set that cannot be
// exported (no scenes, a scene without views, cameras that disagree), OutputError for an
// unusable out_dir. `progress(done, total)` is called after each scene if given. Uses the
// process-wide renderer (holds SharedRendererMutex()).
BopExportSummary ExportBopDataset(const std::string& set_dir, const std::string& out_dir,
                                  const BopExportOptions& options,
                                  const std::function<void(int, int)>& progress = {});

}  // namespace supportbench
