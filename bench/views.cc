// Rendered views, perception with the defaults, the default set and rendered pictures.
#include "bench/views.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <set>

#include "bench/progress.h"
#include "perception/matching.h"
#include "perception/perceive.h"
#include "perception/report.h"
#include "scenes/camera.h"
#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "sim/render/renderer.h"

namespace supportbench {

namespace fs = std::filesystem;

ViewWriter RenderedViewWriter(RenderOptions options) {
  options.Validate();
  if (options.rig.num_views == 0) return {};
  return [options](const Scene& scene, const std::string& scene_dir) {
    RenderOptions seeded = options;
    seeded.sensor.seed = scene.seed.value_or(0);
    WriteRenderedViews(scene, seeded, scene_dir);
  };
}

void WriteGeneratedScene(const GeneratedPile& pile, const PileOptions& options,
                         const std::string& scene_dir, bool render, int ensemble_members,
                         const std::vector<RemovalEngine>& other_engines) {
  // Exactly generate's files, with generate's default views (3, noise on).
  EnsembleOptions ensemble;
  ensemble.members = ensemble_members;
  ensemble.other_engines = other_engines;
  WriteSceneFolder(pile, options.gt, ComputeEnsemble(pile.scene, pile.gt, options.gt, ensemble),
                   render ? RenderedViewWriter(GeneratedSetRenderOptions(3, true)) : ViewWriter{},
                   scene_dir);
}

void PerceiveWithDefaults(const std::string& scene_dir) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  PerceiveAndWrite(scene_dir, PerceptionOptions{}, MatchOptions{});
}

