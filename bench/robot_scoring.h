// The seam for the robot-scoring table (issue 6, item 2; Algorithm 1 lives in robot/).
//
// The comparison table prints a second table, "robot scoring per strategy", only when the
// robot layer has registered an executor here. Nothing in bench/ invents these numbers.
// To plug in: in a translation unit that is linked into the binary (e.g. a file under
// tools/supportbench/ or robot/ referenced from there), call
//     static const bool kReg = supportbench::RegisterRobotExecutor(
//         [] { return std::make_unique<MyExecutor>(); });
// The executor receives each scene and each strategy's hypothesis graph and returns counts.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/graph.h"
#include "sim/groundtruth.h"

namespace supportbench {

struct SceneData;

// Counts for one strategy on one scene (or summed over scenes).
struct RobotScore {
  int tasks = 0;              // seeded task list: lift each top-most object, push a few
  int done_clean = 0;         // tasks done with nothing falling
  int falls_caused = 0;       // objects that fell and were not caught
  int falls_caught = 0;       // objects caught by the securing hand
  int unneeded_securing = 0;  // securing that turned out not to be needed
  int feasible_refused = 0;   // refused although the ground truth says it was safe
  int gcorr_checked = 0;      // corrected graphs compared with the ground truth
  int gcorr_matches = 0;      // ... and found equal
  RobotScore& operator+=(const RobotScore& o);
};

// Runs a scene's tasks with the decisions a hypothesis graph implies. Must be deterministic
// (seeded by the scene) and thread-safe for distinct scenes.
class RobotExecutor {
 public:
  virtual ~RobotExecutor() = default;
  // Short name for the table caption, e.g. "ARMAR-III sim, Algorithm 1".
  virtual std::string Name() const = 0;
  virtual RobotScore Run(const SceneData& scene, const SupportGraph& hypothesis,
                         const std::string& strategy) = 0;
};

using RobotExecutorFactory = std::function<std::unique_ptr<RobotExecutor>()>;

// Registers the robot layer's executor (the last registration wins); returns true.
bool RegisterRobotExecutor(RobotExecutorFactory factory);
// The registered factory, or an empty function when the robot layer provides none.
const RobotExecutorFactory& RobotExecutorFactoryOrNull();

}  // namespace supportbench
