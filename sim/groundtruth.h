// Ground truth by removal (paper §III-A definition, §V-A procedure): an object X supports Y
// iff removing X makes Y lose its motionless state. Each removal runs in a fresh Bullet world
// built from the scene without X; removals run in parallel and the result does not depend on
// the thread count.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/contacts.h"
#include "core/deadline.h"
#include "core/geometry.h"
#include "core/graph.h"
#include "core/name_value.h"
#include "sim/motion_thresholds.h"
#include "sim/run_world.h"
#include "sim/world.h"

namespace supportbench {

class RemovalScope;  // sim/removal_scope.h

// Which graph the ground truth reports:
//  kDirect:  E = {(X,Y) in R : X, Y touch at rest with normal force > 2 % of the lighter
//            dynamic object's weight}  (default; keeps mutual top-down support)
//  kReduced: transitive reduction of R on its condensation (edges in cycles stay),
//            restricted to pairs in contact within delta_c (the paper's ground truth)
//  kClosure: R itself
enum class GtMode { kDirect, kReduced, kClosure };
const char* GtModeName(GtMode mode);
// Parses "direct", "reduced", "closure"; throws std::invalid_argument naming the value.
GtMode ParseGtMode(const std::string& name);

struct GroundTruthOptions {
  double t_gt_s = 2.0;             // simulated time of the rest check and of each removal
  double move_mm = 10.0;           // an object moved if its origin moved more than this ...
  double move_deg = 5.0;           // ... or it turned more than this
  double force_window_s = 0.2;     // rest forces are averaged over the last window
  double force_fraction = 0.02;    // direct edges need this fraction of the lighter weight
  double contact_margin_m = 0.01;  // delta_c for contact pairs (reduced mode, details)
  // End a removal early once every undecided object has been quiet for `quiet_s` (its pose
  // stayed within quiet_move_mm and quiet_deg of its latest pose, sampled every
  // quiet_sample_s; velocities are too noisy at rest to use) or every object has moved.
  bool early_end = true;
  double quiet_s = 0.3;
  double quiet_sample_s = 0.05;
  double quiet_move_mm = 1.0;
  double quiet_deg = 0.5;
  // Worker threads for the removals; 0 = all cores.
  int threads = 0;
  // For the members of a removal ensemble (sim/ensemble.h): the removals run even when some
  // objects move in the rest check, and R leaves those objects out as targets (the member
  // abstains on them). Off: a scene not at rest gets no removals and empty graphs.
  bool removals_when_not_at_rest = false;
  // Each removal simulates only the objects it can affect (sim/removal_scope.h); the rest
  // are recorded as not moved. Off: every removal simulates the whole world (the reference
  // the bounded removals are tested against, tests/sim/removal_scope_test.cc).
  bool bounded_removals = true;
  // Local removals, an approximation for large heaps (off by default; sim/README.md, "Local
  // removals"). With local_removals, a bounded removal of a dynamic object X whose contact
  // set M(X) (sim/removal_scope.h) holds more than local_above_objects dynamic objects
  // simulates only the dynamic objects within local_rings contact hops of X; every other
  // object stays in the world frozen at its pose (a static body). A frozen object is
  // disturbed when a simulated object that touched it (at rest, or within contact_margin_m
  // during the run) moved more than shell_move_mm or turned more than shell_deg; the
  // disturbed objects and their contact neighbours then join the simulated ones and the
  // removal runs again, until nothing frozen is disturbed. Not exact: the frozen shell holds
  // still where a whole heap creeps over the 2 s (on a 200-box heap the direct graph differs
  // from the bounded removals' in 6 of 285 edges, R in 105 of 452), so the graph file says
  // how many removals ran locally.
  bool local_removals = false;
  int local_above_objects = 150;
  int local_rings = 2;
  double shell_move_mm = 1.0;
  double shell_deg = 0.5;
  // Once passed, the work stops at the next simulation step with DeadlineExceeded naming the
  // runs that finished (core/deadline.h); no result is returned.
  Deadline deadline;
  WorldOptions world;
  // The engine every run simulates in (sim/run_world.h): Bullet by default. The engine gets
  // `world` (time step, solver iterations, rolling and spinning friction); what else it
  // reads of it is its own (sim/mujoco/mujoco_world.h).
  RemovalEngine engine;

