// Robot scoring per strategy: seeded tasks, decisions from each graph, cached executions.
#include "bench/robot_executor.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <vector>

#include "bench/scoring.h"
#include "scenes/scene_io.h"

namespace supportbench {

namespace fs = std::filesystem;

namespace {

// One task of a scene's list, with its cache key ("lift:B:A", "push:C:table:+x").
struct RobotTask {
  ManipulationTask task;
  std::string key;
};

// FNV-1a, stable across platforms (std::hash is not).
std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// A graph by node names re-indexed onto the scene's objects (edges to unknown names dropped,
// e.g. unmatched perceived objects: the robot acts in the true world).
SupportGraph MapToScene(const SupportGraph& graph, const Scene& scene) {
  std::vector<std::string> ids;
  for (const Object& o : scene.objects) ids.push_back(o.id);
  SupportGraph out(ids);
  for (const Edge& e : graph.Edges()) {
    const int u = scene.IndexOf(graph.nodes()[e.from]);
    const int v = scene.IndexOf(graph.nodes()[e.to]);
    if (u >= 0 && v >= 0) out.AddEdge(u, v, e.kind);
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

}  // namespace

// Per scene: the true scene, its task list and the executions by "TASK|DECISION".
struct RobotRunCache::SceneState {
  std::mutex mutex;
  bool ready = false;
  Scene scene;
  SupportGraph gt, removal;  // on the scene's indices
  std::string scene_hash;
  std::vector<RobotTask> tasks;
  std::map<std::string, RobotRun> runs;
  bool dirty = false;
};

// Everything that runs with a scene's lock held.
struct RobotSceneRunner {
  RobotRunCache& cache;
  RobotRunCache::SceneState& st;
  const SceneData& data;

  // Executes (task, decision) once: "naive" = one hand, "safe:S" = Algorithm 1 securing S.
  RobotRun Execute(const ManipulationTask& task, const std::string& decision) const {
    ManipulationTask t = task;
    ManipulationMode mode = ManipulationMode::kNaive;
    if (decision.rfind("safe:", 0) == 0) {
      mode = ManipulationMode::kSafe;
      t.secure = st.scene.IndexOf(decision.substr(5));
    }
    RobotRun out;
    ManipulationResult r;
    try {
      r = Manipulate(st.scene, st.gt, t, mode, cache.options_.manipulation);
    } catch (const std::exception&) {
      return out;  // a scene the robot cannot act in: infeasible, never executed
    }
    out.feasible = r.feasible;
    out.executed = r.executed;
    out.succeeded = r.action_succeeded;
    out.fall_detected = r.fall_detected;
    out.wall_s = r.wall_s;
    // Falls: dynamic non-target objects that dropped or tipped past the motion thresholds
    // (objects carried along by the target do not count); the secured object lying on the
    // securing hand is caught.
    const std::string hand = r.securing ? HandNodeName(*r.securing) : std::string();
    for (int i = 0; i < static_cast<int>(r.objects.size()); ++i) {
      if (i == task.target || st.scene.objects[i].is_static) continue;
      const ObjectOutcome& o = r.objects[i];
      const bool on_hand =
          !hand.empty() && std::find(o.touches.begin(), o.touches.end(), hand) != o.touches.end();
      if (i == r.secured_object && on_hand && (o.moved || r.fall_detected)) {
        ++out.falls_caught;
      } else if (o.fell) {
        ++out.falls_caused;
      }
    }
    return out;
  }

  // Makes sure every (task, decision) in `needed` is in the cache, running the missing ones
  // in parallel (isolated, so a worker never picks up another scene's work under this lock).
  void Ensure(const std::vector<std::pair<const RobotTask*, std::string>>& needed) {
    std::vector<std::pair<const RobotTask*, std::string>> missing;
    std::set<std::string> seen;
    for (const auto& [t, d] : needed) {
      const std::string key = t->key + "|" + d;
      if (!st.runs.count(key) && seen.insert(key).second) missing.emplace_back(t, d);
    }
    if (missing.empty()) return;
    std::vector<RobotRun> results(missing.size());
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(std::size_t{0}, missing.size(), [&](std::size_t i) {
        results[i] = Execute(missing[i].first->task, missing[i].second);
      });
    });
    for (std::size_t i = 0; i < missing.size(); ++i) {
      st.runs[missing[i].first->key + "|" + missing[i].second] = results[i];
    }
    st.dirty = true;
    std::lock_guard<std::mutex> lock(cache.mutex_);
    cache.executions_ += static_cast<int>(missing.size());
  }

