// `supportbench-full`: every subcommand, with the OSMesa renderer and PCL perception
// (bench/views.h). `supportbench` runs it for the commands that need them.
#include "bench/views.h"
#include "tools/supportbench/commands.h"

int main(int argc, char** argv) {
  using namespace supportbench;
  using namespace supportbench::cli;
  HeavyLayers layers;
  layers.render = RenderSetup;
  layers.perceive = PerceiveSetup;
  layers.replay = ReplaySetup;
  layers.report = ReportSetup;
  layers.view_writer = [](int views, bool noise) {
    return RenderedViewWriter(GeneratedSetRenderOptions(views, noise));
  };
  layers.ensure_default_set = [](const RunInfo& info, int threads, bool progress) {
    return EnsureDefaultSet(info, threads, progress);
  };
  return RunCommandLine(argc, argv, Commands(layers), layers, "");
}
