#include "sim/render/outputs.h"

#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "sim/render/renderer.h"

namespace supportbench {

namespace fs = std::filesystem;

namespace {

// Removes view files numbered >= num_views left by an earlier run with more views.
void RemoveStaleViews(const fs::path& folder, int num_views) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() != 10 || name.substr(6) != ".png") continue;
    if (name.find_first_not_of("0123456789") != 6) continue;
    // Only regular files: anything else with such a name is not a view this program wrote.
    if (std::stoi(name.substr(0, 6)) >= num_views &&
        entry.symlink_status(ec).type() == fs::file_type::regular) {
      fs::remove(entry.path(), ec);
    }
  }
}

}  // namespace

RenderOptions GeneratedSetRenderOptions(int num_views, bool noise) {
  RenderOptions options;
  options.rig = GeneratedSetRig(num_views);
  options.sensor.noise = noise;
  options.Validate();
  return options;
}

void RenderOptions::Validate() const {
  intrinsics.Validate();
  rig.Validate();
  sensor.Validate();
}

void WriteRenderedViews(const Scene& scene, const RenderOptions& options,
                        const std::string& scene_dir) {
  options.Validate();
  const int K = options.rig.num_views;
  if (K == 0) return;
  const fs::path dir(scene_dir);
  const std::vector<CameraView> views = DefaultViews(scene, options.rig, options.intrinsics);

  // One GL context for the process; the scene is uploaded once for all views.
  std::lock_guard<std::mutex> lock(SharedRendererMutex());
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);

  std::vector<RecordedCamera> cameras;
  std::vector<LabeledPoint> cloud;
  RenderedImages images;  // buffers reused across views
  for (int k = 0; k < K; ++k) {
    // Render, then the sensor model on the clean depth.
    renderer.Render(views[k], kRenderAll, &images);
    const std::vector<float> depth_m =
        ApplySensorModel(images, options.intrinsics, options.sensor, k);
    // Millimetre images: depth rounded to 1 mm, labels as rendered.
    Image16 depth{images.width, images.height, {}};
    depth.pixels.resize(depth_m.size());
    for (std::size_t i = 0; i < depth_m.size(); ++i) {
      const double mm = std::round(1000.0 * depth_m[i]);
      depth.pixels[i] = static_cast<std::uint16_t>(std::min(65535.0, std::max(0.0, mm)));
    }
    const Image16 label{images.width, images.height, images.label};
    const std::string name = ViewFileName(k);
    WriteFileAtomic((dir / kDepthDir / name).string(), EncodePng16(depth));
    WriteFileAtomic((dir / kLabelDir / name).string(), EncodePng16(label));
    if (options.write_rgb) {
      WriteFileAtomic((dir / kRgbDir / name).string(),
                      EncodePngRgb8(images.width, images.height, images.rgb));
    }
    // The cloud from exactly what the depth PNG holds.
    RecordedCamera camera{views[k], 1.0};
    if (options.write_cloud) {
      const std::vector<LabeledPoint> points = BackProjectView(camera, depth, &label);
      cloud.insert(cloud.end(), points.begin(), points.end());
    }
    cameras.push_back(camera);
  }
  // Camera JSON and cloud after the images; stale views of an earlier run removed.
  WriteFileAtomic((dir / kCameraFile).string(), CameraJson(cameras));
  if (options.write_cloud) WriteFileAtomic((dir / kCloudFile).string(), EncodePcd(cloud));
  RemoveStaleViews(dir / kDepthDir, K);
  RemoveStaleViews(dir / kLabelDir, K);
  RemoveStaleViews(dir / kRgbDir, options.write_rgb ? K : 0);
}

}  // namespace supportbench
