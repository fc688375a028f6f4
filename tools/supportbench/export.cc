// `supportbench export`: a set as a BOP dataset (--format bop SET OUT), or one scene as meshes
// for other tools (--format ply|obj|urdf|gltf SCENE OUT). Formats: docs/export.md.
#include "scenes/export.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "bench/progress.h"
#include "scenes/scene_io.h"
#include "sim/render/bop_export.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/options.h"

namespace supportbench::cli {
namespace {

struct ExportArgs {
  std::string format;
  std::string input;
  std::string out;
  std::string split = BopExportOptions{}.split;
};

// --format bop: the set's scenes with their views, ground-truth poses, masks and models.
int ExportBop(const ExportArgs& args, const HeavyLayers& layers) {
  BopExportOptions options;
  options.split = args.split;
  try {
    options.Validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--split: ") + e.what());
  }
  std::unique_ptr<Progress> progress;
  const BopExportSummary summary =
      ExportBopDataset(args.input, args.out, options, [&](int done, int total) {
        if (!progress) progress = std::make_unique<Progress>("scenes", total, CommandProgress(layers));
        progress->Set(done);
      });
  if (progress) progress->Done();
  std::cout << fmt::format(
      "BOP dataset: {} scenes, {} images, {} annotated instances, {} models "
      "-> {} (split {})\n",
      summary.scenes, summary.images, summary.annotations, summary.models, args.out, args.split);
  return 0;
}

// --format ply|obj|urdf|gltf: one scene file, written atomically.
int ExportScene(const ExportArgs& args) {
  if (args.split != BopExportOptions{}.split) {
    throw UsageError("--split applies to --format bop only");
  }
  const Scene scene = ReadSceneFile(args.input);
  CheckOutputPath(args.out, "OUT");
  WriteFileAtomic(args.out, SceneExportText(scene, args.format));
  std::cout << fmt::format("{}: {} objects -> {} ({})\n", scene.name, scene.objects.size(),
                           args.out, args.format);
  return 0;
}

}  // namespace

std::function<int()> ExportSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<ExportArgs>();
  sub.add_option("--format", args->format,
                 "bop (INPUT is a set folder, OUT a dataset folder) or ply, obj, urdf, gltf "
                 "(INPUT is a scene file, OUT the file to write)")
      ->required();
  sub.add_option("input", args->input, "Set folder (bop) or scene file (the other formats)")
      ->required();
  sub.add_option("out", args->out,
                 "Output: a BOP dataset folder (absent, empty or an earlier export; its parent "
                 "must exist) or a file")
      ->required();
  sub.add_option("--split", args->split, "BOP split folder: train, val or test[_TYPE]")
      ->capture_default_str();
  return [args, &layers]() {
    if (args->format == "bop") return ExportBop(*args, layers);
    for (const char* f : kSceneExportFormats) {
      if (args->format == f) return ExportScene(*args);
    }
    throw UsageError("--format must be bop, ply, obj, urdf or gltf, got \"" +
                     Excerpt(args->format) + "\"");
  };
}

}  // namespace supportbench::cli
