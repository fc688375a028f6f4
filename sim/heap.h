// The heap scene family: one connected cluttered heap per scene. Objects of varied shape,
// size and mass are dropped in seeded order into a walled region scaled to their number; once
// the heap settles the walls are removed and it settles again. Nothing is placed to produce a
// particular support relation: layers, multiple supporters, leaning, overhangs and top-down
// support arise (or not) from the drop.
#pragma once

#include "sim/pile.h"

namespace supportbench {

// Draws the next heap from `rng` as placed before the drop: the table, the four temporary
// walls (static boxes with ids kHeapWallPrefix + "xn|xp|yn|yp", right after the table), then
// the dynamic objects in drop order. Pure function of the rng state.
PileDraw DrawHeap(std::mt19937_64& rng, const PileOptions& options);
inline constexpr const char* kHeapWallPrefix = "wall_";

// Drops and settles a drawn heap: settle inside the walls (at most heap.walled_max_s), remove
// them, settle again. Returns false (and counts the reason) if it must be redrawn: an object
// exploded or fell off the table. `creeping` tells that some object was still moving slowly
// at settle_max_s: then the ground-truth rest check decides.
bool SettleHeap(const Scene& drawn, const PileOptions& options, Scene* settled,
                RejectCounts* rejects, bool* creeping);

// The object-count range a heap supports (HeapOptions::Validate checks against it).
inline constexpr int kHeapMinObjects = 2;
inline constexpr int kHeapMaxObjects = 60;

}  // namespace supportbench
