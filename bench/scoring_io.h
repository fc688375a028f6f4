// Scene folders read for scoring (bench/scoring.h scores them). Inputs are scene folders as
// `supportbench generate` writes them (scenes/folder_layout.h names every file):
//   SCENE_DIR/scene.json                  true shapes ("oracle" input)
//   SCENE_DIR/perceived_scene.json        perceived shapes ("perceived" input, from perception)
//   SCENE_DIR/groundtruth.json            direct ground truth (--gt direct)
//   SCENE_DIR/groundtruth_reduced.json    the paper's transitively reduced ground truth
//   SCENE_DIR/groundtruth_closure.json    R, for the closure scores
// Every reader throws InputError naming the file and field; a ground truth or perceived scene
// copied from another scene is refused.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/extractor.h"
#include "core/metrics.h"
#include "core/scene_correspondence.h"
#include "scenes/folder_layout.h"
#include "sim/groundtruth.h"
#include "sim/scene_stats.h"

namespace supportbench {

// Which shapes the extractor sees.
enum class InputKind { kOracle, kPerceived };
// "oracle", "perceived".
const char* InputKindName(InputKind kind);
// Parses "oracle", "perceived" or "both" into a list; throws std::invalid_argument.
std::vector<InputKind> ParseInputKinds(const std::string& text);
// "auto" input: oracle, plus perceived when every scene folder has perceived_scene.json.
// `with_perceived` (optional) receives how many have it.
std::vector<InputKind> AutoInputKinds(const std::vector<std::string>& scene_dirs,
                                      std::size_t* with_perceived = nullptr);
// Parses a comma-separated strategy list ("a0,a10N+UD,sea"); "paper" = the six, "default"
// or "" = the six, then sea and sea-certain.
std::vector<Strategy> ParseStrategyList(const std::string& text);

// The ground-truth file of a mode (scenes/folder_layout.h names every file of a folder).
const char* GroundTruthFileName(GtMode mode);  // groundtruth.json, groundtruth_reduced.json, ...

// Expands command-line folders into scene folders: a set folder (with scenes/NNNNNN/) gives
// each of its complete scenes (scene.json present), a folder with scene.json is one scene.
// Throws InputError naming a folder that is neither or holds no scene. A scene folder reached
// twice (`table A A`, a set and one of its scenes, a symlink to either) is kept once, where
// it came first; the later ones go to `repeated` (if given) for a warning.
std::vector<std::string> ResolveSceneDirs(const std::vector<std::string>& dirs,
                                          std::vector<std::string>* repeated = nullptr);
// The folders of `dirs` whose canonical path (absolute and normal, if it has none) did not
// come before, in order; the others go to `repeated` (if given).
std::vector<std::string> KeepFirstOfEach(const std::vector<std::string>& dirs,
                                         std::vector<std::string>* repeated = nullptr);

// `table --gt robust`: the confidences a removal ensemble wrote into
// groundtruth.json (sim/ensemble.h). Pairs whose fraction lies in (0.1, 0.9), or that no
// member voted on, are contested and left out of both the false positives and the false
// negatives; the ground truth is every pair with fraction >= 0.9. Pairs are (from, to) on the
// true scene's indices (the file names them by object id).
struct RobustTruth {
  std::set<IndexEdge> edges;      // fraction >= kRobustMin
  std::set<IndexEdge> contested;  // scored neither way
  int pairs = 0;                  // pairs the file lists (nominal edges and member edges)
  int nominal_edges = 0;          // the nominal direct edges among them
  int nominal_contested = 0;      // ... of which contested
};
// Reads the "confidence" list of a graph file's text, its node names resolved to indices of
// `scene` (read from `scene_path`). InputError naming `source` and the field: a file without
// one (written without an ensemble: say how to get one), a bad value, or a name that is no
// object of the scene.
RobustTruth ParseRobustTruth(const std::string& json_text, const std::string& source,
                             const Scene& scene, const std::string& scene_path);

// One scene folder read into memory.
struct SceneData {
  std::string dir;
  std::string label;  // column name: the scene name, made unique
  Scene truth;        // scene.json
  // robot_runs.json's key of the scene (bench/robot_runs_io.h SceneFileHash) over the bytes
  // of scene.json as read; empty for a SceneData made in memory.
  std::string scene_hash;
  std::optional<Scene> perceived;  // perceived_scene.json, if requested
  // Which perceived object is which true object, by index: LoadScene reads it from the
  // perceived ids once (CorrespondenceById); one made in memory must set it with `perceived`.
  SceneCorrespondence perceived_match;
  // The ground-truth graphs on the scene's indices: node i is truth.objects[i] (LoadScene
  // re-indexes the files' named nodes; one made in memory must be so too).
  SupportGraph gt;                    // the --gt graph
  SupportGraph gt_direct;             // the direct ground truth (robot decisions of the GT row)
  SupportGraph removal;               // R (groundtruth_closure.json)
  std::optional<RobustTruth> robust;  // groundtruth.json's confidences, if asked for
  // stats.json (family, recipes, pile statistics); absent for scenes made by hand or by
  // older versions: their family is "unknown".
  std::optional<SceneStats> stats;
};

// The perceived scene's correspondence to the truth. Throws std::invalid_argument when
// `scene` has no perceived scene or perceived_match does not fit both scenes' object counts.
const SceneCorrespondence& PerceivedMatch(const SceneData& scene);

// Reads one scene folder. Throws InputError naming the missing or bad file; a missing
// perceived_scene.json is an error only when `need_perceived`, missing confidences only when
// `need_robust` (with the direct ground truth).
SceneData LoadScene(const std::string& dir, GtMode gt_mode, bool need_perceived,
                    bool need_robust = false);

// Reads every scene (in parallel), orders them by (seed, name, folder) so that shards of a
// set score exactly like the whole set, and makes labels unique.
std::vector<SceneData> LoadScenes(const std::vector<std::string>& scene_dirs, GtMode gt_mode,
                                  bool need_perceived, int threads, bool need_robust = false);

}  // namespace supportbench
