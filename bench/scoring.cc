// Table I scoring: load scene folders, run every strategy, compare edge sets by name.
#include "bench/scoring.h"

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>
#include <iterator>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>

#include "bench/dataset.h"
#include "core/parallel.h"
#include "scenes/scene_io.h"
#include "sim/ensemble.h"

namespace supportbench {

namespace fs = std::filesystem;

const char* InputKindName(InputKind kind) {
  return kind == InputKind::kOracle ? "oracle" : "perceived";
}

std::vector<InputKind> ParseInputKinds(const std::string& text) {
  if (text == "oracle") return {InputKind::kOracle};
  if (text == "perceived") return {InputKind::kPerceived};
  if (text == "both") return {InputKind::kOracle, InputKind::kPerceived};
  throw std::invalid_argument("input kinds '" + text + "': expected oracle, perceived or both");
}

std::vector<InputKind> AutoInputKinds(const std::vector<std::string>& scene_dirs,
                                      std::size_t* with_perceived) {
  std::size_t with = 0;
  for (const std::string& d : scene_dirs) {
    with += InputExists(d + "/" + kPerceivedSceneFile) ? 1 : 0;
  }
  if (with_perceived) *with_perceived = with;
  if (!scene_dirs.empty() && with == scene_dirs.size()) {
    return {InputKind::kOracle, InputKind::kPerceived};
  }
  return {InputKind::kOracle};
}

std::vector<Strategy> ParseStrategyList(const std::string& text) {
  if (text == "paper") return PaperStrategies();
  if (text.empty() || text == "default") return DefaultTableStrategies();
  // Comma-separated names; duplicates are an error so columns stay unambiguous.
  std::vector<Strategy> out;
  std::set<std::string> seen;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    Strategy s;
    try {
      s = Strategy::Parse(name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("strategy list '" + text + "': bad strategy '" + name + "' (" +
                                  e.what() + ")");
    }
    if (!seen.insert(s.Name()).second) {
      throw std::invalid_argument("strategy list '" + text + "': '" + s.Name() + "' given twice");
    }
    out.push_back(s);
    start = comma + 1;
  }
  return out;
}

const char* GroundTruthFileName(GtMode mode) {
  switch (mode) {
    case GtMode::kDirect:
      return kGroundTruthDirectFile;
    case GtMode::kReduced:
      return kGroundTruthReducedFile;
    case GtMode::kClosure:
      return kGroundTruthClosureFile;
  }
  return kGroundTruthDirectFile;
}

// Complete scene folders of a set, in folder-name order.
static std::vector<std::string> SetScenes(const fs::path& set_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(set_dir / kScenesDir, ec)) {
    // A symlink loop or unreadable entry is exit 2 naming it (InputIsFolder), not a crash.
    if (InputIsFolder(entry.path().string()) && InputExists((entry.path() / kSceneFile).string())) {
      out.push_back(entry.path().string());
    }
  }
  if (ec) throw InputError("cannot read " + (set_dir / kScenesDir).string() + ": " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> KeepFirstOfEach(const std::vector<std::string>& dirs,
                                         std::vector<std::string>* repeated) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const std::string& d : dirs) {
    std::error_code ec;
    fs::path canonical = fs::canonical(d, ec);
    if (ec) canonical = fs::absolute(d, ec).lexically_normal();
    if (seen.insert(canonical.string()).second) {
      out.push_back(d);
    } else if (repeated) {
      repeated->push_back(d);
    }
  }
  return out;
}

std::vector<std::string> ResolveSceneDirs(const std::vector<std::string>& dirs,
                                          std::vector<std::string>* repeated) {
  std::vector<std::string> out;
  for (const std::string& d : dirs) {
    const fs::path p(d);
    if (!InputIsFolder(d)) {
      throw InputError(d +
                       ": not a folder (expected a set folder with scenes/ or a scene "
                       "folder with scene.json)");
    }
    if (InputExists((p / kSceneFile).string())) {
      out.push_back(p.string());
      continue;
    }
    if (!InputIsFolder((p / kScenesDir).string())) {
      throw InputError(d + ": neither a scene folder (no " + kSceneFile +
                       ") nor a set folder (no scenes/)");
    }
    const std::vector<std::string> scenes = SetScenes(p);
    if (scenes.empty()) {
      throw InputError(d + "/scenes: holds no complete scene (no scenes/*/scene.json)");
    }
    out.insert(out.end(), scenes.begin(), scenes.end());
  }
  return KeepFirstOfEach(out, repeated);
}

