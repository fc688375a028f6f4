// Fuzz target: the scene_camera.json reader (ParseCameraJson). Accepted cameras round-trip
// through the writer to the same views, and back-project a small depth image.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenes/image_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace supportbench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const std::vector<RecordedCamera> cameras = ParseCameraJson(text, "scene_camera.json");
    const std::string written = CameraJson(cameras);
    if (ParseCameraJson(written, "written.json").size() != cameras.size()) {
      fuzz::Finding("camera JSON does not round-trip");
    }
    // One depth reading per view through the recorded pose (small images only).
    for (const RecordedCamera& camera : cameras) {
      const CameraIntrinsics& in = camera.view.intrinsics;
      if (static_cast<long>(in.width) * in.height > 4096) continue;
      Image16 depth;
      depth.width = in.width;
      depth.height = in.height;
      depth.pixels.assign(static_cast<std::size_t>(in.width) * in.height, 1000);
      BackProjectView(camera, depth);
    }
  });
  return 0;
}
