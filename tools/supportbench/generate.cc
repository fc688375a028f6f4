// `supportbench generate`: randomized piles with their ground truth, replayable by seed.
//
// Output layout (DIR):
//   manifest.json                       arguments, parameters, versions (no threads/shard/out:
//                                       they never change any output byte)
//   scenes/000000/scene.json            settled scene, its own seed recorded; written last,
//                                       so its presence marks the scene complete (resume)
//   scenes/000000/groundtruth.json      direct ground truth, exactly as `groundtruth` prints
//   scenes/000000/groundtruth_reduced.json, groundtruth_closure.json, groundtruth_details.json
//   scenes/000000/depth/000000.png ...  with --views K > 0: depth (mm), label and rgb PNGs per
//   scenes/000000/scene_camera.json     view, BOP-style cameras and the registered cloud.pcd,
//   scenes/000000/cloud.pcd             the sensor model seeded by the scene's seed
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "bench/dataset.h"
#include "bench/scene_folder.h"
#include "scenes/camera.h"
#include "scenes/folder_layout.h"
#include "scenes/json_archive.h"
#include "scenes/scene_io.h"
#include "sim/ensemble.h"
#include "sim/groundtruth.h"
#include "sim/pile.h"
#include "sim/scene_stats.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/options.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {

namespace fs = std::filesystem;

struct GenerateArgs {
  long long count = 0;
  std::uint64_t seed = 0;
  std::string out_dir;
  std::string family = "heap";
  double heap_fill = HeapOptions{}.fill;  // drop region = summed footprint / fill
  std::optional<std::string> objects;     // unset: the family's default (ParseFamilyAndObjects)
  int threads = 0;
  std::string shard = "0/1";
  int views = 3;             // rendered views per scene; 0 = no rendering
  std::string noise = "on";  // sensor model on the rendered depth
  EnsembleFlags ensemble_flags;
  EnsembleOptions ensemble;  // resolved from the two flags
};

bool SceneComplete(const std::string& dir) {
  for (const char* f : kGeneratedSceneFiles) {
    if (!fs::exists(dir + "/" + f)) return false;
  }
  return true;
}

// Leftovers of a killed run: temporary files of atomic writes anywhere in a scene folder
// (its depth/, label/ and rgb/ subfolders too), from any machine: a pending scene belongs to
// this shard alone.
void RemoveStrayTemporaries(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> stray;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
    // Regular files only: a folder, symlink or FIFO with such a name is not this program's.
    if (entry.path().filename().string().find(".tmp.") != std::string::npos &&
        entry.symlink_status(ec).type() == fs::file_type::regular) {
      stray.push_back(entry.path());
    }
  }
  for (const fs::path& p : stray) fs::remove(p, ec);
}

