// Randomized piles on a table, drawn from a seed by mixing recipes that produce the support
// situations the paper studies, settled in Bullet and rejected/redrawn deterministically.
//
// Replay: everything is a function of the 64-bit seed. Random numbers come from
// std::mt19937_64's raw output, mapped to doubles here (std::uniform_*_distribution differs
// across standard libraries).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "sim/groundtruth.h"

namespace supportbench {

// Portable random numbers from a seed.
class PileRng {
 public:
  explicit PileRng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double Unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  // Uniform integer in [lo, hi].
  int Int(int lo, int hi) {
    return lo + static_cast<int>(Unit() * static_cast<double>(hi - lo + 1));
  }
  bool Chance(double p) { return Unit() < p; }

 private:
  std::mt19937_64 engine_;
};

// Pile recipes, mixed per scene.
enum class Recipe {
  kDrop,             // random boxes and cylinders dropped into a pile
  kStack,            // 2-4 boxes stacked
  kBridge,           // a board bridging two boxes
  kCounterweight,    // overhanging board held down by a box on its inner end
  kShiftedMass,      // same geometry, board's mass shifted so the box is not needed
  kLeaning,          // a board leaning on a box's top edge
  kSideBySide,       // 2-3 boxes touching side by side
  kCylinderUpright,  // an upright cylinder, sometimes carrying a box
  kCylinderLying,    // a cylinder lying on its side
  kCradle,           // a sphere resting on two bars
};
const char* RecipeName(Recipe recipe);

struct PileOptions {
  int min_objects = 5;  // dynamic objects per scene (the table is extra)
  int max_objects = 15;
  double off_centre_fraction = 0.2;  // fraction of free boxes with an off-centre mass
  double cell_m = 0.5;               // each recipe group gets one cell of the table
  // Settling: stop when every object is quiet for settle_quiet_s (after settle_min_s),
  // reject when not quiet by settle_max_s.
  double settle_min_s = 0.5;
  double settle_max_s = 5.0;
  double settle_quiet_s = 0.3;
  double explode_speed_mps = 10.0;  // any faster means the pile exploded
  int max_attempts = 100;           // draws per seed before giving up
  GroundTruthOptions gt;

  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

// Why a draw was rejected.
struct RejectCounts {
  int exploded = 0;
  int off_table = 0;
  int not_settled = 0;
  int not_at_rest = 0;
  int total() const { return exploded + off_table + not_settled + not_at_rest; }
};

// One drawn pile before settling (poses as placed), with the recipes used.
struct PileDraw {
  Scene scene;
  std::vector<Recipe> recipes;
};

// Draws the next pile from `rng` (unsettled). Pure function of the rng state.
PileDraw DrawPile(PileRng& rng, const PileOptions& options);

// Settles a drawn pile; returns false (and counts the reason) if it must be redrawn.
bool SettlePile(const Scene& drawn, const PileOptions& options, Scene* settled,
                RejectCounts* rejects);

// A generated scene with its ground truth.
struct GeneratedPile {
  Scene scene;     // settled poses, scene.seed set; exactly what the scene file holds
  GroundTruth gt;  // computed on the scene as read back from its JSON
  std::vector<Recipe> recipes;
  int attempts = 0;  // draws used (1 = first draw accepted)
  RejectCounts rejects;
};

// Draw, settle, check rest and compute ground truth until a draw passes. Throws
// std::runtime_error naming the seed if max_attempts draws all fail.
GeneratedPile GeneratePile(std::uint64_t seed, const PileOptions& options);

// Parameters as JSON text (sorted keys) for manifests.
std::string PileOptionsJson(const PileOptions& options);

}  // namespace supportbench
