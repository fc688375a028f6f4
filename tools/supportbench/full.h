// The commands and layers of `supportbench-full`, every subcommand with the OSMesa renderer and
// PCL perception (bench/views.h): its main and the Python bindings' in-process runs
// (python/cli_module.cc) take them from here, so both run the same code.
#pragma once

#include "bench/views.h"
#include "tools/supportbench/commands.h"

namespace supportbench::cli {

inline CommandSetups FullSetups() {
  CommandSetups setups = SimSetups();
  setups.render = RenderSetup;
  setups.perceive = PerceiveSetup;
  setups.replay = ReplaySetup;
  setups.report = ReportSetup;
  setups.exports = ExportSetup;
  return setups;
}

inline HeavyLayers FullLayers() {
  HeavyLayers layers;
  layers.view_writer = [](int views, bool noise) {
    return RenderedViewWriter(GeneratedSetRenderOptions(views, noise));
  };
  layers.ensure_default_set = [](const RunInfo& info, int threads, bool progress) {
    return EnsureDefaultSet(info, threads, progress);
  };
  return layers;
}

}  // namespace supportbench::cli