// The set's manifest: what every command's manifest holds (BaseManifest: command, resolved
// arguments, project, commit and library versions, renderer, perception), then the view rig,
// the pile parameters and the layout. Nothing that differs between runs of the same arguments
// (no time, host or --threads/--shard/--out), so shards and resumed runs write the same bytes.
nlohmann::json Manifest(const GenerateArgs& args, const PileOptions& options) {
  const RunInfo info{
      "generate",
      {{"count", args.count},
       {"seed", args.seed},
       {"family", FamilyChoiceName(options.family)},
       {"objects", std::to_string(options.min_objects) + ":" + std::to_string(options.max_objects)},
       {"views", args.views},
       {"noise", args.noise},
       {"gt_ensemble", args.ensemble.members}},
      kProjectVersion,
      kGitCommit};
  nlohmann::json m = BaseManifest(info);
  // --gt-engines when it adds engines (absent otherwise: earlier sets resume with their bytes).
  const EnsembleOptions& e = args.ensemble;
  if (!e.other_engines.empty()) {
    std::string engines = "bullet";
    for (const RemovalEngine& other : e.other_engines) engines += "," + other.name;
    m["arguments"]["gt_engines"] = engines;
    m["mujoco_version"] = MujocoVersion();
  }
  // The view rig (ViewRig::Serialize) and whether the sensor adds noise.
  m["render"] = ToJson(GeneratedSetRig(args.views));
  m["render"]["sensor_noise"] = args.noise == "on";
  m["seed"] = args.seed;
  m["count"] = args.count;
  m["scene_seed"] =
      "seed + index (scene i of the set is what `generate --count 1 --seed S+i` writes)";
  m["not_recorded"] = "--threads, --shard and --out change no output byte";
  m["parameters"] = nlohmann::json::parse(PileOptionsJson(options));
  // The removal ensemble behind every scene's confidences (sim/ensemble.h); 0 members: none.
  // Engines: the K perturbed Bullet members, and one nominal member per other engine.
  nlohmann::json engine_members = nlohmann::json::object();
  if (e.members > 0) {
    engine_members["bullet"] = e.members;
    for (const RemovalEngine& other : e.other_engines) engine_members[other.name] = 1;
  }
  m["ground_truth_ensemble"] = {
      {"members", e.members > 0 ? e.members + static_cast<int>(e.other_engines.size()) : 0},
      {"engines", engine_members},
      {"friction_scale", {e.friction_scale_lo, e.friction_scale_hi}},
      {"mass_scale", {e.mass_scale_lo, e.mass_scale_hi}},
      {"com_shift_max_mm", 1e3 * e.com_shift_max_m},
      {"solver_iterations", {e.solver_iterations_lo, e.solver_iterations_hi}},
      {"time_step_s", {e.time_step_lo_s, e.time_step_hi_s}},
      {"member_seed", "from the scene seed and the member index"},
      {"contested_fraction", {kContestedLow, kContestedHigh}}};
  m["layout"] = {{"scene_dir", "scenes/NNNNNN"},
                 {"files", std::vector<std::string>(std::begin(kGeneratedSceneFiles),
                                                    std::end(kGeneratedSceneFiles))}};
  return m;
}

// The scene folders already in OUT/scenes, by name (none for a new set).
std::vector<std::string> ExistingSceneFolders(const std::string& out) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out + "/" + kScenesDir, ec)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Scenes without the manifest that says what made them (it is written before any scene, so
// it was lost or the scenes came from elsewhere): resuming would count them as this run's and
// write a manifest claiming this run's seed and parameters, so the folder is refused, naming
// the first scene and the seed it records.
void RefuseScenesWithoutManifest(const std::string& out, const GenerateArgs& args) {
  const std::vector<std::string> scenes = ExistingSceneFolders(out);
  if (scenes.empty()) return;
  std::string recorded;
  const std::string first = out + "/" + kScenesDir + "/" + scenes.front();
  try {
    const Scene scene = ReadSceneFile(first + "/" + kSceneFile);
    if (scene.seed) recorded = " (" + first + " records seed " + std::to_string(*scene.seed) + ")";
  } catch (const InputError&) {
    // Incomplete or damaged: the refusal stands without the seed.
  }
  throw UsageError(out + ": holds " + std::to_string(scenes.size()) + " scene folder(s) in " +
                   kScenesDir + "/ but no " + kManifestFile + recorded +
                   ", so nothing says they were made by --seed " + std::to_string(args.seed) +
                   " and these arguments; use another --out, or restore " + kManifestFile);
}

// Writes the manifest, or checks an existing one was made with the same arguments; a folder
// with scenes and no manifest is refused (RefuseScenesWithoutManifest).
void WriteOrCheckManifest(const std::string& out, const GenerateArgs& args,
                          const nlohmann::json& manifest) {
  const std::string path = out + "/" + kManifestFile;
  if (fs::exists(path)) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(ReadTextFile(path));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": not valid JSON (" + e.what() + ")");
    }
    for (const char* key : {"format", "arguments", "parameters", "render"}) {
      if (old.value(key, nlohmann::json()) != manifest[key]) {
        throw UsageError(path + ": field '" + key + "' is " +
                         old.value(key, nlohmann::json()).dump() + " but this run has " +
                         manifest[key].dump() +
                         "; use another --out or the same arguments to resume");
      }
    }
    if (old.value("git_commit", "") != manifest["git_commit"] ||
        old.value("project_version", "") != manifest["project_version"]) {
      std::cerr << "supportbench generate: warning: " << path
                << " was written by another build; resuming with this one\n";
    }
    return;
  }
  RefuseScenesWithoutManifest(out, args);
  WriteFileAtomic(path, manifest.dump(2) + "\n");
}

