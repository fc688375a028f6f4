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

}  // namespace

std::function<int()> GroundtruthSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<GroundTruthArgs>();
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
  return [args, &layers]() {
    // Flags first: a bad flag is a usage error (exit 2) before any file is read.
    const GtMode mode = ParseFlag("--gt", [&] { return ParseGtMode(args->gt); });
    GroundTruthOptions options;
    options.engine = ResolveEngineFlag(args->engine);
    EnsembleOptions ensemble_options;
    ensemble_options.other_engines =
        ResolveGtEnginesFlag(args->ensemble_flags.engines, options.engine.name);
    if (args->local_removals && !options.engine.local_removals) {
      throw UsageError("--local-removals: not supported with --engine " + args->engine +
                       " (Bullet only)");
    }
    options.deadline =
        ParseFlag("--time-limit", [&] { return Deadline::After(args->time_limit_s); });
    try {
      options.t_gt_s = args->t_gt_s;
      options.move_mm = args->move_mm;
      options.move_deg = args->move_deg;
      options.threads = args->threads;
      options.bounded_removals = !args->full_removals;
      options.local_removals = args->local_removals;
      options.force_window_s = std::min(options.force_window_s, options.t_gt_s);
      options.Validate();
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    ensemble_options.members = args->ensemble_flags.Resolve();
    if (!options.engine.is_bullet() || !ensemble_options.other_engines.empty()) {
      RouteMujocoMessagesToStderr();  // stdout carries the graph
    }
    if (!args->details_path.empty()) CheckOutputPath(args->details_path, "--details");
    const Scene scene = ReadSceneFile(args->scene_path);
    // A scene the engine cannot take (a MuJoCo body below its compiler's minimum inertia) is
    // an input error naming the object.
    // n + 1 Bullet runs (the rest check of the whole scene, then one bounded removal per
    // object): a bar on a terminal, since thousands of objects take minutes.
    // Off a terminal, a plain progress line every 10 s (ProgressEverySeconds).
    // Then the ensemble's K perturbed removal ground truths (sim/ensemble.h), if at rest: a
    // progress of its own, its members counted when all are done (the heartbeat shows the time
    // they take meanwhile).
    GroundTruth gt;
    Ensemble ensemble;
    try {
      {
        Progress progress("ground-truth runs (rest check + one removal per object)",
                          static_cast<long>(scene.objects.size()) + 1, CommandProgress(layers));
        gt = ComputeGroundTruth(scene, options, [&progress] { progress.Tick(); });
      }
      if (gt.at_rest()) {
        const long members =
            ensemble_options.members + static_cast<long>(ensemble_options.other_engines.size());
        Progress progress("ensemble members (perturbed ground truths)",
                          ensemble_options.members > 0 ? members : 0, CommandProgress(layers));
        ensemble = ComputeEnsemble(scene, gt, options, ensemble_options);
        progress.Set(members);
      }
    } catch (const DeadlineExceeded& e) {
      throw InputError(args->scene_path + ": stopped at --time-limit " +
                       SecondsText(args->time_limit_s) + " s after " + e.finished() +
                       "; nothing written");
    } catch (const std::invalid_argument& e) {
      throw InputError(args->scene_path + ": " + e.what());
    }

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
