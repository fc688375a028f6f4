// The contact-wrench LP of static equilibrium (see core/sea.h): a scene's bodies and contact
// patches, and the LP over a set C of dynamic objects in Clp's arrays. At every vertex of every
// contact region with an end in C, a force in the linearised (4-sided, inscribed) friction
// pyramid, f = sum_e beta_e (n + mu t_e), beta_e >= 0, pushing the object on the normal's side
// away from the other. Each object of C has 6 balance rows (force over its weight, torque
// about its centre of mass over weight times bounding radius) with an L1 slack pair per row;
// the objective is the sum of slacks. Contacts with dynamic objects outside C keep given
// forces (moved to the right-hand side); contacts with static objects are always free.
// Internal to core/sea.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/contact_region.h"
#include "core/deadline.h"
#include "core/geometry.h"
#include "core/sea.h"
#include "core/sea/clp_backend.h"

namespace supportbench::sea_internal {

constexpr int kPyramidEdges = 4;
constexpr int kRowsPerObject = 6;
// Clp's infinite bound (COIN_DBL_MAX).
constexpr double kInfinity = std::numeric_limits<double>::max();

// The fixed description of a scene for the LPs: bodies and the usable contact regions.
struct Body {
  bool dynamic = false;
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  const Shape* shape = nullptr;
  double weight_N = 1;  // nominal: kDefaultDensity * volume * |g|
  double length_m = 1;  // bounding radius, the torque scale
};
struct Patch {
  int a = 0, b = 0;  // force on b along +n, on a along -n
  std::vector<Eigen::Vector3d> vertices_W;
  Eigen::Vector3d n_W, t1_W, t2_W;
};
struct Model {
  std::vector<Body> bodies;
  std::vector<Patch> patches;
  std::vector<std::vector<int>> patches_of;  // per object
  Eigen::Vector3d g_hat = -Eigen::Vector3d::UnitZ();
  // Per object: reaches something static through contacts with everything present (see
  // GroundedMask). Only objects grounded at rest can be cut off by a removal.
  std::vector<char> grounded_at_rest;
};

// Per-sample parameters.
struct Params {
  double mu = 0.5;
  std::vector<Eigen::Vector3d> com_W;  // per object
};

// Forces on b at each vertex of each patch (the nominal solution).
using PatchForces = std::vector<std::vector<Eigen::Vector3d>>;

struct LpResult {
  bool ok = true;
  std::string status;
  std::vector<double> slack;  // per object (only C filled)
  PatchForces forces;         // only when asked
};

// The model of a scene: its bodies (nominal weights, bounding radii) and its valid regions.
Model BuildModel(const Scene& scene, const std::vector<ContactRegion>& regions);

// The other end of patch p from object i.
inline int Other(const Patch& p, int i) { return p.a == i ? p.b : p.a; }

// A force between objects a and b below this is none (a tiny fraction of the lighter weight).
inline double NegligibleForce_N(const Model& m, int a, int b) {
  return 1e-9 * std::min(m.bodies[a].weight_N, m.bodies[b].weight_N);
}

// Column-major LP in Clp's arrays.
struct LpArrays {
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> value, col_lb, col_ub, obj, row_lb, row_ub;
  void EndColumn(double cost) {
    start.push_back(static_cast<CoinBigIndex>(index.size()));
    col_lb.push_back(0);
    col_ub.push_back(kInfinity);
    obj.push_back(cost);
  }
};

// The LP over the objects in `c` as arrays, and which patches got columns (in column order).
struct BuiltLp {
  LpArrays lp;
  std::vector<int> free_patches;
  std::vector<int> first_column;  // per patch in free_patches
  int force_columns = 0;
  int rows = 0;
};

// The LP over the objects in `c` (`in_c` its mask); objects marked `gone` take no part; the
// patches to dynamic objects outside C take their forces from `fixed`.
BuiltLp BuildLp(const Model& m, const Params& prm, const std::vector<int>& c,
                const std::vector<char>& in_c, const std::vector<char>& gone,
                const PatchForces* fixed);

// Loads the arrays into `model` (no scaling, see the definition) with an iteration limit.
void LoadModel(const BuiltLp& built, int iteration_limit, const LpModel& model);

// LP work done so far: solves and simplex iterations.
struct LpWork {
  int solves = 0;
  long iterations = 0;
  int local_settled = 0;  // removals a local LP settled (no whole-scene re-solve)
  Deadline deadline;      // checked before every solve
};

// Runs the dual simplex from the model's current basis, and counts it. If the dual stops at
// the iteration limit, `restart` puts the model back at a start (its own or another valid
// basis) and the primal simplex runs from there with a fresh budget (the dual can stall on
// large degenerate LPs, such as a box grid's whole-scene re-solve, where the primal from the
// rest basis ends; tests/core/sea_test.cc has the grid).
void SolveDual(const LpModel& model, LpWork* work, const std::function<void()>& restart);

// Slacks (and, if asked, forces) of a solved model; ok = false with Clp's status otherwise.
LpResult ReadResult(const LpModel& model, const BuiltLp& built, const Model& m, const Params& prm,
                    const std::vector<int>& c, bool want_forces);

// Solves the LP over the objects in `c` (objects marked gone take no part).
LpResult SolveLp(const Model& m, const Params& prm, const std::vector<int>& c,
                 const std::vector<char>& in_c, const std::vector<char>& gone,
                 const PatchForces* fixed, bool want_forces, int iteration_limit, LpWork* work);

// The per-sample parameters: the sample's friction, and each centre of mass moved `fraction`
// of the way to the shape's support point along the sample's direction when it shifts them.
Params MakeParams(const Model& m, const SeaSample& s, double fraction);

}  // namespace supportbench::sea_internal
