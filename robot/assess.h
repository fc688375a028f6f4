// The Assess stage of a manipulation (robot/safe_manipulation.h runs Decide -> Plan ->
// Execute -> Assess): where every object ended up, what touches it, whether the robot touched
// what it should not have, whether the action did what it was meant to; and Algorithm 1's
// graph updates from the securing hand's detection.
//
// Frames: W world (gravity along scene.gravity_W). Units SI, angles in degrees.
#pragma once

#include <optional>
#include <vector>

#include "core/graph.h"
#include "robot/execute.h"
#include "robot/safe_manipulation.h"
#include "sim/motion_thresholds.h"

namespace supportbench {

// An object's motion from its scene pose to X_WB_end: displacement, rotation, drop along
// g_hat (the unit gravity direction), moved (displacement or rotation past `thresholds`) and
// fell (drop or rotation past them). Touches and robot contact are left empty.
ObjectOutcome MeasureMotion(const Object& obj, const Eigen::Isometry3d& X_WB_end,
                            const Eigen::Vector3d& g_hat, const MotionThresholds& thresholds);

// The outcome of a run.
struct Assessment {
  std::vector<ObjectOutcome> objects;  // scene order
  bool action_succeeded = false;       // only for an executed run
  double simulated_s = 0;
};

// AssessOutcome: per object its motion (ManipulationOptions::motion_thresholds()), what
// touches it now (the welded target also touches the acting hand), and robot_contact: a
// robot part touched a dynamic object at some time, other than H_T touching the target and
// H_S touching the secured object `S`. The action succeeded when `executed` and the target
// rose success_fraction of lift_height_m, or moved that fraction of push_distance_m along the
// push direction.
Assessment AssessOutcome(const Run& run, const Scene& scene, const ManipulationTask& task, int S,
                         Hand H_T, std::optional<Hand> H_S, bool executed,
                         const ManipulationOptions& options);

// Algorithm 1's graphs after a run.
struct GraphUpdate {
  SupportGraph graph_new;           // G_new: the estimate, plus (H_S, S) when a fall was detected
  SupportGraph graph_corrected;     // G_corr: the estimate, minus (T, S) when none was
  SupportGraph graph_after_action;  // G_new with the action's effects (when executed)
};

// UpdateGraphs (Algorithm 1): for an executed run securing S (>= 0), a detected fall adds
// (H_S, S) to G_new, none drops (T, S) from G_corr; G_new with the action's effects
// (ApplyEffects with the acting hand H_T) is the graph after the action.
GraphUpdate UpdateGraphs(const SupportGraph& estimate, const ManipulationTask& task, int S,
                         Hand H_T, Hand H_S, bool executed, bool fall_detected);

}  // namespace supportbench
