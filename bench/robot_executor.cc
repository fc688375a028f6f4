// Robot scoring per strategy: seeded tasks, decisions from each graph, classified and cached
// executions (see robot_executor.h).
#include "bench/robot_executor.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <vector>

#include "bench/scoring.h"
#include "core/check.h"
#include "core/extractor.h"
#include "core/format.h"
#include "core/graph_on_scene.h"
#include "robot/base_placement.h"
#include "robot/motion_plan.h"
#include "robot/push_direction.h"
#include "robot/robot_description.h"
#include "scenes/scene_io.h"

namespace supportbench {

namespace {

// One task of a scene's list, with its kind and cache key ("lift:B:A", "push:C:table:+x").
struct RobotTask {
  ManipulationTask task;
  std::string kind;  // "top-down", "shifted", "lift", "push"
  std::string key;
  // Planning done while the task list was built (a push's direction, ChoosePushDirection),
  // added once to the task's planning time: to its one-hand run, which every task has (s).
  double choice_s = 0;
};

// A candidate dropped as infeasible: its key, kind, one-hand outcome (if it ran) and message,
// and the reason when it is not the one-hand outcome itself.
struct DroppedTask {
  std::string key, kind;
  RobotOutcome outcome = RobotOutcome::kError;
  std::string message;
  std::string reason;  // e.g. the control run, or the ground-truth decision's outcome
};

// A securing phase that moved a bystander more than this disturbed the heap (the ground
// truth's "moved", sim/motion_thresholds.h).
constexpr double kSecuringDisturbed_m = 0.01;

// Reasons of dropped tasks that are counted apart.
constexpr const char* kUnaidedReason = "moves without the robot (control run)";
constexpr const char* kTruthUncleanReason = "not clean with ground-truth decisions";

// The task list's seed for a scene without one: the cache's own hash (robot_runs_io.h).
std::uint64_t Fnv1a(const std::string& text) { return RobotRunsHash(text); }

// The ground-truth decision graph: the direct ground truth with every edge (T, X) that the
// action check's "X rests on T and moves with it" reading gets wrong marked uncertain, so the
// same check secures X: X lies below T (T holds it down from above), or X also rests on
// something besides T (it stays behind and falls when T leaves).
SupportGraph TruthDecisionGraph(const SupportGraph& gt, const Scene& scene) {
  SupportGraph out(gt.nodes());
  for (const Edge& e : gt.Edges()) {
    const bool below = scene.objects[e.to].position_WB.z() < scene.objects[e.from].position_WB.z();
    const bool shared = gt.Predecessors(e.to).size() > 1;
    out.AddEdge(e.from, e.to, below || shared ? EdgeKind::kUncertain : EdgeKind::kCertain);
  }
  return out;
}

// Seeded Fisher-Yates with raw mt19937_64 draws (std::shuffle is implementation-defined).
void SeededShuffle(std::vector<int>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng() % i);
    std::swap(v[i - 1], v[j]);
  }
}

bool Executed(RobotOutcome o) {
  return o != RobotOutcome::kUnreachable && o != RobotOutcome::kError &&
         o != RobotOutcome::kRefused;
}

// Kept for scoring: the one-hand run is clean or a support fall.
bool Kept(RobotOutcome naive) {
  return naive == RobotOutcome::kClean || naive == RobotOutcome::kSupportFall;
}

// The robot at one stand that chooses push directions: kinematics and the whole-body checker
// against the scene.
struct StandRobot {
  Kinematics kin;
  RobotCollisionModel collision;
  StandRobot(const Scene& scene, const Eigen::Isometry3d& X_WB)
      : kin(LoadRobotDescription(DefaultRobotUrdfPath()), X_WB), collision(kin) {
    collision.SetObstacles(scene);
  }
};

// A push task's direction (ChoosePushDirection) from the stands in Manipulate's order: the
// first stand's choice when an arm reaches it from there, else the first other stand's whose
// choice an arm reaches, else the first stand's (the first clear direction, else the seeded
// axis). (*robots)[k] is the robot at stands[k], built on first use. choice_s sums every
// stand's time.
PushDirectionChoice ChooseFromStands(const Scene& scene, const ManipulationOptions& options,
                                     const std::vector<Stand>& stands,
                                     std::vector<std::unique_ptr<StandRobot>>* robots,
                                     const ManipulationTask& task, int first_axis,
                                     const std::vector<int>& rides_on_T) {
  PushDirectionChoice first;
  double choice_s = 0;
  for (std::size_t k = 0; k < stands.size(); ++k) {
    std::unique_ptr<StandRobot>& robot = (*robots)[k];
    if (!robot) robot = std::make_unique<StandRobot>(scene, stands[k].X_WB);
    ManipulationOptions placed = options;
    placed.X_WB = stands[k].X_WB;
    PushDirectionChoice c = ChoosePushDirection(robot->kin, robot->collision, scene, task,
                                                first_axis, rides_on_T, placed);
    choice_s += c.choice_s;
    // No clear direction at the first stand: none is clear anywhere (geometry alone).
    if (k == 0 && !c.clear) return c;
    if (k == 0) first = c;
    if (c.reached) {
      c.choice_s = choice_s;
      return c;
    }
  }
  first.choice_s = choice_s;
  return first;
}

}  // namespace

