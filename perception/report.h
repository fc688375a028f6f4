// The perception report: what `supportbench perceive` writes beside perceived_scene.json.
//   {"format": "supportbench.perception_report", "version": 1, "segmentation", "counts",
//    "summary": {matched_fraction, mean errors}, "matches": [{true_id, perceived_id, errors,
//    fit quality}], "unmatched_true": [...], "unmatched_perceived": [...], "table", ...}
#pragma once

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

}  // namespace supportbench
