// A removal ensemble: the ground truth by removal run again in K perturbed worlds,
// so that every pair says in how many of them its edge holds. Some labels are facts of
// physics; others are facts of one engine, one friction rule, one set of masses and one
// solver (a cylinder near its friction limit, a board leaning on an edge). A pair is
// contested when its fraction lies strictly between 0.1 and 0.9.
//
// Contract.
//  * Member k draws, from a generator seeded by (scene seed, k), independently per object:
//    friction x s_f and mass x s_m with s log-uniform in [0.8, 1.25]; a centre-of-mass shift
//    uniform in a ball of radius min(5 mm, half the shape's smallest half-extent); and per
//    world the solver iterations (uniform integer in [40, 60]) and the time step
//    (log-uniform in [1/300, 1/200] s; nominal 50 and 1/240 s). Static objects draw their
//    friction (a table is part of every pair it holds up), never mass or centre of mass.
//  * The scene seed is Scene::seed, else a hash of the scene's JSON text (a hand-built scene
//    still replays): reruns are byte-identical for any thread count.
//  * Each member first settles its perturbed scene under its own options (SettleOnce, at most
//    t_gt): a heap at rest in nominal physics need not be at rest with a shifted centre of
//    mass. Objects that moved past the ground truth's thresholds while settling (a sphere's
//    turn never counts, a cylinder's only as the turn of its axis) are in another
//    configuration: the member abstains on pairs with them as target. Then ComputeGroundTruth
//    on the settled poses, with its own bounded removal scope (lower friction reaches
//    farther); objects that move in its rest check are abstained on too.
//  * fraction(pair, mode) = members whose `mode` graph has the edge / members voting on it.
//  * A flip is a member whose R verdict on a pair differs from the nominal run's. Each flip is
//    attributed by re-running that removal in four worlds that carry one part of the member's
//    perturbation each (friction, mass, centre of mass, solver; the centre-of-mass world
//    settled first, as a member is): the parts that alone reproduce the member's verdict.
//    None: the parts flip it only together.
//  * Other engines (EnsembleOptions::other_engines, e.g. MuJoCo beside Bullet): each adds its
//    nominal run as one more member, unperturbed and not settled (the scene's own poses; what
//    moves in that engine's rest check is abstained on). Its flips are attributed to
//    "engine". The K perturbed members run in the nominal engine (GroundTruthOptions::engine);
//    only Bullet members settle first (the settle is Bullet's).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/graph.h"
#include "sim/groundtruth.h"