std::vector<DetectionSample> ReadDetectionSamples(const std::string& scene_dir,
                                                  const std::string& commit,
                                                  const std::string& scene_hash) {
  std::optional<RobotRunsFile> file;
  try {
    file = ReadRobotRuns(scene_dir + "/" + kRobotRunsFile, commit, scene_hash);
  } catch (const InputError&) {
  }
  std::vector<DetectionSample> out;
  if (!file) return out;
  const std::map<std::string, RobotRun>& runs = file->runs;
  for (const auto& [key, r] : runs) {
    // "TASK|safe:ID" against "TASK|naive".
    const std::size_t bar = key.rfind('|');
    if (!r.safe || !Executed(r.outcome) || bar == std::string::npos) continue;
    std::string secured = key.substr(bar + 1 + std::string("safe:").size());
    const std::size_t at = secured.rfind("@perceived");
    const bool perceived = at != std::string::npos;
    secured = secured.substr(0, at);
    const auto naive_it = runs.find(key.substr(0, bar) + "|naive");
    if (naive_it == runs.end() || !Executed(naive_it->second.outcome)) continue;
    const std::vector<std::string>& fallen = naive_it->second.fallen;
    const bool fell = std::find(fallen.begin(), fallen.end(), secured) != fallen.end();
    out.push_back({r.peak_load_fraction, r.peak_filtered_force_N, fell, r.peak_load_down_fraction,
                   r.end_load_fraction, perceived, r.detection_fraction});
  }
  return out;
}

// Per scene: the true scene, its graphs, task list and executions by "TASK|DECISION".
struct RobotRunCache::SceneState {
  std::mutex mutex;
  bool ready = false;
  Scene scene;
  std::vector<bool> is_static;
  SupportGraph gt, removal, truth_decisions;  // on the scene's indices
  std::vector<double> unaided_s;              // first unaided motion (control run), or +inf
  std::string scene_hash;
  std::vector<RobotTask> tasks;
  std::vector<DroppedTask> dropped;
  // Dropped candidates whose one-hand run is a support fall and whose ground-truth decision
  // refuses or does not run clean: hazards the executor cannot catch (scored by decision).
  std::vector<RobotTask> dropped_hazards;
  std::map<std::string, RobotRun> runs;
  bool dirty = false;
  // groundtruth_closure.json's contested pairs (sim/ensemble.h) on the scene's indices, when
  // it has confidences.
  bool has_confidence = false;
  std::set<IndexEdge> contested;
};

// Everything that runs with a scene's lock held.
struct RobotSceneRunner {
  RobotRunCache& cache;
  RobotRunCache::SceneState& st;
  const SceneData& data;

  // The cache key of (task, decision).
  std::string Key(const std::string& task_key, const RobotDecision& decision) const {
    return RunKey(task_key, decision, st.scene);
  }

  // Executes (task, decision) once: one hand, or Algorithm 1 securing decision.secured.
  // Anything the simulation throws is an `error` run with its message.
  RobotRun Execute(const ManipulationTask& task, const RobotDecision& decision) const {
    ManipulationTask t = task;
    ManipulationMode mode = ManipulationMode::kNaive;
    RobotRun out;
    if (decision.kind == RobotDecision::Kind::kAlgorithm1) {
      mode = ManipulationMode::kSafe;
      t.secure = decision.secured;
      out.safe = true;
    }
    try {
      // A perceived decision secures S as the perceived scene shows it.
      std::optional<SeenScene> seen;
      if (decision.perceived) {
        if (!data.perceived) {
          throw std::invalid_argument("a perceived decision without " +
                                      std::string(kPerceivedSceneFile) + " loaded");
        }
        seen.emplace(SeenScene{*data.perceived, PerceivedMatch(data)});
      }
      Classify(task,
               Manipulate(st.scene, st.gt, t, mode, cache.options_.manipulation,
                          seen ? &*seen : nullptr),
               &out);
    } catch (const std::exception& e) {
      out.outcome = RobotOutcome::kError;
      out.message = e.what();
    }
    return out;
  }

