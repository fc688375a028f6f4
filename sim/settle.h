// Settling a scene in the same Bullet world as generation and ground truth: run it until
// every dynamic object is quiet, and (for any scene, hand-built or from another engine) until
// the stored poses pass the ground-truth rest check.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "sim/groundtruth.h"

namespace supportbench {

struct SettleOptions {
  // Stop once every dynamic object has been quiet for quiet_s (after min_s): its pose stayed
  // within gt.quiet_move_mm and gt.quiet_deg, sampled every gt.quiet_sample_s. Give up at max_s.
  double min_s = 0.5;
  double max_s = 5.0;
  double quiet_s = 0.3;
  double explode_speed_mps = 10.0;  // any faster means the scene exploded
  // SettleToRest: settle, store, rest check; repeat up to this many rounds.
  int max_rounds = 4;
  // World, quiet thresholds and the rest check. gt.deadline bounds the whole of SettleToRest
  // (its settling and its rest checks): once passed, DeadlineExceeded names the rounds done.
  GroundTruthOptions gt;

  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

enum class SettleStatus {
  kSettled,     // every dynamic object quiet (SettleToRest: and at rest when rebuilt)
  kExploded,    // an object moved faster than explode_speed_mps, or not finite
  kOffTable,    // an object fell below the lowest static point (LowestStaticPoint)
  kNotSettled,  // still moving at max_s
  kNotAtRest,   // SettleToRest: still moving in the rest check after max_rounds
};
const char* SettleStatusName(SettleStatus status);

struct SettleResult {
  SettleStatus status = SettleStatus::kSettled;
  Scene scene;                 // the scene at the last simulated poses (settled if kSettled)
  std::vector<int> offenders;  // scene indices of the objects behind a failure, sorted
  double simulated_s = 0;      // total simulated time
  int rounds = 0;              // SettleToRest rounds used
};

// Called with the seconds simulated so far, every quiet sample (0.05 s simulated) and after
// each rest check; at most SettleBound_s(options) in all.
using SettleProgress = std::function<void(double simulated_s)>;
// The most SettleToRest simulates: max_rounds * (max_s + gt.t_gt_s).
double SettleBound_s(const SettleOptions& options);

// Simulates `scene` until its dynamic objects are quiet or a failure (first one wins).
// Checks options.gt.deadline every step (DeadlineExceeded, "part of a settling run").
SettleResult SettleOnce(const Scene& scene, const SettleOptions& options,
                        const SettleProgress& on_progress = {});

// Settles, stores the poses as a scene file would hold them (a JSON round trip), and runs the
// ground-truth rest check on them; repeats while the check finds motion. A round still
// creeping at max_s goes to the rest check too (the check decides); an explosion or a fall
// ends it. kSettled means `groundtruth` accepts the result.
SettleResult SettleToRest(const Scene& scene, const SettleOptions& options,
                          const SettleProgress& on_progress = {});

// The long rest check of a generated heap. Bullet heaps that pass a 2 s rest check can still
// creep (balls and lying cylinders roll, boards slide) over the seconds a robot task takes.
// Simulates `scene` (poses as a scene file holds them) for horizon_s with no early end; an
// object whose pose leaves its start by more than gt.move_mm or gt.move_deg creeps. Then the
// heap goes on from the poses reached (through a JSON round trip, velocities dropped) and the
// check repeats, at most `rounds` times in all.
//   kSettled:   no object moved over one whole horizon; `scene` is the scene that held.
//   kNotAtRest: still creeping after `rounds`; offenders are the last round's movers.
//   kExploded, kOffTable: as in SettleOnce (an object that creeps off the table ends it).
SettleResult HoldOverHorizon(const Scene& scene, double horizon_s, int rounds,
                             const SettleOptions& options);

// How far a dynamic object went between two poses of one scene (`settle --report`).
struct ObjectMove {
  int index = 0;
  double move_mm = 0;   // of the body origin
  double turn_deg = 0;  // the rotation between the two orientations
};
// Every dynamic object of `before` that moved more than move_mm or turned more than move_deg
// in `after` (the same objects in the same order), in scene order.
std::vector<ObjectMove> MovedObjects(const Scene& before, const Scene& after, double move_mm,
                                     double move_deg);
// The settle report (`settle --report FILE`, sorted keys): status, rounds, simulated time, the
// thresholds and every object MovedObjects lists, with its id.
std::string SettleReportJson(const Scene& before, const SettleResult& result, double move_mm,
                             double move_deg);

// "o3, o7" for the offenders' ids (at most `limit`, then "and N more").
std::string OffenderList(const Scene& scene, const std::vector<int>& offenders, int limit = 10);

}  // namespace supportbench
