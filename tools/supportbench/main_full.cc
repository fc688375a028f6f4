// `supportbench-full`: every subcommand, with the OSMesa renderer and PCL perception
// (bench/views.h). The other binaries run it for the commands that need them
// (tools/supportbench/command.h).
#include "bench/views.h"
#include "tools/supportbench/commands.h"

int main(int argc, char** argv) {
  using namespace supportbench;
  using namespace supportbench::cli;
  CommandSetups setups = SimSetups();
  setups.render = RenderSetup;
  setups.perceive = PerceiveSetup;
  setups.replay = ReplaySetup;
  setups.report = ReportSetup;
  HeavyLayers layers;
  layers.view_writer = [](int views, bool noise) {
    return RenderedViewWriter(GeneratedSetRenderOptions(views, noise));
  };
  layers.ensure_default_set = [](const RunInfo& info, int threads, bool progress) {
    return EnsureDefaultSet(info, threads, progress);
  };
  return RunCommandLine(argc, argv, Commands(setups), layers, OtherBinary());
}