  // The outcome: a support fall when an object of R(T) fell uncaught; collateral when another
  // object fell, or moved after a robot part touched it; not achieved when the action's own
  // criterion failed; else clean. The secured object lying on the securing hand, or still in
  // its grip (ManipulationResult::secured_held), is caught.
  void Classify(const ManipulationTask& task, const ManipulationResult& r, RobotRun* out) const {
    out->wall_s = r.wall_s;
    out->simulated_s = r.simulated_s;
    out->fall_detected = r.sensor.fall_detected;
    out->peak_filtered_force_N = r.sensor.peak_filtered_force_N;
    out->peak_load_fraction = r.sensor.peak_load_fraction;
    out->peak_load_down_fraction = r.sensor.peak_load_down_fraction;
    out->peak_load_support_fraction = r.sensor.peak_load_support_fraction;
    out->peak_load_off_push_fraction = r.sensor.peak_load_off_push_fraction;
    out->end_load_fraction = r.sensor.end_load_fraction;
    out->detection_fraction = r.sensor.detection_fraction;
    out->candidates = r.sensor.candidates;
    out->planning_s = r.planning_s;
    out->candidates_tried = r.candidates_tried;
    out->acting_candidate = r.acting_candidate;
    out->extraction = r.extraction;
    out->unreachable_stage = r.unreachable_stage;
    out->plan_attempts.assign(
        r.plan_attempts.begin(),
        r.plan_attempts.begin() +
            std::min<std::size_t>(r.plan_attempts.size(), kMaxPlanAttemptsKept));
    if (!r.feasible || !r.executed) {
      out->outcome = RobotOutcome::kUnreachable;
      out->message = r.why;
      return;
    }
    for (int i = 0; i < static_cast<int>(r.objects.size()); ++i) {
      if (i == task.target || st.is_static[i] || st.unaided_s[i] <= r.simulated_s) continue;
      out->disturbance_m += r.objects[i].displacement_m;
    }
    // What the securing phase moved: bystanders (not T, not S) when the grasp had closed.
    for (std::size_t i = 0; i < r.securing_displacement_m.size(); ++i) {
      const int j = static_cast<int>(i);
      if (j == task.target || j == r.secured_object || st.is_static[i] ||
          st.unaided_s[i] <= r.securing_end_s) {
        continue;
      }
      out->securing_disturbance_m =
          std::max(out->securing_disturbance_m, r.securing_displacement_m[i]);
    }
    const std::string hand = r.securing ? HandNodeName(*r.securing) : std::string();
    for (int i = 0; i < static_cast<int>(r.objects.size()); ++i) {
      // Moved without the robot before this run ended: nobody's doing.
      if (i == task.target || st.is_static[i] || st.unaided_s[i] <= r.simulated_s) continue;
      const ObjectOutcome& o = r.objects[i];
      if (i == r.secured_object) out->secured_moved = o.moved;
      // The securing hand has S: S lies on it, or S is still in its grip.
      const bool on_hand = !hand.empty() && (std::find(o.touches.begin(), o.touches.end(), hand) !=
                                                 o.touches.end() ||
                                             (i == r.secured_object && r.secured_held));
      if (o.fell && !(i == r.secured_object && on_hand)) {
        out->fallen.push_back(st.scene.objects[i].id);
      }
      if (i == r.secured_object && on_hand && (o.moved || r.sensor.fall_detected)) {
        ++out->falls_caught;
      } else if (o.fell && st.removal.HasEdge(task.target, i)) {
        ++out->objects_fallen;
      } else if (o.fell || (o.moved && o.robot_contact)) {
        out->collateral.push_back(st.scene.objects[i].id);
      }
    }
    out->outcome = out->objects_fallen > 0    ? RobotOutcome::kSupportFall
                   : !out->collateral.empty() ? RobotOutcome::kCollateral
                   : !r.action_succeeded      ? RobotOutcome::kNotAchieved
                                              : RobotOutcome::kClean;
  }

