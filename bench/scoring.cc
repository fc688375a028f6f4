// Table I scoring: run every strategy on loaded scenes (bench/scoring_io.h), compare edge
// sets on the true scene's indices (a perceived scene's through its correspondence), and
// summarize per strategy and group.
#include "bench/scoring.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "core/enum_names.h"
#include "core/parallel.h"
#include "scenes/scene_io.h"

namespace supportbench {

// The names of SplitBy, one table both ways (core/enum_names.h).
constexpr EnumNames<SplitBy, 3> kSplitByNames{
    "split key",
    {{{SplitBy::kNone, "none"}, {SplitBy::kFamily, "family"}, {SplitBy::kRecipe, "recipe"}}}};

const char* SplitByName(SplitBy by) { return kSplitByNames.Name(by); }

SplitBy ParseSplitBy(const std::string& text) { return kSplitByNames.Parse(text); }

std::vector<std::string> SceneGroups(const SceneData& scene, SplitBy by) {
  if (by == SplitBy::kNone) return {"all"};
  if (!scene.stats || scene.stats->family.empty()) return {"unknown"};
  if (by == SplitBy::kFamily || scene.stats->recipes.empty()) return {scene.stats->family};
  std::set<std::string> unique(scene.stats->recipes.begin(), scene.stats->recipes.end());
  return {unique.begin(), unique.end()};
}

// Object bookkeeping of `out`: a dynamic perceived object is matched when its true object is
// dynamic; a dynamic true object is missed when no dynamic perceived object is it.
static void CountObjects(const Scene& truth, const Scene& seen, const SceneCorrespondence& match,
                         SceneScore* out) {
  for (const Object& o : truth.objects) out->true_objects += o.is_static ? 0 : 1;
  for (int i = 0; i < static_cast<int>(seen.objects.size()); ++i) {
    if (seen.objects[i].is_static) continue;
    ++out->input_objects;
    const int j = match.TrueOf(i);
    if (j >= 0 && !truth.objects[j].is_static) {
      ++out->matched_objects;
    } else {
      ++out->unmatched_objects;
    }
  }
  for (int j = 0; j < static_cast<int>(truth.objects.size()); ++j) {
    if (truth.objects[j].is_static) continue;
    const int i = match.SeenOf(j);
    if (i < 0 || seen.objects[i].is_static) ++out->missed_objects;
  }
}

namespace {

// The edge sets a scene's hypotheses are scored against, on scored indices: a true object's
// index, and for a perceived object without a true one, true object count + its own index, so
// its edges match nothing. Sets: the ground truth (the robust edges with options.robust, else
// the nominal ones), the removal relation for closures, and the static ends (static objects
// of the true scene and of the input).
struct TruthEdges {
  // Throws std::invalid_argument for robust scoring of a scene without confidences.
  TruthEdges(const SceneData& scene, const Scene& seen, const SceneCorrespondence& match,
             bool robust_scoring)
      : robust(robust_scoring),
        true_objects(static_cast<int>(scene.truth.objects.size())),
        match(&match),
        nominal_gt(IndexEdges(scene.gt)),
        removal(IndexEdges(scene.removal)) {
    if (robust && !scene.robust) {
      throw std::invalid_argument("robust scoring: scene " + scene.dir + " has no confidences");
    }
    if (robust) contested = scene.robust->contested;
    gt = robust ? scene.robust->edges : nominal_gt;
    is_static.assign(true_objects + seen.objects.size(), false);
    for (int j = 0; j < true_objects; ++j) is_static[j] = scene.truth.objects[j].is_static;
    for (int i = 0; i < static_cast<int>(seen.objects.size()); ++i) {
      if (seen.objects[i].is_static) is_static[ScoredIndex(i)] = true;
    }
    gt_dynamic = WithoutStatic(gt);
  }

  // The scored index of perceived object i.
  int ScoredIndex(int i) const {
    const int j = match->TrueOf(i);
    return j >= 0 ? j : true_objects + i;
  }
  // Pairs of perceived indices (a hypothesis, its closure) on scored indices.
  std::set<IndexEdge> Scoring(const std::set<IndexEdge>& seen_edges) const {
    std::set<IndexEdge> out;
    for (const auto& [u, v] : seen_edges) out.emplace(ScoredIndex(u), ScoredIndex(v));
    return out;
  }
  // Whether a scored index is an object of the true scene.
  bool InTruth(int k) const { return k < true_objects; }