namespace {

// The default set's scenes into `tmp`, rendered and perceived, in parallel; a scene that
// fails removes `tmp` and rethrows. A perception failure leaves the scene usable for oracle
// input (a warning).
void GenerateDefaultScenes(const DefaultSetSpec& spec, const PileOptions& options,
                           const std::string& tmp, int threads, bool progress) {
  std::error_code ec;
  ProgressOptions shown;
  shown.quiet = !progress;
  Progress bar("default set", spec.count, shown);
  std::vector<std::exception_ptr> errors(spec.count);
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(0, spec.count, [&](int i) {
      try {
        const std::string scene_dir = SceneFolderPath(tmp, i);
        const GeneratedPile pile = GeneratePile(spec.seed + static_cast<std::uint64_t>(i), options);
        WriteGeneratedScene(pile, options, scene_dir, /*render=*/true);
        try {
          PerceiveWithDefaults(scene_dir);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "\nsupportbench: warning: perception failed on %s: %s\n",
                       scene_dir.c_str(), e.what());
        }
        if (progress) bar.Tick();
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  });
  for (const auto& e : errors) {
    if (e) {
      fs::remove_all(tmp, ec);
      std::rethrow_exception(e);
    }
  }
}

// The default set's manifest, holding its key.
nlohmann::json DefaultSetManifest(const RunInfo& info, const DefaultSetSpec& spec,
                                  const nlohmann::json& key) {
  nlohmann::json manifest = BaseManifest(info);
  manifest["command"] = "default-set";
  manifest["arguments"] = {{"count", spec.count},
                           {"seed", spec.seed},
                           {"family", FamilyChoiceName(spec.family)},
                           {"objects", key["objects"]}};
  manifest["seed"] = spec.seed;
  manifest["count"] = spec.count;
  manifest["equivalent_command"] = "supportbench generate --count " + std::to_string(spec.count) +
                                   " --seed " + std::to_string(spec.seed) + " --family " +
                                   FamilyChoiceName(spec.family) + " --objects " +
                                   key["objects"].get<std::string>() + " --out DIR";
  manifest["scene_seed"] = "seed + index";
  manifest["parameters"] = key["parameters"];
  manifest["default_set_key"] = key;
  return manifest;
}

// The default set's folder as messages name it: the variable that chose it, if one did.
std::string ShownDefaultSetDir(const std::string& dir) {
  const char* env = std::getenv("SUPPORTBENCH_DEFAULT_SET");
  if (env != nullptr && *env != '\0') return "SUPPORTBENCH_DEFAULT_SET " + dir;
  return "the default set folder " + dir;
}

// The folder the set goes to: DefaultSetDir(), or where it points if it is a symlink (the
// link is kept; the set is replaced behind it). InputError if it cannot be followed.
std::string ResolvedDefaultSetDir() {
  const std::string dir = DefaultSetDir();
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (ec && st.type() != fs::file_type::not_found) {
    throw InputError(ShownDefaultSetDir(dir) + ": cannot be used (" + ec.message() + ")");
  }
  if (st.type() != fs::file_type::symlink) return dir;
  const fs::path target = fs::canonical(dir, ec);
  if (ec) {
    throw InputError(ShownDefaultSetDir(dir) + ": a symlink that cannot be followed (" +
                     ec.message() + ")");
  }
  return target.string();
}

// A default set written before sets carried kOwnedFolderMarker (until 2026-12-23): a real
// folder holding exactly manifest.json and scenes/, the manifest a default-set manifest.
// Anything added to it (a user's notes.txt) makes it no longer this program's to replace.
bool IsUnmarkedDefaultSet(const std::string& dir) {
  std::error_code ec;
  if (fs::symlink_status(dir, ec).type() != fs::file_type::directory) return false;
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.insert(e.path().filename());
  if (ec || names != std::set<std::string>{kManifestFile, kScenesDir}) return false;
  try {
    const nlohmann::json m = nlohmann::json::parse(ReadTextFile(dir + "/" + kManifestFile));
    return m.value("format", "") == "supportbench.manifest" &&
           m.value("command", "") == "default-set" && m.contains("default_set_key");
  } catch (const std::exception&) {
    return false;
  }
}

// Whether this program may replace or delete the set folder `dir`.
bool IsReplaceableSet(const std::string& dir) {
  return IsOwnedFolder(dir) || IsUnmarkedDefaultSet(dir);
}

// InputError unless `dir` is absent or a set this program made (marked with
// kOwnedFolderMarker, or an unmarked set of an earlier version, IsUnmarkedDefaultSet): a
// user's file or folder there is never renamed or deleted.
void CheckDefaultSetReplaceable(const std::string& dir, const std::string& shown) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (st.type() == fs::file_type::not_found) return;
  const std::string fix =
      "; it is left as it is: remove it yourself, or set SUPPORTBENCH_DEFAULT_SET to a new path";
  if (st.type() != fs::file_type::directory) {
    throw InputError(shown + ": exists and is not a folder" + fix);
  }
  if (!IsReplaceableSet(dir)) {
    throw InputError(shown + ": is a folder that supportbench did not create (it has no " +
                     kOwnedFolderMarker + " file)" + fix);
  }
}

// Swaps the finished `tmp` into `dir` (replacing a stale set this program made), unless
// another process put the same set there first: then theirs is used. The stale set is renamed
// to its own temporary (TemporaryPathFor(dir + ".old")) and removed.
void MoveIntoPlace(const std::string& tmp, const std::string& dir, const RunInfo& info,
                   const DefaultSetSpec& spec) {
  std::error_code ec;
  if (FindDefaultSet(info, spec)) {
    fs::remove_all(tmp, ec);  // another process finished first (tmp is ours)
    return;
  }
  try {
    CheckDefaultSetReplaceable(dir, ShownDefaultSetDir(dir));  // again: minutes have passed
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  const std::string old = TemporaryPathFor(dir + ".old");
  const bool had_old = fs::symlink_status(dir, ec).type() == fs::file_type::directory;
  if (had_old) fs::rename(dir, old, ec);
  fs::rename(tmp, dir, ec);
  if (ec) {
    // Lost a race with another process that put the same set in place: use theirs.
    const std::string why = ec.message();
    fs::remove_all(tmp, ec);
    if (!FindDefaultSet(info, spec)) {
      throw OutputError(ShownDefaultSetDir(dir) + ": cannot move the generated set into place (" +
                        why + ")");
    }
  }
  if (had_old && IsReplaceableSet(old)) fs::remove_all(old, ec);
}

// A private marked temporary folder for the set, beside `dir`, with its scenes/ folder.
std::string CreateTemporarySet(const std::string& dir) {
  const std::string tmp = TemporaryPathFor(dir);
  std::error_code ec;
  if (IsOwnedFolder(tmp)) fs::remove_all(tmp, ec);  // a dead process with our pid left it
  if (fs::symlink_status(tmp, ec).type() != fs::file_type::not_found) {
    throw OutputError(ShownDefaultSetDir(dir) + ": " + tmp +
                      " is in the way and was not made by supportbench; it is left as it is");
  }
  fs::create_directories(tmp + "/" + kScenesDir, ec);
  if (ec) {
    throw OutputError(ShownDefaultSetDir(dir) + ": cannot create the folder " + tmp + " (" +
                      ec.message() + ")");
  }
  MarkFolderOwned(tmp, "the default set of supportbench table");
  return tmp;
}

}  // namespace