// Reads a ground-truth graph file and checks it is what its name says.
static SupportGraph ReadGroundTruth(const std::string& path, GtMode mode) {
  if (!InputExists(path)) {
    throw InputError(path +
                     ": missing (scene folders need the ground truth that "
                     "`supportbench generate` writes)");
  }
  const GraphDocument doc = ReadGraphFile(path);
  if (doc.kind != "ground_truth") {
    throw InputError(path + ": field 'kind' is '" + doc.kind + "', expected 'ground_truth'");
  }
  if (!doc.gt_mode.empty() && doc.gt_mode != GtModeName(mode)) {
    throw InputError(path + ": field 'gt_mode' is '" + doc.gt_mode + "', expected '" +
                     GtModeName(mode) + "'");
  }
  return doc.graph;
}

// At most 10 ids, each cut to 80 characters, quoted: "\"a\", \"b\" and 3 more".
static std::string IdList(const std::vector<std::string>& ids) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(ids.size(), 10);
  for (std::size_t i = 0; i < shown; ++i) {
    out += (i ? ", \"" : "\"") + Excerpt(ids[i], 80) + "\"";
  }
  if (ids.size() > shown) out += " and " + std::to_string(ids.size() - shown) + " more";
  return out;
}

// A ground-truth graph belongs to its scene: its nodes are exactly the scene's object ids.
// A graph copied from another scene was otherwise scored without a word (P = R = 0).
static void CheckGraphNodes(const SupportGraph& graph, const std::string& graph_path,
                            const Scene& scene, const std::string& scene_path) {
  std::set<std::string> objects, nodes(graph.nodes().begin(), graph.nodes().end());
  for (const Object& o : scene.objects) objects.insert(o.id);
  if (nodes == objects) return;
  std::vector<std::string> missing, extra;
  std::set_difference(objects.begin(), objects.end(), nodes.begin(), nodes.end(),
                      std::back_inserter(missing));
  std::set_difference(nodes.begin(), nodes.end(), objects.begin(), objects.end(),
                      std::back_inserter(extra));
  std::string what;
  if (!missing.empty()) what += "lacks the objects " + IdList(missing);
  if (!extra.empty())
    what += (what.empty() ? "" : "; ") + std::string("has nodes that are no ") +
            "objects of the scene: " + IdList(extra);
  throw InputError(graph_path + ": does not belong to " + scene_path + " (" + what +
                   "); was it copied from another scene? Write it again with `supportbench "
                   "groundtruth " +
                   scene_path + "` or `supportbench generate`");
}

// A perceived scene belongs to its true scene: perception names each dynamic object by its
// matched true id or "unmatched_K", and the scene "<true name>_perceived".
static void CheckPerceivedIds(const Scene& perceived, const std::string& perceived_path,
                              const Scene& truth, const std::string& scene_path) {
  std::set<std::string> ids;
  for (const Object& o : truth.objects) ids.insert(o.id);
  std::vector<std::string> foreign;
  for (const Object& o : perceived.objects) {
    if (o.is_static) continue;  // the table keeps perception's id if the truth has none
    if (!ids.count(o.id) && o.id.rfind("unmatched_", 0) != 0) foreign.push_back(o.id);
  }
  const std::string suffix = "_perceived";
  const bool named_by_perception =
      perceived.name.size() > suffix.size() &&
      perceived.name.compare(perceived.name.size() - suffix.size(), suffix.size(), suffix) == 0;
  const bool other_name =
      named_by_perception && perceived.name != truth.name + suffix && !truth.name.empty();
  if (foreign.empty() && !other_name) return;
  const std::string what =
      !foreign.empty()
          ? "has objects that are neither objects of the scene nor unmatched_K: " + IdList(foreign)
          : "is named \"" + Excerpt(perceived.name, 80) + "\", not \"" + Excerpt(truth.name, 80) +
                suffix + "\"";
  throw InputError(perceived_path + ": does not belong to " + scene_path + " (" + what +
                   "); was it copied from another scene? Perceive it again with `supportbench "
                   "perceive " +
                   fs::path(scene_path).parent_path().string() + "`");
}

