#include "sim/groundtruth.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "core/check.h"
#include "core/enum_names.h"
#include "scenes/json_archive.h"
#include "scenes/scene_io.h"
#include "sim/removal_scope.h"

namespace supportbench {

// The names of GtMode, one table both ways (core/enum_names.h).
constexpr EnumNames<GtMode, 3> kGtModeNames{
    "ground truth mode",
    {{{GtMode::kDirect, "direct"}, {GtMode::kReduced, "reduced"}, {GtMode::kClosure, "closure"}}}};

const char* GtModeName(GtMode mode) { return kGtModeNames.Name(mode); }

GtMode ParseGtMode(const std::string& name) { return kGtModeNames.Parse(name); }

void GroundTruthOptions::Validate() const {
  ThrowUnless(t_gt_s > 0 && t_gt_s <= 60, "ground truth: t_gt_s", "in (0, 60] seconds", t_gt_s);
  ThrowUnless(move_mm > 0 && std::isfinite(move_mm), "ground truth: move_mm", "finite and > 0",
              move_mm);
  ThrowUnless(move_deg > 0 && move_deg < 180, "ground truth: move_deg", "in (0, 180)", move_deg);
  ThrowUnless(force_window_s > 0 && force_window_s <= t_gt_s, "ground truth: force_window_s",
              "in (0, t_gt_s]", force_window_s);
  ThrowUnless(force_fraction >= 0, "ground truth: force_fraction", ">= 0", force_fraction);
  ThrowUnless(quiet_s > 0, "ground truth: quiet_s", "> 0", quiet_s);
  ThrowUnless(quiet_sample_s > 0 && quiet_sample_s <= quiet_s, "ground truth: quiet_sample_s",
              "in (0, quiet_s]", quiet_sample_s);
  ThrowUnless(quiet_move_mm > 0, "ground truth: quiet_move_mm", "> 0", quiet_move_mm);
  ThrowUnless(quiet_deg > 0, "ground truth: quiet_deg", "> 0", quiet_deg);
  ThrowUnless(contact_margin_m >= 0, "ground truth: contact_margin_m", ">= 0", contact_margin_m);
  ThrowUnless(threads >= 0 && threads <= 1024, "ground truth: threads", "in [0, 1024]", threads);
  ThrowUnless(world.time_step_s > 0 && world.time_step_s <= 0.05, "ground truth: world.time_step_s",
              "in (0, 0.05]", world.time_step_s);
  ThrowUnless(world.solver_iterations >= 1, "ground truth: world.solver_iterations", ">= 1",
              world.solver_iterations);
  ThrowUnless(local_above_objects >= 0, "ground truth: local_above_objects", ">= 0",
              local_above_objects);
  ThrowUnless(local_rings >= 1, "ground truth: local_rings", ">= 1", local_rings);
  ThrowUnless(shell_move_mm > 0 && std::isfinite(shell_move_mm), "ground truth: shell_move_mm",
              "finite and > 0", shell_move_mm);
  ThrowUnless(shell_deg > 0 && shell_deg < 180, "ground truth: shell_deg", "in (0, 180)",
              shell_deg);
  if (local_removals && !engine.local_removals) {
    throw std::invalid_argument("ground truth: local_removals: not supported by engine '" +
                                engine.name + "' (Bullet only)");
  }
}

int GroundTruth::LocalRemovals() const {
  return static_cast<int>(std::count_if(removals.begin(), removals.end(),
                                        [](const RunResult& run) { return run.attempts > 0; }));
}

const SupportGraph& GroundTruth::Graph(GtMode mode) const {
  switch (mode) {
    case GtMode::kReduced:
      return reduced;
    case GtMode::kClosure:
      return closure;
    case GtMode::kDirect:
      break;
  }
  return direct;
}

QuietWindow::QuietWindow(int num_objects, int window_samples)
    : QuietWindow(
          [num_objects] {
            std::vector<int> all(std::max(0, num_objects));
            for (int i = 0; i < num_objects; ++i) all[i] = i;
            return all;
          }(),
          num_objects, window_samples) {}

QuietWindow::QuietWindow(std::vector<int> objects, int num_objects, int window_samples)
    : window_samples_(std::max(2, window_samples)),
      objects_(std::move(objects)),
      slot_of_(std::max(0, num_objects), -1) {
  for (int k = 0; k < static_cast<int>(objects_.size()); ++k) slot_of_.at(objects_[k]) = k;
}

namespace {

template <typename World>
void AddSample(const World& world, const std::vector<int>& objects, int window_samples,
               std::vector<std::vector<Eigen::Isometry3d>>* samples) {
  std::vector<Eigen::Isometry3d> poses(objects.size());
  for (std::size_t k = 0; k < objects.size(); ++k) poses[k] = world.X_WB(objects[k]);
  samples->push_back(std::move(poses));
  if (static_cast<int>(samples->size()) > window_samples) samples->erase(samples->begin());
}

}  // namespace

void QuietWindow::Add(const SimWorld& sim) { AddSample(sim, objects_, window_samples_, &samples_); }

void QuietWindow::Add(const RunWorld& world) {
  AddSample(world, objects_, window_samples_, &samples_);
}

bool QuietWindow::Quiet(int i, double move_m, double rot_rad) const {
  if (static_cast<int>(samples_.size()) < window_samples_) return false;
  const int slot = slot_of_.at(i);
  if (slot < 0) return true;  // not watched: not in the world, it cannot move
  const Eigen::Isometry3d& last = samples_.back()[slot];
  for (const auto& sample : samples_) {
    const Eigen::Isometry3d& X = sample[slot];
    if ((X.translation() - last.translation()).norm() > move_m) return false;
    if (Eigen::AngleAxisd(X.linear().transpose() * last.linear()).angle() > rot_rad) return false;
  }
  return true;
}

double LowestStaticTop(const Scene& scene) {
  const Eigen::Vector3d up_W = -scene.gravity_W.normalized();
  double top = std::numeric_limits<double>::infinity();
  for (const Object& o : scene.objects) {
    if (!o.is_static) continue;
    const Eigen::Vector3d up_B = o.orientation_WB.conjugate() * up_W;
    top = std::min(top, up_W.dot(o.position_WB) + ShapeSupport(o.shape, up_B));
  }
  return std::isfinite(top) ? top : -std::numeric_limits<double>::infinity();
}

double LowestStaticPoint(const Scene& scene) {
  const Eigen::Vector3d up_W = -scene.gravity_W.normalized();
  double low = std::numeric_limits<double>::infinity();
  for (const Object& o : scene.objects) {
    if (!o.is_static) continue;
    const Eigen::Vector3d down_B = o.orientation_WB.conjugate() * (-up_W);
    low = std::min(low, up_W.dot(o.position_WB) - ShapeSupport(o.shape, down_B));
  }
  return std::isfinite(low) ? low : -std::numeric_limits<double>::infinity();
}

Motion RunResult::MotionOf(int i) const {
  const auto it = std::lower_bound(simulated.begin(), simulated.end(), i);
  if (it == simulated.end() || *it != i) return Motion{};
  return simulated_motions[it - simulated.begin()];
}

std::vector<int> RunResult::Moved() const {
  std::vector<int> moved;
  for (std::size_t k = 0; k < simulated.size(); ++k) {
    if (simulated_motions[k].moved) moved.push_back(simulated[k]);
  }
  return moved;
}

RunResult SimulateRun(const Scene& scene, int removed, const GroundTruthOptions& options,
                      bool allow_early_end, std::vector<RestForce>* forces) {
  std::vector<bool> include(scene.objects.size(), true);
  if (removed >= 0) include.at(removed) = false;
  return SimulateRun(scene, removed, include, options, allow_early_end, forces);
}

namespace {

// Step counts and thresholds of a run, from the options.
struct RunLimits {
  int steps = 1;         // t_gt
  int window_steps = 1;  // the force window
  int sample_steps = 1;  // between quiet-window samples
  int window_samples = 2;
  double quiet_m = 0, quiet_rad = 0;
  MotionThresholds motion;
};

RunLimits LimitsOf(const GroundTruthOptions& options) {
  RunLimits l;
  const double dt = options.world.time_step_s;
  l.steps = std::max(1, static_cast<int>(std::lround(options.t_gt_s / dt)));
  l.window_steps =
      std::clamp(static_cast<int>(std::lround(options.force_window_s / dt)), 1, l.steps);
  l.sample_steps = std::max(1, static_cast<int>(std::lround(options.quiet_sample_s / dt)));
  l.window_samples =
      1 + std::max(1, static_cast<int>(std::lround(options.quiet_s / options.quiet_sample_s)));
  l.quiet_m = 1e-3 * options.quiet_move_mm;
  l.quiet_rad = options.quiet_deg * M_PI / 180.0;
  l.motion = options.motion();
  return l;
}

// The objects a run watches, in index order: the included dynamic objects that are not
// frozen (static, frozen and removed ones cannot move).
std::vector<int> WatchedObjects(const Scene& scene, const std::vector<bool>& include,
                                const std::vector<bool>& frozen) {
  std::vector<int> watched;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const bool held = !frozen.empty() && frozen[i];
    if (include[i] && !scene.objects[i].is_static && !held) watched.push_back(i);
  }
  return watched;
}

// The motion record of the watched objects of a run: the largest motion from the start pose
// so far per object (into result->simulated_motions); an object past a motion threshold is
// decided. An object whose origin drops more than kFellOff_m below the lowest point of every
// static object has left the scene: it no longer needs to be quiet.
class MotionRecord {
 public:
  MotionRecord(const Scene& scene, const RunLimits& limits, RunResult* result)
      : limits_(limits),
        result_(result),
        decided_(result->simulated.size(), false),
        up_W_(-scene.gravity_W.normalized()),
        fell_off_height_m_(LowestStaticPoint(scene) - kFellOff_m) {
    for (int i : result->simulated) X_WB0_.push_back(scene.objects[i].X_WB());
  }