std::string EnsureDefaultSet(const RunInfo& info, int threads, bool progress,
                             const DefaultSetSpec& spec) {
  // Leftovers of killed builds (this machine, dead pids, marked folders only) go first.
  const std::string dir = ResolvedDefaultSetDir();
  RemoveDeadTemporaries(dir);
  RemoveDeadTemporaries(dir + ".old");
  if (std::optional<std::string> cached = FindDefaultSet(info, spec)) return *cached;

  // Refuse before minutes of work if the path holds anything but a set this program made.
  const std::string shown = ShownDefaultSetDir(dir);
  CheckDefaultSetReplaceable(dir, shown);
  if (fs::path(dir).has_parent_path()) {
    std::error_code ec;
    fs::create_directories(fs::path(dir).parent_path(), ec);
    if (ec) throw OutputError(shown + ": cannot create its parent folder (" + ec.message() + ")");
  }
  PileOptions options = DefaultSetPileOptions(spec);
  options.gt.threads = threads;
  const nlohmann::json key = DefaultSetKey(info, spec);

  // Generate into a private temporary folder beside the cache.
  const auto start = std::chrono::steady_clock::now();
  std::fprintf(stderr, "supportbench: generating the default set (%d scenes) into %s ...\n",
               spec.count, dir.c_str());
  const std::string tmp = CreateTemporarySet(dir);
  GenerateDefaultScenes(spec, options, tmp, threads, progress);

  // Manifest with the key, then the folder into place.
  WriteFileAtomic(tmp + "/" + kManifestFile, DefaultSetManifest(info, spec, key).dump(2) + "\n");
  MoveIntoPlace(tmp, dir, info, spec);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "supportbench: default set ready in %.1f s (reused on later runs)\n",
               seconds);
  return DefaultSetDir();
}

