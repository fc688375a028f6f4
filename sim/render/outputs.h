// Rendering a scene folder: depth, label and colour images per view, scene_camera.json and
// cloud.pcd (formats and readers: scenes/image_io.h), through the OSMesa renderer and the
// depth sensor model.
#pragma once

#include <string>

#include "core/geometry.h"
#include "scenes/camera.h"
#include "scenes/image_io.h"
#include "sim/render/sensor.h"

namespace supportbench {

// What WriteRenderedViews renders: camera, rig (rig.num_views = 0: nothing), sensor.
struct RenderOptions {
  CameraIntrinsics intrinsics;
  ViewRig rig;
  SensorOptions sensor;
  bool write_rgb = true;
  bool write_cloud = true;
  // Throws std::invalid_argument naming the field and value if not usable.
  void Validate() const;
};

// The rendering of a generated set (`generate --views K --noise on|off`, and the default
// set with 3 views and noise): the default rig fitted to each pile, the sensor model seeded
// per scene by the scene folder writer.
RenderOptions GeneratedSetRenderOptions(int num_views, bool noise);

// Renders the scene from the default rig and writes every output above into scene_dir
// (creating folders; files of views >= K from an earlier run are removed). Reuses the
// process-wide GL context. Does nothing if options.rig.num_views == 0.
void WriteRenderedViews(const Scene& scene, const RenderOptions& options,
                        const std::string& scene_dir);

}  // namespace supportbench
