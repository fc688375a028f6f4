// Whole-body collision checks (robot/collision_model.h) on a settled 20-object heap (seeded
// draw, table and heap, walls removed): the rate a joint-space planner's validity checker gets.
//
//   bench_collision_bench                  # all three
//   BM_CheckUniform    q uniform within the joint limits (what a sampling planner draws)
//   BM_CheckOverHeap   q with the left palm over the heap, 2-25 cm above the table (IK)
//   BM_CheckDistance   as BM_CheckOverHeap, with the minimum distance over every pair
//   BM_Construct       building the model (self pairs: 200 sampled configurations), which
//                      every RobotModel also does for its Bullet self-collision filter
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <stdexcept>

#include "core/random.h"
#include "robot/collision_model.h"
#include "sim/heap.h"

namespace supportbench {
namespace {

const Kinematics& Kdl() {
  static const Kinematics k(LoadRobotDescription(DefaultRobotUrdfPath()), DefaultRobotBasePose());
  return k;
}

// A settled heap of 20 objects (seed 5000 and on, the first that settles).
const Scene& Heap() {
  static const Scene scene = [] {
    PileOptions options;
    options.family = FamilyChoice::kHeap;
    options.min_objects = options.max_objects = 20;
    options.heap.rest_horizon_s = 0;  // geometry is what matters here
    for (std::uint64_t seed = 5000; seed < 5020; ++seed) {
      std::mt19937_64 rng(seed);
      const PileDraw draw = DrawHeap(rng, options);
      Scene settled;
      RejectCounts rejects;
      bool creeping = false;
      if (SettleHeap(draw.scene, options, &settled, &rejects, &creeping)) {
        std::fprintf(stderr, "heap: seed %llu, %zu objects with the table\n",
                     static_cast<unsigned long long>(seed), settled.objects.size());
        return settled;
      }
    }
    throw std::runtime_error("collision_bench: no heap settled");
  }();
  return scene;
}

const RobotCollisionModel& Model() {
  static const RobotCollisionModel m = [] {
    RobotCollisionModel model(Kdl());
    model.SetObstacles(Heap());
    return model;
  }();
  return m;
}

std::vector<Eigen::VectorXd> UniformQ(int count) {
  const RobotDescription& d = Kdl().description();
  std::mt19937_64 rng(1);
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd q(d.num_joints());
    for (int j = 0; j < d.num_joints(); ++j) q(j) = UniformIn(rng, d.lower(j), d.upper(j));
    out.push_back(q);
  }
  return out;
}

// Configurations with the left palm down over the heap's bounding square, 2-25 cm high.
std::vector<Eigen::VectorXd> OverHeapQ(int count) {
  const Kinematics& k = Kdl();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const Object& o : Heap().objects) {
    if (o.is_static) continue;
    lo = lo.cwiseMin(o.position_WB);
    hi = hi.cwiseMax(o.position_WB);
  }
  std::mt19937_64 rng(2);
  std::vector<Eigen::VectorXd> out;
  Eigen::VectorXd seed = k.description().MidRange();
  while (static_cast<int>(out.size()) < count) {
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    X_WP.linear() =
        Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // fingers +x
    X_WP.translation() = Eigen::Vector3d(
        UniformIn(rng, lo.x(), hi.x()), UniformIn(rng, lo.y(), hi.y()), UniformIn(rng, 0.02, 0.25));
    const IkResult ik = k.SolveBimanual(X_WP, std::nullopt, seed);
    if (ik.success) out.push_back(ik.q);
  }
  return out;
}

void Run(benchmark::State& state, const std::vector<Eigen::VectorXd>& qs,
         const CollisionQuery& query) {
  const RobotCollisionModel& m = Model();
  size_t i = 0;
  long free = 0, total = 0;
  for (auto _ : state) {
    const CollisionResult r = m.Check(qs[i++ % qs.size()], query);
    free += r.free;
    ++total;
    benchmark::DoNotOptimize(r.min_distance_m);
  }
  state.counters["free"] = static_cast<double>(free) / total;
  state.counters["checks_per_s"] = benchmark::Counter(total, benchmark::Counter::kIsRate);
}

void BM_CheckUniform(benchmark::State& state) {
  static const std::vector<Eigen::VectorXd> qs = UniformQ(1000);
  Run(state, qs, CollisionQuery{});
}
BENCHMARK(BM_CheckUniform)->Unit(benchmark::kMicrosecond);

void BM_CheckOverHeap(benchmark::State& state) {
  static const std::vector<Eigen::VectorXd> qs = OverHeapQ(200);
  Run(state, qs, CollisionQuery{});
}
BENCHMARK(BM_CheckOverHeap)->Unit(benchmark::kMicrosecond);

void BM_CheckDistance(benchmark::State& state) {
  static const std::vector<Eigen::VectorXd> qs = OverHeapQ(200);
  CollisionQuery query;
  query.compute_distance = true;
  Run(state, qs, query);
}
BENCHMARK(BM_CheckDistance)->Unit(benchmark::kMicrosecond);

void BM_Construct(benchmark::State& state) {
  for (auto _ : state) {
    const RobotCollisionModel m(Kdl());
    benchmark::DoNotOptimize(m.num_self_pairs());
  }
}
BENCHMARK(BM_Construct)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace supportbench

BENCHMARK_MAIN();
