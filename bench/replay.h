// `supportbench replay`: one pile regenerated from its seed with everything about it.
//
// OUT/ holds: manifest.json; scene.json and groundtruth*.json exactly as scene 0 of
// `supportbench generate --count 1 --seed S` (same GeneratePile, same writer); rendered
// views (depth/ label/ rgb/ scene_camera.json cloud.pcd) when the renderer is built;
// perceived_scene.json when perception is built; ids.png (colour render with object ids);
// pointcloud.png (the registered cloud seen from view 0); view0_{rgb,depth,label}.png (view
// 0, its depth colour-mapped and its labels: bench/scene_figures.h);
// graphs/<strategy>.{json,dot,svg} and graphs/groundtruth_<mode>.{dot,svg}; scores.csv (this
// pile's row of Table I); and report.html, the paper's Table II row for this pile with every
// strategy's graph over the image and on one layout with the ground truth, edges judged true,
// false or missed; self-contained apart from the PNGs beside it (relative links), so it opens
// offline.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/dataset.h"
#include "bench/progress.h"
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
  // Where the steps done are reported (kReplaySteps of them: generate the pile, the ensemble
  // and views, perceive, score, figures, the page): a Progress (bench/progress.h) made for
  // (label, total), as TableOptions::progress; empty: none.
  ProgressFactory progress;
};

// The steps RunReplay reports to ReplayOptions::progress.
inline constexpr long kReplaySteps = 6;

// What replay wrote, for the command's summary.
struct ReplayResult {
  std::vector<std::string> files;     // relative to out_dir, sorted
  std::vector<std::string> warnings;  // e.g. "dot not found: no SVG"
};

ReplayResult RunReplay(const ReplayOptions& options, const RunInfo& info);

}  // namespace supportbench