  // Robust: contested pairs count neither way, so they leave the hypothesis.
  std::set<IndexEdge> Scored(const std::set<IndexEdge>& edges) const {
    if (!robust) return edges;
    std::set<IndexEdge> kept;
    std::set_difference(edges.begin(), edges.end(), contested.begin(), contested.end(),
                        std::inserter(kept, kept.end()));
    return kept;
  }

  // The edges with neither end static.
  std::set<IndexEdge> WithoutStatic(const std::set<IndexEdge>& edges) const {
    std::set<IndexEdge> kept;
    for (const IndexEdge& e : edges) {
      if (!is_static[e.first] && !is_static[e.second]) kept.insert(e);
    }
    return kept;
  }

  bool robust;
  int true_objects;                  // objects of the true scene
  const SceneCorrespondence* match;  // perceived <-> true
  std::set<IndexEdge> nominal_gt, removal;
  std::set<IndexEdge> gt, gt_dynamic;
  std::vector<bool> is_static;    // by scored index: static in the true scene or the input
  std::set<IndexEdge> contested;  // robust only
};

// One strategy's scores on the input `seen` of a scene: edges against the truth (and the
// nominal truth when robust), closure against removal, dynamic edges, edges naming objects
// the truth lacks, and the robot run through options.robot. *sea is shared by the sea
// strategies.
StrategyScore ScoreStrategy(const SceneData& scene, InputKind input, const Scene& seen,
                            const ExtractorOptions& ex_options,
                            const std::vector<Contact>& contacts, const TruthEdges& truth,
                            const TableOptions& options, std::optional<SeaAnalysis>* sea) {
  const Extraction ex = ExtractSupport(seen, ex_options, contacts, sea);
  StrategyScore s;
  s.strategy = ex_options.strategy.Name();
  s.failed = ex.failed;
  s.failure = ex.failure;
  s.hypothesis = ex.graph;
  const std::set<IndexEdge> hyp = truth.Scoring(IndexEdges(ex.graph));  // empty when failed
  s.edges = ScoreEdges(truth.Scored(hyp), truth.gt);
  if (options.robust) s.nominal_edges = ScoreEdges(hyp, truth.nominal_gt);
  s.closure = ScoreEdges(truth.Scoring(ex.graph.ClosurePairs()), truth.removal);
  s.dynamic_edges = ScoreEdges(truth.WithoutStatic(truth.Scored(hyp)), truth.gt_dynamic);
  for (const IndexEdge& e : hyp) {
    if (!truth.InTruth(e.first) || !truth.InTruth(e.second)) ++s.unmatched_edges;
  }
  // Robot scoring, only through the executor passed in (see robot_scoring.h).
  if (options.robot) {
    s.robot = options.robot->Run(scene, ex.graph, s.strategy,
                                 input == InputKind::kPerceived ? &seen : nullptr);
  }
  return s;
}

}  // namespace

SceneScore ScoreScene(const SceneData& scene, InputKind input, const TableOptions& options) {
  if (input == InputKind::kPerceived && !scene.perceived) {
    throw InputError(scene.dir + "/" + kPerceivedSceneFile + ": not loaded");
  }
  const Scene& seen = input == InputKind::kOracle ? scene.truth : *scene.perceived;
  const SceneCorrespondence itself = IdentityCorrespondence(scene.truth);
  const SceneCorrespondence& match = input == InputKind::kOracle ? itself : PerceivedMatch(scene);
  SceneScore out;
  out.label = scene.label;
  out.dir = scene.dir;
  out.seed = scene.truth.seed;
  CountObjects(scene.truth, seen, match, &out);

  // Contacts once, then every strategy.
  ExtractorOptions ex_options = options.extractor;
  ex_options.Validate();
  const std::vector<Contact> contacts =
      ComputeContacts(seen, ContactOptions{ex_options.contact_margin_m});
  const TruthEdges truth(scene, seen, match, options.robust);
  out.groups = SceneGroups(scene, options.by);
  if (scene.stats) {
    out.family = scene.stats->family;
    out.recipes = scene.stats->recipes;
  }
  std::optional<SeaAnalysis> sea;  // shared by the sea strategies
  for (const Strategy& strategy : options.strategies) {
    ex_options.strategy = strategy;
    out.strategies.push_back(
        ScoreStrategy(scene, input, seen, ex_options, contacts, truth, options, &sea));
  }
  if (options.robot) {
    for (RobotBound b : {RobotBound::kGroundTruth, RobotBound::kAlwaysOneHand}) {
      out.robot_bounds.push_back(options.robot->RunBound(scene, b));
    }
  }
  return out;
}

std::vector<StrategySummary> Summarize(const std::vector<SceneScore>& scenes,
                                       const std::vector<std::string>& strategies) {
  std::vector<StrategySummary> out;
  for (std::size_t k = 0; k < strategies.size(); ++k) {
    StrategySummary s;
    s.strategy = strategies[k];
    // Sums in scene order, so the result is the same for any thread count.
    for (const SceneScore& scene : scenes) {
      const StrategyScore& r = scene.strategies.at(k);
      s.mean_precision += r.failed ? 0.0 : r.edges.precision();
      s.failed_scenes += r.failed ? 1 : 0;
      s.mean_recall += r.edges.recall();
      s.micro.true_positives += r.edges.true_positives;
      s.micro.hypothesis_edges += r.edges.hypothesis_edges;
      s.micro.ground_truth_edges += r.edges.ground_truth_edges;
      if (r.nominal_edges) {
        if (!s.nominal_micro) s.nominal_micro = EdgeScore{};
        s.nominal_micro->true_positives += r.nominal_edges->true_positives;
        s.nominal_micro->hypothesis_edges += r.nominal_edges->hypothesis_edges;
        s.nominal_micro->ground_truth_edges += r.nominal_edges->ground_truth_edges;
      }
      s.closure.true_positives += r.closure.true_positives;
      s.closure.hypothesis_edges += r.closure.hypothesis_edges;
      s.closure.ground_truth_edges += r.closure.ground_truth_edges;
      s.dynamic_edges.true_positives += r.dynamic_edges.true_positives;
      s.dynamic_edges.hypothesis_edges += r.dynamic_edges.hypothesis_edges;
      s.dynamic_edges.ground_truth_edges += r.dynamic_edges.ground_truth_edges;
      if (r.robot) {
        if (!s.robot) s.robot = RobotScore{};
        *s.robot += *r.robot;
      }
    }
    if (!scenes.empty()) {
      s.mean_precision /= static_cast<double>(scenes.size());
      s.mean_recall /= static_cast<double>(scenes.size());
    }
    out.push_back(s);
  }
  return out;
}

// Scene statistics summed over the scenes picked by `take`, if every one of them has them.
template <typename Take>
static std::optional<SceneStatsSummary> StatsOf(const std::vector<SceneData>& scenes, Take take) {
  std::vector<SceneStats> stats;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (!take(i)) continue;
    if (!scenes[i].stats) return std::nullopt;
    stats.push_back(*scenes[i].stats);
  }
  if (stats.empty()) return std::nullopt;
  return SummarizeSceneStats(stats);
}

