// Pile generation's pipeline (sim/pile.h): draw, settle, hold over the rest horizon, check
// rest and compute the ground truth, redrawing from the same rng until a draw passes. The
// recipes and draws live in sim/pile.cc and sim/heap.cc.
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "scenes/scene_io.h"
#include "sim/heap.h"
#include "sim/pile.h"

namespace supportbench {

bool SettlePile(const Scene& drawn, const PileOptions& options, Scene* settled,
                RejectCounts* rejects) {
  SettleResult result = SettleOnce(drawn, PileSettleOptions(options));
  if (!CountReject(result, rejects)) return false;
  *settled = std::move(result.scene);
  return true;
}

GeneratedPile GeneratePile(std::uint64_t seed, const PileOptions& options) {
  options.Validate();
  std::mt19937_64 rng(seed);
  GeneratedPile out;
  out.family = SceneFamily(seed, options.family);
  const bool heap = out.family == Family::kHeap;
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    PileDraw draw = heap ? DrawHeap(rng, options) : DrawPile(rng, options);
    draw.scene.name = (heap ? "heap-" : "pile-") + std::to_string(seed);
    draw.scene.seed = seed;
    Scene settled;
    bool creeping = false;
    const bool ok = heap ? SettleHeap(draw.scene, options, &settled, &out.rejects, &creeping)
                         : SettlePile(draw.scene, options, &settled, &out.rejects);
    if (!ok) continue;

    // Ground truth on exactly what the scene file will hold; a heap that was still creeping
    // must pass the rest check alone first (saves the removals of a draw that is rejected).
    Scene stored =
        ParseScene(SceneToJson(settled), "generated scene (seed " + std::to_string(seed) + ")");
    if (heap && options.heap.rest_horizon_s > 0) {
      // A heap must hold still over a task's length; what holds passes the rest check too
      // (its first t_gt seconds are the same simulation).
      SettleResult held = HoldOverHorizon(stored, options.heap.rest_horizon_s,
                                          options.heap.rest_rounds, PileSettleOptions(options));
      if (!CountReject(held, &out.rejects)) continue;
      stored = std::move(held.scene);
    } else if (creeping && !CheckRest(stored, options.gt).empty()) {
      ++out.rejects.not_at_rest;
      continue;
    }
    GroundTruth gt = ComputeGroundTruth(stored, options.gt);
    if (!gt.at_rest()) {
      ++out.rejects.not_at_rest;
      continue;
    }
    out.scene = std::move(stored);
    out.gt = std::move(gt);
    out.recipes = draw.recipes;
    out.attempts = attempt;
    return out;
  }
  throw std::runtime_error("seed " + std::to_string(seed) + ": no pile passed in " +
                           std::to_string(options.max_attempts) + " draws");
}

}  // namespace supportbench
