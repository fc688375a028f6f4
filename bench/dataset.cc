// Scene files, the default set cache, manifests, and the render/perception seams.
#include "bench/dataset.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <mutex>

#include "scenes/scene_io.h"
#include "sim/groundtruth.h"
#include "sim/scene_folder.h"
#include "sim/world.h"
#ifdef SUPPORTBENCH_HAVE_RENDER
#include "sim/render/outputs.h"
#endif
#ifdef SUPPORTBENCH_HAVE_PERCEPTION
#include "perception/matching.h"
#include "perception/perceive.h"
#include "perception/report.h"
#endif

namespace supportbench {

namespace fs = std::filesystem;

nlohmann::json BaseManifest(const RunInfo& info) {
  nlohmann::json m;
  m["format"] = "supportbench.manifest";
  m["version"] = 1;
  m["command"] = info.command;
  m["arguments"] = info.arguments;
  m["project_version"] = info.project_version;
  m["git_commit"] = info.git_commit;
  m["bullet_version"] = BulletVersion();
  m["renderer"] = HaveRenderer() ? "osmesa" : "none";
  m["perception"] = DefaultPerceiver() ? "pcl" : "none";
  return m;
}

bool WriteGeneratedScene(const GeneratedPile& pile, const PileOptions& options,
                         const std::string& scene_dir, bool render) {
  // Exactly generate's files, with generate's default views (3, noise on).
  const bool rendered = render && HaveRenderer();
  const RenderOptions render_options;
  WriteSceneFolder(pile, options.gt, rendered ? &render_options : nullptr, scene_dir);
  return rendered;
}

bool HaveRenderer() {
#ifdef SUPPORTBENCH_HAVE_RENDER
  return true;
#else
  return false;
#endif
}

#ifdef SUPPORTBENCH_HAVE_PERCEPTION
// Serialised: one scene at a time, so perception's thread safety is never assumed.
static void PerceiveWithDefaults(const std::string& scene_dir) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  PerceiveAndWrite(scene_dir, PerceptionOptions{}, MatchOptions{});
}
#endif

Perceiver DefaultPerceiver() {
#ifdef SUPPORTBENCH_HAVE_PERCEPTION
  return PerceiveWithDefaults;
#else
  return {};
#endif
}

