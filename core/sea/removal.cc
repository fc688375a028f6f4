// The warm-started scene LP, the local LP of large scenes, and one sample's removals
// (removal.h).
#include "core/sea/removal.h"

#include <algorithm>

namespace supportbench::sea_internal {

namespace {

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

}  // namespace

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

std::string RemovalsDone(int done, int n) {
  return std::to_string(done) + " of " + std::to_string(n) + " removals";
}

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

}  // namespace supportbench::sea_internal
