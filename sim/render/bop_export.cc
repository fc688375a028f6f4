#include "sim/render/bop_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <variant>
#include <vector>

#include "core/overloaded.h"
#include "scenes/export.h"
#include "scenes/folder_layout.h"
#include "scenes/image_io.h"
#include "scenes/mesh.h"
#include "scenes/scene_io.h"
#include "sim/render/renderer.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// "000042" for ids in file names.
std::string Id6(long long id) { return SceneFolderName(id); }

// ---- Models: one per distinct primitive ----

// The exact identity of a primitive: its type and dimensions as hexadecimal floats.
std::string ShapeKey(const Shape& shape) {
  char text[160];
  std::visit(
      Overloaded{
          [&](const Box& b) {
            std::snprintf(text, sizeof(text), "box %a %a %a", b.size.x(), b.size.y(), b.size.z());
          },
          [&](const Cylinder& c) {
            std::snprintf(text, sizeof(text), "cylinder %a %a", c.radius, c.height);
          },
          [&](const Sphere& s) { std::snprintf(text, sizeof(text), "sphere %a", s.radius); }},
      shape);
  return text;
}

// The models of one export, obj_id from 1 in order of first appearance.
class ModelTable {
 public:
  int IdOf(const Shape& shape) {
    const auto [it, added] = ids_.emplace(ShapeKey(shape), static_cast<int>(shapes_.size()) + 1);
    if (added) shapes_.push_back(shape);
    return it->second;
  }
  const std::vector<Shape>& shapes() const { return shapes_; }  // shapes()[obj_id - 1]

 private:
  std::map<std::string, int> ids_;
  std::vector<Shape> shapes_;
};

// models_info.json's entry of a mesh in mm: the largest vertex distance and the bounding box.
json ModelInfo(const TriangleMesh& mesh_B) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3d& p : mesh_B.p_B) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double diameter_sq = 0;
  for (std::size_t i = 0; i < mesh_B.p_B.size(); ++i) {
    for (std::size_t j = i + 1; j < mesh_B.p_B.size(); ++j) {
      diameter_sq = std::max(diameter_sq, (mesh_B.p_B[i] - mesh_B.p_B[j]).squaredNorm());
    }
  }
  const Eigen::Vector3d lo_mm = 1000 * lo, size_mm = 1000 * (hi - lo);
  return {{"diameter", 1000 * std::sqrt(diameter_sq)},
          {"min_x", lo_mm.x()},
          {"min_y", lo_mm.y()},
          {"min_z", lo_mm.z()},
          {"size_x", size_mm.x()},
          {"size_y", size_mm.y()},
          {"size_z", size_mm.z()}};
}

// OUT/models/: obj_OBJID.ply and models_info.json.
void WriteModels(const std::string& out, const ModelTable& models) {
  json info = json::object();
  for (std::size_t i = 0; i < models.shapes().size(); ++i) {
    const int obj_id = static_cast<int>(i) + 1;
    const TriangleMesh mesh = TessellateShape(models.shapes()[i]);
    WriteFileAtomic(out + "/models/obj_" + Id6(obj_id) + ".ply", MeshPly(mesh, 1000.0));
    info[std::to_string(obj_id)] = ModelInfo(mesh);
  }
  WriteFileAtomic(out + "/models/models_info.json", info.dump(2) + "\n");
}

// ---- One object instance in one image (calc_gt_info.py, calc_gt_masks.py) ----

struct InstanceInfo {
  json gt_info;
  std::vector<std::uint8_t> mask, mask_visib;  // 255 on the silhouette, image-sized
};

// calc_2d_bbox: [x, y, w, h] with w = max x - min x (not + 1), or [-1, -1, -1, -1].
struct PixelBox {
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
  void Add(int x, int y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  }
  json Json(bool defined) const {
    if (!defined || x0 > x1) return {-1, -1, -1, -1};
    return {x0, y0, x1 - x0, y1 - y0};
  }
};

