// The least hand load of a held object (hand_load.h), on the wrench LP's arrays.
#include "core/sea/hand_load.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/check.h"
#include "core/sea/wrench_lp.h"

namespace supportbench {

using sea_internal::BuildLp;
using sea_internal::BuiltLp;
using sea_internal::kRowsPerObject;

void HandLoadOptions::Validate() const {
  ThrowUnless(std::isfinite(mu) && mu >= 0, "HandLoadOptions: mu", "finite and >= 0", mu);
  ThrowUnless(std::isfinite(grip_radius_m) && grip_radius_m > 0, "HandLoadOptions: grip_radius_m",
              "finite and > 0", grip_radius_m);
  ThrowUnless(lp_iteration_limit > 0, "HandLoadOptions: lp_iteration_limit", "> 0",
              lp_iteration_limit);
  regions.Validate();
}

namespace {

// The cost of one unit of hand force (S's weight) or torque (weight times grip radius):
// far below a unit of S's residual (cost 1), so the hand takes up all it can.
constexpr double kHandCost = 1e-3;

// Appends the hand's 12 columns (+-force, +-torque per world axis) to S's rows 0-5: force
// columns in units of W, torque columns in units of W r, torque rows over W L.
void AddHandColumns(int row0, const Eigen::Vector3d& r_W, double length_m, double grip_radius_m,
                    sea_internal::LpArrays* lp) {
  for (int kind = 0; kind < 2; ++kind) {
    for (int a = 0; a < 3; ++a) {
      for (double sign : {1.0, -1.0}) {
        const Eigen::Vector3d e = sign * Eigen::Vector3d::Unit(a);
        const Eigen::Vector3d tau =
            kind == 0 ? r_W.cross(e) / length_m : Eigen::Vector3d(e * grip_radius_m / length_m);
        if (kind == 0) {
          lp->index.push_back(row0 + a);
          lp->value.push_back(sign);
        }
        for (int row = 0; row < 3; ++row) {
          if (tau[row] == 0) continue;
          lp->index.push_back(row0 + 3 + row);
          lp->value.push_back(tau[row]);
        }
        lp->EndColumn(kHandCost);
      }
    }
  }
}

}  // namespace

HandLoad LeastHandLoad(const Scene& scene, const std::vector<Contact>& contacts, int held,
                       const Eigen::Vector3d& p_WG, int removed, const HandLoadOptions& options) {
  options.Validate();
  const int n = static_cast<int>(scene.objects.size());
  if (held < 0 || held >= n || scene.objects[held].is_static) {
    throw std::invalid_argument("LeastHandLoad: held must be a dynamic object of the " +
                                std::to_string(n) + " in the scene, got " + std::to_string(held));
  }
  if (removed < -1 || removed >= n || removed == held) {
    throw std::invalid_argument("LeastHandLoad: removed must be -1 or another of the " +
                                std::to_string(n) + " objects of the scene, got " +
                                std::to_string(removed));
  }
  // S's contacts only, its neighbours standing still (static in the model); or everything.
  std::vector<Contact> own;
  for (const Contact& c : contacts) {
    if (options.whole_scene || c.a == held || c.b == held) own.push_back(c);
  }
  sea_internal::Model m =
      sea_internal::BuildModel(scene, ComputeContactRegions(scene, own, options.regions));
  std::vector<int> c;
  std::vector<char> in_c(n, 0), gone(n, 0);
  if (removed >= 0) gone[removed] = 1;
  for (int i = 0; i < n; ++i) {
    if (!options.whole_scene) m.bodies[i].dynamic = i == held;
    if (m.bodies[i].dynamic && !gone[i]) c.push_back(i), in_c[i] = 1;
  }
  const int k_S = static_cast<int>(std::find(c.begin(), c.end(), held) - c.begin());
  sea_internal::Params prm;
  prm.mu = options.mu;
  for (const sea_internal::Body& b : m.bodies) prm.com_W.push_back(b.centroid_W);
  // S's own mass and centre of mass, as the scene gives them (not the nominal model's).
  const Object& o = scene.objects[held];
  if (o.mass_kg > 0) m.bodies[held].weight_N = o.mass_kg * scene.gravity_W.norm();
  prm.com_W[held] = o.X_WB() * o.p_BoBcm_B;
  BuiltLp built = BuildLp(m, prm, c, in_c, gone, nullptr);
  const sea_internal::Body& S = m.bodies[held];
  AddHandColumns(kRowsPerObject * k_S, p_WG - prm.com_W[held], S.length_m, options.grip_radius_m,
                 &built.lp);
  // Solve, then read the slack and the hand's columns (after the 12 slack columns).
  const sea_internal::LpModel model;
  sea_internal::LoadModel(built, options.lp_iteration_limit, model);
  sea_internal::LpWork work;
  sea_internal::SolveDual(
      model, &work, [&] { sea_internal::LoadModel(built, options.lp_iteration_limit, model); });
  HandLoad out;
  out.weight_N = S.weight_N;
  const sea_internal::ClpApi& clp = model.clp();
  if (clp.status(model.get()) != 0) {
    out.status = "Clp status " + std::to_string(clp.status(model.get())) + " on the hand LP of " +
                 scene.objects[held].id;
    return out;
  }
  const double* x = clp.primal_column_solution(model.get());
  for (int k = 0; k < 2 * kRowsPerObject; ++k) {
    out.residual += x[built.force_columns + 2 * kRowsPerObject * k_S + k];
  }
  const int hand = built.force_columns + 2 * kRowsPerObject * static_cast<int>(c.size());
  for (int a = 0; a < 3; ++a) {
    out.force_W_N[a] = S.weight_N * (x[hand + 2 * a] - x[hand + 2 * a + 1]);
    out.torque_W_Nm[a] =
        S.weight_N * options.grip_radius_m * (x[hand + 6 + 2 * a] - x[hand + 6 + 2 * a + 1]);
  }
  out.ok = true;
  out.status = "optimal";
  return out;
}

}  // namespace supportbench
