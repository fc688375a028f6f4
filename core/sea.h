// Static equilibrium analysis (SEA): which objects can stay at rest, and which fall once an
// object is removed, under a nominal mass model (uniform density: mass proportional to
// volume, centre of mass at the centroid) and nominal friction. SUPP(A, B) holds iff B falls
// once A is removed, for touching pairs. The edge is certain if it holds for every sample of
// the unknown parameters (friction over [mu_min, mu_max], centres of mass over the central
// half of each object), uncertain if it holds for some. LPs are solved with COIN-OR Clp.
#pragma once

#include <string>
#include <vector>

#include "core/contact_region.h"
#include "core/contacts.h"
#include "core/deadline.h"
#include "core/geometry.h"
#include "core/graph.h"

namespace supportbench {

struct SeaOptions {
  double mu_nominal = 0.5;  // friction of the nominal model (the scenes' default)
  double mu_min = 0.3;      // the friction range the edges must hold over to be certain
  double mu_max = 0.9;
  // Centre-of-mass samples: the nominal centroid and, for each of this many horizontal
  // directions d_k (angle 2 pi k / count from the first ground axis), the point of the shape
  // scaled by com_fraction about its centroid that lies farthest along d_k.
  int com_directions = 8;
  double com_fraction = 0.5;  // "the central half of the object's extent"
  // After a removal, an object falls when its LP slack (force residual over its weight plus
  // torque residual over weight times bounding radius, L1) exceeds its slack with everything
  // present, under the same sample, by more than this. (The scene is at rest; an object the
  // model cannot balance at rest is judged by how much worse it gets.)
  double slack_tolerance = 1e-4;
  // Removals are decided by re-solving the whole scene's LP warm from its rest basis, except
  // that scenes with more than this many dynamic objects first try a local LP around the removed
  // object (contacts to objects outside keep their rest forces), widened by the neighbours of
  // objects that cannot balance at most local_widenings times: if everything in it balances,
  // nothing falls and the whole-scene LP is not needed. A settled local LP means "an
  // equilibrium exists with no object worse than at rest"; the whole-scene LP's optimum
  // agrees where the scene balances at rest (up to a few slack tolerances) and need not with
  // objects unbalanced at rest.
  int local_test_above_objects = 150;
  int local_widenings = 2;
  // Simplex iterations allowed per LP solve. A dual simplex that reaches it hands over to the
  // primal simplex with a fresh budget; a primal that reaches it too is a solver failure.
  int lp_iteration_limit = 100000;
  // Samples analysed at once, each on its own thread (0 = all cores, at most 1024). The
  // analysis is the same for every value: each sample's rest LP starts from the nominal
  // sample's rest basis. 1 by default, since callers such as `table` run scenes in parallel.
  int threads = 1;
  // Once passed, the analysis stops before its next LP solve with DeadlineExceeded naming the
  // samples and removals done (a solve under way finishes first: at most lp_iteration_limit
  // iterations). With a limit, the nominal sample runs first and alone; if the other samples,
  // each costing about what it cost, cannot finish in the time left, the analysis is refused
  // then and there with DeadlineExceeded saying so (an estimate, not a bound).
  Deadline deadline;
  RegionOptions regions;
  // Throws std::invalid_argument naming the bad field and value.
  void Validate() const;
};

// One parameter sample: friction for every contact and the direction of the centre-of-mass
// shift for every object (none for the nominal centroid).
struct SeaSample {
  std::string name;  // "nominal", "mu=0.3", "com+45deg"
  double mu = 0.5;
  bool shift_com = false;
  Eigen::Vector3d direction_W = Eigen::Vector3d::Zero();  // unit, horizontal
};

// The samples SEA evaluates, in order: nominal, mu_min, mu_max, then the com shifts at
// mu_nominal. Deterministic: depends only on the options and the gravity direction.
std::vector<SeaSample> SeaSamples(const SeaOptions& options, const Eigen::Vector3d& gravity_W);

// What one removal predicts under the nominal sample.
struct SeaRemoval {
  int removed = 0;
  std::vector<int> falls;  // scene indices, sorted
};

// One candidate edge (touching pair): in how many samples it held.
struct SeaEdgeSamples {
  int from = 0;  // removed object
  int to = 0;    // the object that falls
  int held = 0;
  int samples = 0;
};

struct SeaAnalysis {
  std::vector<ContactRegion> regions;  // one per contact, in contact order
  std::vector<std::string> warnings;   // skipped pairs, objects unbalanced at rest, ...
  // "optimal" when every LP solved; otherwise the failing solver status and context.
  std::string lp_status = "optimal";
  bool failed = false;
  // Nominal slack of every object with everything present (0 for static objects).
  std::vector<double> object_slack;
  std::vector<SeaRemoval> removals;   // one per object, in scene order
  std::vector<SeaEdgeSamples> edges;  // touching ordered pairs that held in any sample
  std::vector<SeaSample> samples;
  // LP solves and simplex iterations over all samples (when failed: up to and including the
  // first failing sample).
  int lp_solves = 0;
  long lp_iterations = 0;
  // Removals (over all samples) that a local LP showed to make nothing fall, sparing the
  // whole-scene re-solve (scenes above local_test_above_objects only).
  int local_settled = 0;
};

// Runs the analysis on a scene with its contacts (from ComputeContacts). Throws
// std::invalid_argument on bad options; a solver failure comes back as failed = true with the
// reason in lp_status and an empty graph.
SeaAnalysis AnalyzeEquilibrium(const Scene& scene, const std::vector<Contact>& contacts,
                               const SeaOptions& options);

// The support graph of an analysis: (A, B) certain if it held in every sample, uncertain if
// in some; only certain edges when `certain_only`. Static objects are never supported.
SupportGraph SeaGraph(const Scene& scene, const SeaAnalysis& analysis, bool certain_only);

}  // namespace supportbench