namespace supportbench {

// Contested: kContestedLow < fraction < kContestedHigh. Robust edges: fraction >= kRobustMin.
inline constexpr double kContestedLow = 0.1;
inline constexpr double kContestedHigh = 0.9;
inline constexpr double kRobustMin = 0.9;
// The members `groundtruth`, `generate` and `replay` run unless told otherwise: 4 keeps
// `generate --count 100 --threads 2 --views 0` near its 5 min target (README, "Ensemble and
// confidences", has the figures).
inline constexpr int kDefaultEnsembleMembers = 4;
// The most members an ensemble may have (a larger K is a usage error).
inline constexpr int kMaxEnsembleMembers = 64;

struct EnsembleOptions {
  int members = 0;  // K; 0 = no ensemble (the nominal ground truth alone)
  double friction_scale_lo = 0.8;
  double friction_scale_hi = 1.25;
  double mass_scale_lo = 0.8;
  double mass_scale_hi = 1.25;
  double com_shift_max_m = 0.005;
  int solver_iterations_lo = 40;
  int solver_iterations_hi = 60;
  double time_step_lo_s = 1.0 / 300.0;
  double time_step_hi_s = 1.0 / 200.0;
  // Re-run each flipped removal with one part of the perturbation at a time (see contract).
  bool attribute_flips = true;
  // Engines besides the nominal one whose nominal run joins as one member each (names unique
  // and not the nominal engine's; see contract).
  std::vector<RemovalEngine> other_engines;

  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

// One member's perturbation, per object in scene order.
struct MemberDraw {
  std::uint64_t seed = 0;
  std::vector<double> friction_scale;
  std::vector<double> mass_scale;              // 1 for static objects
  std::vector<Eigen::Vector3d> com_shift_B_m;  // zero for static objects
  int solver_iterations = 50;
  double time_step_s = 1.0 / 240.0;
};

// The parts of a perturbation, for applying one alone (flip attribution).
// kEngine: the member runs in another engine (its nominal run), nothing else differs.
enum class PerturbationPart { kFriction, kMass, kCom, kSolver, kEngine };
const char* PerturbationPartName(PerturbationPart part);

// The seed members are drawn from: scene.seed, else a 64-bit FNV-1a hash of SceneToJson.
std::uint64_t EnsembleSeed(const Scene& scene);
// Member `index`'s draw for `scene` (pure function of the seed, index and options).
MemberDraw DrawMember(const Scene& scene, std::uint64_t seed, int index,
                      const EnsembleOptions& options);
// The scene with the draw's friction, mass and centre of mass applied (all, or one part).
Scene PerturbedScene(const Scene& scene, const MemberDraw& draw);
Scene PerturbedScene(const Scene& scene, const MemberDraw& draw, PerturbationPart part);
// Ground-truth options with the draw's solver settings (solver part only, or all).
GroundTruthOptions PerturbedOptions(const GroundTruthOptions& nominal, const MemberDraw& draw);

// One member's verdicts: the graphs of its removal ground truth.
struct EnsembleMember {
  MemberDraw draw;
  std::string engine = "bullet";
  bool perturbed = true;         // false: another engine's nominal run (the draw is the identity)
  std::vector<int> not_at_rest;  // objects that moved in its rest check (it abstains on them)
  SupportGraph direct;
  SupportGraph reduced;
  SupportGraph closure;  // R
};

// A member whose R verdict on (from, to) differs from the nominal run's.
struct EnsembleFlip {
  int member = 0;
  int from = 0;
  int to = 0;
  bool nominal_edge = false;                 // the nominal R has the edge (the member not)
  std::vector<PerturbationPart> flipped_by;  // parts that alone reproduce the flip
  bool attributed = false;                   // the attribution runs were made
};

// The confidence of one ordered pair in one mode.
struct PairConfidence {
  int from = 0;
  int to = 0;
  bool nominal = false;  // the nominal graph has the edge
  int holds = 0;         // members whose graph has it
  int voting = 0;        // members not abstaining on `to`
  double fraction() const { return voting > 0 ? static_cast<double>(holds) / voting : 0.0; }
  // No member voted, or the fraction lies in (kContestedLow, kContestedHigh).
  bool contested() const;
};

struct Ensemble {
  EnsembleOptions options;
  std::uint64_t seed = 0;
  std::vector<EnsembleMember> members;
  std::vector<EnsembleFlip> flips;  // sorted by (from, to, member)

  bool empty() const { return members.empty(); }
  // Every pair that the nominal graph or any member's graph of `mode` has, sorted by (from, to)
  // scene indices.
  std::vector<PairConfidence> Confidences(const GroundTruth& nominal, GtMode mode) const;
};

// The ensemble of `scene` around its nominal ground truth (which must be at rest): the members
// run in parallel on `gt_options.threads`; the result does not depend on the thread count.
// options.members == 0 gives an empty ensemble.
Ensemble ComputeEnsemble(const Scene& scene, const GroundTruth& nominal,
                         const GroundTruthOptions& gt_options, const EnsembleOptions& options);

// What the graph file of `mode` gains ("ensemble" and "confidence" keys), and the details file
// ("ensemble": the members' draws, verdicts and the flips). Empty ensembles add nothing, so
// the files keep their bytes.
std::string GroundTruthGraphJson(const GroundTruth& gt, GtMode mode, const Ensemble& ensemble);
std::string GroundTruthDetailsJson(const GroundTruth& gt, const GroundTruthOptions& options,
                                   const Ensemble& ensemble);

}  // namespace supportbench