  // Updates the record from the world after a step. Sets *all_decided if every watched
  // object is decided, *all_quiet if `sample` and every object still on the scene is quiet
  // in the window (moved ones too: a knock-on fall, A removed, B slides, C falls off B, can
  // start after the undecided objects were quiet).
  void Update(const RunWorld& sim, const QuietWindow& window, bool sample, bool* all_decided,
              bool* all_quiet) {
    *all_decided = true;
    *all_quiet = sample;
    for (std::size_t k = 0; k < X_WB0_.size(); ++k) {
      const int i = result_->simulated[k];
      const Eigen::Isometry3d X = sim.X_WB(i);
      const Eigen::Isometry3d& X0 = X_WB0_[k];
      const double d = (X.translation() - X0.translation()).norm();
      const double a_deg =
          Eigen::AngleAxisd(X0.linear().transpose() * X.linear()).angle() * 180.0 / M_PI;
      Motion& motion = result_->simulated_motions[k];
      motion.move_mm = std::max(motion.move_mm, 1e3 * d);
      motion.rot_deg = std::max(motion.rot_deg, a_deg);
      if (limits_.motion.Moved(d, a_deg)) motion.moved = decided_[k] = true;
      if (!decided_[k]) *all_decided = false;
      if (*all_quiet && up_W_.dot(X.translation()) > fell_off_height_m_ &&
          !window.Quiet(i, limits_.quiet_m, limits_.quiet_rad)) {
        *all_quiet = false;
      }
    }
  }