RobustTruth ParseRobustTruth(const std::string& json_text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  const auto it = doc.find("confidence");
  if (it == doc.end()) {
    throw InputError(source +
                     ": field 'confidence' is missing (the ground truth was written without a "
                     "removal ensemble; write it again with `supportbench generate "
                     "--gt-ensemble K` or `supportbench groundtruth --gt-ensemble K`)");
  }
  if (!it->is_array()) throw InputError(source + ": field 'confidence' must be an array");
  RobustTruth out;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const nlohmann::json& c = (*it)[i];
    const std::string field = "confidence[" + std::to_string(i) + "]";
    const auto text = [&](const char* key) {
      if (!c.is_object() || !c.contains(key) || !c[key].is_string() ||
          c[key].get<std::string>().empty()) {
        throw InputError(source + ": field '" + field + "." + key + "' must be a node name");
      }
      return c[key].get<std::string>();
    };
    const NamedEdge e{text("from"), text("to")};
    const nlohmann::json f = c.value("fraction", nlohmann::json());
    const nlohmann::json m = c.value("members", nlohmann::json());
    const nlohmann::json nominal = c.value("nominal", nlohmann::json());
    if (!f.is_number() || !(f.get<double>() >= 0 && f.get<double>() <= 1)) {
      throw InputError(source + ": field '" + field +
                       ".fraction' must be a number in [0, 1], got " + Excerpt(f.dump()));
    }
    if (!m.is_number_unsigned()) {
      throw InputError(source + ": field '" + field + ".members' must be a count of members, got " +
                       Excerpt(m.dump()));
    }
    if (!nominal.is_boolean()) {
      throw InputError(source + ": field '" + field + ".nominal' must be true or false, got " +
                       Excerpt(nominal.dump()));
    }
    // Contested as sim/ensemble.h defines it, from the fraction and the votes.
    const double fraction = f.get<double>();
    const bool contested =
        m.get<unsigned>() == 0 || (fraction > kContestedLow && fraction < kContestedHigh);
    ++out.pairs;
    out.nominal_edges += nominal.get<bool>() ? 1 : 0;
    if (contested) {
      out.contested.insert(e);
      out.nominal_contested += nominal.get<bool>() ? 1 : 0;
    } else if (fraction >= kRobustMin) {
      out.edges.insert(e);
    }
  }
  return out;
}

