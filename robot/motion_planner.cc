#include "robot/motion_planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>

#include "core/check.h"

namespace supportbench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// A uniform double in [0, 1) from raw mt19937_64 output (std distributions differ between
// standard libraries; stack.md pitfall 8).
double Uniform01(std::mt19937_64& gen) { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }

// A standard normal by Box-Muller from raw draws.
double Normal(std::mt19937_64& gen) {
  const double u1 = 1.0 - Uniform01(gen);  // (0, 1]
  const double u2 = Uniform01(gen);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

// OMPL's state sampler with a generator of its own, seeded per plan, so that what is sampled
// does not depend on OMPL's process-wide seed sequence.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::StateSampler(space), gen_(seed) {}

  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < b.low.size(); ++i) {
      s->values[i] = b.low[i] + (b.high[i] - b.low[i]) * Uniform01(gen_);
    }
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* c = near->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < b.low.size(); ++i) {
      const double v = c->values[i] + distance * (2 * Uniform01(gen_) - 1);
      s->values[i] = std::clamp(v, b.low[i], b.high[i]);
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* m = mean->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < b.low.size(); ++i) {
      s->values[i] = std::clamp(m->values[i] + stddev * Normal(gen_), b.low[i], b.high[i]);
    }
  }

 private:
  std::mt19937_64 gen_;
};

// OMPL logs every plan's start and end to stderr; this library reports through PlanResult.
void SilenceOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

// The checked inputs of PlanJointPath: bounds and the clamped start and goal.
void CheckInput(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                const PlannerOptions& options) {
  options.Validate();
  const Eigen::Index n = lower.size();
  ThrowUnless(n > 0 && upper.size() == n && q_start.size() == n && q_goal.size() == n,
              "PlanJointPath: sizes", "equal and > 0 (lower, upper, start, goal)",
              static_cast<double>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    ThrowUnless(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] < upper[i],
                "PlanJointPath: bounds of joint " + std::to_string(i), "finite, lower < upper",
                upper[i] - lower[i]);
    ThrowUnless(std::isfinite(q_start[i]) && std::isfinite(q_goal[i]),
                "PlanJointPath: start and goal of joint " + std::to_string(i), "finite",
                q_start[i] + q_goal[i]);
  }
}

// Random shortcuts between waypoints i < j (seeded), then a greedy pass from the start that
// joins each waypoint to the farthest later one it sees directly.
void Shortcut(std::vector<Eigen::VectorXd>* path, const ValidityCheck& is_valid,
              const PlannerOptions& options, long* checks) {
  std::mt19937_64 gen(options.seed ^ 0x9e3779b97f4a7c15ull);
  for (int a = 0; a < options.shortcut_attempts && path->size() > 2; ++a) {
    const std::size_t n = path->size();
    std::size_t i = static_cast<std::size_t>(gen() % n), j = static_cast<std::size_t>(gen() % n);
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    if (MotionValid((*path)[i], (*path)[j], is_valid, options.check_step_rad, checks)) {
      path->erase(path->begin() + static_cast<long>(i) + 1, path->begin() + static_cast<long>(j));
    }
  }
  std::vector<Eigen::VectorXd> out = {path->front()};
  std::size_t i = 0;
  while (i + 1 < path->size()) {
    std::size_t j = path->size() - 1;
    while (j > i + 1 &&
           !MotionValid((*path)[i], (*path)[j], is_valid, options.check_step_rad, checks)) {
      --j;
    }
    out.push_back((*path)[j]);
    i = j;
  }
  *path = std::move(out);
}

// RRT-Connect over the box [lower, upper]; fills result->path when an exact solution exists.
void RunRrtConnect(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                   const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                   const ValidityCheck& is_valid, const PlannerOptions& options,
                   std::chrono::steady_clock::time_point t0, PlanResult* result) {
  const unsigned n = static_cast<unsigned>(lower.size());
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned i = 0; i < n; ++i) {
    bounds.setLow(i, lower[i]);
    bounds.setHigh(i, upper[i]);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  space->setLongestValidSegmentFraction(
      std::min(1.0, options.check_step_rad / space->getMaximumExtent()));

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    ++result->validity_checks;
    return is_valid(Eigen::Map<const Eigen::VectorXd>(v->values, n));
  });
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  for (unsigned i = 0; i < n; ++i) {
    start[i] = q_start[i];
    goal[i] = q_goal[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(options.range_rad);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  planner->setProblemDefinition(pdef);
  planner->setup();

  // The iteration budget ends the search deterministically; the clock only as a safety net.
  const ob::PlannerTerminationCondition ptc([&] {
    if (result->iterations >= options.max_iterations) return true;
    ++result->iterations;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > options.time_budget_s) result->stopped_by_time = true;
    return result->stopped_by_time;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return;
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (const ob::State* s : path->getStates()) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    result->path.emplace_back(Eigen::Map<const Eigen::VectorXd>(v->values, n));
  }
}

}  // namespace

void PlannerOptions::Validate() const {
  ThrowUnless(time_budget_s > 0 && std::isfinite(time_budget_s), "PlannerOptions: time_budget_s",
              "finite and > 0", time_budget_s);
  ThrowUnless(max_iterations > 0, "PlannerOptions: max_iterations", "> 0", max_iterations);
  ThrowUnless(range_rad > 0 && std::isfinite(range_rad), "PlannerOptions: range_rad",
              "finite and > 0", range_rad);
  ThrowUnless(check_step_rad > 0 && std::isfinite(check_step_rad), "PlannerOptions: check_step_rad",
              "finite and > 0", check_step_rad);
  ThrowUnless(shortcut_attempts >= 0, "PlannerOptions: shortcut_attempts", ">= 0",
              shortcut_attempts);
}

bool MotionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const ValidityCheck& is_valid,
                 double check_step_rad, long* checks) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / check_step_rad)));
  for (int k = 0; k <= steps; ++k) {
    if (checks) ++*checks;
    if (!is_valid(a + (b - a) * (static_cast<double>(k) / steps))) return false;
  }
  return true;
}

PlanResult PlanJointPath(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         const ValidityCheck& is_valid, const PlannerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckInput(q_start, q_goal, lower, upper, options);
  SilenceOmpl();
  const Eigen::VectorXd start = q_start.cwiseMax(lower).cwiseMin(upper);
  const Eigen::VectorXd goal = q_goal.cwiseMax(lower).cwiseMin(upper);
  PlanResult result;
  auto finish = [&](PlanResult& r) -> PlanResult {
    r.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::move(r);
  };

  // Ends first, then the straight line, then RRT-Connect and the shortcut pass.
  ++result.validity_checks;
  if (!is_valid(start)) {
    result.why = "start in collision";
    return finish(result);
  }
  ++result.validity_checks;
  if (!is_valid(goal)) {
    result.why = "goal in collision";
    return finish(result);
  }
  if (MotionValid(start, goal, is_valid, options.check_step_rad, &result.validity_checks)) {
    result.solved = result.direct = true;
    result.path = {start, goal};
    return finish(result);
  }
  RunRrtConnect(start, goal, lower, upper, is_valid, options, t0, &result);
  if (result.path.empty()) {
    result.why =
        result.stopped_by_time
            ? "no plan within the time budget of " + std::to_string(options.time_budget_s) + " s"
            : "no plan within " + std::to_string(options.max_iterations) + " iterations";
    return finish(result);
  }
  Shortcut(&result.path, is_valid, options, &result.validity_checks);
  result.solved = true;
  return finish(result);
}

}  // namespace supportbench