 private:
  const RunLimits& limits_;
  RunResult* result_;
  std::vector<bool> decided_;
  std::vector<Eigen::Isometry3d> X_WB0_;
  Eigen::Vector3d up_W_;
  double fell_off_height_m_;
};

// Adds to *touched every (simulated, frozen) pair of the world in contact within margin_m.
void AddTouchedFrozen(const RunWorld& sim, const std::vector<bool>& frozen, double margin_m,
                      std::set<std::pair<int, int>>* touched) {
  for (const auto& [a, b] : sim.TouchingPairs(margin_m)) {
    if (frozen[a] != frozen[b]) touched->insert(frozen[a] ? std::pair{b, a} : std::pair{a, b});
  }
}

// A run with `frozen` objects in the world held still (empty: none); `touched_frozen`, if
// given, receives every (simulated, frozen) pair in contact within the contact margin at any
// step. The deadline is checked every step. Throws std::invalid_argument if the removed
// object is included.
RunResult SimulateMasked(const Scene& scene, int removed, const std::vector<bool>& include,
                         const std::vector<bool>& frozen, const GroundTruthOptions& options,
                         bool allow_early_end, std::vector<RestForce>* forces,
                         std::set<std::pair<int, int>>* touched_frozen) {
  const int n = static_cast<int>(scene.objects.size());
  if (removed >= 0 && include.at(removed)) {
    throw std::invalid_argument("SimulateRun: the removed object is in the include mask");
  }
  const std::unique_ptr<RunWorld> world =
      options.engine.Make(scene, options.world, include, frozen);
  RunWorld& sim = *world;
  RunResult result;
  result.removed = removed;
  result.simulated = WatchedObjects(scene, include, frozen);
  result.simulated_motions.assign(result.simulated.size(), Motion{});
  const RunLimits limits = LimitsOf(options);
  QuietWindow window(result.simulated, n, limits.window_samples);
  MotionRecord record(scene, limits, &result);

  std::map<std::pair<int, int>, double> impulse_sum;
  int step = 0;
  for (step = 1; step <= limits.steps; ++step) {
    ThrowIfPassed(options.deadline, [] { return std::string("part of a run"); });
    sim.Step();
    if (touched_frozen != nullptr) {
      AddTouchedFrozen(sim, frozen, options.contact_margin_m, touched_frozen);
    }
    const bool sample = step % limits.sample_steps == 0;
    if (sample) window.Add(sim);
    bool all_decided = true, all_quiet = sample;
    record.Update(sim, window, sample, &all_decided, &all_quiet);

    // Rest forces: applied normal impulses of the last window, summed per pair.
    if (forces != nullptr && step > limits.steps - limits.window_steps) {
      for (const SimWorld::PairImpulse& p : sim.LastStepNormalImpulses()) {
        impulse_sum[{p.a, p.b}] += p.impulse_Ns;
      }
    }

    // Early end: everything decided, or every object on the scene quiet long enough.
    if (allow_early_end && options.early_end && (all_decided || all_quiet)) break;
  }
  const double dt = options.world.time_step_s;
  result.simulated_s = std::min(step, limits.steps) * dt;

  // Rest forces (N): the summed impulses over the window's duration.
  if (forces != nullptr) {
    forces->clear();
    const double window_s = limits.window_steps * dt;
    for (const auto& [key, impulse] : impulse_sum) {
      forces->push_back({key.first, key.second, impulse / window_s});
    }
  }
  return result;
}

}  // namespace