  const RobotRun& Run(const RobotTask& t, const std::string& decision) {
    Ensure({{&t, decision}});
    return st.runs.at(t.key + "|" + decision);
  }

  // Keeps the first `count` candidates (in order) whose one-hand execution is feasible.
  std::vector<RobotTask> Reachable(const std::vector<RobotTask>& candidates, int count) {
    std::vector<RobotTask> out;
    std::size_t next = 0;
    while (static_cast<int>(out.size()) < count && next < candidates.size()) {
      // Check as many as are still needed at once.
      const std::size_t n =
          std::min(candidates.size() - next, static_cast<std::size_t>(count) - out.size());
      std::vector<std::pair<const RobotTask*, std::string>> batch;
      for (std::size_t i = next; i < next + n; ++i) batch.emplace_back(&candidates[i], "naive");
      Ensure(batch);
      for (std::size_t i = next; i < next + n; ++i) {
        if (st.runs.at(candidates[i].key + "|naive").feasible) out.push_back(candidates[i]);
      }
      next += n;
    }
    return out;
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
    return best >= 0 ? best : DefaultFrom(st.gt, target);
  }

  // The scene's seeded task list.
  void BuildTasks() {
    const Scene& s = st.scene;
    std::mt19937_64 rng(s.seed ? *s.seed : Fnv1a(s.name.empty() ? data.dir : s.name));
    // Dynamic objects resting on something in the ground truth; top-most ones for lifts.
    // "Y rests on X": a ground-truth edge (X, Y) with Y's centre above X's (top-down edges
    // such as a counterweight's (T, S) do not make T a supporter in this sense).
    auto z = [&](int i) { return s.objects[i].position_WB.z(); };
    std::vector<int> lift, push;
    for (int i = 0; i < static_cast<int>(s.objects.size()); ++i) {
      if (s.objects[i].is_static || From(i) < 0) continue;
      push.push_back(i);
      bool topmost = true;
      for (int j : st.gt.Successors(i)) topmost = topmost && z(j) <= z(i);
      if (topmost) lift.push_back(i);
    }
    SeededShuffle(lift, rng);
    SeededShuffle(push, rng);
    std::vector<RobotTask> lifts, pushes;
    for (int i : lift) {
      RobotTask t;
      t.task.action = ActionType::kLift;
      t.task.target = i;
      t.task.from = From(i);
      t.key = "lift:" + s.objects[i].id + ":" + s.objects[t.task.from].id;
      lifts.push_back(t);
    }
    static const char* kDirNames[] = {"+x", "-x", "+y", "-y"};
    static const Eigen::Vector3d kDirs[] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                            Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
    for (int i : push) {
      const int d = static_cast<int>(rng() % 4);
      RobotTask t;
      t.task.action = ActionType::kPush;
      t.task.target = i;
      t.task.from = From(i);
      t.task.direction_W = kDirs[d];
      t.key = "push:" + s.objects[i].id + ":" + s.objects[t.task.from].id + ":" + kDirNames[d];
      pushes.push_back(t);
    }
    st.tasks = Reachable(lifts, cache.options_.max_lifts);
    for (const RobotTask& t : Reachable(pushes, cache.options_.pushes)) st.tasks.push_back(t);
  }

  // Loads the on-disk cache when it belongs to this commit and scene.
  void Load() {
    const std::string path = data.dir + "/" + kRobotRunsFile;
    std::error_code ec;
    if (!fs::exists(path, ec)) return;
    // A stale cache (other commit or scene) is silently replaced; a damaged one is said.
    try {
      auto runs = ParseRobotRuns(ReadTextFile(path), path, cache.commit_, st.scene_hash);
      if (runs) st.runs = std::move(*runs);
    } catch (const std::exception& e) {
      st.runs.clear();
      std::fprintf(stderr,
                   "\nsupportbench: warning: discarding a damaged robot-runs cache, "
                   "its executions run again: %s\n",
                   e.what());
    }
  }

