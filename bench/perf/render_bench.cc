// Depth frames per second of the OSMesa renderer at 640x480 for a 20-object pile (plus
// the table), from the three default views. The target is >= 150 depth frames/s.
//   build-render/bench/bench_render_bench [--benchmark_filter=Depth]
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/render/outputs.h"
#include "sim/render/renderer.h"
#include "sim/render/sensor.h"

namespace supportbench {
namespace {

// A deterministic 20-object pile on a table: boxes, cylinders and spheres on a grid in
// two layers, each slightly rotated.
Scene TwentyObjectPile() {
  Scene scene;
  scene.name = "bench_pile_20";
  Object table;
  table.id = "table";
  table.shape = Box{Eigen::Vector3d(1.2, 0.8, 0.05)};
  table.position_WB = {0, 0, -0.025};
  table.is_static = true;
  scene.objects.push_back(table);
  for (int i = 0; i < 20; ++i) {
    Object o;
    o.id = "obj" + std::to_string(i);
    o.mass_kg = 0.2;
    const int layer = i / 12, cell = i % 12;
    o.position_WB = {-0.25 + 0.1 * (cell % 6), -0.1 + 0.1 * (cell / 6) + 0.05 * layer,
                     0.04 + 0.08 * layer};
    o.orientation_WB =
        Eigen::AngleAxisd(0.37 * i, Eigen::Vector3d(std::sin(i), std::cos(i), 2.0).normalized());
    switch (i % 3) {
      case 0:
        o.shape = Box{Eigen::Vector3d(0.08, 0.06, 0.05)};
        break;
      case 1:
        o.shape = Cylinder{0.03, 0.08};
        break;
      default:
        o.shape = Sphere{0.035};
        break;
    }
    scene.objects.push_back(o);
  }
  return scene;
}

// Depth only (the fast path): draw, float read-back.
void BM_DepthFrame(benchmark::State& state) {
  const Scene scene = TwentyObjectPile();
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  const std::vector<CameraView> views = DefaultViews(scene, ViewRig{});
  std::vector<float> depth;
  std::size_t k = 0;
  for (auto _ : state) {
    renderer.RenderDepth(views[k++ % views.size()], &depth);
    benchmark::DoNotOptimize(depth.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(renderer.triangle_count());
}
BENCHMARK(BM_DepthFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// All channels: depth, incidence, label and colour.
void BM_AllChannelsFrame(benchmark::State& state) {
  const Scene scene = TwentyObjectPile();
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  const std::vector<CameraView> views = DefaultViews(scene, ViewRig{});
  std::size_t k = 0;
  for (auto _ : state) {
    RenderedImages images = renderer.Render(views[k++ % views.size()], kRenderAll);
    benchmark::DoNotOptimize(images.depth_m.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AllChannelsFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// Sensor model on one rendered frame.
void BM_SensorModel(benchmark::State& state) {
  const Scene scene = TwentyObjectPile();
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  const CameraView view = DefaultViews(scene, ViewRig{})[0];
  const RenderedImages images = renderer.Render(view, kRenderDepth);
  SensorOptions options;
  for (auto _ : state) {
    std::vector<float> depth = ApplySensorModel(images, view.intrinsics, options, 0);
    benchmark::DoNotOptimize(depth.data());
  }
}
BENCHMARK(BM_SensorModel)->Unit(benchmark::kMillisecond)->UseRealTime();

// Whole per-scene output: 3 views rendered, noised, PNG-encoded, cloud, all written.
void BM_WriteRenderedViews(benchmark::State& state) {
  const Scene scene = TwentyObjectPile();
  const std::string dir = "/tmp/supportbench_render_bench";
  RenderOptions options;
  for (auto _ : state) WriteRenderedViews(scene, options, dir);
}
BENCHMARK(BM_WriteRenderedViews)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace supportbench

BENCHMARK_MAIN();