  // Makes sure every (task, decision) in `needed` is in the cache, running the missing ones
  // in parallel (isolated, so a worker never picks up another scene's work under this lock).
  void Ensure(const std::vector<std::pair<const RobotTask*, RobotDecision>>& needed) {
    std::vector<std::pair<const RobotTask*, RobotDecision>> missing;
    std::set<std::string> seen;
    for (const auto& [t, d] : needed) {
      const std::string key = Key(t->key, d);
      if (!st.runs.count(key) && seen.insert(key).second) missing.emplace_back(t, d);
    }
    if (missing.empty()) return;
    std::vector<RobotRun> results(missing.size());
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(std::size_t{0}, missing.size(), [&](std::size_t i) {
        results[i] = Execute(missing[i].first->task, missing[i].second);
        if (missing[i].second == RobotDecision::OneHand()) {
          results[i].planning_s += missing[i].first->choice_s;
        }
      });
    });
    for (std::size_t i = 0; i < missing.size(); ++i) {
      st.runs[Key(missing[i].first->key, missing[i].second)] = results[i];
    }
    st.dirty = true;
    std::lock_guard<std::mutex> lock(cache.mutex_);
    cache.executions_ += static_cast<int>(missing.size());
  }

  const RobotRun& Run(const RobotTask& t, const RobotDecision& decision) {
    Ensure({{&t, decision}});
    return st.runs.at(Key(t.key, decision));
  }

  // The one-hand run of a task, which must be in the cache.
  const RobotRun& OneHandRun(const std::string& task_key) const {
    return st.runs.at(Key(task_key, RobotDecision::OneHand()));
  }

  // Keeps the first `count` of the candidates (trying at most count + extra_candidates) that
  // the executor can do: the one-hand run is clean or a support fall, and the run with the
  // ground-truth decision is clean (so the ground-truth row is the best a strategy can do,
  // and a fall Algorithm 1 cannot catch even when told exactly what to secure is the
  // executor's). Records the others tried as dropped, with the reason.
  void Keep(const std::vector<RobotTask>& candidates, int count, std::set<std::string>* taken) {
    std::vector<RobotTask> fresh;
    for (const RobotTask& t : candidates) {
      if (taken->count(t.key)) continue;
      if (const std::string why = Unsettled(t.task.target, cache.options_.min_task_s);
          !why.empty()) {
        taken->insert(t.key);
        st.dropped.push_back({t.key, t.kind, RobotOutcome::kError, "", why});
        continue;
      }
      fresh.push_back(t);
    }
    const std::size_t limit =
        std::min(fresh.size(), static_cast<std::size_t>(count + cache.options_.extra_candidates));
    int kept = 0;
    std::size_t next = 0;
    while (kept < count && next < limit) {
      // Run as many as are still needed at once: one hand, then the ground-truth decisions.
      const std::size_t n = std::min(limit - next, static_cast<std::size_t>(count - kept));
      std::vector<std::pair<const RobotTask*, RobotDecision>> batch;
      for (std::size_t i = next; i < next + n; ++i) {
        batch.emplace_back(&fresh[i], RobotDecision::OneHand());
      }
      Ensure(batch);
      batch.clear();
      for (std::size_t i = next; i < next + n; ++i) {
        const RobotDecision d = Decision(st.truth_decisions, fresh[i]);
        if (Kept(OneHandRun(fresh[i].key).outcome) && d.kind != RobotDecision::Kind::kRefused) {
          batch.emplace_back(&fresh[i], d);
        }
      }
      Ensure(batch);
      for (std::size_t i = next; i < next + n; ++i) {
        const RobotRun& naive = OneHandRun(fresh[i].key);
        const RobotDecision d = Decision(st.truth_decisions, fresh[i]);
        taken->insert(fresh[i].key);
        // The ground-truth decision ran only for candidates whose one-hand run is kept.
        const auto truth_it = st.runs.find(Key(fresh[i].key, d));
        const RobotRun* truth = truth_it == st.runs.end() ? nullptr : &truth_it->second;
        const double end_s = std::max(naive.simulated_s, truth ? truth->simulated_s : 0.0);
        if (!Kept(naive.outcome) || kept >= count) {
          st.dropped.push_back({fresh[i].key, fresh[i].kind, naive.outcome, naive.message, ""});
        } else if (const std::string why = Unsettled(fresh[i].task.target, end_s); !why.empty()) {
          st.dropped.push_back({fresh[i].key, fresh[i].kind, naive.outcome, "", why});
        } else if (d.kind == RobotDecision::Kind::kRefused || !truth) {
          st.dropped.push_back({fresh[i].key, fresh[i].kind, naive.outcome, "",
                                "refused with ground-truth decisions"});
          if (naive.outcome == RobotOutcome::kSupportFall) st.dropped_hazards.push_back(fresh[i]);
        } else if (truth->outcome != RobotOutcome::kClean) {
          if (naive.outcome == RobotOutcome::kSupportFall) st.dropped_hazards.push_back(fresh[i]);
          st.dropped.push_back({fresh[i].key, fresh[i].kind, naive.outcome, truth->message,
                                std::string(kTruthUncleanReason) + " (" +
                                    RobotDecisionName(d, st.scene) + ": " +
                                    RobotOutcomeName(truth->outcome) + ")"});
        } else {
          st.tasks.push_back(fresh[i]);
          ++kept;
        }
      }
      next += n;
    }
  }

  // Why a task on `target` cannot be judged over its first horizon_s: it, or an object of
  // R(target), moved in the control run without the robot by then. Empty when it can.
  std::string Unsettled(int target, double horizon_s) const {
    std::vector<std::string> ids;
    for (int i = 0; i < static_cast<int>(st.unaided_s.size()); ++i) {
      if (st.unaided_s[i] <= horizon_s && (i == target || st.removal.HasEdge(target, i))) {
        ids.push_back(st.scene.objects[i].id);
      }
    }
    if (ids.empty()) return "";
    return std::string(kUnaidedReason) + " within " + ExactNumber(horizon_s) +
           " s: " + ExcerptList(ids, 10, 200, " ");
  }

  // When each object first moves in the control run (cached as the run kControlRunKey).
  void FindUnaided() {
    if (!st.runs.count(kControlRunKey)) {
      RobotRun control;
      const auto t0 = std::chrono::steady_clock::now();
      try {
        const std::vector<double> t =
            UnaidedMotionTimes(st.scene, cache.options_.unaided_s, cache.options_.manipulation);
        for (std::size_t i = 0; i < t.size(); ++i) {
          if (std::isfinite(t[i])) control.moved_at_s[st.scene.objects[i].id] = t[i];
        }
        control.outcome = RobotOutcome::kClean;
      } catch (const std::exception& e) {
        control.message = e.what();
      }
      control.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      control.simulated_s = cache.options_.unaided_s;
      st.runs[kControlRunKey] = control;
      st.dirty = true;
    }
    st.unaided_s.assign(st.scene.objects.size(), std::numeric_limits<double>::infinity());
    for (const auto& [id, t] : st.runs.at(kControlRunKey).moved_at_s) {
      const int i = st.scene.IndexOf(id);
      if (i >= 0) st.unaided_s[i] = t;
    }
  }

  // What `target` rests on: its highest ground-truth supporter below its centre, else the
  // graph's default supporter.
  int From(int target) const {
    const Scene& s = st.scene;
    int best = -1;
    for (int j : st.gt.Predecessors(target)) {
      if (s.objects[j].position_WB.z() >= s.objects[target].position_WB.z()) continue;
      if (best < 0 || s.objects[j].position_WB.z() > s.objects[best].position_WB.z()) best = j;
    }
    return best >= 0 ? best : DefaultFrom(s, st.gt, target);
  }

  RobotTask Lift(int target, const std::string& kind) const {
    RobotTask t;
    t.kind = kind;
    t.task.action = ActionType::kLift;
    t.task.target = target;
    t.task.from = From(target);
    t.key = "lift:" + st.scene.objects[target].id + ":" + st.scene.objects[t.task.from].id;
    return t;
  }

  // Targets by kind (see robot_executor.h): top-most objects, those holding something below
  // down in the ground truth, those with an uncertain edge of the reference extractor that
  // R does not confirm, and every dynamic object that rests on something.
  struct Targets {
    std::vector<int> top_down, shifted, lift, push;
  };
  Targets FindTargets() const {
    const Scene& s = st.scene;
    auto z = [&](int i) { return s.objects[i].position_WB.z(); };
    ExtractorOptions reference;
    reference.strategy = Strategy::Parse("a10N+UD");
    const SupportGraph ud = ExtractSupport(s, reference).graph;
    Targets out;
    for (int i = 0; i < static_cast<int>(s.objects.size()); ++i) {
      if (s.objects[i].is_static || From(i) < 0) continue;
      out.push.push_back(i);
      bool topmost = true, holds_down = false, doubtful = false;
      for (int j : st.gt.Successors(i)) {
        topmost = topmost && z(j) <= z(i);
        holds_down = holds_down || (z(j) < z(i) && !s.objects[j].is_static);
      }
      for (int j : ud.Successors(i)) {
        doubtful = doubtful || (ud.Kind(i, j) == EdgeKind::kUncertain && !st.removal.HasEdge(i, j));
      }
      if (!topmost) continue;
      out.lift.push_back(i);
      if (holds_down) out.top_down.push_back(i);
      if (doubtful) out.shifted.push_back(i);
    }
    return out;
  }

  // The scene's seeded task list.
  void BuildTasks() {
    const Scene& s = st.scene;
    std::mt19937_64 rng(s.seed ? *s.seed : Fnv1a(s.name.empty() ? data.dir : s.name));
    Targets targets = FindTargets();
    for (std::vector<int>* v :
         {&targets.top_down, &targets.shifted, &targets.lift, &targets.push}) {
      SeededShuffle(*v, rng);
    }
    auto lifts = [&](const std::vector<int>& ids, const std::string& kind) {
      std::vector<RobotTask> out;
      for (int i : ids) out.push_back(Lift(i, kind));
      return out;
    };
    std::vector<RobotTask> pushes;
    const SupportGraph closure = st.gt.Closure();
    const RobotTaskOptions& o = cache.options_;
    // The places Manipulate may stand the robot at for this scene, in its order
    // (robot/base_placement.h), and the robot at each that chooses the pushes' directions,
    // against this scene (built on first use).
    const std::vector<Stand> stands = Stands(s, o.manipulation.X_WB);
    std::vector<std::unique_ptr<StandRobot>> robots(stands.size());
    int settled = 0;
    for (int i : targets.push) {
      // The seeded axis is drawn for every target, so that the list does not depend on which
      // directions are chosen.
      const int d0 = static_cast<int>(rng() % 4);
      // Keep tries the first pushes + extra_candidates settled pushes and drops every unsettled
      // one: later settled ones are never looked at, so their directions are not chosen.
      const bool unsettled = !Unsettled(i, o.min_task_s).empty();
      if (!unsettled && settled >= o.pushes + o.extra_candidates) continue;
      settled += unsettled ? 0 : 1;
      RobotTask t;
      t.kind = "push";
      t.task.action = ActionType::kPush;
      t.task.target = i;
      t.task.from = From(i);
      // What the push carries along, as the Plan stage reads it from the graph Manipulate is
      // given (the direct ground truth): what T supports, directly or through others.
      std::vector<int> rides;
      for (int j : closure.Successors(i)) {
        if (!s.objects[j].is_static) rides.push_back(j);
      }
      // The first clear direction an arm reaches, in PushDirectionsFrom's order from the seeded
      // axis on (the four axes, then the twelve between them, 22.5 degrees apart), from the
      // first stand, else from the next ones in turn; else the first stand's choice: the first
      // clear one, else the seeded axis.
      const PushDirectionChoice chosen =
          ChooseFromStands(s, o.manipulation, stands, &robots, t.task, d0, rides);
      t.task.direction_W = chosen.direction.d_W;
      t.choice_s = chosen.choice_s;
      t.key =
          "push:" + s.objects[i].id + ":" + s.objects[t.task.from].id + ":" + chosen.direction.name;
      pushes.push_back(t);
    }
    std::set<std::string> taken;
    Keep(lifts(targets.top_down, "top-down"), o.top_down, &taken);
    Keep(lifts(targets.shifted, "shifted"), o.shifted, &taken);
    Keep(lifts(targets.lift, "lift"), o.max_lifts, &taken);
    Keep(pushes, o.pushes, &taken);
  }

  // The contested pairs of the scene's removal ground truth, when groundtruth_closure.json
  // carries the ensemble's confidences (a file without them, or an unreadable one or one naming
  // an object the scene lacks, adds none: LoadScene has checked the graph itself).
  void LoadContested() {
    const std::string path = data.dir + "/" + GroundTruthFileName(GtMode::kClosure);
    try {
      const std::string text = ReadTextFile(path);
      if (!nlohmann::json::parse(text).contains("confidence")) return;
      st.contested = ParseRobustTruth(text, path, st.scene, data.dir + "/" + kSceneFile).contested;
      st.has_confidence = true;
    } catch (const std::exception&) {
      st.contested.clear();
      st.has_confidence = false;
    }
  }

  // Loads the on-disk cache when it belongs to this commit and scene.
  void Load() {
    const std::string path = data.dir + "/" + kRobotRunsFile;
    // A stale cache (other commit or scene) is silently replaced; a damaged one is said.
    try {
      std::optional<RobotRunsFile> file = ReadRobotRuns(path, cache.commit_, st.scene_hash);
      if (file) st.runs = std::move(file->runs);
    } catch (const std::exception& e) {
      st.runs.clear();
      std::fprintf(stderr,
                   "\nsupportbench: warning: discarding a damaged robot-runs cache, "
                   "its executions run again: %s\n",
                   e.what());
    }
  }

  // The scene's runs and task list as robot_runs.json records them: kept tasks, then the
  // dropped candidates with their one-hand outcome when that run is known.
  RobotRunsFile File() const {
    RobotRunsFile file{cache.commit_, st.scene_hash, st.runs, {}};
    for (const RobotTask& t : st.tasks) {
      const bool hazard = OneHandRun(t.key).outcome == RobotOutcome::kSupportFall;
      file.tasks.push_back({t.key, t.kind, true, hazard, std::nullopt, "", ""});
    }
    for (const DroppedTask& d : st.dropped) {
      RobotTaskRecord record{d.key, d.kind, false, false, std::nullopt, d.message, d.reason};
      if (d.reason.empty() || st.runs.count(Key(d.key, RobotDecision::OneHand()))) {
        record.one_hand_outcome = d.outcome;
      }
      file.tasks.push_back(std::move(record));
    }
    return file;
  }

  void Save() {
    if (!st.dirty) return;
    // The disk cache is an optimisation: a read-only scene folder only costs re-running.
    try {
      WriteRobotRuns(data.dir + "/" + kRobotRunsFile, File());
      st.dirty = false;
    } catch (const std::exception&) {
    }
  }

  // The decision `graph` implies for a task: refused, one hand, or Algorithm 1 securing the
  // check's first object to secure (`perceived`: the graph comes from perceived shapes).
  RobotDecision Decision(const SupportGraph& graph, const RobotTask& t,
                         bool perceived = false) const {
    const ActionCheck c =
        CheckAction(graph, t.task.action, t.task.target, t.task.from, st.is_static);
    if (c.verdict == ActionVerdict::kRefused) return RobotDecision::Refused();
    if (c.verdict == ActionVerdict::kUnsafe && !c.objects_to_secure.empty()) {
      return RobotDecision::Algorithm1(c.objects_to_secure.front(), perceived);
    }
    return RobotDecision::OneHand();
  }

  // A hazard's S (the first object of R(T) that fell in its one-hand run), its kind
  // (robot/hazard_kind.h, in the true scene) and whether the ensemble contests (T, S).
  struct Hazard {
    int S = -1;
    HazardKind kind = HazardKind::kOther;
    bool contested = false;
  };
  Hazard HazardOf(const RobotTask& t) const {
    Hazard h;
    const int T = t.task.target;
    for (const std::string& id : OneHandRun(t.key).fallen) {
      const int i = st.scene.IndexOf(id);
      if (i >= 0 && i != T && st.removal.HasEdge(T, i)) {
        h.S = i;
        break;
      }
    }
    if (h.S < 0) return h;
    h.kind = ClassifyHazard(st.scene, h.S, T);
    h.contested = st.contested.count({T, h.S}) > 0;
    return h;
  }

  // The cost of one executed Algorithm 1 run: securing an S that did not fall one-handed,
  // and what the securing phase moved.
  void CountSecuring(const RobotTask& t, const RobotDecision& d, const RobotRun& r,
                     RobotScore* score) const {
    const std::vector<std::string>& fallen = OneHandRun(t.key).fallen;
    const std::string& S = st.scene.objects[d.secured].id;
    score->secured_without_support += std::find(fallen.begin(), fallen.end(), S) == fallen.end();
    score->securing_disturbance_m += r.securing_disturbance_m;
    score->securing_disturbance_max_m =
        std::max(score->securing_disturbance_max_m, r.securing_disturbance_m);
    score->securing_disturbed += r.securing_disturbance_m > kSecuringDisturbed_m;
  }

  // Scores one decision per task, and the dropped hazards `graph` flags; `graph` (may be null:
  // no G_corr, nothing flagged) is the deciding graph.
  RobotScore ScoreDecisions(const std::vector<RobotDecision>& decisions,
                            const SupportGraph* graph) {
    std::vector<std::pair<const RobotTask*, RobotDecision>> needed;
    for (std::size_t k = 0; k < st.tasks.size(); ++k) {
      if (decisions[k].kind != RobotDecision::Kind::kRefused) {
        needed.emplace_back(&st.tasks[k], decisions[k]);
      }
    }
    Ensure(needed);  // all missing executions in one parallel batch
    RobotScore score;
    CountDropped(&score);
    score.confidence_scenes = st.has_confidence ? 1 : 0;
    for (std::size_t k = 0; k < st.tasks.size(); ++k) {
      const RobotTask& t = st.tasks[k];
      const RobotDecision& d = decisions[k];
      const bool hazard = Run(t, RobotDecision::OneHand()).outcome == RobotOutcome::kSupportFall;
      const bool safe = d.kind == RobotDecision::Kind::kAlgorithm1;
      ++score.tasks;
      ++(hazard ? score.hazards : score.safe_tasks);
      if (hazard) {
        const Hazard h = HazardOf(t);
        ++score.hazards_by_kind[static_cast<int>(h.kind)];
        score.hazards_contested += h.contested;
      }
      if (d.kind == RobotDecision::Kind::kRefused) {
        ++score.outcomes[static_cast<int>(RobotOutcome::kRefused)];
        ++(hazard ? score.hazards_refused : score.safe_refused_needlessly);
        continue;
      }
      const RobotRun& r = Run(t, d);
      ++score.outcomes[static_cast<int>(r.outcome)];
      score.planning_s += r.planning_s;
      if (Executed(r.outcome)) {
        ++score.executed;
        score.secured += safe;
        score.disturbance_m += r.disturbance_m;
        if (safe) CountSecuring(t, d, r, &score);
      }
      score.objects_fallen += r.objects_fallen;
      score.falls_caught += r.falls_caught;
      if (hazard && !Executed(r.outcome)) {
        ++score.hazards_unexecuted;  // e.g. the securing pose the decision asks for is unreachable
      } else if (hazard) {
        const bool caught = r.outcome != RobotOutcome::kSupportFall && safe;
        ++(caught ? score.hazards_caught : score.hazards_missed);
        const Hazard h = HazardOf(t);
        score.hazards_caught_by_kind[static_cast<int>(h.kind)] += caught;
        score.hazards_contested_caught += caught && h.contested;
      } else {
        ++(safe ? score.safe_secured_needlessly : score.safe_one_hand);
      }
      // G_corr keeps (T, S) iff the graph had it and a fall was detected.
      if (safe && graph && Executed(r.outcome)) {
        const int T = t.task.target, S = d.secured;
        ++score.gcorr_checked;
        const bool kept = graph->HasEdge(T, S) && r.fall_detected;
        if (kept == st.removal.HasEdge(T, S)) ++score.gcorr_matches;
      }
    }
    ScoreDroppedHazards(graph, &score);
    return score;
  }

  // The dropped candidates, by why: moving unaided, not clean with the ground-truth decision,
  // and, for a one-hand run that did not run clean, its Plan stage or collateral.
  void CountDropped(RobotScore* score) const {
    score->dropped = static_cast<int>(st.dropped.size());
    for (const DroppedTask& d : st.dropped) {
      score->dropped_unaided += d.reason.rfind(kUnaidedReason, 0) == 0;
      score->dropped_truth_unclean += d.reason.rfind(kTruthUncleanReason, 0) == 0;
      if (!d.reason.empty()) continue;
      if (d.outcome == RobotOutcome::kCollateral) ++score->dropped_collateral;
      if (d.outcome != RobotOutcome::kUnreachable) continue;
      const auto it = st.runs.find(Key(d.key, RobotDecision::OneHand()));
      const std::string stage = it == st.runs.end() ? "" : it->second.unreachable_stage;
      score->dropped_no_clear_pose += stage == "no clear pose";
      score->dropped_no_ik += stage == "no IK";
      score->dropped_no_plan += stage == "no plan";
    }
  }

  // The dropped hazards that `graph` flags: its decision secures or refuses (null graph: the
  // always-one-hand bound, which flags none).
  void ScoreDroppedHazards(const SupportGraph* graph, RobotScore* score) const {
    score->dropped_hazards = static_cast<int>(st.dropped_hazards.size());
    for (const RobotTask& t : st.dropped_hazards) {
      const Hazard h = HazardOf(t);
      const int k = static_cast<int>(h.kind);
      const bool flagged = graph && Decision(*graph, t).kind != RobotDecision::Kind::kOneHand;
      ++score->dropped_hazards_by_kind[k];
      score->dropped_hazards_contested += h.contested;
      score->dropped_hazards_flagged += flagged;
      score->dropped_hazards_flagged_by_kind[k] += flagged;
      score->dropped_hazards_contested_flagged += flagged && h.contested;
    }
  }

  // `hypothesis` is on the perceived scene's indices when `perceived`, else on the truth's.
  RobotScore Score(const SupportGraph& hypothesis, bool perceived) {
    const SupportGraph hyp =
        perceived ? OnTrueIndices(hypothesis, PerceivedMatch(data), st.scene)
                  : OnTrueIndices(hypothesis, IdentityCorrespondence(st.scene), st.scene);
    std::vector<RobotDecision> decisions;
    for (const RobotTask& t : st.tasks) decisions.push_back(Decision(hyp, t, perceived));
    return ScoreDecisions(decisions, &hyp);
  }

  RobotScore ScoreBound(RobotBound bound) {
    std::vector<RobotDecision> decisions;
    for (const RobotTask& t : st.tasks) {
      decisions.push_back(bound == RobotBound::kGroundTruth ? Decision(st.truth_decisions, t)
                                                            : RobotDecision::OneHand());
    }
    return ScoreDecisions(decisions,
                          bound == RobotBound::kGroundTruth ? &st.truth_decisions : nullptr);
  }
};

