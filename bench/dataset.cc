// Manifests, the default set's place and key, and the progress bar.
#include "bench/dataset.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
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

Progress::Progress(std::string label, long total, double plain_every_s, bool quiet)
    : label_(std::move(label)),
      total_(total),
      terminal_(!quiet && ::isatty(2) == 1 && total > 0),
      quiet_(quiet || total <= 0),
      plain_every_s_(plain_every_s > 0 ? plain_every_s : kPlainEvery_s),
      created_(Clock::now()),
      first_(created_),
      last_line_(created_) {}

Progress::Progress(std::string label, long total, ProgressSink sink)
    : label_(std::move(label)),
      total_(total),
      terminal_(false),
      quiet_(!sink),
      plain_every_s_(kPlainEvery_s),
      sink_(std::move(sink)),
      created_(Clock::now()),
      first_(created_),
      last_line_(created_) {}

void Progress::Tick() {
  std::lock_guard<std::mutex> lock(ProgressMutex());
  if (quiet_) return;
  ++done_;
  Show();
}

void Progress::Set(long done) {
  std::lock_guard<std::mutex> lock(ProgressMutex());
  if (quiet_) return;
  done_ = done;
  Show();
}

std::string FormatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

std::string Progress::Figures(const std::string& separator) const {
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - created_).count();
  const double rated_s = std::chrono::duration<double>(Clock::now() - first_).count();
  std::string out = std::to_string(done_) + "/" + std::to_string(total_);
  if (separator != "  ") out += " (" + std::to_string(100 * done_ / total_) + " %)";
  // The first change starts the clock, so the rate counts the changes after it.
  if (started_ && rated_s > 0.5 && done_ > first_done_) {
    const double rate = static_cast<double>(done_ - first_done_) / rated_s;
    char text[32];
    std::snprintf(text, sizeof(text), rate >= 10 ? "%.0f/s" : "%.2g/s", rate);
    out += separator + text;
    out += separator + FormatDuration(elapsed_s) + " elapsed";
    if (done_ < total_) out += separator + "ETA " + FormatDuration((total_ - done_) / rate);
  } else {
    out += separator + FormatDuration(elapsed_s) + " elapsed";
  }
  return out;
}

void Progress::Show() {
  if (sink_) {
    sink_(label_, done_, total_);
    return;
  }
  const Clock::time_point now = Clock::now();
  if (!started_) started_ = true, first_ = now, first_done_ = done_;
  const double since_line_s = std::chrono::duration<double>(now - last_line_).count();
  if (terminal_) {
    if (since_line_s < 0.1 && done_ < total_ && printed_) return;
    last_line_ = now;
    printed_ = true;
    const int width = 30;
    const int filled = static_cast<int>(width * std::clamp(done_, 0L, total_) / total_);
    std::fprintf(stderr, "\r[%s%s] %s  %s\033[K", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), label_.c_str(), Figures("  ").c_str());
    std::fflush(stderr);
    return;
  }
  const double since_start_s = std::chrono::duration<double>(now - created_).count();
  const long decile = 10 * std::clamp(done_, 0L, total_) / total_;
  const bool due = since_line_s >= plain_every_s_ || decile > last_decile_;
  if (since_start_s < kSilentFor_s || !due || done_ >= total_) return;
  last_line_ = now;
  last_decile_ = decile;
  printed_ = true;
  std::fprintf(stderr, "%s: %s\n", label_.c_str(), Figures(", ").c_str());
  std::fflush(stderr);
}

void Progress::Done() {
  std::lock_guard<std::mutex> lock(ProgressMutex());
  const double ran_s = std::chrono::duration<double>(Clock::now() - created_).count();
  // A log gets the last line of any run that took longer than the silent start.
  const bool shown =
      !quiet_ && !sink_ && (printed_ || (!terminal_ && started_ && ran_s >= kSilentFor_s));
  quiet_ = true;
  if (!shown) return;
  if (terminal_) {
    std::fprintf(stderr, "\n");
    return;
  }
  std::fprintf(stderr, "%s: %ld/%ld in %s\n", label_.c_str(), done_, total_,
               FormatDuration(ran_s).c_str());
}

Progress::~Progress() { Done(); }

}  // namespace supportbench
