#include "sim/settle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/check.h"
#include "core/enum_names.h"
#include "core/format.h"
#include "scenes/scene_io.h"
#include "sim/world.h"

namespace supportbench {
namespace {

// What ends a settle or hold run at this step for dynamic object i: an explosion (faster than
// explode_speed_mps, or not finite), a fall (origin kFellOff_m below the lowest point of any
// static object, as in the ground truth: low on a tilted slab is still on it),
// or nothing (kSettled).
SettleStatus StepFailure(const SimWorld& sim, int i, double explode_speed_mps,
                         const Eigen::Vector3d& up_W, double lowest_static_m) {
  const double v = sim.v_WBcm(i).norm();
  const Eigen::Vector3d p = sim.X_WB(i).translation();
  if (!std::isfinite(v) || !p.allFinite() || v > explode_speed_mps) return SettleStatus::kExploded;
  if (up_W.dot(p) < lowest_static_m - kFellOff_m) return SettleStatus::kOffTable;
  return SettleStatus::kSettled;
}

// "7.00"
std::string TwoDecimals(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

}  // namespace

void SettleOptions::Validate() const {
  ThrowUnless(std::isfinite(max_s) && max_s > 0 && max_s <= 600, "settle max_s",
              "in (0, 600] seconds", max_s);
  ThrowUnless(std::isfinite(min_s) && min_s >= 0 && min_s <= max_s, "settle min_s", "in [0, max_s]",
              min_s);
  ThrowUnless(std::isfinite(quiet_s) && quiet_s > 0 && quiet_s <= max_s, "settle quiet_s",
              "in (0, max_s]", quiet_s);
  ThrowUnless(std::isfinite(explode_speed_mps) && explode_speed_mps > 0, "settle explode_speed_mps",
              "positive", explode_speed_mps);
  ThrowUnless(max_rounds >= 1 && max_rounds <= 100, "settle max_rounds", "in [1, 100]", max_rounds);
  gt.Validate();
}

// The names of SettleStatus, one table both ways (core/enum_names.h).
constexpr EnumNames<SettleStatus, 5> kSettleStatusNames{
    "settle status",
    {{{SettleStatus::kSettled, "settled"},
      {SettleStatus::kExploded, "exploded"},
      {SettleStatus::kOffTable, "off table"},
      {SettleStatus::kNotSettled, "not settled"},
      {SettleStatus::kNotAtRest, "not at rest"}}}};

const char* SettleStatusName(SettleStatus status) { return kSettleStatusNames.Name(status); }

double SettleBound_s(const SettleOptions& options) {
  return options.max_rounds * (options.max_s + options.gt.t_gt_s);
}

SettleResult SettleOnce(const Scene& scene, const SettleOptions& options,
                        const SettleProgress& on_progress) {
  SimWorld sim(scene, options.gt.world);
  const int n = sim.num_objects();
  const GroundTruthOptions& gt = options.gt;
  const double dt = gt.world.time_step_s;
  const int max_steps = static_cast<int>(std::lround(options.max_s / dt));
  const int min_steps = static_cast<int>(std::lround(options.min_s / dt));
  const int sample_steps = std::max(1, static_cast<int>(std::lround(gt.quiet_sample_s / dt)));
  QuietWindow window(
      n, 1 + std::max(1, static_cast<int>(std::lround(options.quiet_s / gt.quiet_sample_s))));
  const double quiet_m = 1e-3 * gt.quiet_move_mm;
  const double quiet_rad = gt.quiet_deg * M_PI / 180.0;
  const Eigen::Vector3d up_W = -scene.gravity_W.normalized();
  const double lowest_static_m = LowestStaticPoint(scene);

  SettleResult result;
  auto fail = [&](SettleStatus status, std::vector<int> who, int step) {
    result.status = status;
    result.offenders = std::move(who);
    result.simulated_s = step * dt;
    result.scene = sim.CurrentScene();
    return result;
  };
  // Each step: explosion (too fast or not finite) and falling off the table end the run at
  // once; every sample, the run ends when all dynamic objects are quiet (after min_s).
  for (int step = 1; step <= max_steps; ++step) {
    ThrowIfPassed(gt.deadline, [] { return std::string("part of a settling run"); });
    sim.Step();
    const bool sample = step % sample_steps == 0 || step == max_steps;
    if (sample) window.Add(sim);
    if (sample && on_progress) on_progress(step * dt);
    std::vector<int> exploded, fell, moving;
    for (int i = 0; i < n; ++i) {
      if (scene.objects[i].is_static) continue;
      const SettleStatus failure =
          StepFailure(sim, i, options.explode_speed_mps, up_W, lowest_static_m);
      if (failure == SettleStatus::kExploded) {
        exploded.push_back(i);
      } else if (failure == SettleStatus::kOffTable) {
        fell.push_back(i);
      } else if (sample && !window.Quiet(i, quiet_m, quiet_rad)) {
        moving.push_back(i);
      }
    }
    if (!exploded.empty()) return fail(SettleStatus::kExploded, exploded, step);
    if (!fell.empty()) return fail(SettleStatus::kOffTable, fell, step);
    if (sample && step >= min_steps && moving.empty()) {
      result.simulated_s = step * dt;
      result.scene = sim.CurrentScene();
      // At rest, but below every static object: nothing holds it there, off the table.
      std::vector<int> below;
      for (int i = 0; i < n; ++i) {
        if (!scene.objects[i].is_static &&
            up_W.dot(result.scene.objects[i].position_WB) < lowest_static_m) {
          below.push_back(i);
        }
      }
      if (!below.empty()) return fail(SettleStatus::kOffTable, below, step);
      return result;
    }
    if (step == max_steps) return fail(SettleStatus::kNotSettled, moving, step);
  }
  return fail(SettleStatus::kNotSettled, {}, 0);
}

namespace {

// One horizon round: objects past the move thresholds (largest motion from the start pose),
// or the first explosion or fall. `end` receives the poses reached.
SettleResult HorizonRound(const Scene& scene, double horizon_s, const SettleOptions& options,
                          Scene* end) {
  SimWorld sim(scene, options.gt.world);
  const int n = sim.num_objects();
  const GroundTruthOptions& gt = options.gt;
  const int steps = std::max(1, static_cast<int>(std::lround(horizon_s / gt.world.time_step_s)));
  const MotionThresholds motion = gt.motion();
  const Eigen::Vector3d up_W = -scene.gravity_W.normalized();
  const double lowest_static_m = LowestStaticPoint(scene);
  std::vector<bool> moved(n, false);
  SettleResult result;
  result.status = SettleStatus::kSettled;
  for (int step = 1; step <= steps; ++step) {
    sim.Step();
    std::vector<int> exploded, fell;
    for (int i = 0; i < n; ++i) {
      if (scene.objects[i].is_static) continue;
      const SettleStatus failure =
          StepFailure(sim, i, options.explode_speed_mps, up_W, lowest_static_m);
      if (failure == SettleStatus::kExploded) exploded.push_back(i);
      if (failure == SettleStatus::kOffTable) fell.push_back(i);
      const Eigen::Isometry3d X_WB = sim.X_WB(i);
      const Eigen::Isometry3d X_WB0 = scene.objects[i].X_WB();
      const double d = (X_WB.translation() - X_WB0.translation()).norm();
      const double a_deg =
          Eigen::AngleAxisd(X_WB0.linear().transpose() * X_WB.linear()).angle() * 180.0 / M_PI;
      if (motion.Moved(d, a_deg)) moved[i] = true;
    }
    if (!exploded.empty() || !fell.empty()) {
      result.status = exploded.empty() ? SettleStatus::kOffTable : SettleStatus::kExploded;
      result.offenders = exploded.empty() ? fell : exploded;
      result.simulated_s = step * gt.world.time_step_s;
      *end = sim.CurrentScene();
      return result;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (moved[i]) result.offenders.push_back(i);
  }
  if (!result.offenders.empty()) result.status = SettleStatus::kNotAtRest;
  result.simulated_s = steps * gt.world.time_step_s;
  *end = sim.CurrentScene();
  return result;
}

}  // namespace

SettleResult HoldOverHorizon(const Scene& scene, double horizon_s, int rounds,
                             const SettleOptions& options) {
  ThrowUnless(std::isfinite(horizon_s) && horizon_s > 0 && horizon_s <= 600, "horizon_s",
              "in (0, 600] seconds", horizon_s);
  ThrowUnless(rounds >= 1 && rounds <= 100, "horizon rounds", "in [1, 100]", rounds);
  SettleResult total;
  Scene current = scene;
  for (int round = 1; round <= rounds; ++round) {
    Scene end;
    SettleResult once = HorizonRound(current, horizon_s, options, &end);
    total.simulated_s += once.simulated_s;
    total.rounds = round;
    total.status = once.status;
    total.offenders = once.offenders;
    total.scene = current;
    if (once.status != SettleStatus::kNotAtRest) return total;
    // Crept: go on from where the creep led, as a scene file would hold it.
    current = ParseScene(SceneToJson(end), "heap after creeping");
  }
  return total;
}

SettleResult SettleToRest(const Scene& scene, const SettleOptions& options,
                          const SettleProgress& on_progress) {
  options.Validate();
  SettleResult total;
  Scene current = scene;
  // Past the deadline: what finished, as "1 of at most 4 rounds (round 2 stopped in its rest
  // check; 7.00 s simulated)".
  const auto stopped = [&](int round, const char* phase) {
    return DeadlineExceeded(options.gt.deadline,
                            std::to_string(round - 1) + " of at most " +
                                std::to_string(options.max_rounds) + " rounds (round " +
                                std::to_string(round) + " stopped " + phase + "; " +
                                TwoDecimals(total.simulated_s) + " s simulated before it)");
  };
  for (int round = 1; round <= options.max_rounds; ++round) {
    SettleResult once;
    try {
      once = SettleOnce(current, options, [&](double s) {
        if (on_progress) on_progress(total.simulated_s + s);
      });
    } catch (const DeadlineExceeded&) {
      throw stopped(round, "while settling");
    }
    total.simulated_s += once.simulated_s;
    total.rounds = round;
    // An explosion or a fall ends it. A scene still creeping at max_s (balls and lying
    // cylinders roll by millimetres per second in a heap) goes on to the rest check, which
    // decides, as it does for generated heaps.
    const bool creeping = once.status == SettleStatus::kNotSettled;
    if (once.status != SettleStatus::kSettled && !creeping) {
      once.simulated_s = total.simulated_s;
      once.rounds = round;
      return once;
    }
    // Exactly what a scene file holds, then the rest check on it.
    current = ParseScene(SceneToJson(once.scene), "settled scene");
    std::vector<int> moved;
    try {
      moved = CheckRest(current, options.gt);
    } catch (const DeadlineExceeded&) {
      throw stopped(round, "in its rest check");
    }
    total.simulated_s += options.gt.t_gt_s;
    if (on_progress) on_progress(total.simulated_s);
    total.scene = current;
    if (moved.empty()) {
      total.status = SettleStatus::kSettled;
      total.offenders.clear();
      return total;
    }
    total.status = creeping ? SettleStatus::kNotSettled : SettleStatus::kNotAtRest;
    total.offenders = creeping ? once.offenders : moved;
  }
  return total;
}

std::vector<ObjectMove> MovedObjects(const Scene& before, const Scene& after, double move_mm,
                                     double move_deg) {
  if (before.objects.size() != after.objects.size()) {
    throw std::invalid_argument("MovedObjects: the scenes have " +
                                std::to_string(before.objects.size()) + " and " +
                                std::to_string(after.objects.size()) + " objects");
  }
  std::vector<ObjectMove> out;
  for (std::size_t i = 0; i < before.objects.size(); ++i) {
    const Object& a = before.objects[i];
    if (a.is_static) continue;
    const Object& b = after.objects[i];
    ObjectMove m;
    m.index = static_cast<int>(i);
    m.move_mm = 1e3 * (b.position_WB - a.position_WB).norm();
    m.turn_deg = a.orientation_WB.angularDistance(b.orientation_WB) * 180.0 / M_PI;
    // Not finite (an exploded scene) counts as moved.
    if (!(m.move_mm <= move_mm) || !(m.turn_deg <= move_deg)) out.push_back(m);
  }
  return out;
}

std::string SettleReportJson(const Scene& before, const SettleResult& result, double move_mm,
                             double move_deg) {
  nlohmann::json moved = nlohmann::json::array();
  int dynamic = 0;
  for (const Object& o : before.objects) dynamic += o.is_static ? 0 : 1;
  const auto finite = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  for (const ObjectMove& m : MovedObjects(before, result.scene, move_mm, move_deg)) {
    moved.push_back({{"id", before.objects[m.index].id},
                     {"move_mm", finite(m.move_mm)},
                     {"turn_deg", finite(m.turn_deg)}});
  }
  nlohmann::json offenders = nlohmann::json::array();
  for (int i : result.offenders) offenders.push_back(before.objects.at(i).id);
  const nlohmann::json doc = {{"format", "supportbench.settle_report"},
                              {"version", 1},
                              {"scene", before.name},
                              {"status", SettleStatusName(result.status)},
                              {"rounds", result.rounds},
                              {"simulated_s", result.simulated_s},
                              {"move_mm", move_mm},
                              {"move_deg", move_deg},
                              {"dynamic_objects", dynamic},
                              {"moved", moved},
                              {"offenders", offenders}};
  return doc.dump(2) + "\n";
}

std::string OffenderList(const Scene& scene, const std::vector<int>& offenders, int limit) {
  std::vector<std::string> ids;
  for (int i : offenders) ids.push_back(scene.objects.at(i).id);
  return ExcerptList(ids, static_cast<std::size_t>(std::max(limit, 0)));
}

}  // namespace supportbench