RobotRunCache::RobotRunCache(std::string commit, RobotTaskOptions options)
    : commit_(std::move(commit)), options_(std::move(options)) {
  options_.manipulation.Validate();
}

RobotRunCache::~RobotRunCache() = default;

int RobotRunCache::executions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return executions_;
}

RobotRunCache::SceneState& RobotRunCache::State(const SceneData& scene) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<SceneState>& st = scenes_[scene.dir];
  if (!st) st = std::make_unique<SceneState>();
  return *st;
}

// Whether node i of `graph` is object i of `scene` for every object, and no node is more
// (asserted: Release builds leave it unused).
[[maybe_unused]] static bool IsOnSceneIndices(const SupportGraph& graph, const Scene& scene) {
  if (graph.nodes().size() != scene.objects.size()) return false;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (graph.nodes()[i] != scene.objects[i].id) return false;
  }
  return true;
}

// First use of a scene, with its lock held: graphs on scene indices, the disk cache, the task
// list.
void RobotRunCache::Prepare(SceneState& st, const SceneData& scene) {
  if (st.ready) return;
  st.scene = scene.truth;
  st.is_static = st.scene.StaticMask();
  SUPPORTBENCH_ASSERT(IsOnSceneIndices(scene.gt_direct, st.scene));
  SUPPORTBENCH_ASSERT(IsOnSceneIndices(scene.removal, st.scene));
  st.gt = scene.gt_direct;
  st.removal = scene.removal;
  st.truth_decisions = TruthDecisionGraph(st.gt, st.scene);
  st.scene_hash = scene.scene_hash;
  RobotSceneRunner runner{*this, st, scene};
  runner.LoadContested();
  runner.Load();
  runner.FindUnaided();
  runner.BuildTasks();
  st.ready = true;
}