  // The removal parameters a set's manifest records (scenes/json_archive.h). Not among them:
  // `world` (PileOptions records it beside these), and the choices of how to run that leave
  // the result as it is (threads, deadline, engine, bounded removals, ensemble members' rest
  // rule) or are recorded by the command line (local removals).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(SB_NVP(t_gt_s));
    a->Visit(SB_NVP(move_mm));
    a->Visit(SB_NVP(move_deg));
    a->Visit(SB_NVP(force_window_s));
    a->Visit(SB_NVP(force_fraction));
    a->Visit(SB_NVP(contact_margin_m));
    a->Visit(SB_NVP(early_end));
    a->Visit(SB_NVP(quiet_s));
    a->Visit(SB_NVP(quiet_sample_s));
    a->Visit(SB_NVP(quiet_move_mm));
    a->Visit(SB_NVP(quiet_deg));
  }

  // move_mm and move_deg as the shared definition of "moved" (sim/motion_thresholds.h).
  MotionThresholds motion() const { return {1e-3 * move_mm, move_deg}; }
  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

// Poses of every object sampled over a sliding window: an object is quiet when all samples
// stay close to the latest one. Robust to the velocity jitter of resting Bullet contacts.
class QuietWindow {
 public:
  // Watches every object of the scene.
  QuietWindow(int num_objects, int window_samples);
  // Watches only `objects` (scene indices) of a scene of num_objects.
  QuietWindow(std::vector<int> objects, int num_objects, int window_samples);
  void Add(const SimWorld& sim);
  void Add(const RunWorld& world);
  // True once the window is full and object i stayed within the bounds (always, once the
  // window is full, for an object not watched).
  bool Quiet(int i, double move_m, double rot_rad) const;

 private:
  int window_samples_;
  std::vector<int> objects_;                             // watched, scene indices
  std::vector<int> slot_of_;                             // scene index -> slot, or -1
  std::vector<std::vector<Eigen::Isometry3d>> samples_;  // oldest first, one pose per slot
};

// Largest displacement of an object during a run, from its initial pose.
struct Motion {
  double move_mm = 0;
  double rot_deg = 0;
  bool moved = false;  // past either threshold
};

// One simulation run: the rest check (removed == -1) or the removal of one object. Only the
// dynamic objects in the world have a motion (a bounded removal leaves most out), so a run
// costs memory for what it simulated, not for the whole scene.
struct RunResult {
  int removed = -1;
  std::vector<int> simulated;             // dynamic objects in the world, ascending indices
  std::vector<Motion> simulated_motions;  // simulated_motions[k] is object simulated[k]'s
  double simulated_s = 0;                 // less than t_gt when the run ended early
  // Local removals only (0 otherwise): frozen objects in the world, and how many runs it took
  // until nothing frozen was disturbed (the result is the last run's).
  int frozen = 0;
  int attempts = 0;

  // Motion of scene object i: zero for a static, removed or unsimulated object.
  Motion MotionOf(int i) const;
  // Scene indices of the objects that moved, ascending.
  std::vector<int> Moved() const;
};

// Mean normal contact force between two touching objects at rest (a < b, scene indices).
struct RestForce {
  int a = 0;
  int b = 0;
  double force_N = 0;
};

struct GroundTruth {
  std::vector<std::string> ids;        // scene object ids, the graph nodes
  RunResult rest;                      // the rest check
  std::vector<int> not_at_rest;        // objects that moved in the rest check
  std::vector<RunResult> removals;     // one per object, scene order (empty if not at rest)
  std::vector<RestForce> rest_forces;  // sorted by (a, b)
  std::vector<Contact> contacts;       // pairs within contact_margin_m
  SupportGraph removal;                // R: (X, Y) iff removing X moves Y
  SupportGraph direct;
  SupportGraph reduced;
  SupportGraph closure;  // == removal