// One summary per group of scenes, groups sorted by name.
static std::vector<GroupSummary> GroupSummaries(const std::vector<SceneData>& data,
                                                const InputTable& table,
                                                const std::vector<std::string>& strategies) {
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < table.scenes.size(); ++i) {
    for (const std::string& g : table.scenes[i].groups) members[g].push_back(i);
  }
  std::vector<GroupSummary> out;
  for (const auto& [group, indices] : members) {
    std::vector<SceneScore> picked;
    for (std::size_t i : indices) picked.push_back(table.scenes[i]);
    GroupSummary g;
    g.group = group;
    g.scenes = static_cast<int>(indices.size());
    g.summary = Summarize(picked, strategies);
    const std::set<std::size_t> in(indices.begin(), indices.end());
    g.stats = StatsOf(data, [&](std::size_t i) { return in.count(i) > 0; });
    out.push_back(std::move(g));
  }
  return out;
}

// The executor's detection samples of each scene folder once, folders in path order: only the
// runs of decisions made on the inputs this table scores (true shapes, perceived shapes), so
// the figure does not depend on which other tables filled the cache before.
std::vector<DetectionSample> RecordedDetection(const std::vector<SceneData>& scenes,
                                               RobotExecutor& executor,
                                               const std::vector<InputKind>& inputs) {
  std::map<std::string, const SceneData*> by_dir;
  for (const SceneData& s : scenes) by_dir.emplace(s.dir, &s);
  std::vector<DetectionSample> out;
  for (const auto& [dir, scene] : by_dir) {
    for (const DetectionSample& d : executor.DetectionSamples(*scene)) {
      const InputKind made_on = d.perceived ? InputKind::kPerceived : InputKind::kOracle;
      if (std::find(inputs.begin(), inputs.end(), made_on) != inputs.end()) out.push_back(d);
    }
  }
  return out;
}

