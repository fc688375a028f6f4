// Static equilibrium analysis with COIN-OR Clp (through its C interface, loaded when the first
// LP is solved: a process that never solves one, like most `supportbench extract` runs, does
// not pay for loading Clp and the LAPACK, BLAS and Fortran libraries it pulls).
//
// The LP of a set C of dynamic objects: at every vertex of every contact region with an end in
// C, a force in the linearised (4-sided, inscribed) friction pyramid, f = sum_e beta_e
// (n + mu t_e), beta_e >= 0, pushing the object on the normal's side away from the other.
// Each object of C has 6 balance rows (force over its weight, torque about its centre of mass
// over weight times bounding radius) with an L1 slack pair per row; the objective is the sum
// of slacks. C is every dynamic object for the rest LP and for the removals (warm re-solves,
// see SceneLp). Large scenes first try a local C around the removed object, whose contacts
// with dynamic objects outside C keep the forces of the rest solution (so objects outside C
// stay balanced); it can only show that nothing falls (see SettlesLocally). Contacts with
// static objects are always free.
#include "core/sea.h"

#include <Clp_C_Interface.h>
#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>

#include "core/check.h"
#include "core/format.h"
#include "core/ud.h"

namespace supportbench {
namespace {

constexpr int kPyramidEdges = 4;
constexpr int kRowsPerObject = 6;
// Clp's infinite bound (COIN_DBL_MAX).
constexpr double kInfinity = std::numeric_limits<double>::max();

// The functions of Clp's C interface that the LPs use, from the shared library loaded at the
// first call of Clp() (with RTLD_LOCAL: nothing else sees its symbols). Their types come from
// Clp_C_Interface.h; supportbench::core does not link Clp.
struct ClpApi {
  decltype(&Clp_newModel) new_model;
  decltype(&Clp_deleteModel) delete_model;
  decltype(&Clp_loadProblem) load_problem;
  decltype(&Clp_setLogLevel) set_log_level;
  decltype(&Clp_setMaximumIterations) set_maximum_iterations;
  decltype(&Clp_scaling) scaling;
  decltype(&Clp_dual) dual;
  decltype(&Clp_primal) primal;
  decltype(&Clp_status) status;
  decltype(&Clp_secondaryStatus) secondary_status;
  decltype(&Clp_primalColumnSolution) primal_column_solution;
  decltype(&Clp_chgColumnUpper) chg_column_upper;
  decltype(&Clp_statusArray) status_array;
  decltype(&Clp_getNumCols) num_cols;
  decltype(&Clp_getNumRows) num_rows;
  decltype(&Clp_numberIterations) iterations;
  decltype(&Clp_copyinStatus) copyin_status;
};

constexpr const char* kClpLibrary = "libClp.so.1";

ClpApi LoadClp() {
  void* library = ::dlopen(kClpLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* error = ::dlerror();
    throw std::runtime_error(std::string("static equilibrium analysis: cannot load COIN-OR Clp (") +
                             kClpLibrary + "): " + (error ? error : "unknown error") +
                             " (Debian: coinor-libclp1)");
  }
  // Never closed: the functions stay valid for the process.
  ClpApi api;
  const auto resolve = [library](auto* function, const char* name) {
    void* symbol = ::dlsym(library, name);
    if (symbol == nullptr) {
      throw std::runtime_error(std::string("static equilibrium analysis: ") + kClpLibrary +
                               " has no function " + name);
    }
    *function = reinterpret_cast<std::remove_pointer_t<decltype(function)>>(symbol);
  };
  resolve(&api.new_model, "Clp_newModel");
  resolve(&api.delete_model, "Clp_deleteModel");
  resolve(&api.load_problem, "Clp_loadProblem");
  resolve(&api.set_log_level, "Clp_setLogLevel");
  resolve(&api.set_maximum_iterations, "Clp_setMaximumIterations");
  resolve(&api.scaling, "Clp_scaling");
  resolve(&api.dual, "Clp_dual");
  resolve(&api.primal, "Clp_primal");
  resolve(&api.status, "Clp_status");
  resolve(&api.secondary_status, "Clp_secondaryStatus");
  resolve(&api.primal_column_solution, "Clp_primalColumnSolution");
  resolve(&api.chg_column_upper, "Clp_chgColumnUpper");
  resolve(&api.status_array, "Clp_statusArray");
  resolve(&api.num_cols, "Clp_getNumCols");
  resolve(&api.num_rows, "Clp_getNumRows");
  resolve(&api.iterations, "Clp_numberIterations");
  resolve(&api.copyin_status, "Clp_copyinStatus");
  return api;
}

// Loaded once per process, on first use (thread-safe; a failed load throws and is retried by
// the next call).
const ClpApi& Clp() {
  static const ClpApi api = LoadClp();
  return api;
}

// One Clp simplex model (ClpSimplex behind the C interface), owned.
class LpModel {
 public:
  LpModel() : clp_(Clp()), model_(clp_.new_model()) {}
  ~LpModel() { clp_.delete_model(model_); }
  LpModel(const LpModel&) = delete;
  LpModel& operator=(const LpModel&) = delete;

  const ClpApi& clp() const { return clp_; }
  Clp_Simplex* get() const { return model_; }

