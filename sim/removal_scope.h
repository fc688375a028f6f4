// Which objects one removal of the ground truth can move, so that the
// removal simulates only those and large scenes cost about n small runs instead of n runs
// of the whole world.
//
// Contract. On a scene that passed the rest check, the removal of X simulates
//   S(X) = every static object
//        + M(X): the dynamic objects contact-connected to X through dynamic objects (pairs
//          within the ground truth's contact margin), X itself left out,
//        + every dynamic object within ReachOf(M) of an object of M, with its whole
//          dynamic contact group, repeated until nothing is added (a toppling stack that
//          hits a second one can topple that one in turn: the reach of the grown set
//          applies again).
// Objects outside S(X) are recorded as not moved. The claim is that they would not move in
// the full removal either: nothing touches them that moves, and nothing that moves can travel
// far enough to hit them, under these assumptions (sim/README.md, "Bounded removals"):
//   * energy: an object of the moving set gets no faster than free fall from the highest
//     top of the set above the lowest static top, H: v_max = sqrt(2 g H) (restitution 0;
//     levers that fling a light object, a catapult, are not bounded by this);
//   * a falling or toppling object travels at most 2 H sideways in the air (speed v_max
//     for the fall time sqrt(2 H / g)), then slides at most v_max^2 / (2 mu g) = H / mu on
//     landing (mu the smallest friction coefficient of the scene: a pair's coefficient is
//     the geometric mean of two, never below the smaller);
//   * a sphere or cylinder can roll without sliding friction for the whole run:
//     v_max * t_gt;
//   * a body's points move at most its centre of mass's travel plus twice its bounding
//     radius about the centre of mass; pairs are measured between world AABBs at rest (never
//     farther apart than the shapes), plus the contact margin.
// With no static object (nothing to measure H from) or mu = 0 the reach is infinite and the
// removal simulates the whole world. The scope is a pure function of the scene, so the
// ground truth stays identical for every thread count.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/contacts.h"
#include "core/geometry.h"

namespace supportbench {

// The reach bound of the contract: how far (metres, between world AABBs at rest) a moving
// set can affect another object. `height_m`: the set's highest top above the lowest static
// top; `friction`: the smallest coefficient of the scene; `rounds`: the set holds a sphere
// or cylinder; `radius_m`: the largest bounding radius about a centre of mass in the set.
double ReachOf_m(double height_m, double friction, bool rounds, double radius_m, double g_mps2,
                 double t_gt_s, double contact_margin_m);

class RemovalScope {
 public:
  // `contacts`: the pairs within `contact_margin_m` (core ComputeContacts on `scene`, as the
  // ground truth computes them); `t_gt_s`: the length of a removal run.
  RemovalScope(const Scene& scene, const std::vector<Contact>& contacts, double t_gt_s,
               double contact_margin_m);

  // M(X) plus what lies within reach, as above: dynamic objects, ascending scene indices,
  // never `removed` itself.
  std::vector<int> Simulated(int removed) const;
  // The SimWorld include mask of the removal: Simulated(removed) and every static object but
  // `removed`.
  std::vector<bool> IncludeMask(int removed) const;

  // |M(X)| for X = removed: the dynamic objects of the contact groups X touches (its own when
  // it is dynamic), X left out. Cheap (no reach queries): it decides whether a removal runs
  // locally (GroundTruthOptions::local_above_objects).
  int ContactSetSize(int removed) const;
  // The dynamic objects within `rings` contact hops of `removed` through dynamic objects (ring
  // 1: its dynamic contact neighbours), `removed` left out; ascending scene indices.
  std::vector<int> Rings(int removed, int rings) const;
  // Contact neighbours of object i (pairs within the contact margin), static ones included.
  const std::vector<int>& Touching(int i) const { return touch_.at(i); }
  bool IsStatic(int i) const { return static_.at(i); }

 private:
  struct Aabb_W {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero();
    Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  };
  static double Gap_m(const Aabb_W& a, const Aabb_W& b);
  // Adds the dynamic contact group of `i` to `in_set` / `members`.
  void AddGroup(int i, std::vector<bool>* in_set, std::vector<int>* members) const;
  double ReachOfSet_m(const std::vector<int>& members) const;
  // Dynamic objects not yet in the set within reach_m of object i.
  void NearbyOutside(int i, double reach_m, const std::vector<bool>& in_set,
                     std::vector<int>* found) const;

  double t_gt_s_;
  double contact_margin_m_;
  double g_mps2_;
  double lowest_static_top_m_;
  double friction_min_;
  std::vector<bool> static_;              // per object
  std::vector<bool> round_;               // sphere or cylinder
  std::vector<Aabb_W> aabbs_;             // per object, world frame, at the scene's poses
  std::vector<double> top_m_;             // highest point along -gravity, per object
  std::vector<double> radius_m_;          // bounding radius about the centre of mass
  std::vector<std::vector<int>> touch_;   // contact neighbours, per object
  std::vector<int> group_;                // dynamic contact group id, -1 for static objects
  std::vector<std::vector<int>> groups_;  // members of each group, ascending
  std::vector<int> by_lo_x_;              // dynamic objects sorted by aabbs_[i].lo.x()
  std::vector<double> lo_x_;              // aabbs_[by_lo_x_[k]].lo.x()
  double widest_x_m_ = 0;                 // largest AABB extent along x of a dynamic object
};

}  // namespace supportbench