void AddGenerateOptions(CLI::App& sub, GenerateArgs* args) {
  AddNumberOption(sub, "--count", &args->count, "Number of scenes in the set",
                  NumberRange<long long>{1, 1000000})
      ->required()
      ->default_str("");
  AddSeedOption(sub, "--seed", &args->seed,
                "Seed of scene 0; scene i uses seed + i (the last must be at most 2^64 - 1)");
  sub.add_option("--out", args->out_dir, "Output folder (created; re-runs resume)")->required();
  sub.add_option("--family", args->family,
                 "Scene family: heap (one connected heap), groups (recipe groups in cells of "
                 "the table) or mixed (drawn per scene)")
      ->capture_default_str();
  AddOptionalText(sub, "--objects", &args->objects,
                  "Dynamic objects per scene, MIN:MAX or N (default: 8:20 for heap and mixed, "
                  "5:15 for groups; a heap holds 2 to 60)");
  AddNumberOption(sub, "--heap-fill", &args->heap_fill,
                  "Heap packing: the drop region's area is the objects' summed footprint / "
                  "FILL (0.2 to 10; larger is a taller, denser heap)");
  AddThreadsOption(sub, &args->threads, "Worker threads (0 = all cores)");
  sub.add_option("--shard", args->shard, "Write only scenes i with i % K == I (I/K)")
      ->capture_default_str();
  AddNumberOption(sub, "--views", &args->views, "Rendered depth views per scene (0 = no rendering)",
                  NumberRange<int>{0, 64});
  sub.add_option("--noise", args->noise, "Depth sensor noise model: on|off")->capture_default_str();
  AddEnsembleOptions(sub, &args->ensemble_flags);
}

// The arguments checked together (each number was checked when parsed): usage errors
// (exit 2) before anything is done.
void CheckArguments(const GenerateArgs& args) {
  CheckSeedRange(args.seed, args.count);
  if (args.out_dir.empty()) throw UsageError("--out: must not be empty");
  if (args.noise != "on" && args.noise != "off") {
    throw UsageError("--noise " + args.noise + ": must be on or off");
  }
}

// Views need the renderer (the default rig, K views, the sensor model seeded per scene); a
// binary without it has the full one run this command, before anything is written. Empty
// for --views 0.
ViewWriter MakeViewWriter(const GenerateArgs& args, const HeavyLayers& layers) {
  ViewWriter write_views;
  if (args.views > 0) {
    if (!layers.view_writer) throw NeedsFullBinary("generate --views");
    write_views = layers.view_writer(args.views, args.noise == "on");
  }
  return write_views;
}

// Scenes i with i % total == index.
struct Shard {
  int index = 0;
  int total = 1;
};

// A complete scene folder's scene.json must read (this program writes it atomically, so a
// damaged one is someone else's doing and not overwritten). @throws InputError naming the
// file, what is wrong and how to regenerate it.
void CheckCompleteScene(const std::string& dir) {
  try {
    ReadSceneFile(dir + "/scene.json");
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) +
                     " (the scene folder has all its files, so generate would skip it; delete " +
                     dir + " to generate it again)");
  }
}

// This shard's scenes that are not complete yet; `skipped` counts the complete ones.
std::vector<long long> PendingScenes(const GenerateArgs& args, const Shard& shard,
                                     long long* skipped) {
  std::vector<long long> todo;
  for (long long i = shard.index; i < args.count; i += shard.total) {
    if (SceneComplete(SceneFolderPath(args.out_dir, i))) {
      CheckCompleteScene(SceneFolderPath(args.out_dir, i));
      ++*skipped;
    } else {
      todo.push_back(i);
    }
  }
  return todo;
}

// What the workers did: scenes written, redraws summed, the first failure.
struct GenerateRun {
  long long done = 0;
  RejectCounts rejects;
  std::exception_ptr failure;
};