 private:
  const ClpApi& clp_;
  Clp_Simplex* model_;
};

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

Model BuildModel(const Scene& scene, const std::vector<ContactRegion>& regions) {
  Model m;
  m.g_hat = scene.gravity_W.normalized();
  const double g = scene.gravity_W.norm();
  const int n = static_cast<int>(scene.objects.size());
  m.bodies.resize(n);
  m.patches_of.resize(n);
  for (int i = 0; i < n; ++i) {
    const Object& o = scene.objects[i];
    Body& b = m.bodies[i];
    b.dynamic = !o.is_static;
    b.X_WB = o.X_WB();
    b.centroid_W = o.position_WB;  // primitives are centred on their body origin
    b.shape = &o.shape;
    b.weight_N = kDefaultDensity * ShapeVolume(o.shape) * g;
    b.length_m = ShapeBoundingRadius(o.shape);
  }
  for (const ContactRegion& r : regions) {
    if (!r.valid) continue;
    Patch p;
    p.a = r.a;
    p.b = r.b;
    p.vertices_W = r.vertices_W;
    p.n_W = r.normal_W;
    p.t1_W = p.n_W.unitOrthogonal();
    p.t2_W = p.n_W.cross(p.t1_W);
    const int k = static_cast<int>(m.patches.size());
    m.patches.push_back(p);
    m.patches_of[r.a].push_back(k);
    m.patches_of[r.b].push_back(k);
  }
  return m;
}

int Other(const Patch& p, int i) { return p.a == i ? p.b : p.a; }

// A force between objects a and b below this is none (a tiny fraction of the lighter weight).
double NegligibleForce_N(const Model& m, int a, int b) {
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

// Adds one pushing direction at vertex v of patch k to the rows of its ends in C.
void AddForceEntries(const Model& m, const Params& prm, const Patch& p, const Eigen::Vector3d& v,
                     const Eigen::Vector3d& f_on_b, const std::vector<int>& row_of, LpArrays* lp) {
  // Row indices ascending within the column, as Clp's packed matrix expects.
  const bool b_first = row_of[p.b] < row_of[p.a];
  for (int side = 0; side < 2; ++side) {
    const bool is_b = (side == 0) == b_first;
    const int i = is_b ? p.b : p.a;
    if (row_of[i] < 0) continue;
    const Eigen::Vector3d f = is_b ? f_on_b : Eigen::Vector3d(-f_on_b);
    const Body& body = m.bodies[i];
    const Eigen::Vector3d tau = (v - prm.com_W[i]).cross(f) / (body.weight_N * body.length_m);
    const Eigen::Vector3d fs = f / body.weight_N;
    for (int r = 0; r < 3; ++r) {
      lp->index.push_back(row_of[i] + r);
      lp->value.push_back(fs[r]);
    }
    for (int r = 0; r < 3; ++r) {
      lp->index.push_back(row_of[i] + 3 + r);
      lp->value.push_back(tau[r]);
    }
  }
}

// The LP over the objects in `c` as arrays, and which patches got columns (in column order).
struct BuiltLp {
  LpArrays lp;
  std::vector<int> free_patches;
  std::vector<int> first_column;  // per patch in free_patches
  int force_columns = 0;
  int rows = 0;
};

BuiltLp BuildLp(const Model& m, const Params& prm, const std::vector<int>& c,
                const std::vector<char>& in_c, const std::vector<char>& gone,
                const PatchForces* fixed) {
  const int n = static_cast<int>(m.bodies.size());
  std::vector<int> row_of(n, -1);
  for (size_t k = 0; k < c.size(); ++k) row_of[c[k]] = static_cast<int>(kRowsPerObject * k);
  BuiltLp out;
  out.rows = static_cast<int>(kRowsPerObject * c.size());
  LpArrays& lp = out.lp;
  lp.row_lb.assign(out.rows, 0);
  // Gravity: the weight over itself is g_hat; balance needs sum of contact terms = -g_hat.
  for (size_t k = 0; k < c.size(); ++k) {
    for (int r = 0; r < 3; ++r) lp.row_lb[kRowsPerObject * k + r] = -m.g_hat[r];
  }
  // Patches touching C: free columns, or fixed forces moved to the right-hand side.
  std::vector<int> seen(m.patches.size(), 0);
  for (int i : c) {
    for (int k : m.patches_of[i]) {
      if (seen[k]++) continue;
      const Patch& p = m.patches[k];
      const int j = Other(p, i);
      if (gone[j] || gone[i]) continue;
      if (!m.bodies[j].dynamic || in_c[j]) {
        out.free_patches.push_back(k);
        continue;
      }
      // j dynamic outside C: its nominal forces act on i.
      for (size_t v = 0; v < p.vertices_W.size(); ++v) {
        const Eigen::Vector3d f = i == p.b ? (*fixed)[k][v] : Eigen::Vector3d(-(*fixed)[k][v]);
        const Body& body = m.bodies[i];
        const Eigen::Vector3d fs = f / body.weight_N;
        const Eigen::Vector3d tau =
            (p.vertices_W[v] - prm.com_W[i]).cross(f) / (body.weight_N * body.length_m);
        for (int r = 0; r < 3; ++r) {
          lp.row_lb[row_of[i] + r] -= fs[r];
          lp.row_lb[row_of[i] + 3 + r] -= tau[r];
        }
      }
    }
  }
  for (int k : out.free_patches) {
    const Patch& p = m.patches[k];
    out.first_column.push_back(static_cast<int>(lp.obj.size()));
    for (const Eigen::Vector3d& v : p.vertices_W) {
      for (int e = 0; e < kPyramidEdges; ++e) {
        const Eigen::Vector3d t = (e < 2 ? p.t1_W : p.t2_W) * (e % 2 == 0 ? 1.0 : -1.0);
        AddForceEntries(m, prm, p, v, p.n_W + prm.mu * t, row_of, &lp);
        lp.EndColumn(0);
      }
    }
  }
  out.force_columns = static_cast<int>(lp.obj.size());
  for (int r = 0; r < out.rows; ++r) {
    for (double sign : {1.0, -1.0}) {
      lp.index.push_back(r);
      lp.value.push_back(sign);
      lp.EndColumn(1);
    }
  }
  lp.row_ub = lp.row_lb;
  return out;
}

void LoadModel(const BuiltLp& built, int iteration_limit, const LpModel& model) {
  const LpArrays& lp = built.lp;
  const ClpApi& clp = model.clp();
  clp.set_log_level(model.get(), 0);
  clp.set_maximum_iterations(model.get(), iteration_limit);
  clp.load_problem(model.get(), static_cast<int>(lp.obj.size()), built.rows, lp.start.data(),
                   lp.index.data(), lp.value.data(), lp.col_lb.data(), lp.col_ub.data(),
                   lp.obj.data(), lp.row_lb.data(), lp.row_ub.data());
  // No scaling: with Clp 1.17's default scaling the dual (and primal) simplex reported
  // "optimal" at twice the true minimum on these small, badly conditioned LPs (checked
  // against a hand-built feasible point).
  clp.scaling(model.get(), 0);
}

// LP work done so far: solves and simplex iterations.
struct LpWork {
  int solves = 0;
  long iterations = 0;
  int local_settled = 0;  // removals a local LP settled (no whole-scene re-solve)
  Deadline deadline;      // checked before every solve
};

// Clp's status when a solve stopped at the iteration limit.
constexpr int kClpStoppedOnLimit = 3;

// Runs the dual simplex from the model's current basis, and counts it. If the dual stops at
// the iteration limit, `restart` puts the model back at a start (its own or another valid
// basis) and the primal simplex runs from there with a fresh budget: on large degenerate LPs
// the dual can stall (a 500-box grid's whole-scene re-solve: 100 000 dual iterations without
// an end, 1257 primal ones from the rest basis).
void SolveDual(const LpModel& model, LpWork* work, const std::function<void()>& restart) {
  const ClpApi& clp = model.clp();
  ThrowIfPassed(work->deadline, [] { return std::string("part of a sample"); });
  clp.dual(model.get(), 0);
  ++work->solves;
  work->iterations += clp.iterations(model.get());
  if (clp.status(model.get()) != kClpStoppedOnLimit) return;
  restart();
  ThrowIfPassed(work->deadline, [] { return std::string("part of a sample"); });
  clp.primal(model.get(), 0);
  ++work->solves;
  work->iterations += clp.iterations(model.get());
}

// Slacks (and, if asked, forces) of a solved model; ok = false with Clp's status otherwise.
LpResult ReadResult(const LpModel& model, const BuiltLp& built, const Model& m, const Params& prm,
                    const std::vector<int>& c, bool want_forces) {
  LpResult out;
  const ClpApi& clp = model.clp();
  const int status = clp.status(model.get());
  if (status != 0) {
    out.ok = false;
    // Clp's status codes: 1 primal infeasible, 2 dual infeasible, 3 stopped on a limit,
    // 4 stopped on errors, 5 stopped by an event handler.
    const char* meaning = status == kClpStoppedOnLimit
                              ? ": the iteration limit was reached (lp_iteration_limit, "
                                "extract --lp-iteration-limit)"
                              : "";
    out.status = "Clp status " + std::to_string(status) + " (secondary " +
                 std::to_string(clp.secondary_status(model.get())) + ") on an LP of " +
                 std::to_string(c.size()) + " objects" + meaning;
    return out;
  }
  const double* x = clp.primal_column_solution(model.get());
  out.slack.assign(m.bodies.size(), 0);
  for (size_t k = 0; k < c.size(); ++k) {
    double s = 0;
    for (int r = 0; r < 2 * kRowsPerObject; ++r) {
      s += x[built.force_columns + 2 * kRowsPerObject * k + r];
    }
    out.slack[c[k]] = s;
  }
  if (!want_forces) return out;
  out.forces.resize(m.patches.size());
  int col = 0;
  for (int k : built.free_patches) {
    const Patch& p = m.patches[k];
    out.forces[k].assign(p.vertices_W.size(), Eigen::Vector3d::Zero());
    for (size_t v = 0; v < p.vertices_W.size(); ++v) {
      for (int e = 0; e < kPyramidEdges; ++e, ++col) {
        const Eigen::Vector3d t = (e < 2 ? p.t1_W : p.t2_W) * (e % 2 == 0 ? 1.0 : -1.0);
        out.forces[k][v] += x[col] * (p.n_W + prm.mu * t);
      }
    }
  }
  return out;
}

// Solves the LP over the objects in `c` (objects marked gone take no part).
LpResult SolveLp(const Model& m, const Params& prm, const std::vector<int>& c,
                 const std::vector<char>& in_c, const std::vector<char>& gone,
                 const PatchForces* fixed, bool want_forces, int iteration_limit, LpWork* work) {
  const BuiltLp built = BuildLp(m, prm, c, in_c, gone, fixed);
  const LpModel model;
  LoadModel(built, iteration_limit, model);
  SolveDual(model, work, [&] { LoadModel(built, iteration_limit, model); });
  return ReadResult(model, built, m, prm, c, want_forces);
}

// Which objects reach something static through contacts between objects that are not gone
// (static objects themselves count as grounded).
std::vector<char> GroundedMask(const Model& m, const std::vector<char>& gone) {
  const int n = static_cast<int>(m.bodies.size());
  std::vector<char> grounded(n, 0);
  std::vector<int> queue;
  for (int i = 0; i < n; ++i) {
    if (!m.bodies[i].dynamic && !gone[i]) grounded[i] = 1, queue.push_back(i);
  }
  for (size_t q = 0; q < queue.size(); ++q) {
    for (int k : m.patches_of[queue[q]]) {
      const int j = Other(m.patches[k], queue[q]);
      if (!gone[j] && !grounded[j]) grounded[j] = 1, queue.push_back(j);
    }
  }
  return grounded;
}

// The objects that `gone` cuts off from everything static: grounded at rest, not gone, and
// no longer grounded. They fall at once (gravity has no counterpart).
std::vector<int> CutOff(const Model& m, const std::vector<char>& gone) {
  const std::vector<char> grounded = GroundedMask(m, gone);
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(m.bodies.size()); ++i) {
    if (m.grounded_at_rest[i] && !grounded[i] && !gone[i]) out.push_back(i);
  }
  return out;
}

// The whole scene's LP for one sample, kept in Clp between removals: a removal fixes the
// columns of the gone objects' contacts to zero and re-solves with the dual simplex from the
// rest basis (a bound change keeps that basis dual feasible); then everything is restored.
// Two exact shortcuts spare solves: objects that a removal cuts off from everything static
// fall at once (gravity has no counterpart), and when no contact that loses its force carried
// any in the current solution, that solution still holds for every object left, so nothing
// more falls. The column upper bounds are kept here too (upper_) and handed to Clp whole
// (Clp_chgColumnUpper) whenever they change: the C interface has no per-column setter.
class SceneLp {
 public:
  SceneLp(const Model& m, const Params& prm, const SeaOptions& options)
      : m_(m),
        prm_(prm),
        tol_(options.slack_tolerance),
        iteration_limit_(options.lp_iteration_limit),
        gone_(m.bodies.size(), 0) {
    std::vector<char> in_c(m.bodies.size(), 0);
    for (int i = 0; i < static_cast<int>(m.bodies.size()); ++i) {
      if (m.bodies[i].dynamic) c_.push_back(i), in_c[i] = 1;
    }
    built_ = BuildLp(m, prm, c_, in_c, gone_, nullptr);
    LoadModel(built_, iteration_limit_, model_);
    upper_ = built_.lp.col_ub;
    column_of_.assign(m.patches.size(), -1);
    for (size_t q = 0; q < built_.free_patches.size(); ++q) {
      column_of_[built_.free_patches[q]] = built_.first_column[q];
    }
  }