RunResult SimulateRun(const Scene& scene, int removed, const std::vector<bool>& include,
                      const GroundTruthOptions& options, bool allow_early_end,
                      std::vector<RestForce>* forces) {
  return SimulateMasked(scene, removed, include, {}, options, allow_early_end, forces, nullptr);
}

RunResult SimulateLocalRemoval(const Scene& scene, int removed, const RemovalScope& scope,
                               const GroundTruthOptions& options) {
  const int n = static_cast<int>(scene.objects.size());
  std::vector<bool> include(n, true), simulated(n, false);
  include.at(removed) = false;
  for (int i : scope.Rings(removed, options.local_rings)) simulated[i] = true;
  const double shell_m = 1e-3 * options.shell_move_mm;
  for (int attempt = 1;; ++attempt) {
    // Everything dynamic outside the simulated set is frozen.
    std::vector<bool> frozen(n, false);
    int frozen_count = 0;
    for (int i = 0; i < n; ++i) {
      frozen[i] = i != removed && !scene.objects[i].is_static && !simulated[i];
      frozen_count += frozen[i] ? 1 : 0;
    }
    std::set<std::pair<int, int>> touched;
    RunResult run = SimulateMasked(scene, removed, include, frozen, options,
                                   /*allow_early_end=*/true, nullptr, &touched);
    run.frozen = frozen_count;
    run.attempts = attempt;

    // Disturbed: frozen objects touched, at rest or in the run, by one that moved past the
    // shell thresholds.
    std::vector<int> disturbed;
    for (std::size_t k = 0; k < run.simulated.size(); ++k) {
      const Motion& m = run.simulated_motions[k];
      if (1e-3 * m.move_mm <= shell_m && m.rot_deg <= options.shell_deg) continue;
      const int a = run.simulated[k];
      for (int f : scope.Touching(a)) {
        if (frozen[f]) disturbed.push_back(f);
      }
      for (auto it = touched.lower_bound({a, -1}); it != touched.end() && it->first == a; ++it) {
        disturbed.push_back(it->second);
      }
    }
    if (disturbed.empty()) return run;
    // They and their dynamic neighbours are simulated in the next attempt.
    for (int f : disturbed) {
      simulated[f] = true;
      for (int g : scope.Touching(f)) {
        if (g != removed && !scene.objects[g].is_static) simulated[g] = true;
      }
    }
  }
}