std::string DefaultSetDir() {
  if (const char* d = std::getenv("SUPPORTBENCH_DEFAULT_SET"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) {
    return std::string(x) + "/supportbench/default-v1";
  }
  if (const char* h = std::getenv("HOME"); h && *h) {
    return std::string(h) + "/.cache/supportbench/default-v1";
  }
  return "supportbench-default-v1";
}

// What the cached set must have been generated with to be reused. The build's commit is
// part of it: generator, renderer and perception code change with it.
static nlohmann::json DefaultSetKey(const DefaultSetSpec& spec, const PileOptions& options,
                                    const RunInfo& info, bool perceived) {
  return {
      {"count", spec.count},
      {"git_commit", info.git_commit},
      {"project_version", info.project_version},
      {"seed", spec.seed},
      {"objects", std::to_string(spec.min_objects) + ":" + std::to_string(spec.max_objects)},
      {"parameters", nlohmann::json::parse(PileOptionsJson(options))},
      {"bullet_version", BulletVersion()},
      {"rendered", HaveRenderer() ? "3 views, sensor noise on, seeded by the scene seed" : "no"},
      {"perceived", perceived}};
}

// The cached set's key, or null if there is no usable cache.
static nlohmann::json CachedKey(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  std::error_code ec;
  if (!fs::exists(path, ec)) return nullptr;
  try {
    return nlohmann::json::parse(ReadTextFile(path)).value("default_set_key", nlohmann::json());
  } catch (const std::exception&) {
    return nullptr;
  }
}

std::string EnsureDefaultSet(const RunInfo& info, int threads, bool progress,
                             const Perceiver& perceive, const DefaultSetSpec& spec) {
  PileOptions options;
  options.min_objects = spec.min_objects;
  options.max_objects = spec.max_objects;
  options.gt.threads = threads;
  const nlohmann::json key = DefaultSetKey(spec, options, info, static_cast<bool>(perceive));
  const std::string dir = DefaultSetDir();
  if (CachedKey(dir) == key) return dir;

  // Generate into a private temporary folder beside the cache.
  const auto start = std::chrono::steady_clock::now();
  std::fprintf(stderr, "supportbench: generating the default set (%d scenes) into %s ...\n",
               spec.count, dir.c_str());
  const std::string tmp = dir + ".tmp." + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp + "/scenes", ec);
  if (ec) throw std::runtime_error(tmp + ": cannot create folder (" + ec.message() + ")");
  Progress bar("default set", spec.count);
  std::vector<std::exception_ptr> errors(spec.count);
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(0, spec.count, [&](int i) {
      try {
        char name[32];
        std::snprintf(name, sizeof(name), "/scenes/%06d", i);
        const std::string scene_dir = tmp + name;
        const GeneratedPile pile = GeneratePile(spec.seed + static_cast<std::uint64_t>(i), options);
        if (WriteGeneratedScene(pile, options, scene_dir, /*render=*/true)) {
          if (perceive) {
            // A perception failure leaves the scene usable for oracle input.
            try {
              perceive(scene_dir);
            } catch (const std::exception& e) {
              std::fprintf(stderr, "\nsupportbench: warning: perception failed on %s: %s\n",
                           scene_dir.c_str(), e.what());
            }
          }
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

  // Manifest with the key, then swap the folder into place (replacing a stale cache).
  nlohmann::json manifest = BaseManifest(info);
  manifest["command"] = "default-set";
  manifest["arguments"] = {{"count", spec.count}, {"seed", spec.seed}, {"objects", key["objects"]}};
  manifest["seed"] = spec.seed;
  manifest["count"] = spec.count;
  manifest["equivalent_command"] = "supportbench generate --count " + std::to_string(spec.count) +
                                   " --seed " + std::to_string(spec.seed) + " --objects " +
                                   key["objects"].get<std::string>() + " --out DIR";
  manifest["scene_seed"] = "seed + index";
  manifest["parameters"] = key["parameters"];
  manifest["default_set_key"] = key;
  WriteFileAtomic(tmp + "/manifest.json", manifest.dump(2) + "\n");
  fs::create_directories(fs::path(dir).parent_path(), ec);
  if (CachedKey(dir) == key) {
    fs::remove_all(tmp, ec);  // another process finished first
  } else {
    const std::string old = dir + ".old." + std::to_string(::getpid());
    if (fs::exists(dir)) fs::rename(dir, old, ec);
    fs::rename(tmp, dir, ec);
    if (ec) {
      // Lost a race with another process that put the same set in place: use theirs.
      const std::string why = ec.message();
      fs::remove_all(tmp, ec);
      if (CachedKey(dir) != key) {
        throw std::runtime_error(dir + ": cannot move the generated set into place (" + why + ")");
      }
    }
    fs::remove_all(old, ec);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "supportbench: default set ready in %.1f s (reused on later runs)\n",
               seconds);
  return dir;
}

static std::mutex& ProgressMutex() {
  static std::mutex m;
  return m;
}

Progress::Progress(std::string label, long total)
    : label_(std::move(label)), total_(total), enabled_(::isatty(2) == 1 && total > 0) {}

void Progress::Tick() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(ProgressMutex());
  ++done_;
  const int width = 30;
  const int filled = static_cast<int>(width * done_ / total_);
  std::fprintf(stderr, "\r[%s%s] %ld/%ld %s", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done_, total_, label_.c_str());
  std::fflush(stderr);
}

Progress::~Progress() {
  if (enabled_ && done_ > 0) std::fprintf(stderr, "\n");
}

}  // namespace supportbench
