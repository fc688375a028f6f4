// Scene folders into memory for scoring: input and strategy lists from the command line, set
// folders expanded into scene folders, and each folder's scene, ground truths, perceived
// scene, confidences and statistics read and checked against each other.
#include "bench/scoring_io.h"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "bench/robot_runs_io.h"
#include "core/graph_on_scene.h"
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
static SupportGraph OnSceneOf(const SupportGraph& graph, const std::string& graph_path,
                              const Scene& scene, const std::string& scene_path) {
  std::set<std::string> objects, nodes(graph.nodes().begin(), graph.nodes().end());
  for (const Object& o : scene.objects) objects.insert(o.id);
  if (nodes == objects) return OnSceneIndices(graph, scene);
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

RobustTruth ParseRobustTruth(const std::string& json_text, const std::string& source,
                             const Scene& scene, const std::string& scene_path) {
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
    // An end: an object id of the scene, as its index.
    const auto end = [&](const char* key) {
      if (!c.is_object() || !c.contains(key) || !c[key].is_string() ||
          c[key].get<std::string>().empty()) {
        throw InputError(source + ": field '" + field + "." + key + "' must be a node name");
      }
      const std::string id = c[key].get<std::string>();
      const int index = scene.IndexOf(id);
      if (index < 0) {
        throw InputError(source + ": field '" + field + "." + key + "' names \"" + Excerpt(id, 80) +
                         "\", no object of " + scene_path);
      }
      return index;
    };
    const IndexEdge e{end("from"), end("to")};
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

const SceneCorrespondence& PerceivedMatch(const SceneData& scene) {
  const SceneCorrespondence& m = scene.perceived_match;
  if (!scene.perceived || m.true_of_seen.size() != scene.perceived->objects.size() ||
      m.seen_of_true.size() != scene.truth.objects.size()) {
    throw std::invalid_argument(
        scene.dir + ": perceived_match does not fit " +
        (scene.perceived ? "its scenes" : "a scene without a perceived one") +
        " (build it with CorrespondenceById)");
  }
  return m;
}

SceneData LoadScene(const std::string& dir, GtMode gt_mode, bool need_perceived, bool need_robust) {
  SceneData data;
  data.dir = dir;
  const std::string scene_path = dir + "/" + kSceneFile;
  if (!InputExists(scene_path)) throw InputError(scene_path + ": missing");
  const std::string scene_text = ReadTextFile(scene_path);
  data.truth = ParseScene(scene_text, scene_path);
  data.scene_hash = SceneFileHash(scene_text);
  data.label = data.truth.name.empty() ? fs::path(dir).filename().string() : data.truth.name;
  // The graph files, on the scene's indices (their nodes must be the scene's objects).
  const auto read_graph = [&](GtMode mode) {
    const std::string path = dir + "/" + GroundTruthFileName(mode);
    return OnSceneOf(ReadGroundTruth(path, mode), path, data.truth, scene_path);
  };
  data.gt = read_graph(gt_mode);
  data.gt_direct = gt_mode == GtMode::kDirect ? data.gt : read_graph(GtMode::kDirect);
  data.removal = read_graph(GtMode::kClosure);
  // Robust scoring: the direct file's confidences, between the scene's objects.
  if (need_robust) {
    const std::string path = dir + "/" + GroundTruthFileName(GtMode::kDirect);
    data.robust = ParseRobustTruth(ReadTextFile(path), path, data.truth, scene_path);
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
    data.perceived_match = CorrespondenceById(data.truth, *data.perceived);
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

}  // namespace supportbench