std::optional<RgbImage> RenderIdsImage(const Scene& scene, int view) {
  // Render colour and labels with the process-wide context (one thread at a time).
  std::lock_guard<std::mutex> lock(SharedRendererMutex());
  const std::vector<CameraView> views = DefaultViews(scene, ViewRig{});
  if (views.empty()) return std::nullopt;
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  const RenderedImages images =
      renderer.Render(views[std::min<int>(view, views.size() - 1)], kRenderLabel | kRenderColor);
  RgbImage out{images.width, images.height, images.rgb};

  // Centre of each object's visible pixels; ids of dynamic objects drawn there.
  const std::size_t n = scene.objects.size();
  std::vector<double> su(n, 0), sv(n, 0), count(n, 0);
  for (int v = 0; v < images.height; ++v) {
    for (int u = 0; u < images.width; ++u) {
      const int label = images.label[static_cast<std::size_t>(v) * images.width + u];
      if (label == 0 || static_cast<std::size_t>(label) > n) continue;
      su[label - 1] += u;
      sv[label - 1] += v;
      count[label - 1] += 1;
    }
  }
  // Labels that would overlap an earlier one move down until they are clear.
  struct Box {
    int x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  for (std::size_t i = 0; i < n; ++i) {
    if (scene.objects[i].is_static || count[i] < 20) continue;
    const std::string& id = scene.objects[i].id;
    const int w = TextWidth(id, 1) + 1, h = 9;
    const int x = static_cast<int>(su[i] / count[i]) - w / 2;
    int y = static_cast<int>(sv[i] / count[i]) - h / 2;
    for (bool moved = true; moved;) {
      moved = false;
      for (const Box& b : placed) {
        if (x < b.x1 && b.x0 < x + w && y < b.y1 && b.y0 < y + h) {
          y = b.y1 + 1;
          moved = true;
        }
      }
    }
    placed.push_back({x, y, x + w, y + h});
    DrawText(&out, x, y, id, 1, Rgb{255, 255, 255}, Rgb{20, 20, 20});
  }
  return out;
}

std::optional<SceneView> RenderSceneView(const Scene& scene, int view) {
  std::lock_guard<std::mutex> lock(SharedRendererMutex());
  const std::vector<CameraView> views = DefaultViews(scene, ViewRig{});
  if (views.empty()) return std::nullopt;
  SceneView out;
  out.camera = views[std::min<std::size_t>(view, views.size() - 1)];
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  const RenderedImages images =
      renderer.Render(out.camera, kRenderDepth | kRenderLabel | kRenderColor);
  // Depth to whole millimetres (0 = background), as the depth PNGs hold it.
  out.depth_mm = {images.width, images.height, std::vector<std::uint16_t>(images.depth_m.size())};
  for (std::size_t k = 0; k < images.depth_m.size(); ++k) {
    out.depth_mm.pixels[k] =
        static_cast<std::uint16_t>(std::clamp(std::lround(images.depth_m[k] * 1000.0), 0L, 65535L));
  }
  out.label = {images.width, images.height, images.label};
  out.rgb_png = EncodePngRgb8(images.width, images.height, images.rgb);
  return out;
}

std::optional<SceneView> SceneViewOf(const std::string& scene_dir, const Scene& scene) {
  if (std::optional<SceneView> recorded = ReadSceneView(scene_dir)) return recorded;
  return RenderSceneView(scene);
}

std::optional<RgbImage> PointCloudImage(const std::string& scene_dir, const Scene& scene) {
  const std::string cloud_path = scene_dir + "/cloud.pcd";
  const std::string camera_path = scene_dir + "/scene_camera.json";
  if (!fs::exists(cloud_path) || !fs::exists(camera_path)) return std::nullopt;
  const std::vector<RecordedCamera> cameras = ReadCameraJson(camera_path);
  if (cameras.empty()) return std::nullopt;
  const CameraView& view = cameras[0].view;
  const std::vector<LabeledPoint> points = ReadCloudPcd(cloud_path);

  // Splat each point as one pixel with a z-buffer, coloured like the renderer colours objects.
  RgbImage out;
  out.width = view.intrinsics.width;
  out.height = view.intrinsics.height;
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 255);
  std::vector<double> zbuf(static_cast<std::size_t>(out.width) * out.height,
                           std::numeric_limits<double>::infinity());
  for (const LabeledPoint& p : points) {
    double depth = 0;
    const Eigen::Vector2d uv = ProjectToPixel(view, p.p_W.cast<double>(), &depth);
    const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
    if (depth <= 0 || u < 0 || v < 0 || u >= out.width || v >= out.height) continue;
    const std::size_t k = static_cast<std::size_t>(v) * out.width + u;
    if (depth >= zbuf[k]) continue;
    zbuf[k] = depth;
    Eigen::Vector3d c(0.5, 0.5, 0.5);
    if (p.label > 0 && p.label <= scene.objects.size()) {
      c = ObjectColor(static_cast<int>(p.label) - 1, scene.objects[p.label - 1].is_static);
    }
    // ObjectColor may be 0..1 or 0..255: normalise to bytes.
    const double scale = c.maxCoeff() > 1.0 ? 1.0 : 255.0;
    for (int ch = 0; ch < 3; ++ch) {
      out.rgb[3 * k + ch] = static_cast<std::uint8_t>(std::clamp(c[ch] * scale, 0.0, 255.0));
    }
  }
  return out;
}

}  // namespace supportbench