std::vector<int> CheckRest(const Scene& scene, const GroundTruthOptions& options, RunResult* rest) {
  RunResult run = SimulateRun(scene, -1, options, /*allow_early_end=*/false);
  std::vector<int> moved = run.Moved();
  if (rest != nullptr) *rest = std::move(run);
  return moved;
}

namespace {

// The rest check (run 0, full length, with forces) and the removals (run k > 0 removes object
// k - 1), each bounded by `scope` when given, and local (SimulateLocalRemoval) when its
// contact set is large. Each run writes only its own slot, so any thread count gives the same.
// Small scenes run all at once (both cores stay busy); large ones check rest first, so a scene
// that is not at rest costs one run instead of n + 1. Only the workers' own worlds exist at
// any time: memory grows with the thread count, not with n. Past the deadline no run starts
// and the runs under way stop at their next step; then DeadlineExceeded names what finished.
std::vector<RunResult> RunAll(const Scene& scene, const GroundTruthOptions& options,
                              const RemovalScope* scope, std::vector<RestForce>* forces,
                              const std::function<void()>& on_run_done) {
  const int n = static_cast<int>(scene.objects.size());
  std::vector<RunResult> runs(n + 1);
  std::atomic<int> removals_done{0};
  std::atomic<bool> rest_done{false}, stopped{false};
  auto run_one = [&](int k) {
    if (stopped) return;
    try {
      if (k == 0) {
        runs[0] = SimulateRun(scene, -1, options, /*allow_early_end=*/false, forces);
      } else if (scope != nullptr && options.local_removals && !scope->IsStatic(k - 1) &&
                 scope->ContactSetSize(k - 1) > options.local_above_objects) {
        runs[k] = SimulateLocalRemoval(scene, k - 1, *scope, options);
      } else if (scope != nullptr) {
        runs[k] = SimulateRun(scene, k - 1, scope->IncludeMask(k - 1), options,
                              /*allow_early_end=*/true);
      } else {
        runs[k] = SimulateRun(scene, k - 1, options, /*allow_early_end=*/true);
      }
    } catch (const DeadlineExceeded&) {
      stopped = true;
      return;
    }
    if (k == 0) {
      rest_done = true;
    } else {
      ++removals_done;
    }
    if (on_run_done) on_run_done();
  };
  const auto finished = [&] {
    return std::to_string(removals_done + (rest_done ? 1 : 0)) + " of " + std::to_string(n + 1) +
           " runs (the rest check " + (rest_done ? "done" : "not done") + ", " +
           std::to_string(removals_done) + " of " + std::to_string(n) + " removals)";
  };
  constexpr int kRestFirstObjects = 32;
  const bool rest_first = n > kRestFirstObjects;
  if (rest_first) {
    run_one(0);
    if (stopped) throw DeadlineExceeded(options.deadline, finished());
    if (!runs[0].Moved().empty() && !options.removals_when_not_at_rest) return runs;
  }
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(rest_first ? 1 : 0, n + 1, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int k = r.begin(); k < r.end(); ++k) run_one(k);
        },
        tbb::simple_partitioner());
  });
  if (stopped) throw DeadlineExceeded(options.deadline, finished());
  return runs;
}

