// Ground truth of a 15-object generated pile with 1 and 2 threads (<= 1 s
// wall with 2 threads on the 2-core machine, speed-up >= 1.6x), and a whole
// 15-object heap, drawn, dropped, settled and with its ground truth, on one core
// (target <= 1.5 s): the median over --heaps seeds, redraws included.
//   bench_groundtruth_bench [--family groups|heap] [--objects N] [--seed S] [--reps R]
//                           [--heaps H]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sim/groundtruth.h"
#include "sim/pile.h"

using namespace supportbench;

namespace {

// A whole heap of `objects` on one core: draw, drop, settle, ground truth, for `heaps` seeds.
void BenchHeaps(int objects, int heaps, unsigned long long seed) {
  PileOptions heap;
  heap.family = FamilyChoice::kHeap;
  heap.min_objects = heap.max_objects = objects;
  heap.gt.threads = 1;
  std::vector<double> times;
  int redraws = 0;
  for (int k = 0; k < heaps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const GeneratedPile p = GeneratePile(seed + 100 + k, heap);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    redraws += p.attempts - 1;
  }
  std::sort(times.begin(), times.end());
  std::printf(
      "heap of %d objects with its ground truth, one core: median %.3f s (min %.3f, "
      "max %.3f) over %d seeds, %d redraws\n",
      objects, times[times.size() / 2], times.front(), times.back(), heaps, redraws);
}

// Median wall time of ComputeGroundTruth with 1 and 2 threads (median[1], median[2]); false
// if the outputs differ.
bool BenchThreads(const GeneratedPile& generated, int reps, double median[3]) {
  std::string reference;
  for (int threads : {1, 2}) {
    GroundTruthOptions options;
    options.threads = threads;
    std::vector<double> times;
    for (int r = 0; r < reps; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      const GroundTruth gt = ComputeGroundTruth(generated.scene, options);
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      const std::string details = GroundTruthDetailsJson(gt, options);
      if (reference.empty()) reference = details;
      if (details != reference) {
        std::fprintf(stderr, "ground truth differs with %d threads\n", threads);
        return false;
      }
    }
    std::sort(times.begin(), times.end());
    median[threads] = times[times.size() / 2];
    std::printf("threads %d: median %.3f s (min %.3f, max %.3f) over %d runs\n", threads,
                median[threads], times.front(), times.back(), reps);
  }
  std::printf("speed-up 2 threads: %.2fx; identical output: yes\n", median[1] / median[2]);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int objects = 15, reps = 5,
      heaps = 41;  // per-heap times spread 0.4-4 s: 15 seeds gave medians 1.2-2.0 s
  unsigned long long seed = 1;
  FamilyChoice family = FamilyChoice::kGroups;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--objects")) objects = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--seed")) seed = std::strtoull(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--heaps")) heaps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--family")) family = ParseFamilyChoice(argv[i + 1]);
  }
  if (heaps > 0) BenchHeaps(objects, heaps, seed);

  // The pile: a generated scene with exactly `objects` dynamic objects (plus the table).
  PileOptions pile;
  pile.family = family;
  pile.min_objects = pile.max_objects = objects;
  pile.gt.threads = 2;
  const GeneratedPile generated = GeneratePile(seed, pile);
  std::printf("%s pile: seed %llu, %zu objects incl. table, recipes:", FamilyChoiceName(family),
              seed, generated.scene.objects.size());
  for (Recipe r : generated.recipes) std::printf(" %s", RecipeName(r));
  std::printf("\n");
  double median[3] = {0, 0, 0};
  if (!BenchThreads(generated, reps, median)) return 1;

  // Load balance: the rest check is the longest single task (full t_gt, no early end); with
  // 2 free cores the wall time cannot go below max(rest, T1 / 2).
  GroundTruthOptions options;
  const auto t0 = std::chrono::steady_clock::now();
  SimulateRun(generated.scene, -1, options, false);
  const double rest = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double bound = std::max(rest, 0.5 * median[1]);
  std::printf(
      "rest-check task %.3f s of %.3f s serial: 2-thread bound %.3f s (%.2fx) on 2 free "
      "cores\n",
      rest, median[1], bound, median[1] / bound);
  return 0;
}