  bool at_rest() const { return not_at_rest.empty(); }
  // Removals that ran locally (GroundTruthOptions::local_removals): approximate.
  int LocalRemovals() const;
  const SupportGraph& Graph(GtMode mode) const;
};

// Height along -gravity of the lowest top of a static object (the table top, normally);
// minus infinity when nothing is static (the removal scope's energy bound measures from it).
double LowestStaticTop(const Scene& scene);
// Height along -gravity of the lowest point of any static object; minus infinity when nothing
// is static. An object whose origin drops more than kFellOff_m below it has fallen off: no
// static object is left below to hold it. (Not the lowest static top: an object resting on
// the low end of a tilted slab lies far below the slab's top corner and is still on it.)
double LowestStaticPoint(const Scene& scene);
inline constexpr double kFellOff_m = 0.1;

// Simulates one run: the whole scene (removed == -1) or the scene without `removed`.
// `forces`, if given, receives the rest forces averaged over the last force window.
RunResult SimulateRun(const Scene& scene, int removed, const GroundTruthOptions& options,
                      bool allow_early_end, std::vector<RestForce>* forces = nullptr);
// The same with the objects in the world given by `include` (one flag per scene object;
// `removed`, if >= 0, must be left out): a bounded removal.
RunResult SimulateRun(const Scene& scene, int removed, const std::vector<bool>& include,
                      const GroundTruthOptions& options, bool allow_early_end,
                      std::vector<RestForce>* forces = nullptr);

// The rest check alone (one run of t_gt): indices of objects that moved.
std::vector<int> CheckRest(const Scene& scene, const GroundTruthOptions& options,
                           RunResult* rest = nullptr);

// A local removal of dynamic object `removed` (see GroundTruthOptions::local_above_objects):
// grows the simulated set from local_rings contact hops until no frozen object is disturbed.
RunResult SimulateLocalRemoval(const Scene& scene, int removed, const RemovalScope& scope,
                               const GroundTruthOptions& options);

// Rest check, removals (skipped when the scene is not at rest) and all three graphs. With
// options.bounded_removals each removal simulates only RemovalScope::IncludeMask; runs hold
// no world beyond their own, so memory grows with the thread count, not with n.
// `on_run_done`, if given, is called (from worker threads) after each run that finishes, e.g.
// to tick a progress bar; it does not change the result. That is n + 1 calls, except: a scene
// of more than 32 objects runs its rest check first and, found not at rest (without
// options.removals_when_not_at_rest), makes 1 call; past options.deadline, one per run that
// finished before DeadlineExceeded is thrown.
GroundTruth ComputeGroundTruth(const Scene& scene, const GroundTruthOptions& options,
                               const std::function<void()>& on_run_done = {});

// The details file: options, R, contact pairs, rest forces, each run's motions. Sorted keys.
std::string GroundTruthDetailsJson(const GroundTruth& gt, const GroundTruthOptions& options);

// The graph file text exactly as `supportbench groundtruth` prints it; with local removals it
// has one more key, "local_removals": how many ran locally.
std::string GroundTruthGraphJson(const GroundTruth& gt, GtMode mode);

// The error of a scene that is not at rest, naming each object that moved in the rest check:
// "<source>: scene is not at rest: with nothing removed, within 2 s these objects moved more
// than 10 mm or turned more than 5 deg: A (moved 31.2 mm, turned 0.4 deg), ...".
std::string NotAtRestMessage(const Scene& scene, const GroundTruth& gt,
                             const GroundTruthOptions& options, const std::string& source);

}  // namespace supportbench
