// Offscreen OSMesa renderer (GL 4.5 core, llvmpipe): metric depth, instance labels and
// Lambert-shaded colour of a scene's primitives seen through a CameraView.
//
// Depth is written by the fragment shader as a float (p_C.z, perspective-correctly
// interpolated), so it is exact up to float rounding (~1e-7 m at 1 m), not a depth-buffer
// value. Labels: object i of the scene -> i + 1 (static objects too), 0 = background.
// One GL context lives as long as the Renderer; reuse it across frames and scenes.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "core/geometry.h"
#include "scenes/camera.h"
#include "scenes/mesh.h"

namespace supportbench {

// Which images a render produces.
enum RenderChannel : unsigned {
  kRenderDepth = 1u << 0,  // depth_m and cos_incidence
  kRenderLabel = 1u << 1,
  kRenderColor = 1u << 2,
  kRenderAll = kRenderDepth | kRenderLabel | kRenderColor,
};

// The images of one view, row-major, row 0 at the top (v = 0), width * height entries each
// (rgb: 3 bytes per pixel). Channels not requested are left empty.
struct RenderedImages {
  int width = 0;
  int height = 0;
  std::vector<float> depth_m;        // p_C.z of the nearest surface, 0 = background
  std::vector<float> cos_incidence;  // |cos| of the angle between normal and view ray
  std::vector<std::uint16_t> label;  // object index + 1, 0 = background
  std::vector<std::uint8_t> rgb;     // 8-bit RGB, shaded
};

// Tessellation of round shapes: kRoundSegments and kSphereRings (scenes/mesh.h).

// Colour of object i (8-bit RGB): distinct hues by the golden ratio; static objects grey.
Eigen::Vector3d ObjectColor(int index, bool is_static);

class Renderer {
 public:
  // Creates the OSMesa GL 4.5 core context. Throws std::runtime_error if that fails.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Tessellates and uploads the scene (once per scene; frames then only change the camera).
  // Throws std::invalid_argument if the scene has more than 65535 objects.
  void SetScene(const Scene& scene);

  // Renders the uploaded scene from `view`. Throws std::invalid_argument for bad intrinsics.
  RenderedImages Render(const CameraView& view, unsigned channels = kRenderAll);
  // Same, into caller-owned images whose buffers are reused (no allocation per frame).
  void Render(const CameraView& view, unsigned channels, RenderedImages* out);

  // Fast path: depth only, into a caller-owned buffer (resized to width * height).
  void RenderDepth(const CameraView& view, std::vector<float>* depth_m);

  // Triangles uploaded by the last SetScene.
  std::size_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A process-wide renderer, created on first use, so that one GL context serves every scene.
// Not for concurrent use: every user holds SharedRendererMutex() while it sets a scene and
// renders.
Renderer& SharedRenderer();
std::mutex& SharedRendererMutex();

}  // namespace supportbench
