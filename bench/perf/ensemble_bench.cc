// The removal ensemble's cost (an ensemble of 8 on a 15-object heap takes
// <= 4x one nominal ground truth, on one core) and what it finds: for --heaps generated heaps
// of --objects objects, one core each, the nominal ground truth and the ensemble of --members
// timed (CPU-bound, one thread), their ratio, and the contested share of the direct pairs.
//   bench_ensemble_bench [--objects N] [--heaps H] [--members K] [--seed S] [--no-attribution]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "sim/ensemble.h"
#include "sim/pile.h"

using namespace supportbench;

namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  int objects = 15, heaps = 5, members = 8;
  unsigned long long seed = 5000;
  bool attribution = true;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--objects") && has_value) objects = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--heaps") && has_value) heaps = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--members") && has_value) members = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--seed") && has_value) seed = std::strtoull(argv[++i], nullptr, 10);
    if (!std::strcmp(argv[i], "--no-attribution")) attribution = false;
  }
  PileOptions pile;
  pile.family = FamilyChoice::kHeap;
  pile.min_objects = pile.max_objects = objects;
  pile.gt.threads = 1;
  EnsembleOptions ensemble;
  ensemble.members = members;
  ensemble.attribute_flips = attribution;

  // Per heap: nominal and ensemble, one thread each, timed back to back.
  std::vector<double> ratios;
  double nominal_sum = 0, ensemble_sum = 0;
  int pairs = 0, contested = 0, flips = 0;
  for (int h = 0; h < heaps; ++h) {
    const GeneratedPile p = GeneratePile(seed + h, pile);
    auto t0 = std::chrono::steady_clock::now();
    const GroundTruth gt = ComputeGroundTruth(p.scene, pile.gt);
    const double nominal_s = Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const Ensemble ens = ComputeEnsemble(p.scene, gt, pile.gt, ensemble);
    const double ensemble_s = Seconds(t0);
    int c = 0;
    const std::vector<PairConfidence> conf = ens.Confidences(gt, GtMode::kDirect);
    for (const PairConfidence& pc : conf) c += pc.contested() ? 1 : 0;
    pairs += static_cast<int>(conf.size());
    contested += c;
    flips += static_cast<int>(ens.flips.size());
    nominal_sum += nominal_s;
    ensemble_sum += ensemble_s;
    ratios.push_back(ensemble_s / nominal_s);
    std::printf(
        "heap seed %llu (%zu objects): nominal %.3f s, ensemble of %d %.3f s (%.2fx), "
        "%d of %zu direct pairs contested, %zu R flips\n",
        seed + h, p.scene.objects.size(), nominal_s, members, ensemble_s, ensemble_s / nominal_s, c,
        conf.size(), ens.flips.size());
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf(
      "ensemble of %d vs nominal, one core, %d heaps of %d objects: median %.2fx, "
      "summed %.2fx (%.1f s vs %.1f s); contested %d of %d direct pairs (%.1f %%), "
      "%d R flips; attribution %s\n",
      members, heaps, objects, ratios[ratios.size() / 2], ensemble_sum / nominal_sum, ensemble_sum,
      nominal_sum, contested, pairs, pairs ? 100.0 * contested / pairs : 0.0, flips,
      attribution ? "on" : "off");
  return 0;
}
