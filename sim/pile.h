// Randomized piles on a table, drawn from a seed by mixing recipes that produce the support
// situations the paper studies, settled in Bullet and rejected/redrawn deterministically.
//
// Replay: everything is a function of the 64-bit seed. Random numbers come from
// std::mt19937_64's raw output, mapped to values by core/random.h
// (std::uniform_*_distribution differs across standard libraries).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/geometry.h"
#include "core/name_value.h"
#include "core/random.h"
#include "sim/groundtruth.h"
#include "sim/settle.h"

namespace supportbench {

// A uniformly random rotation (Shoemake), from three draws.
Eigen::Quaterniond RandomRotation(std::mt19937_64& rng);

// Scene families: `groups` lays recipe groups out in cells of the table (the original
// generator); `heap` drops all objects into one heap (sim/heap.h). `mixed` draws the family
// per scene.
enum class Family { kGroups, kHeap };
enum class FamilyChoice { kGroups, kHeap, kMixed };
const char* FamilyName(Family family);
const char* FamilyChoiceName(FamilyChoice choice);
// Parses "groups", "heap" or "mixed"; throws std::invalid_argument naming the value.
FamilyChoice ParseFamilyChoice(const std::string& name);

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

// How heaps are drawn (sim/heap.h). Sizes in metres, densities in kg/m^3.
struct HeapOptions {
  // Shares of the object kinds (normalised): cubes, bricks, flat boards, cylinders, spheres.
  double cube_share = 0.2;
  double brick_share = 0.3;
  double board_share = 0.2;
  double cylinder_share = 0.2;
  double sphere_share = 0.1;
  double min_density = 150;  // drawn per object
  double max_density = 900;
  double min_mass_kg = 0.03;  // masses are kept in the household range
  double max_mass_kg = 2.0;
  // Fraction of boxes and cylinders with an off-centre mass; the centre of mass then lies
  // uniformly within +-off_centre_extent of each half extent.
  double off_centre_fraction = 0.25;
  double off_centre_extent = 0.5;
  // The drop region is a square whose area is the objects' summed footprint / fill, and at
  // least as wide as the longest object; walls of this height stand around it.
  double fill = 1.2;
  double wall_height_m = 0.3;
  double walled_max_s = 3.0;     // settling time inside the walls, at most
  double table_margin_m = 0.35;  // table beyond the region on every side
  // The long rest check (HoldOverHorizon): a settled heap must hold still for rest_horizon_s
  // (a robot task's length; 0 = only the 2 s rest check). One that creeps goes on from where
  // it crept, at most rest_rounds horizons in all, and is redrawn if it still creeps.
  double rest_horizon_s = 16.0;
  int rest_rounds = 3;

  // Every field, for the manifest (scenes/json_archive.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(SB_NVP(cube_share));
    a->Visit(SB_NVP(brick_share));
    a->Visit(SB_NVP(board_share));
    a->Visit(SB_NVP(cylinder_share));
    a->Visit(SB_NVP(sphere_share));
    a->Visit(SB_NVP(min_density));
    a->Visit(SB_NVP(max_density));
    a->Visit(SB_NVP(min_mass_kg));
    a->Visit(SB_NVP(max_mass_kg));
    a->Visit(SB_NVP(off_centre_fraction));
    a->Visit(SB_NVP(off_centre_extent));
    a->Visit(SB_NVP(fill));
    a->Visit(SB_NVP(wall_height_m));
    a->Visit(SB_NVP(walled_max_s));
    a->Visit(SB_NVP(table_margin_m));
    a->Visit(SB_NVP(rest_horizon_s));
    a->Visit(SB_NVP(rest_rounds));
  }

  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

// The names of FamilyChoice, one table both ways (core/enum_names.h).
inline constexpr EnumNames<FamilyChoice, 3> kFamilyChoiceNames{"scene family",
                                                               {{{FamilyChoice::kGroups, "groups"},
                                                                 {FamilyChoice::kHeap, "heap"},
                                                                 {FamilyChoice::kMixed, "mixed"}}}};

struct PileOptions {
  FamilyChoice family = FamilyChoice::kGroups;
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
  HeapOptions heap;
  GroundTruthOptions gt;

  // The parameters of generation, as a set's manifest records them (PileOptionsJson): the
  // removal parameters under "groundtruth" and its physics world beside them, as "world".
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(NamedEnum<FamilyChoice, decltype(kFamilyChoiceNames)>{"family", &family,
                                                                   &kFamilyChoiceNames});
    a->Visit(SB_NVP(min_objects));
    a->Visit(SB_NVP(max_objects));
    a->Visit(SB_NVP(off_centre_fraction));
    a->Visit(SB_NVP(cell_m));
    a->Visit(SB_NVP(settle_min_s));
    a->Visit(SB_NVP(settle_max_s));
    a->Visit(SB_NVP(settle_quiet_s));
    a->Visit(SB_NVP(explode_speed_mps));
    a->Visit(SB_NVP(max_attempts));
    a->Visit(SB_NVP(heap));
    a->Visit(NameValue<GroundTruthOptions>{"groundtruth", &gt});
    a->Visit(NameValue<WorldOptions>{"world", &gt.world});
  }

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

// One drawn pile before settling (poses as placed), with its family and the recipes used
// (none for a heap).
struct PileDraw {
  Scene scene;
  Family family = Family::kGroups;
  std::vector<Recipe> recipes;
};

// Draws the next pile from `rng` (unsettled). Pure function of the rng state.
PileDraw DrawPile(std::mt19937_64& rng, const PileOptions& options);

// Settles a drawn pile; returns false (and counts the reason) if it must be redrawn
// (sim/generate_pile.cc).
bool SettlePile(const Scene& drawn, const PileOptions& options, Scene* settled,
                RejectCounts* rejects);

// The settle parameters of pile generation, and the reject counter for a settle result
// (returns true when it settled).
SettleOptions PileSettleOptions(const PileOptions& options);
bool CountReject(const SettleResult& result, RejectCounts* rejects);

// The family of scene `seed`: the chosen one, or for kMixed a draw from a stream of its own
// (so a mixed set's groups scene is byte-identical to the groups scene of the same seed).
Family SceneFamily(std::uint64_t seed, FamilyChoice choice);

// A generated scene with its ground truth.
struct GeneratedPile {
  Scene scene;     // settled poses, scene.seed set; exactly what the scene file holds
  GroundTruth gt;  // computed on the scene as read back from its JSON
  Family family = Family::kGroups;
  std::vector<Recipe> recipes;
  int attempts = 0;  // draws used (1 = first draw accepted)
  RejectCounts rejects;
};

// Draw, settle, check rest and compute ground truth until a draw passes (the pipeline, in
// sim/generate_pile.cc). Throws std::runtime_error naming the seed if max_attempts draws all
// fail.
GeneratedPile GeneratePile(std::uint64_t seed, const PileOptions& options);

// Parameters as JSON text (sorted keys) for manifests.
std::string PileOptionsJson(const PileOptions& options);

}  // namespace supportbench
