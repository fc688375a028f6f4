// Robot scores: outcome names and sums (see robot_scoring.h).
#include "bench/robot_scoring.h"

#include <algorithm>
#include <stdexcept>

namespace supportbench {

RobotScore& RobotScore::operator+=(const RobotScore& o) {
  tasks += o.tasks;
  dropped += o.dropped;
  dropped_unaided += o.dropped_unaided;
  dropped_truth_unclean += o.dropped_truth_unclean;
  for (int i = 0; i < kRobotOutcomeCount; ++i) outcomes[i] += o.outcomes[i];
  objects_fallen += o.objects_fallen;
  falls_caught += o.falls_caught;
  hazards += o.hazards;
  hazards_caught += o.hazards_caught;
  hazards_refused += o.hazards_refused;
  hazards_missed += o.hazards_missed;
  hazards_unexecuted += o.hazards_unexecuted;
  safe_tasks += o.safe_tasks;
  safe_one_hand += o.safe_one_hand;
  safe_secured_needlessly += o.safe_secured_needlessly;
  safe_refused_needlessly += o.safe_refused_needlessly;
  gcorr_checked += o.gcorr_checked;
  gcorr_matches += o.gcorr_matches;
  dropped_hazards += o.dropped_hazards;
  dropped_hazards_flagged += o.dropped_hazards_flagged;
  dropped_no_clear_pose += o.dropped_no_clear_pose;
  dropped_no_ik += o.dropped_no_ik;
  dropped_no_plan += o.dropped_no_plan;
  dropped_collateral += o.dropped_collateral;
  executed += o.executed;
  secured += o.secured;
  planning_s += o.planning_s;
  disturbance_m += o.disturbance_m;
  for (int k = 0; k < kHazardKindCount; ++k) {
    hazards_by_kind[k] += o.hazards_by_kind[k];
    hazards_caught_by_kind[k] += o.hazards_caught_by_kind[k];
    dropped_hazards_by_kind[k] += o.dropped_hazards_by_kind[k];
    dropped_hazards_flagged_by_kind[k] += o.dropped_hazards_flagged_by_kind[k];
  }
  hazards_contested += o.hazards_contested;
  hazards_contested_caught += o.hazards_contested_caught;
  dropped_hazards_contested += o.dropped_hazards_contested;
  dropped_hazards_contested_flagged += o.dropped_hazards_contested_flagged;
  confidence_scenes += o.confidence_scenes;
  secured_without_support += o.secured_without_support;
  securing_disturbed += o.securing_disturbed;
  securing_disturbance_m += o.securing_disturbance_m;
  securing_disturbance_max_m = std::max(securing_disturbance_max_m, o.securing_disturbance_max_m);
  return *this;
}

}  // namespace supportbench
