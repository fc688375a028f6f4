// `supportbench replay`: one pile regenerated from its seed with everything about it.
//
// OUT/ holds: manifest.json; scene.json and groundtruth*.json exactly as scene 0 of
// `supportbench generate --count 1 --seed S` (same GeneratePile, same writer); rendered
// views (depth/ label/ rgb/ scene_camera.json cloud.pcd) when the renderer is built;
// perceived_scene.json when perception is built; ids.png (colour render with object ids);
// pointcloud.png (the registered cloud seen from view 0); graphs/<strategy>.{json,dot,svg}
// and graphs/groundtruth_<mode>.{dot,svg}; scores.csv (this pile's row of Table I); and
// report.html, the paper's Table II row for this pile, self-contained apart from the two
// PNGs beside it (relative links), so it opens offline.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bench/dataset.h"
#include "core/extractor.h"
#include "sim/ensemble.h"
#include "sim/pile.h"

namespace supportbench {

struct ReplayOptions {
  std::uint64_t seed = 0;
  std::string out_dir;
  PileOptions pile;  // objects range etc.; must match the generate run being replayed
  int ensemble_members = kDefaultEnsembleMembers;  // generate's --gt-ensemble (0: none)
  std::vector<RemovalEngine> ensemble_engines;     // generate's --gt-engines beside Bullet
  std::vector<Strategy> strategies = DefaultTableStrategies();
  ExtractorOptions extractor;
};

// What replay wrote, for the command's summary.
struct ReplayResult {
  std::vector<std::string> files;     // relative to out_dir, sorted
  std::vector<std::string> warnings;  // e.g. "dot not found: no SVG"
};

ReplayResult RunReplay(const ReplayOptions& options, const RunInfo& info);

}  // namespace supportbench