// Direct and reduced graphs from R, the rest forces and the contact pairs.
void AddDirectAndReduced(const Scene& scene, const GroundTruthOptions& options, GroundTruth* gt) {
  // Direct: R edges between objects touching at rest with enough normal force.
  const double g = scene.gravity_W.norm();
  std::map<std::pair<int, int>, double> force_of;
  for (const RestForce& f : gt->rest_forces) force_of[{f.a, f.b}] = f.force_N;
  for (const Edge& e : gt->removal.Edges()) {
    const Object& a = scene.objects[e.from];
    const Object& b = scene.objects[e.to];
    double lighter = 0;
    if (!a.is_static && !b.is_static) {
      lighter = std::min(a.mass_kg, b.mass_kg);
    } else if (!a.is_static || !b.is_static) {
      lighter = a.is_static ? b.mass_kg : a.mass_kg;
    } else {
      continue;
    }
    const auto it = force_of.find({std::min(e.from, e.to), std::max(e.from, e.to)});
    if (it != force_of.end() && it->second > options.force_fraction * lighter * g) {
      gt->direct.AddEdge(e.from, e.to, EdgeKind::kCertain);
    }
  }

  // Reduced: transitive reduction on the condensation, then only pairs in contact.
  std::set<std::pair<int, int>> in_contact;
  for (const Contact& c : gt->contacts) in_contact.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
  for (const Edge& e : gt->removal.TransitiveReduction().Edges()) {
    if (in_contact.count({std::min(e.from, e.to), std::max(e.from, e.to)})) {
      gt->reduced.AddEdge(e.from, e.to, EdgeKind::kCertain);
    }
  }
}

}  // namespace

GroundTruth ComputeGroundTruth(const Scene& scene, const GroundTruthOptions& options,
                               const std::function<void()>& on_run_done) {
  options.Validate();
  const int n = static_cast<int>(scene.objects.size());
  GroundTruth gt;
  for (const Object& obj : scene.objects) gt.ids.push_back(obj.id);

  // Contact pairs first: the removal scopes are built from them.
  gt.contacts = ComputeContacts(scene, ContactOptions{options.contact_margin_m});
  std::unique_ptr<RemovalScope> scope;
  if (options.bounded_removals) {
    scope = std::make_unique<RemovalScope>(scene, gt.contacts, options.t_gt_s,
                                           options.contact_margin_m);
  }
  std::vector<RunResult> runs = RunAll(scene, options, scope.get(), &gt.rest_forces, on_run_done);

  // Rest check verdict.
  gt.rest = std::move(runs[0]);
  gt.not_at_rest = gt.rest.Moved();
  gt.removal = SupportGraph(gt.ids);
  gt.direct = SupportGraph(gt.ids);
  gt.reduced = SupportGraph(gt.ids);
  gt.closure = SupportGraph(gt.ids);
  if (!gt.at_rest() && !options.removals_when_not_at_rest) return gt;

  // Removal relation R (objects that moved in the rest check are no target: see
  // removals_when_not_at_rest).
  std::vector<bool> unstable(n, false);
  for (int i : gt.not_at_rest) unstable[i] = true;
  for (int k = 1; k <= n; ++k) gt.removals.push_back(std::move(runs[k]));
  for (int x = 0; x < n; ++x) {
    for (int y : gt.removals[x].Moved()) {
      if (!unstable[y]) gt.removal.AddEdge(x, y, EdgeKind::kCertain);
    }
  }
  gt.closure = gt.removal;
  AddDirectAndReduced(scene, options, &gt);
  return gt;
}

namespace {

nlohmann::json EdgesJson(const SupportGraph& graph) {
  nlohmann::json out = nlohmann::json::array();
  for (const Edge& e : graph.EdgesByName()) {
    out.push_back({{"from", graph.nodes()[e.from]}, {"to", graph.nodes()[e.to]}});
  }
  return out;
}

nlohmann::json RunJson(const GroundTruth& gt, const RunResult& run) {
  nlohmann::json motions = nlohmann::json::array();
  nlohmann::json moved = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(gt.ids.size()); ++i) {
    if (i == run.removed) continue;
    const Motion m = run.MotionOf(i);
    motions.push_back(
        {{"id", gt.ids[i]}, {"move_mm", m.move_mm}, {"rot_deg", m.rot_deg}, {"moved", m.moved}});
    if (m.moved) moved.push_back(gt.ids[i]);
  }
  // simulated_objects: the dynamic objects in the run's world (a bounded removal leaves out
  // what it cannot move; their motions read zero).
  nlohmann::json out = {{"motions", motions},
                        {"moved", moved},
                        {"simulated_objects", run.simulated.size()},
                        {"simulated_s", run.simulated_s}};
  if (run.removed >= 0) out["removed"] = gt.ids[run.removed];
  // A local removal: the objects it held frozen and the runs it took (absent otherwise, so
  // details of scenes without local removals keep their bytes).
  if (run.attempts > 0) {
    out["frozen_objects"] = run.frozen;
    out["local_attempts"] = run.attempts;
  }
  return out;
}

}  // namespace

