// Joint-space motion planning with OMPL (Debian's libompl-dev 1.5): RRT-Connect between two
// configurations, then a deterministic shortcut pass, with a caller's validity check (the
// whole-body collision model) deciding which configurations are free.
//
// Determinism: the same inputs give the same path, in any process, on any thread, whatever
// other plans ran before. OMPL's own random generators draw from one process-wide seed
// sequence, so this planner samples with its own seeded generator (a state sampler of its
// own), uses linear nearest-neighbour search (GNAT picks pivots at random) and shortcuts the
// path itself (OMPL's PathSimplifier draws from a generator it keeps private). The budget is
// counted in planner iterations; the wall-clock budget is a safety net, and a plan that hits it
// says so (`stopped_by_time`), since only that case can depend on the machine's load.
//
// Units: joint positions in rad (every joint of the robot is revolute).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace supportbench {

struct PlannerOptions {
  // Wall-clock safety budget per plan (s). Must be > 0 and finite. Only a safety net: the
  // iteration budget ends a search deterministically, and a clock stop makes a run's record
  // depend on the machine's load (at 2 s, one of the default set's 227 runs stopped by the clock
  // with a build beside it; none of 1479 idle runs of three sets did), so it sits far above 4000
  // iterations' time on an idle machine.
  double time_budget_s = 10.0;
  // RRT-Connect iterations (one sample, two tree extensions each) before giving up.
  int max_iterations = 4000;
  // RRT-Connect's extension length, in joint space (rad, Euclidean over all joints).
  double range_rad = 0.5;
  // Motions are checked at configurations at most this far apart (rad, Euclidean).
  double check_step_rad = 0.03;
  // Shortcut attempts after a path is found (0: keep RRT-Connect's path as it is).
  int shortcut_attempts = 60;
  // Seed of the planner's sampler and of the shortcut pass.
  std::uint64_t seed = 1;
  // Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

// A configuration's validity: true when it is free (the planner never calls it concurrently).
using ValidityCheck = std::function<bool(const Eigen::VectorXd& q)>;

struct PlanResult {
  bool solved = false;
  // Waypoints from start to goal (both included), each motion between two consecutive ones
  // valid at check_step_rad. Empty when not solved.
  std::vector<Eigen::VectorXd> path;
  // Why not solved: "start in collision", "goal in collision", "no plan within N iterations",
  // "no plan within the time budget of T s".
  std::string why;
  bool direct = false;           // the straight line was free: no sampling was needed
  bool stopped_by_time = false;  // the wall-clock budget ended the search
  int iterations = 0;
  long validity_checks = 0;
  double planning_s = 0;  // wall-clock time of the whole call
};

// Plans from q_start to q_goal within the box [lower, upper]. Throws std::invalid_argument
// when sizes differ, a bound is not finite or lower > upper, or the options are invalid; a
// start or goal outside the bounds is clamped into them first. Not finding a path is an
// outcome (`solved == false` with `why`), never an error.
PlanResult PlanJointPath(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         const ValidityCheck& is_valid, const PlannerOptions& options = {});

// Whether the straight joint-space motion a -> b is valid at check_step_rad (both ends
// included). Counts the checks it makes into *checks when given.
bool MotionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const ValidityCheck& is_valid,
                 double check_step_rad, long* checks = nullptr);

}  // namespace supportbench