  void Save() {
    if (!st.dirty) return;
    nlohmann::json j;
    j["format"] = "supportbench.robot_runs";
    j["version"] = 1;
    j["commit"] = cache.commit_;
    j["scene_hash"] = st.scene_hash;
    j["runs"] = nlohmann::json::object();
    for (const auto& [key, run] : st.runs) j["runs"][key] = RunToJson(run);
    // The disk cache is an optimisation: a read-only scene folder only costs re-running.
    try {
      WriteFileAtomic(data.dir + "/" + kRobotRunsFile, j.dump(1) + "\n");
      st.dirty = false;
    } catch (const std::exception&) {
    }
  }

  // Scores one hypothesis on the task list.
  RobotScore Score(const SupportGraph& hypothesis_by_name) {
    const Scene& s = st.scene;
    const SupportGraph hyp = MapToScene(hypothesis_by_name, s);
    std::vector<bool> is_static;
    for (const Object& o : s.objects) is_static.push_back(o.is_static);
    // Decisions first, so that all missing executions run in one parallel batch.
    std::vector<std::string> decisions;
    std::vector<ActionCheck> checks;
    std::vector<std::pair<const RobotTask*, std::string>> needed;
    for (const RobotTask& t : st.tasks) {
      ActionCheck c = CheckAction(hyp, t.task.action, t.task.target, t.task.from, is_static);
      std::string d = "naive";
      if (c.verdict == ActionVerdict::kRefused) {
        d = "refused";
      } else if (c.verdict == ActionVerdict::kUnsafe && !c.objects_to_secure.empty()) {
        d = "safe:" + s.objects[c.objects_to_secure.front()].id;
      }
      // A refusal is judged by the one-hand execution.
      needed.emplace_back(&t, d == "refused" ? "naive" : d);
      decisions.push_back(d);
      checks.push_back(std::move(c));
    }
    Ensure(needed);
    RobotScore score;
    for (std::size_t k = 0; k < st.tasks.size(); ++k) {
      const RobotTask& t = st.tasks[k];
      const std::string& d = decisions[k];
      ++score.tasks;
      if (d == "refused") {
        const RobotRun& naive = Run(t, "naive");
        if (naive.feasible && naive.succeeded && naive.falls_caused == 0) ++score.feasible_refused;
        continue;
      }
      const RobotRun& r = Run(t, d);
      if (r.feasible && r.executed && r.succeeded && r.falls_caused == 0) ++score.done_clean;
      score.falls_caused += r.falls_caused;
      score.falls_caught += r.falls_caught;
      if (d.rfind("safe:", 0) == 0) {
        const int T = t.task.target, S = checks[k].objects_to_secure.front();
        // Securing not needed: S does not fall when T is removed (no (T, S) in R).
        if (!st.removal.HasEdge(T, S)) ++score.unneeded_securing;
        // G_corr keeps (T, S) iff the hypothesis had it and a fall was detected.
        if (r.executed) {
          ++score.gcorr_checked;
          const bool kept = hyp.HasEdge(T, S) && r.fall_detected;
          if (kept == st.removal.HasEdge(T, S)) ++score.gcorr_matches;
        }
      }
    }
    return score;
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

RobotScore RobotRunCache::Score(const SceneData& scene, const SupportGraph& hypothesis) {
  SceneState& st = State(scene);
  std::lock_guard<std::mutex> lock(st.mutex);
  RobotSceneRunner runner{*this, st, scene};
  // First use of the scene: its graphs on scene indices, the disk cache, the task list.
  if (!st.ready) {
    st.scene = scene.truth;
    st.gt = MapToScene(scene.gt, st.scene);
    st.removal = MapToScene(scene.removal, st.scene);
    const std::string scene_path = scene.dir + "/" + kSceneFile;
    std::error_code ec;
    st.scene_hash = std::to_string(
        Fnv1a(fs::exists(scene_path, ec) ? ReadTextFile(scene_path) : std::string()));
    runner.Load();
    runner.BuildTasks();
    st.ready = true;
  }
  const RobotScore score = runner.Score(hypothesis);
  runner.Save();
  return score;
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
                 const std::string& /*strategy*/) override {
    return cache_->Score(scene, hypothesis);
  }

 private:
  std::shared_ptr<RobotRunCache> cache_;
};

}  // namespace

RobotExecutorFactory SimRobotExecutorFactory(std::shared_ptr<RobotRunCache> cache) {
  return [cache]() -> std::unique_ptr<RobotExecutor> {
    return std::make_unique<SimRobotExecutor>(cache);
  };
}

}  // namespace supportbench