  // The rest solution, from `start` (another sample's rest basis: the LPs share their shape)
  // when given; keeps its basis for the removals.
  bool SolveRest(const std::vector<unsigned char>* start, LpWork* work, LpResult* rest) {
    const ClpApi& clp = model_.clp();
    const auto begin = [&] {
      if (start != nullptr) clp.copyin_status(model_.get(), start->data());
    };
    begin();
    SolveDual(model_, work, [&] {
      LoadModel(built_, iteration_limit_, model_);
      begin();
    });
    *rest = ReadResult(model_, built_, m_, prm_, c_, true);
    if (!rest->ok) return false;
    rest_slack_ = rest->slack;
    const int columns = clp.num_cols(model_.get());
    const unsigned char* status = clp.status_array(model_.get());
    status_.assign(status, status + columns + clp.num_rows(model_.get()));
    const double* x = clp.primal_column_solution(model_.get());
    x_.assign(x, x + columns);
    return true;
  }
  const std::vector<unsigned char>& rest_basis() const { return status_; }

  // Removes `a`, then drops every object whose slack rose above its rest slack, until none
  // does. `fell` gets a mask of the fallen objects.
  bool Remove(int a, std::vector<char>* fell, LpWork* work, std::string* status) {
    fell->assign(m_.bodies.size(), 0);
    std::vector<int> fixed_columns;
    std::vector<int> newly{a};
    bool ok = true;
    for (size_t guard = 0; guard <= m_.bodies.size() && !newly.empty(); ++guard) {
      for (int i : newly) gone_[i] = 1;
      DropCutOff(&newly, fell);
      bool disturbed = false;
      for (int i : newly) {
        for (int k : m_.patches_of[i]) disturbed |= Fix(k, i, &fixed_columns);
      }
      if (!disturbed) break;
      model_.clp().chg_column_upper(model_.get(), upper_.data());
      SolveDual(model_, work, [this] { RestoreRestBasis(); });
      const LpResult r = ReadResult(model_, built_, m_, prm_, c_, false);
      if (!r.ok) {
        *status = r.status;
        ok = false;
        break;
      }
      newly.clear();
      for (int i : c_) {
        if (!gone_[i] && r.slack[i] > rest_slack_[i] + tol_) newly.push_back(i), (*fell)[i] = 1;
      }
    }
    Restore(fixed_columns);
    return ok;
  }