// The distance from the camera centre of the point at depth z (any unit) seen at (u, v).
double DistanceFactor(const CameraIntrinsics& k, int u, int v) {
  const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
  return std::sqrt(x * x + y * y + 1);
}

// Silhouette pixel count and bounding box of the model on a canvas 3x the image, centred on
// it, as calc_gt_info renders it for objects cut by the border.
std::pair<long, PixelBox> LargeSilhouette(Renderer& renderer, const CameraView& view,
                                          std::vector<float>* depth_m) {
  CameraView large = view;
  const int W = view.intrinsics.width, H = view.intrinsics.height;
  large.intrinsics.width = 3 * W;
  large.intrinsics.height = 3 * H;
  large.intrinsics.cx += W;
  large.intrinsics.cy += H;
  renderer.RenderDepth(large, depth_m);
  long count = 0;
  PixelBox box;
  for (int v = 0; v < 3 * H; ++v) {
    for (int u = 0; u < 3 * W; ++u) {
      if ((*depth_m)[static_cast<std::size_t>(v) * 3 * W + u] > 0) ++count, box.Add(u - W, v - H);
    }
  }
  return {count, box};
}

// Renders the model (the renderer holds only it) in `view` and compares it with the image's
// depth (mm, 0 = no reading).
InstanceInfo AnalyseInstance(Renderer& renderer, const CameraView& view,
                             const std::vector<float>& image_depth_mm, double delta_mm,
                             std::vector<float>* depth_m) {
  const CameraIntrinsics& k = view.intrinsics;
  const int W = k.width, H = k.height;
  renderer.RenderDepth(view, depth_m);
  InstanceInfo out;
  out.mask.assign(static_cast<std::size_t>(W) * H, 0);
  out.mask_visib.assign(out.mask.size(), 0);
  long all = 0, valid = 0, visib = 0;
  bool touches_border = false;
  PixelBox box_all, box_visib;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const double model_mm = 1000.0 * (*depth_m)[i];
      if (!(model_mm > 0)) continue;
      ++all;
      box_all.Add(u, v);
      touches_border = touches_border || u == 0 || v == 0 || u == W - 1 || v == H - 1;
      out.mask[i] = 255;
      const double scene_mm = image_depth_mm[i];
      if (scene_mm > 0) ++valid;
      const double factor = DistanceFactor(k, u, v);
      if (scene_mm == 0 || model_mm * factor - scene_mm * factor <= delta_mm) {
        ++visib;
        box_visib.Add(u, v);
        out.mask_visib[i] = 255;
      }
    }
  }
  // An object cut by the border (or outside the image) is counted on the 3x canvas.
  if (touches_border || all == 0) std::tie(all, box_all) = LargeSilhouette(renderer, view, depth_m);
  out.gt_info = {{"bbox_obj", box_all.Json(visib > 0)},
                 {"bbox_visib", box_visib.Json(visib > 0)},
                 {"px_count_all", all},
                 {"px_count_valid", valid},
                 {"px_count_visib", visib},
                 {"visib_fract", all > 0 ? static_cast<double>(visib) / all : 0.0}};
  return out;
}

// ---- One scene ----

// Row-major 3x3 and a translation in mm, as scene_gt and scene_camera hold them.
json RowMajor(const Eigen::Matrix3d& R) {
  json out = json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.push_back(R(r, c));
  }
  return out;
}
json Millimetres(const Eigen::Vector3d& t_m) {
  return {1000 * t_m.x(), 1000 * t_m.y(), 1000 * t_m.z()};
}

// scene_camera.json with BOP's keys only.
json BopSceneCamera(const std::vector<RecordedCamera>& cameras) {
  json out = json::object();
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    const CameraIntrinsics& in = cameras[k].view.intrinsics;
    const Eigen::Isometry3d X_CW = cameras[k].view.X_CW();
    out[std::to_string(k)] = {{"cam_K", {in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0}},
                              {"cam_R_w2c", RowMajor(X_CW.linear())},
                              {"cam_t_w2c", Millimetres(X_CW.translation())},
                              {"depth_scale", cameras[k].depth_scale}};
  }
  return out;
}