// Runs `score` on the scene's runner with the scene's lock held, then saves the disk cache.
RobotScore RobotRunCache::ScoreWith(const SceneData& scene,
                                    const std::function<RobotScore(RobotSceneRunner&)>& score) {
  SceneState& st = State(scene);
  std::lock_guard<std::mutex> lock(st.mutex);
  Prepare(st, scene);
  RobotSceneRunner runner{*this, st, scene};
  const RobotScore out = score(runner);
  runner.Save();
  return out;
}

RobotScore RobotRunCache::Score(const SceneData& scene, const SupportGraph& hypothesis,
                                const Scene* decision_scene) {
  return ScoreWith(scene, [&](RobotSceneRunner& r) {
    return r.Score(hypothesis, decision_scene && decision_scene != &scene.truth);
  });
}

RobotScore RobotRunCache::ScoreBound(const SceneData& scene, RobotBound bound) {
  return ScoreWith(scene, [&](RobotSceneRunner& r) { return r.ScoreBound(bound); });
}

std::vector<DetectionSample> RobotRunCache::DetectionSamples(const SceneData& scene) const {
  return ReadDetectionSamples(scene.dir, commit_, scene.scene_hash);
}

namespace {

// Thin executor over the shared cache.
class SimRobotExecutor : public RobotExecutor {
 public:
  explicit SimRobotExecutor(std::shared_ptr<RobotRunCache> cache) : cache_(std::move(cache)) {}
  std::string Name() const override {
    return "ARMAR-III in Bullet, Algorithm 1; executions cached in " + std::string(kRobotRunsFile);
  }
  RobotScore Run(const SceneData& scene, const SupportGraph& hypothesis,
                 const std::string& /*strategy*/, const Scene* decision_scene) override {
    return cache_->Score(scene, hypothesis, decision_scene);
  }
  RobotScore RunBound(const SceneData& scene, RobotBound bound) override {
    return cache_->ScoreBound(scene, bound);
  }
  std::vector<DetectionSample> DetectionSamples(const SceneData& scene) override {
    return cache_->DetectionSamples(scene);
  }

 private:
  std::shared_ptr<RobotRunCache> cache_;
};

}  // namespace

std::shared_ptr<RobotExecutor> MakeSimRobotExecutor(std::shared_ptr<RobotRunCache> cache) {
  return std::make_shared<SimRobotExecutor>(std::move(cache));
}

}  // namespace supportbench
