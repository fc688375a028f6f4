// `supportbench groundtruth`: ground truth by removal (Bullet, or MuJoCo with --engine) for one
// scene file.
#include "sim/groundtruth.h"

#include <iostream>
#include <memory>
#include <string>

#include "bench/progress.h"
#include "core/deadline.h"
#include "scenes/scene_io.h"
#include "sim/ensemble.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/options.h"

namespace supportbench::cli {
namespace {

struct GroundTruthArgs {
  std::string scene_path;
  std::string gt = "direct";
  double t_gt_s = 2.0;
  double move_mm = 10.0;
  double move_deg = 5.0;
  int threads = 0;
  bool full_removals = false;
  bool local_removals = false;
  double time_limit_s = 0;
  std::string details_path;
  std::string engine = "bullet";
  EnsembleFlags ensemble_flags;
};

// The groundtruth subcommand's options, bound to *args.
void AddGroundtruthOptions(CLI::App& sub, GroundTruthArgs* args) {
  sub.add_option("scene", args->scene_path, "Scene file (supportbench.scene JSON)")->required();
  sub.add_option("--gt", args->gt,
                 "direct (removal + touching with force), reduced (paper: transitive reduction "
                 "of R on contact pairs) or closure (R)")
      ->capture_default_str();
  AddNumberOption(sub, "--t-gt", &args->t_gt_s, "Simulated seconds per rest check and removal");
  AddNumberOption(sub, "--move-mm", &args->move_mm,
                  "An object moved if it moved more than this (mm)");
  AddNumberOption(sub, "--move-deg", &args->move_deg, "... or turned more than this (degrees)");
  AddThreadsOption(sub, &args->threads, "Worker threads for removals (0 = all cores)");
  sub.add_flag("--full-removals", args->full_removals,
               "Simulate the whole world in every removal (the reference; by default a removal "
               "simulates only the objects it can affect, sim/removal_scope.h)");
  sub.add_flag("--local-removals", args->local_removals,
               "Approximate, for heaps of hundreds of objects: a removal whose contact set holds "
               "more than 150 objects simulates a shell around the removed object, grown until "
               "nothing outside it is disturbed; the graph says how many did (sim/README.md)");
  AddNumberOption(sub, "--time-limit", &args->time_limit_s,
                  "Stop after this many seconds (0 = none): exit 2 saying how many runs finished; "
                  "nothing is written");
  sub.add_option("--engine", args->engine,
                 "Engine of the removal ground truth: bullet or mujoco (MuJoCo 2.2, "
                 "sim/mujoco/mujoco_world.h); the same output either way")
      ->capture_default_str();
  AddEnsembleOptions(sub, &args->ensemble_flags);
  sub.add_option("--details", args->details_path,
                 "Also write R, contact pairs, rest forces and per-removal motions (JSON)");
}

// The ground-truth and ensemble options from the flags; throws UsageError naming the flag
// for a bad value (before any file is read).
GroundTruthOptions ResolveGroundtruthOptions(const GroundTruthArgs& args,
                                             EnsembleOptions* ensemble_options) {
  GroundTruthOptions options;
  options.engine = ResolveEngineFlag(args.engine);
  ensemble_options->other_engines =
      ResolveGtEnginesFlag(args.ensemble_flags.engines, options.engine.name);
  if (args.local_removals && !options.engine.local_removals) {
    throw UsageError("--local-removals: not supported with --engine " + args.engine +
                     " (Bullet only)");
  }
  options.deadline = ParseFlag("--time-limit", [&] { return Deadline::After(args.time_limit_s); });
  try {
    options.t_gt_s = args.t_gt_s;
    options.move_mm = args.move_mm;
    options.move_deg = args.move_deg;
    options.threads = args.threads;
    options.bounded_removals = !args.full_removals;
    options.local_removals = args.local_removals;
    options.force_window_s = std::min(options.force_window_s, options.t_gt_s);
    options.Validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  ensemble_options->members = args.ensemble_flags.Resolve();
  return options;
}

// The removal ground truth of the scene (n + 1 runs: the rest check of the whole scene,
// then one bounded removal per object, with a bar on a terminal since thousands of objects
// take minutes, else a plain progress line every 10 s), then, if at rest, the ensemble's K
// perturbed removal ground truths (sim/ensemble.h), with a progress of their own. Throws InputError
// naming the scene file at the time limit or for a scene the engine cannot take (a MuJoCo body
// below its compiler's minimum inertia).
void ComputeGroundTruthWithProgress(const Scene& scene, const GroundTruthOptions& options,
                                    const EnsembleOptions& ensemble_options,
                                    const GroundTruthArgs& args, const HeavyLayers& layers,
                                    GroundTruth* gt, Ensemble* ensemble) {
  try {
    {
      Progress progress("ground-truth runs (rest check + one removal per object)",
                        static_cast<long>(scene.objects.size()) + 1, CommandProgress(layers));
      *gt = ComputeGroundTruth(scene, options, [&progress] { progress.Tick(); });
    }
    if (gt->at_rest()) {
      // The members are counted when all are done (sim/ensemble.h has no callback); the
      // heartbeat shows the time they take meanwhile.
      const long members =
          ensemble_options.members + static_cast<long>(ensemble_options.other_engines.size());
      Progress progress("ensemble members (perturbed ground truths)",
                        ensemble_options.members > 0 ? members : 0, CommandProgress(layers));
      *ensemble = ComputeEnsemble(scene, *gt, options, ensemble_options);
      progress.Set(members);
    }
  } catch (const DeadlineExceeded& e) {
    throw InputError(args.scene_path + ": stopped at --time-limit " +
                     SecondsText(args.time_limit_s) + " s after " + e.finished() +
                     "; nothing written");
  } catch (const std::invalid_argument& e) {
    throw InputError(args.scene_path + ": " + e.what());
  }
}

}  // namespace

std::function<int()> GroundtruthSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<GroundTruthArgs>();
  AddGroundtruthOptions(sub, args.get());
  return [args, &layers]() {
    // Flags first: a bad flag is a usage error (exit 2) before any file is read.
    const GtMode mode = ParseFlag("--gt", [&] { return ParseGtMode(args->gt); });
    EnsembleOptions ensemble_options;
    const GroundTruthOptions options = ResolveGroundtruthOptions(*args, &ensemble_options);
    if (!options.engine.is_bullet() || !ensemble_options.other_engines.empty()) {
      RouteMujocoMessagesToStderr();  // stdout carries the graph
    }
    if (!args->details_path.empty()) CheckOutputPath(args->details_path, "--details");
    const Scene scene = ReadSceneFile(args->scene_path);
    GroundTruth gt;
    Ensemble ensemble;
    ComputeGroundTruthWithProgress(scene, options, ensemble_options, *args, layers, &gt, &ensemble);

    // Details are written even when the scene is not at rest: they show what moved.
    if (!args->details_path.empty()) {
      WriteFileAtomic(args->details_path, GroundTruthDetailsJson(gt, options, ensemble));
    }
    if (!gt.at_rest()) {
      throw InputError(NotAtRestMessage(scene, gt, options, args->scene_path));
    }
    std::cout << GroundTruthGraphJson(gt, mode, ensemble);
    return 0;
  };
}

}  // namespace supportbench::cli
