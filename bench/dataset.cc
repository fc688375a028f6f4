// Manifests, the default set's place and key, and the progress bar.
#include "bench/dataset.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>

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

static std::mutex& ProgressMutex() {
  static std::mutex m;
  return m;
}

Progress::Progress(std::string label, long total, double plain_every_s)
    : label_(std::move(label)),
      total_(total),
      terminal_(::isatty(2) == 1 && total > 0),
      plain_every_s_(total > 0 ? plain_every_s : 0),
      last_line_(std::chrono::steady_clock::now()) {}

Progress::Progress(std::string label, long total, ProgressSink sink)
    : label_(std::move(label)),
      total_(total),
      terminal_(false),
      plain_every_s_(0),
      sink_(std::move(sink)),
      last_line_(std::chrono::steady_clock::now()) {}

void Progress::Tick() {
  if (!terminal_ && plain_every_s_ <= 0 && !sink_) return;
  std::lock_guard<std::mutex> lock(ProgressMutex());
  ++done_;
  Show();
}

void Progress::Set(long done) {
  if (!terminal_ && plain_every_s_ <= 0 && !sink_) return;
  std::lock_guard<std::mutex> lock(ProgressMutex());
  done_ = done;
  Show();
}

void Progress::Show() {
  if (sink_) {
    sink_(label_, done_, total_);
    return;
  }
  if (terminal_) {
    const int width = 30;
    const int filled = static_cast<int>(width * std::clamp(done_, 0L, total_) / total_);
    std::fprintf(stderr, "\r[%s%s] %ld/%ld %s", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done_, total_, label_.c_str());
    std::fflush(stderr);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_line_).count() < plain_every_s_) return;
  last_line_ = now;
  std::fprintf(stderr, "%s: %ld/%ld\n", label_.c_str(), done_, total_);
  std::fflush(stderr);
}

Progress::~Progress() {
  if (terminal_ && done_ > 0) std::fprintf(stderr, "\n");
}

}  // namespace supportbench
