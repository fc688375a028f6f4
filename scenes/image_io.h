// Per-scene image, camera and cloud files, in the conventions of BOP and PCL (written by the
// renderer, read by perception):
//   DIR/depth/000000.png   16-bit gray, millimetres (times depth_scale), 0 = no reading
//   DIR/label/000000.png   16-bit gray, object index + 1, 0 = background
//   DIR/rgb/000000.png     8-bit RGB, Lambert-shaded, one colour per object
//   DIR/scene_camera.json  {"0": {"cam_K": [9, row-major], "cam_R_w2c": [9, row-major],
//                          "cam_t_w2c": [3, mm], "depth_scale": 1.0, "width", "height"}, ...}
//                          with p_C[mm] = cam_R_w2c p_W[mm] + cam_t_w2c, OpenCV camera frame
//   DIR/cloud.pcd          PCD v0.7 binary, fields x y z (float, m, world frame) label
//                          (uint32, as in the label images): all views back-projected from
//                          the depth PNGs and registered in the world frame
// Writers give bytes for atomic writes; readers validate and throw InputError naming the file,
// view, field and value.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "scenes/camera.h"
#include "scenes/folder_layout.h"

namespace supportbench {

// A 16-bit single-channel image, row-major, row 0 at the top.
struct Image16 {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> pixels;
  std::uint16_t at(int u, int v) const { return pixels[static_cast<std::size_t>(v) * width + u]; }
};

// One view as recorded in scene_camera.json.
struct RecordedCamera {
  CameraView view;           // intrinsics.min/max_depth_m are not recorded: defaults on reading
  double depth_scale = 1.0;  // depth PNG value * depth_scale = millimetres
};

// A world-frame point with its instance label.
struct LabeledPoint {
  Eigen::Vector3f p_W;
  std::uint32_t label = 0;
};

// The recorded views of a scene folder, validated against each other.
struct RenderedViews {
  std::vector<RecordedCamera> cameras;
  std::vector<Image16> depth_mm;  // per view
  std::vector<Image16> label;     // per view; empty if read without labels
};

// PNG encoding to memory (libpng). Throws std::runtime_error on encoder failure.
std::string EncodePng16(const Image16& image);
std::string EncodePngRgb8(int width, int height, const std::vector<std::uint8_t>& rgb);
// 8-bit single-channel (BOP's mask/ and mask_visib/ images: 255 inside, 0 outside).
std::string EncodePngGray8(int width, int height, const std::vector<std::uint8_t>& gray);
// Reads a 16-bit single-channel PNG; `what` ("depth", "label") appears in errors.
// Throws InputError for a missing/unreadable file, a non-PNG, or another bit depth/format.
Image16 ReadPng16(const std::string& path, const std::string& what);
// The same for the bytes of a PNG file; `path` only names it in errors.
Image16 DecodePng16Image(const std::string& data, const std::string& path, const std::string& what);
// Largest width or height of an image read (the cameras' limit, CameraIntrinsics::Validate).
inline constexpr int kMaxImageSide = 16384;
Image16 ReadDepthPng(const std::string& path);
Image16 ReadLabelPng(const std::string& path);

// scene_camera.json text (sorted keys) and its reader.
std::string CameraJson(const std::vector<RecordedCamera>& cameras);
std::vector<RecordedCamera> ParseCameraJson(const std::string& json_text,
                                            const std::string& source);
std::vector<RecordedCamera> ReadCameraJson(const std::string& path);

// Reads scene_camera.json and every view's depth (and label) PNG of a scene folder;
// throws InputError if a file is missing or an image's size disagrees with the JSON.
RenderedViews ReadRenderedViews(const std::string& scene_dir, bool with_labels = true);

// Back-projects the valid pixels (depth > 0) of one view to the world frame; labels from
// `label` if given (same size), else 0.
std::vector<LabeledPoint> BackProjectView(const RecordedCamera& camera, const Image16& depth,
                                          const Image16* label = nullptr);

// PCD v0.7 binary text of a world-frame labelled cloud, and a reader for that layout.
std::string EncodePcd(const std::vector<LabeledPoint>& points);
std::vector<LabeledPoint> ReadCloudPcd(const std::string& path);
// The same for the bytes of a PCD file; `path` only names it in errors.
std::vector<LabeledPoint> ParseCloudPcd(const std::string& data, const std::string& path);

}  // namespace supportbench