// The image's depth in mm (PNG value times depth_scale), 0 = no reading.
std::vector<float> DepthMillimetres(const Image16& depth, double depth_scale) {
  std::vector<float> out(depth.pixels.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = static_cast<float>(depth.pixels[i] * depth_scale);
  }
  return out;
}

// What one scene contributes: its files under `scene_out`, its models in `models`.
struct SceneExport {
  int images = 0;
  int annotations = 0;
};

// Copies the set's rgb/ and depth/ images byte for byte (a depth PNG is decoded once to
// check it and to return it).
Image16 CopyViewImages(const std::string& scene_dir, const std::string& scene_out, int k) {
  const std::string name = ViewFileName(k);
  const std::string depth_bytes = ReadBinaryFile(scene_dir + "/" + kDepthDir + "/" + name);
  const Image16 depth =
      DecodePng16Image(depth_bytes, scene_dir + "/" + kDepthDir + "/" + name, "depth");
  WriteFileAtomic(scene_out + "/depth/" + name, depth_bytes);
  WriteFileAtomic(scene_out + "/rgb/" + name,
                  ReadBinaryFile(scene_dir + "/" + kRgbDir + "/" + name));
  return depth;
}

SceneExport ExportScene(const std::string& scene_dir, const std::string& scene_out,
                        const BopExportOptions& options, ModelTable* models) {
  const Scene scene = ReadSceneFile(scene_dir + "/" + kSceneFile);
  const std::string camera_path = scene_dir + "/" + kCameraFile;  // checked by the caller
  const std::vector<RecordedCamera> cameras = ReadCameraJson(camera_path);
  // The annotated objects: every dynamic one, in scene order (gt_id = position here).
  std::vector<const Object*> annotated;
  for (const Object& o : scene.objects) {
    if (!o.is_static) annotated.push_back(&o);
  }
  // Per view: the image's depth; per object and view: the instance (objects outside, views
  // inside, so each object is uploaded once).
  std::vector<std::vector<float>> depth_mm;
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    const Image16 depth = CopyViewImages(scene_dir, scene_out, static_cast<int>(k));
    const CameraIntrinsics& in = cameras[k].view.intrinsics;
    if (depth.width != in.width || depth.height != in.height) {
      throw InputError(scene_dir + "/" + kDepthDir + "/" + ViewFileName(static_cast<int>(k)) +
                       ": image is " + std::to_string(depth.width) + "x" +
                       std::to_string(depth.height) + " but " + camera_path + " view \"" +
                       std::to_string(k) + "\" says " + std::to_string(in.width) + "x" +
                       std::to_string(in.height));
    }
    depth_mm.push_back(DepthMillimetres(depth, cameras[k].depth_scale));
  }
  json gt = json::object(), gt_info = json::object();
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    gt[std::to_string(k)] = json::array();
    gt_info[std::to_string(k)] = json::array();
  }
  std::lock_guard<std::mutex> lock(SharedRendererMutex());
  Renderer& renderer = SharedRenderer();
  std::vector<float> buffer;
  for (std::size_t g = 0; g < annotated.size(); ++g) {
    const Object& object = *annotated[g];
    Scene alone;
    alone.objects = {object};
    renderer.SetScene(alone);
    const int obj_id = models->IdOf(object.shape);
    for (std::size_t k = 0; k < cameras.size(); ++k) {
      const CameraView& view = cameras[k].view;
      const Eigen::Isometry3d X_CB = view.X_CW() * object.X_WB();
      gt[std::to_string(k)].push_back({{"cam_R_m2c", RowMajor(X_CB.linear())},
                                       {"cam_t_m2c", Millimetres(X_CB.translation())},
                                       {"obj_id", obj_id}});
      InstanceInfo info =
          AnalyseInstance(renderer, view, depth_mm[k], options.visib_delta_mm, &buffer);
      gt_info[std::to_string(k)].push_back(std::move(info.gt_info));
      const std::string file =
          Id6(static_cast<long long>(k)) + "_" + Id6(static_cast<long long>(g)) + ".png";
      const CameraIntrinsics& in = view.intrinsics;
      WriteFileAtomic(scene_out + "/mask/" + file, EncodePngGray8(in.width, in.height, info.mask));
      WriteFileAtomic(scene_out + "/mask_visib/" + file,
                      EncodePngGray8(in.width, in.height, info.mask_visib));
    }
  }
  WriteFileAtomic(scene_out + "/scene_camera.json", BopSceneCamera(cameras).dump(2) + "\n");
  WriteFileAtomic(scene_out + "/scene_gt.json", gt.dump(2) + "\n");
  WriteFileAtomic(scene_out + "/scene_gt_info.json", gt_info.dump(2) + "\n");
  return {static_cast<int>(cameras.size()), static_cast<int>(cameras.size() * annotated.size())};
}

