// Scene sets on disk: the per-scene files `supportbench generate` writes, the built-in
// default set (generated once into a cache folder and reused), manifests, and the seams
// through which rendering and perception add their files when those layers exist.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/pile.h"

namespace supportbench {

// Resolved arguments and versions for a manifest (filled by the command line).
struct RunInfo {
  std::string command;          // e.g. "table", "replay"
  nlohmann::json arguments;     // resolved arguments (no threads: they change no byte)
  std::string project_version;  // kProjectVersion
  std::string git_commit;       // kGitCommit
};

// {"format": "supportbench.manifest", "version": 1, "command", "arguments", versions...}
nlohmann::json BaseManifest(const RunInfo& info);

// Writes the files of one generated scene exactly as `supportbench generate` does
// (groundtruth.json, groundtruth_reduced.json, groundtruth_closure.json,
// groundtruth_details.json, with `render` and a renderer in the build the rendered views of
// `generate --views 3 --noise on`, then scene.json last, so its presence marks the scene
// complete), through sim's WriteSceneFolder. Returns whether views were rendered.
bool WriteGeneratedScene(const GeneratedPile& pile, const PileOptions& options,
                         const std::string& scene_dir, bool render = false);

// True when this build can render (sim/render linked): images, camera JSON, cloud.
bool HaveRenderer();

// Perception seam: writes SCENE_DIR/perceived_scene.json (and perception_report.json) from
// the rendered files. Callers pass one in; an empty one perceives nothing.
using Perceiver = std::function<void(const std::string& scene_dir)>;
// What `supportbench perceive SCENE_DIR` does with its defaults (PCL segmentation, 50 mm
// gate), one scene at a time; empty in a build without perception.
Perceiver DefaultPerceiver();

// The built-in default set: 24 scenes, seeds 1000..1023, 5..12 objects, the same files as
// `supportbench generate --count 24 --seed 1000 --objects 5:12 --out DIR` (plus rendered
// views and perceived scenes when those layers exist).
struct DefaultSetSpec {
  std::uint64_t seed = 1000;
  int count = 24;
  int min_objects = 5;
  int max_objects = 12;
};

// Where the default set lives: $SUPPORTBENCH_DEFAULT_SET if set, else
// $XDG_CACHE_HOME/supportbench/default-v1, else $HOME/.cache/supportbench/default-v1,
// else ./supportbench-default-v1.
std::string DefaultSetDir();

// Returns the default set folder, generating it first if it is missing or was generated with
// other parameters or by another commit (uncommitted edits are not detected: delete the
// folder to force regeneration). Generation goes to a temporary folder renamed into place, so
// concurrent or killed runs never leave a half set. Progress on stderr when `progress`.
// `perceive` (may be empty: no perceived scenes) runs on every rendered scene.
std::string EnsureDefaultSet(const RunInfo& info, int threads, bool progress,
                             const Perceiver& perceive, const DefaultSetSpec& spec = {});

// A progress bar on stderr ("\r[####....] 3/24 label"), only when stderr is a terminal.
class Progress {
 public:
  Progress(std::string label, long total);
  void Tick();  // thread-safe
  ~Progress();

 private:
  std::string label_;
  long total_;
  long done_ = 0;
  bool enabled_;
};

}  // namespace supportbench
