// The perception report: what `supportbench perceive` writes beside perceived_scene.json.
//   {"format": "supportbench.perception_report", "version": 2, "segmentation",
//    "match_gate_mm", "seconds", "stage_seconds", "points", "segments", "counts",
//    "summary": {matched_fraction, mean errors}, "matches": [{true_id, perceived_id, errors,
//    fit quality}], "unmatched_true": [...], "unmatched_perceived": [...], "table", ...}
#pragma once

#include <optional>
#include <string>

#include "perception/matching.h"
#include "perception/perceive.h"

namespace supportbench {

// Mean errors over the matches (0 if there are none; orientation over the pairs that have one).
struct MatchSummary {
  int matched = 0;
  int true_objects = 0;
  double matched_fraction = 0;
  double mean_centre_mm = 0;
  double mean_extent_mm = 0;
  double mean_orientation_deg = 0;
};
MatchSummary SummarizeMatch(const MatchResult& match);

// Report JSON (sorted keys). `named` is the perceived scene after ApplyMatchIds; the match
// and true scene may be null when no true scene was available.
std::string PerceptionReportJson(const PerceptionResult& result, const Scene& named,
                                 const Scene* true_scene, const MatchResult* match,
                                 const std::string& scene_dir);

// What `supportbench perceive SCENE_DIR` computes and writes.
struct PerceivedFolder {
  PerceptionResult result;
  Scene named;                      // the perceived scene, matched objects under their true ids
  std::optional<Scene> true_scene;  // SCENE_DIR/scene.json, if present
  std::optional<MatchResult> match;
};

// Perceives a scene folder from its depth images and cameras only, then, if
// SCENE_DIR/scene.json exists, matches to it and renames (name "<true name>_perceived").
// Writes the scene to `out_path` (default SCENE_DIR/perceived_scene.json) and
// perception_report.json beside it, atomically.
PerceivedFolder PerceiveAndWrite(const std::string& scene_dir, const PerceptionOptions& options,
                                 const MatchOptions& match_options,
                                 const std::string& out_path = "");

}  // namespace supportbench