// ---- The set and the output folder ----

// The scene folders of a set (SET/scenes/NNNNNN holding scene.json), by index.
std::vector<std::pair<long long, std::string>> SceneFolders(const std::string& set_dir) {
  const std::string scenes = set_dir + "/" + kScenesDir;
  if (!InputIsFolder(scenes)) {
    throw InputError(set_dir + ": not a scene set: " + scenes + " is not a folder");
  }
  std::vector<std::pair<long long, std::string>> out;
  for (const auto& entry : fs::directory_iterator(scenes)) {
    const std::string name = entry.path().filename().string();
    if (name.size() != 6 || name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (!InputExists(entry.path().string() + "/" + kSceneFile)) continue;  // not complete
    out.emplace_back(std::stoll(name), entry.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) {
    throw InputError(scenes + ": holds no scene folder (NNNNNN/" + kSceneFile + ")");
  }
  return out;
}

// camera.json: the one camera of the set; InputError if the set's cameras differ.
json SetCamera(const std::vector<std::pair<long long, std::string>>& scenes) {
  std::optional<RecordedCamera> first;
  std::string first_path;
  for (const auto& [index, dir] : scenes) {
    const std::string path = dir + "/" + kCameraFile;
    for (const RecordedCamera& cam : ReadCameraJson(path)) {
      const CameraIntrinsics& a = cam.view.intrinsics;
      if (!first) first = cam, first_path = path;
      const CameraIntrinsics& b = first->view.intrinsics;
      if (a.fx != b.fx || a.fy != b.fy || a.cx != b.cx || a.cy != b.cy || a.width != b.width ||
          a.height != b.height || cam.depth_scale != first->depth_scale) {
        throw InputError(path + ": the camera differs from " + first_path +
                         "'s (camera.json holds one camera per dataset)");
      }
    }
  }
  const CameraIntrinsics& k = first->view.intrinsics;
  return {{"cx", k.cx},      {"cy", k.cy}, {"depth_scale", first->depth_scale},
          {"fx", k.fx},      {"fy", k.fy}, {"height", k.height},
          {"width", k.width}};
}

// OutputError unless `out` is absent, an empty folder or an earlier export (marked). A
// symbolic link is refused: the export replaces OUT whole, which would replace the link.
void CheckExportTarget(const std::string& out) {
  CheckOutputFolder(out, "OUT");
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(out, ec))) {
    throw OutputError("OUT " + out +
                      ": is a symbolic link; an export replaces its folder whole, so name the "
                      "folder itself (the link and what it points to are left as they are)");
  }
  if (fs::symlink_status(out, ec).type() != fs::file_type::directory) return;
  if (!fs::is_empty(out, ec) && !IsOwnedFolder(out)) {
    throw OutputError("OUT " + out +
                      ": is a non-empty folder that supportbench did not create (no " +
                      kOwnedFolderMarker + " file); it is left as it is");
  }
}