std::string GroundTruthDetailsJson(const GroundTruth& gt, const GroundTruthOptions& options) {
  nlohmann::json doc;
  doc["format"] = "supportbench.groundtruth_details";
  doc["version"] = 1;
  doc["nodes"] = gt.ids;
  // The recorded removal parameters and world, flat, with how removals ran and Bullet's version.
  doc["options"] = ToJson(options);
  doc["options"].update(ToJson(options.world));
  doc["options"]["bounded_removals"] = options.bounded_removals;
  doc["options"]["bullet_version"] = BulletVersion();
  // Another engine than Bullet: its name (Bullet's details keep their bytes).
  if (!options.engine.is_bullet()) doc["options"]["engine"] = options.engine.name;
  // The local-removal options, when a removal ran locally (sim/README.md, "Local removals").
  if (gt.LocalRemovals() > 0) {
    doc["options"]["local_above_objects"] = options.local_above_objects;
    doc["options"]["local_rings"] = options.local_rings;
    doc["options"]["shell_move_mm"] = options.shell_move_mm;
    doc["options"]["shell_deg"] = options.shell_deg;
  }
  doc["at_rest"] = gt.at_rest();
  nlohmann::json not_at_rest = nlohmann::json::array();
  for (int i : gt.not_at_rest) not_at_rest.push_back(gt.ids[i]);
  doc["not_at_rest"] = not_at_rest;
  doc["rest_check"] = RunJson(gt, gt.rest);
  nlohmann::json removals = nlohmann::json::array();
  for (const RunResult& run : gt.removals) removals.push_back(RunJson(gt, run));
  doc["removals"] = removals;
  doc["R"] = EdgesJson(gt.removal);
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& c : gt.contacts) {
    contacts.push_back(
        {{"a", gt.ids[c.a]}, {"b", gt.ids[c.b]}, {"distance_mm", 1e3 * c.distance_m}});
  }
  doc["contact_pairs"] = contacts;
  nlohmann::json forces = nlohmann::json::array();
  for (const RestForce& f : gt.rest_forces) {
    forces.push_back({{"a", gt.ids[f.a]}, {"b", gt.ids[f.b]}, {"force_n", f.force_N}});
  }
  doc["rest_forces"] = forces;
  return doc.dump(2) + "\n";
}

std::string GroundTruthGraphJson(const GroundTruth& gt, GtMode mode) {
  GraphDocument doc;
  doc.graph = gt.Graph(mode);
  doc.kind = "ground_truth";
  doc.gt_mode = GtModeName(mode);
  std::string text = GraphToJson(doc);
  if (text.empty() || text.back() != '\n') text += '\n';
  // Local removals are approximate: the file says how many ran (readers ignore the key).
  const int local = gt.LocalRemovals();
  if (local > 0) {
    nlohmann::json marked = nlohmann::json::parse(text);
    marked["local_removals"] = local;
    text = marked.dump(2) + "\n";
  }
  return text;
}

std::string NotAtRestMessage(const Scene& scene, const GroundTruth& gt,
                             const GroundTruthOptions& options, const std::string& source) {
  // Each moving object with how far it went; ExcerptList bounds the line (ids and count).
  std::vector<std::string> moved;
  char buf[720];  // two %.1f of any double fit
  for (int i : gt.not_at_rest) {
    const Motion m = gt.rest.MotionOf(i);
    std::snprintf(buf, sizeof(buf), " (moved %.1f mm, turned %.1f deg)", m.move_mm, m.rot_deg);
    moved.push_back(Excerpt(scene.objects[i].id) + buf);
  }
  char limits[200];  // three %g of at most 13 characters each fit
  std::snprintf(limits, sizeof(limits),
                "within %g s these objects moved more than %g mm or turned more than %g deg: ",
                options.t_gt_s, options.move_mm, options.move_deg);
  return source + ": scene is not at rest: with nothing removed, " + limits +
         ExcerptList(moved, 10, 300);
}

}  // namespace supportbench