// The scenes `todo` in parallel; each writes only its own folder, scene.json last.
GenerateRun GenerateScenes(const std::vector<long long>& todo, const GenerateArgs& args,
                           const PileOptions& options, const ViewWriter& write_views,
                           const HeavyLayers& layers) {
  GenerateRun run;
  std::mutex mutex;
  Progress progress("scenes", static_cast<long>(todo.size()), CommandProgress(layers));
  auto run_one = [&](long long i) {
    const std::string dir = SceneFolderPath(args.out_dir, i);
    RemoveStrayTemporaries(dir);
    const GeneratedPile pile = GeneratePile(args.seed + static_cast<std::uint64_t>(i), options);
    const Ensemble ensemble = ComputeEnsemble(pile.scene, pile.gt, options.gt, args.ensemble);
    WriteSceneFolder(pile, options.gt, ensemble, write_views, dir);
    std::lock_guard<std::mutex> lock(mutex);
    run.rejects.exploded += pile.rejects.exploded;
    run.rejects.off_table += pile.rejects.off_table;
    run.rejects.not_settled += pile.rejects.not_settled;
    run.rejects.not_at_rest += pile.rejects.not_at_rest;
    ++run.done;
    progress.Tick();
  };
  tbb::task_arena arena(args.threads > 0 ? args.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t k) {
      try {
        run_one(todo[k]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!run.failure) run.failure = std::current_exception();
      }
    });
  });
  return run;
}

// The summary on stderr, always: redraws, and (when every scene was written) what kind of
// piles the shard holds.
void PrintSummary(const GenerateArgs& args, const Shard& shard, const GenerateRun& run,
                  long long skipped, std::chrono::steady_clock::time_point start) {
  std::vector<SceneStats> stats;
  if (!run.failure) {
    for (long long i = shard.index; i < args.count; i += shard.total) {
      const std::string path = SceneFolderPath(args.out_dir, i) + "/" + kSceneStatsFile;
      stats.push_back(ParseSceneStats(ReadTextFile(path), path));
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "supportbench generate: %lld scenes written, %lld already complete (shard "
               "%d/%d of %lld), %d redraws (exploded %d, off table %d, not settled %d, not at "
               "rest %d), %.1f s\n",
               run.done, skipped, shard.index, shard.total, args.count, run.rejects.total(),
               run.rejects.exploded, run.rejects.off_table, run.rejects.not_settled,
               run.rejects.not_at_rest, seconds);
  if (!stats.empty()) {
    std::fprintf(stderr, "supportbench generate: %s\n",
                 SceneStatsSummaryLine(SummarizeSceneStats(stats)).c_str());
  }
}

}  // namespace

std::function<int()> GenerateSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<GenerateArgs>();
  AddGenerateOptions(sub, args.get());
  return [args, &layers]() {
    CheckArguments(*args);
    args->ensemble.members = args->ensemble_flags.Resolve();
    args->ensemble.other_engines = ResolveGtEnginesFlag(args->ensemble_flags.engines, "bullet");
    if (!args->ensemble.other_engines.empty()) RouteMujocoMessagesToStderr();
    const ViewWriter write_views = MakeViewWriter(*args, layers);
    PileOptions options;
    ParseFamilyAndObjects(args->family, args->objects, args->heap_fill, &options);
    options.gt.threads = args->threads;
    Shard shard;
    std::tie(shard.index, shard.total) = ParseShardFlag(args->shard);
    const auto start = std::chrono::steady_clock::now();

    // Manifest first: a mismatching DIR fails before any work.
    CheckOutputFolder(args->out_dir, "--out");
    std::error_code ec;
    fs::create_directories(args->out_dir + "/" + kScenesDir, ec);
    if (ec) throw InputError(args->out_dir + ": cannot create folder (" + ec.message() + ")");
    WriteOrCheckManifest(args->out_dir, *args, Manifest(*args, options));

    long long skipped = 0;
    const std::vector<long long> todo = PendingScenes(*args, shard, &skipped);
    const GenerateRun run = GenerateScenes(todo, *args, options, write_views, layers);
    PrintSummary(*args, shard, run, skipped, start);
    if (run.failure) std::rethrow_exception(run.failure);
    return 0;
  };
}

}  // namespace supportbench::cli
