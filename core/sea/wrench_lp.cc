// The contact-wrench LP's model and arrays, and its solves in Clp (wrench_lp.h).
#include "core/sea/wrench_lp.h"

#include <algorithm>

namespace supportbench::sea_internal {

namespace {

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

}  // namespace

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

LpResult SolveLp(const Model& m, const Params& prm, const std::vector<int>& c,
                 const std::vector<char>& in_c, const std::vector<char>& gone,
                 const PatchForces* fixed, bool want_forces, int iteration_limit, LpWork* work) {
  const BuiltLp built = BuildLp(m, prm, c, in_c, gone, fixed);
  const LpModel model;
  LoadModel(built, iteration_limit, model);
  SolveDual(model, work, [&] { LoadModel(built, iteration_limit, model); });
  return ReadResult(model, built, m, prm, c, want_forces);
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

}  // namespace supportbench::sea_internal