// Swaps the finished temporary folder into `out`: an empty folder or an earlier export there
// is moved aside first and removed after.
void MoveExportIntoPlace(const std::string& tmp, const std::string& out) {
  CheckExportTarget(out);  // again: the export took a while
  std::error_code ec;
  const std::string old = TemporaryPathFor(out + ".old");
  const bool had_old = fs::symlink_status(out, ec).type() == fs::file_type::directory;
  ec.clear();
  if (had_old) fs::rename(out, old, ec);
  if (!ec) fs::rename(tmp, out, ec);
  if (ec) {
    const std::string why = ec.message();
    if (had_old && !fs::exists(out)) fs::rename(old, out, ec);
    throw OutputError("OUT " + out + ": cannot move the export into place (" + why + ")");
  }
  if (had_old && (IsOwnedFolder(old) || fs::is_empty(old, ec))) fs::remove_all(old, ec);
}

}  // namespace

void BopExportOptions::Validate() const {
  const std::string base = split.substr(0, split.find('_'));
  const bool typed_ok = split.find('_') == std::string::npos ||
                        (split.size() > base.size() + 1 &&
                         split.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_",
                                                 base.size()) == std::string::npos);
  if ((base != "train" && base != "val" && base != "test") || !typed_ok) {
    throw std::invalid_argument(
        "split must be train, val or test, optionally with _TYPE "
        "(lower-case letters and digits), got \"" +
        Excerpt(split) + "\"");
  }
  if (!(visib_delta_mm > 0 && visib_delta_mm < 1e4)) {
    throw std::invalid_argument("visib_delta_mm must be in (0, 10000) mm, got " +
                                std::to_string(visib_delta_mm));
  }
}

BopExportSummary ExportBopDataset(const std::string& set_dir, const std::string& out_dir,
                                  const BopExportOptions& options,
                                  const std::function<void(int, int)>& progress) {
  options.Validate();
  // Everything that can be refused is refused before anything is written.
  CheckExportTarget(out_dir);
  const auto scenes = SceneFolders(set_dir);
  for (const auto& [index, dir] : scenes) {
    if (!InputExists(dir + "/" + kCameraFile)) {
      throw InputError(dir + "/" + kCameraFile +
                       ": missing: the scene has no rendered views (generate the set with "
                       "--views K, K >= 1)");
    }
  }
  const json camera = SetCamera(scenes);
  // Build in a private marked folder beside out_dir.
  RemoveDeadTemporaries(out_dir);
  RemoveDeadTemporaries(out_dir + ".old");
  const std::string tmp = TemporaryPathFor(out_dir);
  std::error_code ec;
  if (IsOwnedFolder(tmp)) fs::remove_all(tmp, ec);
  CreateOutputFolder(tmp);
  MarkFolderOwned(tmp, "a BOP dataset exported by supportbench export --format bop");
  BopExportSummary summary;
  try {
    ModelTable models;
    for (const auto& [index, dir] : scenes) {
      const SceneExport s =
          ExportScene(dir, tmp + "/" + options.split + "/" + Id6(index), options, &models);
      ++summary.scenes;
      summary.images += s.images;
      summary.annotations += s.annotations;
      if (progress) progress(summary.scenes, static_cast<int>(scenes.size()));
    }
    WriteModels(tmp, models);
    summary.models = static_cast<int>(models.shapes().size());
    WriteFileAtomic(tmp + "/camera.json", camera.dump(2) + "\n");
    MoveExportIntoPlace(tmp, out_dir);
  } catch (...) {
    fs::remove_all(tmp, ec);  // ours: created and marked above
    throw;
  }
  return summary;
}

}  // namespace supportbench
