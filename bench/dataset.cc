// Manifests, and the default set's place and key.
#include "bench/dataset.h"

#include <cstdlib>
#include <filesystem>

#include "scenes/scene_io.h"
#include "sim/world.h"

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
  m["renderer"] = "osmesa";
  m["perception"] = "pcl";
  return m;
}

std::string DefaultSetDir() {
  if (const char* d = std::getenv("SUPPORTBENCH_DEFAULT_SET"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) {
    return std::string(x) + "/supportbench/default-v2";
  }
  if (const char* h = std::getenv("HOME"); h && *h) {
    return std::string(h) + "/.cache/supportbench/default-v2";
  }
  return "supportbench-default-v2";
}

PileOptions DefaultSetPileOptions(const DefaultSetSpec& spec) {
  PileOptions options;
  options.family = spec.family;
  options.min_objects = spec.min_objects;
  options.max_objects = spec.max_objects;
  return options;
}

nlohmann::json DefaultSetKey(const RunInfo& info, const DefaultSetSpec& spec) {
  const PileOptions options = DefaultSetPileOptions(spec);
  return {{"count", spec.count},
          {"git_commit", info.git_commit},
          {"project_version", info.project_version},
          {"seed", spec.seed},
          {"objects", std::to_string(spec.min_objects) + ":" + std::to_string(spec.max_objects)},
          {"parameters", nlohmann::json::parse(PileOptionsJson(options))},
          {"bullet_version", BulletVersion()},
          {"rendered", "3 views, sensor noise on, seeded by the scene seed"},
          {"perceived", true}};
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

std::optional<std::string> FindDefaultSet(const RunInfo& info, const DefaultSetSpec& spec) {
  std::string dir = DefaultSetDir();
  if (CachedKey(dir) == DefaultSetKey(info, spec)) return dir;
  return std::nullopt;
}

}  // namespace supportbench