 private:
  // Objects grounded at rest that the gone ones cut off from everything static fall now;
  // they join `newly`.
  void DropCutOff(std::vector<int>* newly, std::vector<char>* fell) {
    for (int i : CutOff(m_, gone_)) {
      gone_[i] = 1;
      (*fell)[i] = 1;
      newly->push_back(i);
    }
  }
  // Fixes the force columns of `patch` (of the gone object `i`) at zero. True if the patch's
  // other end is a dynamic object still there and the current solution has a force on it.
  bool Fix(int patch, int i, std::vector<int>* fixed_columns) {
    const int first = column_of_[patch];
    if (first < 0) return false;
    const int count = kPyramidEdges * static_cast<int>(m_.patches[patch].vertices_W.size());
    const int j = Other(m_.patches[patch], i);
    const bool survivor = m_.bodies[j].dynamic && !gone_[j];
    const double scale = NegligibleForce_N(m_, i, j);
    const double* x = model_.clp().primal_column_solution(model_.get());
    bool carried = false;
    for (int col = first; col < first + count; ++col) {
      if (upper_[col] == 0) continue;
      carried |= survivor && x[col] > scale;
      upper_[col] = 0;
      fixed_columns->push_back(col);
    }
    return carried;
  }
  void Restore(const std::vector<int>& fixed_columns) {
    for (int j : fixed_columns) upper_[j] = kInfinity;
    model_.clp().chg_column_upper(model_.get(), upper_.data());
    std::fill(gone_.begin(), gone_.end(), 0);
    RestoreRestBasis();
  }
  // The rest basis and solution back in Clp (the bounds stay as they are).
  void RestoreRestBasis() {
    const ClpApi& clp = model_.clp();
    std::copy(status_.begin(), status_.end(), clp.status_array(model_.get()));
    std::copy(x_.begin(), x_.end(), clp.primal_column_solution(model_.get()));
  }

