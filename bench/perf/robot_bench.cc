// Robot costs: bimanual IK over random reachable tabletop targets, KDL forward kinematics, one
// physics step of the robot alone, and one median-derivative filter update.
#include <benchmark/benchmark.h>

#include <random>

#include "robot/kinematics.h"
#include "robot/median_filter.h"
#include "robot/robot_model.h"
#include "robot/wrist_sensor.h"

namespace supportbench {
namespace {

const Kinematics& Kdl() {
  static const Kinematics k(LoadRobotDescription(DefaultRobotUrdfPath()), DefaultRobotBasePose());
  return k;
}

// Random configurations whose palms both lie over the tabletop.
std::vector<Eigen::VectorXd> Targets(int count) {
  const Kinematics& k = Kdl();
  const RobotDescription& d = k.description();
  std::mt19937_64 rng(1);
  std::vector<Eigen::VectorXd> out;
  while (static_cast<int>(out.size()) < count) {
    Eigen::VectorXd q(d.num_joints());
    for (int i = 0; i < d.num_joints(); ++i) {
      q(i) = d.lower(i) + (d.upper(i) - d.lower(i)) * ((rng() >> 11) * 0x1.0p-53);
    }
    bool ok = true;
    for (Hand h : {Hand::kLeft, Hand::kRight}) {
      const Eigen::Vector3d p = k.PalmPose(h, q).translation();
      ok = ok && std::abs(p.x()) < 0.5 && std::abs(p.y()) < 0.5 && p.z() > 0.02 && p.z() < 0.4;
    }
    if (ok) out.push_back(q);
  }
  return out;
}

void BM_BimanualIk(benchmark::State& state) {
  const Kinematics& k = Kdl();
  const std::vector<Eigen::VectorXd> targets = Targets(64);
  const Eigen::VectorXd seed = k.description().MidRange();
  size_t i = 0;
  int solved = 0, total = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = targets[i++ % targets.size()];
    const IkResult r =
        k.SolveBimanual(k.PalmPose(Hand::kLeft, q), k.PalmPose(Hand::kRight, q), seed);
    solved += r.success;
    ++total;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["success"] = static_cast<double>(solved) / total;
}
BENCHMARK(BM_BimanualIk)->Unit(benchmark::kMillisecond);

void BM_PalmFk(benchmark::State& state) {
  const Kinematics& k = Kdl();
  const Eigen::VectorXd q = k.description().MidRange();
  for (auto _ : state) benchmark::DoNotOptimize(k.PalmPose(Hand::kLeft, q).data());
}
BENCHMARK(BM_PalmFk);

void BM_RobotStep(benchmark::State& state) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  WristSensor sensor(robot, Hand::kLeft);
  double t = 0;
  for (auto _ : state) {
    world->get()->stepSimulation(1.0 / 240.0, 0);
    t += 1.0 / 240.0;
    benchmark::DoNotOptimize(sensor.Update(t));
  }
}
BENCHMARK(BM_RobotStep)->Unit(benchmark::kMicrosecond);

void BM_FilterPush(benchmark::State& state) {
  MedianDerivativeFilter filter;
  std::mt19937_64 rng(2);
  for (auto _ : state) benchmark::DoNotOptimize(filter.Push(StandardNormal(rng)));
}
BENCHMARK(BM_FilterPush);

}  // namespace
}  // namespace supportbench

BENCHMARK_MAIN();
