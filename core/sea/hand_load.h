// The least load a hand must take up to hold an object in static equilibrium once another
// object is gone: the contact-wrench LP of core/sea/wrench_lp.h over the held object alone,
// plus a hand wrench at the grip point. Used by the robot's support detection (robot/execute.h
// ReadSensor): a held S whose support T was real loads the hand about this much when T goes.
//
// Frames: W world. Units SI; S's mass and centre of mass as the scene gives them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/contact_region.h"
#include "core/contacts.h"
#include "core/geometry.h"

namespace supportbench {

struct HandLoadOptions {
  double mu = 0.5;  // friction at S's remaining contacts (the scenes' default)
  // The hand's torque scale: a torque of F * grip_radius_m costs as much as a force F (the
  // securing grip's torque limit is its force limit times this radius, robot/execute.h).
  double grip_radius_m = 0.045;
  // false: S alone, its neighbours standing still (each pushes with whatever force in its
  // friction pyramid balances S). true: the whole scene, every dynamic object balanced too
  // (each at the cost of its residual, as S's), so a neighbour only pushes on S with what its
  // own supports give it.
  bool whole_scene = false;
  RegionOptions regions;
  int lp_iteration_limit = 100000;
  // Throws std::invalid_argument naming the bad field and value.
  void Validate() const;
};

// The hand's share: its force on S (N) and torque on S about the grip point (N m), world
// frame; S's weight (N); the residual S keeps unbalanced even with the hand (L1 slack
// of its balance rows over weight and weight times bounding radius; 0 when the hand can hold
// it). ok = false with Clp's status when the LP did not solve.
struct HandLoad {
  bool ok = false;
  std::string status;
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();
  double weight_N = 0;
  double residual = 0;
};

// The hand wrench at p_WG (on object `held`) of least cost |F|_1 / W + |tau|_1 / (W r) (W:
// S's weight, r: grip_radius_m) that keeps `held` in equilibrium (and, with whole_scene, keeps
// every object's residual least first) with `removed` gone (-1: none) and the contacts
// `contacts` (ComputeContacts of the scene) in friction pyramids. With whole_scene false,
// a lower bound on what a hand holding S still has to carry.
// Throws std::invalid_argument for a bad index, a static `held` or bad options.
HandLoad LeastHandLoad(const Scene& scene, const std::vector<Contact>& contacts, int held,
                       const Eigen::Vector3d& p_WG, int removed, const HandLoadOptions& options);

}  // namespace supportbench