SceneData LoadScene(const std::string& dir, GtMode gt_mode, bool need_perceived, bool need_robust) {
  SceneData data;
  data.dir = dir;
  const std::string scene_path = dir + "/" + kSceneFile;
  if (!InputExists(scene_path)) throw InputError(scene_path + ": missing");
  data.truth = ReadSceneFile(scene_path);
  data.label = data.truth.name.empty() ? fs::path(dir).filename().string() : data.truth.name;
  data.gt = ReadGroundTruth(dir + "/" + GroundTruthFileName(gt_mode), gt_mode);
  data.gt_direct =
      gt_mode == GtMode::kDirect
          ? data.gt
          : ReadGroundTruth(dir + "/" + GroundTruthFileName(GtMode::kDirect), GtMode::kDirect);
  data.removal =
      ReadGroundTruth(dir + "/" + GroundTruthFileName(GtMode::kClosure), GtMode::kClosure);
  CheckGraphNodes(data.gt, dir + "/" + GroundTruthFileName(gt_mode), data.truth, scene_path);
  CheckGraphNodes(data.gt_direct, dir + "/" + GroundTruthFileName(GtMode::kDirect), data.truth,
                  scene_path);
  CheckGraphNodes(data.removal, dir + "/" + GroundTruthFileName(GtMode::kClosure), data.truth,
                  scene_path);
  // Robust scoring: the direct file's confidences, between the scene's objects.
  if (need_robust) {
    const std::string path = dir + "/" + GroundTruthFileName(GtMode::kDirect);
    data.robust = ParseRobustTruth(ReadTextFile(path), path);
    for (const auto* set : {&data.robust->edges, &data.robust->contested}) {
      for (const NamedEdge& e : *set) {
        for (const std::string& id : {e.first, e.second}) {
          if (data.truth.IndexOf(id) < 0) {
            throw InputError(path + ": field 'confidence' names \"" + Excerpt(id, 80) +
                             "\", no object of " + scene_path);
          }
        }
      }
    }
  }
  // Perceived shapes come from the perception layer (`supportbench perceive SCENE_DIR`).
  if (need_perceived) {
    const std::string path = dir + "/" + kPerceivedSceneFile;
    if (!InputExists(path)) {
      throw InputError(path +
                       ": missing (perceived shapes asked for, but perception has not "
                       "run on this scene)");
    }
    data.perceived = ReadSceneFile(path);
    CheckPerceivedIds(*data.perceived, path, data.truth, scene_path);
  }
  const std::string stats_path = dir + "/" + kSceneStatsFile;
  if (InputExists(stats_path)) {
    try {
      data.stats = ParseSceneStats(ReadTextFile(stats_path), stats_path);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }
  return data;
}

const char* SplitByName(SplitBy by) {
  switch (by) {
    case SplitBy::kNone:
      return "none";
    case SplitBy::kFamily:
      return "family";
    case SplitBy::kRecipe:
      return "recipe";
  }
  return "none";
}

SplitBy ParseSplitBy(const std::string& text) {
  if (text == "none") return SplitBy::kNone;
  if (text == "family") return SplitBy::kFamily;
  if (text == "recipe") return SplitBy::kRecipe;
  const std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
  throw std::invalid_argument("split key '" + shown + "': expected none, family or recipe");
}

std::vector<std::string> SceneGroups(const SceneData& scene, SplitBy by) {
  if (by == SplitBy::kNone) return {"all"};
  if (!scene.stats || scene.stats->family.empty()) return {"unknown"};
  if (by == SplitBy::kFamily || scene.stats->recipes.empty()) return {scene.stats->family};
  std::set<std::string> unique(scene.stats->recipes.begin(), scene.stats->recipes.end());
  return {unique.begin(), unique.end()};
}

std::vector<SceneData> LoadScenes(const std::vector<std::string>& scene_dirs, GtMode gt_mode,
                                  bool need_perceived, int threads, bool need_robust) {
  std::vector<SceneData> scenes(scene_dirs.size());
  ParallelForEach(0, scene_dirs.size(), threads, [&](std::size_t i) {
    scenes[i] = LoadScene(scene_dirs[i], gt_mode, need_perceived, need_robust);
  });
  // Order by seed, then name, then folder: shards of one set give the set's order.
  std::stable_sort(scenes.begin(), scenes.end(), [](const SceneData& a, const SceneData& b) {
    const bool sa = a.truth.seed.has_value(), sb = b.truth.seed.has_value();
    if (sa != sb) return sa;
    if (sa && *a.truth.seed != *b.truth.seed) return *a.truth.seed < *b.truth.seed;
    if (a.label != b.label) return a.label < b.label;
    return a.dir < b.dir;
  });
  // Unique labels: a repeated name gets "#2", "#3", ...
  std::map<std::string, int> seen;
  for (SceneData& s : scenes) {
    const int k = ++seen[s.label];
    if (k > 1) s.label += "#" + std::to_string(k);
  }
  return scenes;
}

// Dynamic object ids of a scene.
static std::set<std::string> DynamicIds(const Scene& scene) {
  std::set<std::string> ids;
  for (const Object& o : scene.objects) {
    if (!o.is_static) ids.insert(o.id);
  }
  return ids;
}

// Closure pairs of a graph by node name.
static std::set<NamedEdge> NamedClosure(const SupportGraph& graph) {
  std::set<NamedEdge> out;
  for (const auto& [u, v] : graph.ClosurePairs()) out.emplace(graph.nodes()[u], graph.nodes()[v]);
  return out;
}

// Object bookkeeping of `out`: perceived ids equal to a true id are matched.
static void CountObjects(const Scene& truth, const Scene& seen, SceneScore* out) {
  const std::set<std::string> truth_ids = DynamicIds(truth);
  const std::set<std::string> seen_ids = DynamicIds(seen);
  out->true_objects = static_cast<int>(truth_ids.size());
  out->input_objects = static_cast<int>(seen_ids.size());
  for (const std::string& id : seen_ids) {
    if (truth_ids.count(id)) {
      ++out->matched_objects;
    } else {
      ++out->unmatched_objects;
    }
  }
  for (const std::string& id : truth_ids) {
    if (!seen_ids.count(id)) ++out->missed_objects;
  }
}

SceneScore ScoreScene(const SceneData& scene, InputKind input, const TableOptions& options) {
  if (input == InputKind::kPerceived && !scene.perceived) {
    throw InputError(scene.dir + "/" + kPerceivedSceneFile + ": not loaded");
  }
  const Scene& seen = input == InputKind::kOracle ? scene.truth : *scene.perceived;
  SceneScore out;
  out.label = scene.label;
  out.dir = scene.dir;
  out.seed = scene.truth.seed;

  CountObjects(scene.truth, seen, &out);
  std::set<std::string> all_truth;
  for (const Object& o : scene.truth.objects) all_truth.insert(o.id);

  // Contacts once, then every strategy.
  ExtractorOptions ex_options = options.extractor;
  ex_options.Validate();
  const std::vector<Contact> contacts =
      ComputeContacts(seen, ContactOptions{ex_options.contact_margin_m});
  // Robust: the robust edges are the truth and contested pairs count neither way.
  if (options.robust && !scene.robust) {
    throw std::invalid_argument("robust scoring: scene " + scene.dir + " has no confidences");
  }
  const std::set<NamedEdge> nominal_gt = NamedEdges(scene.gt);
  const std::set<NamedEdge> gt = options.robust ? scene.robust->edges : nominal_gt;
  const std::set<NamedEdge> removal = NamedEdges(scene.removal);
  const auto scored = [&](const std::set<NamedEdge>& edges) {
    if (!options.robust) return edges;
    std::set<NamedEdge> kept;
    std::set_difference(edges.begin(), edges.end(), scene.robust->contested.begin(),
                        scene.robust->contested.end(), std::inserter(kept, kept.end()));
    return kept;
  };
  out.groups = SceneGroups(scene, options.by);
  if (scene.stats) {
    out.family = scene.stats->family;
    out.recipes = scene.stats->recipes;
  }
  // Static ends: static objects of the true scene and of the input.
  std::set<std::string> static_ids;
  for (const Scene* sc : {&scene.truth, &seen}) {
    for (const Object& o : sc->objects) {
      if (o.is_static) static_ids.insert(o.id);
    }
  }
  auto without_static = [&](const std::set<NamedEdge>& edges) {
    std::set<NamedEdge> kept;
    for (const NamedEdge& e : edges) {
      if (!static_ids.count(e.first) && !static_ids.count(e.second)) kept.insert(e);
    }
    return kept;
  };
  const std::set<NamedEdge> gt_dynamic = without_static(gt);
  std::optional<SeaAnalysis> sea;  // shared by the sea strategies
  for (const Strategy& strategy : options.strategies) {
    ex_options.strategy = strategy;
    const Extraction ex = ExtractSupport(seen, ex_options, contacts, &sea);
    StrategyScore s;
    s.strategy = strategy.Name();
    s.failed = ex.failed;
    s.failure = ex.failure;
    s.hypothesis = ex.graph;
    const std::set<NamedEdge> hyp = NamedEdges(ex.graph);  // empty when failed
    s.edges = ScoreEdges(scored(hyp), gt);
    if (options.robust) s.nominal_edges = ScoreEdges(hyp, nominal_gt);
    s.closure = ScoreEdges(NamedClosure(ex.graph), removal);
    s.dynamic_edges = ScoreEdges(without_static(scored(hyp)), gt_dynamic);
    for (const NamedEdge& e : hyp) {
      if (!all_truth.count(e.first) || !all_truth.count(e.second)) ++s.unmatched_edges;
    }
    // Robot scoring, only through the executor passed in (see robot_scoring.h).
    if (options.robot) {
      s.robot = options.robot->Run(scene, ex.graph, s.strategy,
                                   input == InputKind::kPerceived ? &seen : nullptr);
    }
    out.strategies.push_back(s);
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

TableResult ScoreScenes(const std::vector<SceneData>& scenes, const TableOptions& options) {
  if (options.strategies.empty()) throw std::invalid_argument("no strategies to score");
  TableResult result;
  result.gt = options.gt;
  result.robust = options.robust;
  result.by = options.by;
  result.load_fraction_threshold = options.load_fraction_threshold;
  for (const Strategy& s : options.strategies) result.strategies.push_back(s.Name());
  for (InputKind input : options.inputs) {
    InputTable table;
    table.input = input;
    table.scenes.resize(scenes.size());
    const std::unique_ptr<Progress> progress =
        options.progress
            ? options.progress(std::string("scenes scored (") + InputKindName(input) + " shapes)",
                               static_cast<long>(scenes.size()))
            : nullptr;
    ParallelForEach(0, scenes.size(), options.threads, [&](std::size_t i) {
      table.scenes[i] = ScoreScene(scenes[i], input, options);
      if (progress) progress->Tick();
    });
    if (progress) progress->Done();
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
  return result;
}

}  // namespace supportbench