  const Model& m_;
  const Params& prm_;
  double tol_;
  int iteration_limit_;
  std::vector<char> gone_;
  std::vector<int> c_;
  BuiltLp built_;
  LpModel model_;
  std::vector<double> upper_;  // the column upper bounds Clp has
  std::vector<int> column_of_;
  std::vector<double> rest_slack_, x_;
  std::vector<unsigned char> status_;
};

// The local test of one removal (large scenes). The LP covers the removed object's dynamic
// neighbours, widened by the neighbours of objects that cannot balance, at most
// options.local_widenings times; contacts to dynamic objects outside keep their rest forces.
// Settled (true) if every covered object balances within its rest slack: the local forces
// with the rest forces elsewhere are then an equilibrium of the whole scene in which no
// object is worse than at rest, so nothing falls. (Where the scene balances at rest, the
// whole-scene LP's optimum then has next to no slack either; with objects unbalanced at rest
// it could load the slack differently.) A local LP cannot show that something falls
// (objects outside could still help), so otherwise, when the removal cuts objects off from
// everything static, and when a local LP fails, the removal is undecided (false) and the
// whole-scene LP decides.
bool SettlesLocally(const Model& m, const Params& prm, const LpResult& rest, int removed,
                    const SeaOptions& options, LpWork* work) {
  const int n = static_cast<int>(m.bodies.size());
  std::vector<char> gone(n, 0), in_c(n, 0);
  gone[removed] = 1;
  if (!CutOff(m, gone).empty()) return false;
  std::vector<int> c;
  const auto cover_neighbours = [&](int i) {
    for (int k : m.patches_of[i]) {
      const int j = Other(m.patches[k], i);
      if (m.bodies[j].dynamic && !gone[j] && !in_c[j]) in_c[j] = 1, c.push_back(j);
    }
  };
  cover_neighbours(removed);
  for (int widening = 0;; ++widening) {
    const LpResult r =
        SolveLp(m, prm, c, in_c, gone, &rest.forces, false, options.lp_iteration_limit, work);
    if (!r.ok) return false;
    std::vector<int> unbalanced;
    for (int i : c) {
      if (r.slack[i] > rest.slack[i] + options.slack_tolerance) unbalanced.push_back(i);
    }
    if (unbalanced.empty()) return true;
    if (widening == options.local_widenings) return false;
    const size_t before = c.size();
    for (int i : unbalanced) cover_neighbours(i);
    if (c.size() == before) return false;
  }
}

Params MakeParams(const Model& m, const SeaSample& s, double fraction) {
  Params p;
  p.mu = s.mu;
  for (const Body& b : m.bodies) {
    Eigen::Vector3d c = b.centroid_W;
    if (s.shift_com) {
      const Eigen::Vector3d d_B = b.X_WB.linear().transpose() * s.direction_W;
      c += fraction * (b.X_WB.linear() * ShapeSupportPoint(*b.shape, d_B));
    }
    p.com_W.push_back(c);
  }
  return p;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

void SeaOptions::Validate() const {
  ThrowUnless(std::isfinite(mu_min) && mu_min >= 0, "sea options: mu_min", "finite and >= 0",
              mu_min);
  ThrowUnless(std::isfinite(mu_max) && mu_max >= mu_min, "sea options: mu_max",
              ">= mu_min = " + ExactNumber(mu_min), mu_max);
  ThrowUnless(std::isfinite(mu_nominal) && mu_nominal >= mu_min && mu_nominal <= mu_max,
              "sea options: mu_nominal",
              "in [mu_min, mu_max] = [" + ExactNumber(mu_min) + ", " + ExactNumber(mu_max) + "]",
              mu_nominal);
  ThrowUnless(com_directions >= 0 && com_directions <= 64, "sea options: com_directions",
              "in [0, 64]", com_directions);
  ThrowUnless(std::isfinite(com_fraction) && com_fraction >= 0 && com_fraction <= 1,
              "sea options: com_fraction", "in [0, 1]", com_fraction);
  ThrowUnless(local_widenings >= 0, "sea options: local_widenings", ">= 0", local_widenings);
  ThrowUnless(lp_iteration_limit >= 0, "sea options: lp_iteration_limit", ">= 0",
              lp_iteration_limit);
  ThrowUnless(std::isfinite(slack_tolerance) && slack_tolerance > 0, "sea options: slack_tolerance",
              "finite and > 0", slack_tolerance);
  ThrowUnless(threads >= 0 && threads <= 1024, "sea options: threads", "in [0, 1024]", threads);
  regions.Validate();
}

std::vector<SeaSample> SeaSamples(const SeaOptions& options, const Eigen::Vector3d& gravity_W) {
  std::vector<SeaSample> out;
  out.push_back({"nominal", options.mu_nominal, false, Eigen::Vector3d::Zero()});
  out.push_back({"mu=" + Num(options.mu_min), options.mu_min, false, Eigen::Vector3d::Zero()});
  out.push_back({"mu=" + Num(options.mu_max), options.mu_max, false, Eigen::Vector3d::Zero()});
  Eigen::Vector3d u, v;
  GroundAxes(gravity_W, &u, &v);
  // cos and sin are exactly 0 where they should be (90 deg: cos is 6e-17 in floating point),
  // so that a shift along a box's face normal reaches the face centre, not a corner.
  const auto exact = [](double c) { return std::abs(c) < 1e-12 ? 0.0 : c; };
  for (int k = 0; k < options.com_directions; ++k) {
    const double phi = 2 * M_PI * k / options.com_directions;
    out.push_back({"com+" + Num(360.0 * k / options.com_directions) + "deg", options.mu_nominal,
                   true, exact(std::cos(phi)) * u + exact(std::sin(phi)) * v});
  }
  return out;
}

namespace {

// True if every force between object a and its dynamic neighbours is zero in `forces`.
bool CarriesNothing(const Model& m, const PatchForces& forces, int a) {
  for (int k : m.patches_of[a]) {
    const Patch& p = m.patches[k];
    const int j = Other(p, a);
    if (!m.bodies[j].dynamic) continue;
    const double scale = NegligibleForce_N(m, a, j);
    for (const Eigen::Vector3d& f : forces[k]) {
      if (f.norm() > scale) return false;
    }
  }
  return true;
}

// The touching dynamic neighbours of every object (sorted, unique): the candidate edges.
std::vector<std::vector<int>> DynamicNeighbours(const Model& m) {
  std::vector<std::vector<int>> neighbours(m.bodies.size());
  for (size_t a = 0; a < m.bodies.size(); ++a) {
    for (int k : m.patches_of[a]) {
      const int b = Other(m.patches[k], static_cast<int>(a));
      if (m.bodies[b].dynamic) neighbours[a].push_back(b);
    }
    std::sort(neighbours[a].begin(), neighbours[a].end());
    neighbours[a].erase(std::unique(neighbours[a].begin(), neighbours[a].end()),
                        neighbours[a].end());
  }
  return neighbours;
}

// "812 of 2001 removals"
std::string RemovalsDone(int done, int n) {
  return std::to_string(done) + " of " + std::to_string(n) + " removals";
}

// What one sample predicts: every object's slack at rest and, per removed object, a mask of
// what falls (empty when nothing falls without a whole-scene re-solve: the object exerts no
// force on a dynamic neighbour, or a local LP settled the removal).
struct SampleOutcome {
  bool ok = true;
  std::string status;  // the failing solve, when !ok
  std::vector<double> rest_slack;
  std::vector<std::vector<char>> fell;
};

// One sample: the rest solution (the baseline its removals are judged against), then every
// removal. The rest LP is the whole scene's, started from `start` (the nominal sample's rest
// basis) when that is not empty; `rest_basis`, when given, gets this sample's rest basis.
// Removals re-solve that LP warm; with `local_first` (large scenes), a local LP around the
// removed object is tried first and spares the re-solve when it shows that nothing falls
// (see SettlesLocally).
SampleOutcome AnalyzeSample(const Scene& scene, const Model& m, const Params& prm,
                            const SeaOptions& options, bool local_first,
                            const std::vector<std::vector<int>>& neighbours,
                            const std::vector<unsigned char>& start,
                            std::vector<unsigned char>* rest_basis, LpWork* work) {
  const int n = static_cast<int>(m.bodies.size());
  SampleOutcome out;
  out.fell.resize(n);
  LpResult rest;
  SceneLp scene_lp(m, prm, options);
  try {
    if (scene_lp.SolveRest(start.empty() ? nullptr : &start, work, &rest) && rest_basis) {
      *rest_basis = scene_lp.rest_basis();
    }
  } catch (const DeadlineExceeded&) {
    throw DeadlineExceeded(options.deadline,
                           "its rest LP unsolved, 0 of " + std::to_string(n) + " removals");
  }
  if (!rest.ok) {
    out.ok = false;
    out.status = "at rest: " + rest.status;
    return out;
  }
  out.rest_slack = rest.slack;
  for (int a = 0; a < n; ++a) {
    ThrowIfPassed(options.deadline, [&] { return RemovalsDone(a, n); });
    // If a exerts no force on any dynamic neighbour at rest, the rest solution still holds
    // without a: nothing can fall, no LP needed.
    if (neighbours[a].empty() || CarriesNothing(m, rest.forces, a)) continue;
    std::string status;
    bool ok = true;
    try {
      const bool settled = local_first && SettlesLocally(m, prm, rest, a, options, work);
      work->local_settled += settled ? 1 : 0;
      if (!settled) ok = scene_lp.Remove(a, &out.fell[a], work, &status);
    } catch (const DeadlineExceeded&) {
      throw DeadlineExceeded(options.deadline, RemovalsDone(a, n));
    }
    if (!ok) {
      out.ok = false;
      out.status = "removing " + scene.objects[a].id + ": " + status;
      return out;
    }
  }
  return out;
}

// With a time limit, after the nominal sample (run alone, from `started`): refuses the
// analysis (DeadlineExceeded) when the other samples, in waves of `threads` that each take
// what the nominal one took, would end past the deadline. An estimate: samples differ.
void RefuseIfTooSlow(const Deadline& deadline, Deadline::Clock::time_point started, size_t count,
                     size_t threads) {
  if (!deadline.limited() || count < 2) return;
  const double nominal_s = std::chrono::duration<double>(Deadline::Clock::now() - started).count();
  const size_t waves = (count - 1 + threads - 1) / threads;
  const double more_s = nominal_s * static_cast<double>(waves);
  if (more_s <= deadline.Remaining_s()) return;
  throw DeadlineExceeded(
      deadline, "1 of " + std::to_string(count) + " samples (the nominal one, in " +
                    Num(nominal_s) + " s), refused: the other " + std::to_string(count - 1) +
                    " would need about " + Num(more_s) + " s more on " + std::to_string(threads) +
                    " thread(s), and " + Num(deadline.Remaining_s()) + " s are left");
}

// Throws DeadlineExceeded naming the samples that finished and where each stopped one was.
[[noreturn]] void ThrowStopped(const Deadline& deadline, const std::vector<SeaSample>& samples,
                               const std::vector<SampleOutcome>& outcomes,
                               const std::vector<std::string>& stopped) {
  int finished = 0;
  std::string where;
  for (size_t s = 0; s < samples.size(); ++s) {
    finished += outcomes[s].ok ? 1 : 0;
    if (stopped[s].empty()) continue;
    where += (where.empty() ? "" : ", ") + std::string("sample ") + samples[s].name + " after " +
             stopped[s];
  }
  throw DeadlineExceeded(deadline, std::to_string(finished) + " of " +
                                       std::to_string(samples.size()) + " samples (" + where + ")");
}

// Every sample's outcome and its LP work, by sample index.
struct SampleRuns {
  std::vector<SampleOutcome> outcomes;  // "not run" (ok = false) for samples never started
  std::vector<LpWork> work;
};

// Every sample's outcome and LP work, on up to options.threads threads (0: all cores). The
// nominal sample (index 0) runs first, and its rest basis starts every other sample's rest
// LP (the LPs share their shape). The start is part of what the analysis computes: on
// degenerate scenes (brick grids) the slack LP has several optima and the start basis picks
// one, so a fixed start makes each outcome the same whatever thread runs it, in any order. Samples
// are taken in index order and, after a failed one, no later sample is started: every sample before
// the first failure has its outcome. An exception is rethrown when no sample before it failed.
SampleRuns RunSamples(const Scene& scene, const Model& m, const std::vector<SeaSample>& samples,
                      const SeaOptions& options, bool local_first,
                      const std::vector<std::vector<int>>& neighbours) {
  const size_t count = samples.size();
  SampleOutcome not_run;
  not_run.ok = false;
  not_run.status = "not run";
  SampleRuns runs{std::vector<SampleOutcome>(count, not_run), std::vector<LpWork>(count)};
  for (LpWork& w : runs.work) w.deadline = options.deadline;
  std::vector<std::exception_ptr> errors(count);
  std::vector<std::string> stopped(count);  // a sample's DeadlineExceeded::finished()
  std::vector<unsigned char> nominal_basis;
  const auto run = [&](size_t s, const std::vector<unsigned char>& start,
                       std::vector<unsigned char>* rest_basis) {
    try {
      const Params prm = MakeParams(m, samples[s], options.com_fraction);
      runs.outcomes[s] = AnalyzeSample(scene, m, prm, options, local_first, neighbours, start,
                                       rest_basis, &runs.work[s]);
    } catch (const DeadlineExceeded& e) {
      stopped[s] = e.finished();
    } catch (...) {
      errors[s] = std::current_exception();
    }
    return runs.outcomes[s].ok;
  };
  const auto started = Deadline::Clock::now();
  const bool nominal_ok = count > 0 && run(0, {}, &nominal_basis);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const size_t threads =
      count < 2
          ? 1
          : std::min(count - 1, static_cast<size_t>(options.threads > 0 ? options.threads : cores));
  if (nominal_ok) RefuseIfTooSlow(options.deadline, started, count, threads);
  if (nominal_ok) {
    std::atomic<size_t> next{1};
    std::atomic<size_t> first_failed{count};
    const auto worker = [&] {
      for (size_t s = next++; s < count && s < first_failed; s = next++) {
        if (!run(s, nominal_basis, nullptr)) {
          size_t seen = first_failed;
          while (s < seen && !first_failed.compare_exchange_weak(seen, s)) {
          }
        }
      }
    };
    // Plain std::thread, not TBB as in sim/ and bench/: supportbench::core (and the Python
    // _core module built on it) stays free of TBB.
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (size_t t = 1; t < threads; ++t) {
      try {
        pool.emplace_back(worker);
      } catch (...) {
        break;  // no more threads to be had (system_error, bad_alloc): the others do the rest
      }
    }
    worker();
    for (std::thread& t : pool) t.join();
  }
  for (size_t s = 0; s < count; ++s) {
    if (errors[s]) std::rethrow_exception(errors[s]);
    if (!stopped[s].empty()) ThrowStopped(options.deadline, samples, runs.outcomes, stopped);
    if (!runs.outcomes[s].ok) break;
  }
  return runs;
}

}  // namespace

SeaAnalysis AnalyzeEquilibrium(const Scene& scene, const std::vector<Contact>& contacts,
                               const SeaOptions& options) {
  options.Validate();
  const double g = scene.gravity_W.norm();
  if (!std::isfinite(g) || !(g > 0))
    throw std::invalid_argument("gravity must be finite and non-zero");
  SeaAnalysis out;
  out.regions = ComputeContactRegions(scene, contacts, options.regions);
  for (const ContactRegion& r : out.regions) {
    if (!r.warning.empty()) {
      out.warnings.push_back(scene.objects[r.a].id + "-" + scene.objects[r.b].id + ": " +
                             r.warning);
    }
  }
  out.samples = SeaSamples(options, scene.gravity_W);
  Model m = BuildModel(scene, out.regions);
  m.grounded_at_rest = GroundedMask(m, std::vector<char>(m.bodies.size(), 0));
  const int n = static_cast<int>(m.bodies.size());
  const std::vector<std::vector<int>> neighbours = DynamicNeighbours(m);
  const int dynamic = static_cast<int>(
      std::count_if(m.bodies.begin(), m.bodies.end(), [](const Body& b) { return b.dynamic; }));
  const bool local_first = dynamic > options.local_test_above_objects;
  out.removals.resize(n);
  for (int a = 0; a < n; ++a) out.removals[a].removed = a;
  out.object_slack.assign(n, 0);

  const SampleRuns runs = RunSamples(scene, m, out.samples, options, local_first, neighbours);
  std::map<std::pair<int, int>, int> held;  // (removed, fallen) -> samples it held in
  for (size_t s = 0; s < out.samples.size(); ++s) {
    const SampleOutcome& sample = runs.outcomes[s];
    out.lp_solves += runs.work[s].solves;
    out.lp_iterations += runs.work[s].iterations;
    out.local_settled += runs.work[s].local_settled;
    if (!sample.ok) {
      out.failed = true;
      out.lp_status = "sample " + out.samples[s].name + ", " + sample.status;
      return out;
    }
    if (s == 0) out.object_slack = sample.rest_slack;
    for (int a = 0; a < n; ++a) {
      const std::vector<char>& fell = sample.fell[a];
      if (fell.empty()) continue;
      for (int b : neighbours[a]) {
        if (fell[b]) ++held[{a, b}];
      }
      if (s != 0) continue;
      for (int i = 0; i < n; ++i) {
        if (fell[i]) out.removals[a].falls.push_back(i);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (out.object_slack[i] > options.slack_tolerance) {
      out.warnings.push_back(scene.objects[i].id +
                             ": cannot balance under the nominal model (slack " +
                             Num(out.object_slack[i]) + "); judged against that slack");
    }
  }
  for (const auto& [pair, count] : held) {
    out.edges.push_back({pair.first, pair.second, count, static_cast<int>(out.samples.size())});
  }
  return out;
}

SupportGraph SeaGraph(const Scene& scene, const SeaAnalysis& analysis, bool certain_only) {
  std::vector<std::string> ids;
  for (const Object& o : scene.objects) ids.push_back(o.id);
  SupportGraph graph(ids);
  if (analysis.failed) return graph;
  for (const SeaEdgeSamples& e : analysis.edges) {
    if (scene.objects[e.to].is_static) continue;
    const bool certain = e.held == e.samples;
    if (certain_only && !certain) continue;
    graph.AddEdge(e.from, e.to, certain ? EdgeKind::kCertain : EdgeKind::kUncertain);
  }
  return graph;
}

}  // namespace supportbench