namespace {

// The progress of scoring every (input, scene) pair: one line over all inputs, labelled with
// their shapes ("scenes scored (oracle shapes)", "... (oracle and perceived shapes)").
std::unique_ptr<Progress> ScoringProgress(const TableOptions& options, std::size_t scenes) {
  if (!options.progress) return nullptr;
  std::string shapes;
  for (std::size_t k = 0; k < options.inputs.size(); ++k) {
    if (k > 0) shapes += k + 1 == options.inputs.size() ? " and " : ", ";
    shapes += InputKindName(options.inputs[k]);
  }
  return options.progress("scenes scored (" + shapes + " shapes)",
                          static_cast<long>(scenes * options.inputs.size()));
}

}  // namespace

TableResult ScoreScenes(const std::vector<SceneData>& scenes, const TableOptions& options) {
  if (options.strategies.empty()) throw std::invalid_argument("no strategies to score");
  TableResult result;
  result.gt = options.gt;
  result.robust = options.robust;
  result.by = options.by;
  result.load_fraction_threshold = options.load_fraction_threshold;
  for (const Strategy& s : options.strategies) result.strategies.push_back(s.Name());
  // Every input's scenes in one pool (input-major, as a loop over inputs would take them), so
  // that no core waits at the end of one input for the last scene of it; the robot's cache
  // serialises the calls for one scene, and its runs do not depend on their order.
  std::vector<InputTable> tables(options.inputs.size());
  for (std::size_t k = 0; k < tables.size(); ++k) {
    tables[k].input = options.inputs[k];
    tables[k].scenes.resize(scenes.size());
  }
  const std::unique_ptr<Progress> progress = ScoringProgress(options, scenes.size());
  ParallelForEach(0, tables.size() * scenes.size(), options.threads, [&](std::size_t n) {
    const std::size_t k = n / scenes.size(), i = n % scenes.size();
    tables[k].scenes[i] = ScoreScene(scenes[i], tables[k].input, options);
    if (progress) progress->Tick();
  });
  if (progress) progress->Done();
  for (InputTable& table : tables) {
    table.summary = Summarize(table.scenes, result.strategies);
    table.stats = StatsOf(scenes, [](std::size_t) { return true; });
    if (options.robust) {
      ContestedShare share;
      for (const SceneData& sc : scenes) {
        share.pairs += sc.robust->pairs;
        share.contested += static_cast<int>(sc.robust->contested.size());
        share.nominal_edges += sc.robust->nominal_edges;
        share.nominal_contested += sc.robust->nominal_contested;
      }
      table.contested = share;
    }
    if (options.by != SplitBy::kNone) {
      table.groups = GroupSummaries(scenes, table, result.strategies);
    }
    if (options.robot) {
      table.robot_executor = options.robot->Name();
      for (RobotBound b : {RobotBound::kGroundTruth, RobotBound::kAlwaysOneHand}) {
        RobotScore sum;
        for (const SceneScore& sc : table.scenes) sum += sc.robot_bounds.at(static_cast<int>(b));
        table.robot_bounds.emplace_back(RobotBoundName(b), sum);
      }
    }
    result.inputs.push_back(std::move(table));
  }
  if (options.robot) {
    result.detection = RecordedDetection(scenes, *options.robot, options.inputs);
  }
  return result;
}

}  // namespace supportbench
