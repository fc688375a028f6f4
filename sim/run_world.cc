#include "sim/run_world.h"

namespace supportbench {
namespace {

// SimWorld's own methods, one to one.
class BulletRunWorld final : public RunWorld {
 public:
  BulletRunWorld(const Scene& scene, const WorldOptions& options, const std::vector<bool>& include,
                 const std::vector<bool>& frozen)
      : sim_(scene, options, include, frozen) {}
  void Step() override { sim_.Step(); }
  Eigen::Isometry3d X_WB(int index) const override { return sim_.X_WB(index); }
  std::vector<SimWorld::PairImpulse> LastStepNormalImpulses() const override {
    return sim_.LastStepNormalImpulses();
  }
  std::vector<std::pair<int, int>> TouchingPairs(double distance_m) const override {
    return sim_.TouchingPairs(distance_m);
  }

 private:
  SimWorld sim_;
};

}  // namespace

std::unique_ptr<RunWorld> MakeBulletRunWorld(const Scene& scene, const WorldOptions& options,
                                             const std::vector<bool>& include,
                                             const std::vector<bool>& frozen) {
  return std::make_unique<BulletRunWorld>(scene, options, include, frozen);
}

std::unique_ptr<RunWorld> RemovalEngine::Make(const Scene& scene, const WorldOptions& options,
                                              const std::vector<bool>& include,
                                              const std::vector<bool>& frozen) const {
  if (make_world) return make_world(scene, options, include, frozen);
  return MakeBulletRunWorld(scene, options, include, frozen);
}

}  // namespace supportbench
