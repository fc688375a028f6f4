// What one run of the removal ground truth needs from a physics engine (sim/groundtruth.h),
// so the same rest check and removals, thresholds and early end run in Bullet (SimWorld) or in
// another engine (MuJoCo, sim/mujoco/mujoco_world.h). An engine is a name and a factory: no
// registry; the caller that links the engine hands its factory in GroundTruthOptions.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "sim/world.h"

namespace supportbench {

// One simulated scene, built fresh for every run. Objects are in scene order; an object left
// out (include[i] == false) is not in the world, a frozen one is held still at its scene pose.
class RunWorld {
 public:
  virtual ~RunWorld() = default;
  // Advances by one fixed step of the world's time step.
  virtual void Step() = 0;
  // Pose of object i's body frame B (the scene's frame) in W; the scene pose when left out.
  virtual Eigen::Isometry3d X_WB(int index) const = 0;
  // Normal impulses applied in the last step, summed per pair of objects (a < b, N s);
  // pairs without a positive impulse are left out. Sorted by (a, b).
  virtual std::vector<SimWorld::PairImpulse> LastStepNormalImpulses() const = 0;
  // Pairs (a < b) with a contact point at most distance_m apart after the last step, as far
  // as the engine's contact detection reaches (a pair may repeat).
  virtual std::vector<std::pair<int, int>> TouchingPairs(double distance_m) const = 0;
};

// Builds the world of one run (see RunWorld for the masks; empty masks: all in, none frozen).
using RunWorldFactory = std::function<std::unique_ptr<RunWorld>(
    const Scene& scene, const WorldOptions& options, const std::vector<bool>& include,
    const std::vector<bool>& frozen)>;

// The engine a ground truth runs in: "bullet" (make_world empty: SimWorld) or a named one.
struct RemovalEngine {
  std::string name = "bullet";
  RunWorldFactory make_world;  // empty: Bullet
  // Whether the engine supports local removals (frozen shells need contact pairs within the
  // contact margin, which only Bullet's manifolds report).
  bool local_removals = true;

  bool is_bullet() const { return !make_world; }
  std::unique_ptr<RunWorld> Make(const Scene& scene, const WorldOptions& options,
                                 const std::vector<bool>& include,
                                 const std::vector<bool>& frozen) const;
};

// A Bullet SimWorld behind the RunWorld interface.
std::unique_ptr<RunWorld> MakeBulletRunWorld(const Scene& scene, const WorldOptions& options,
                                             const std::vector<bool>& include,
                                             const std::vector<bool>& frozen);

}  // namespace supportbench
