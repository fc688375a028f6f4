// The subcommands of `supportbench`: one Setup per tools/supportbench/<name>.cc, and the one
// list of them. Adding a subcommand: its file, its Setup here, one line in Commands.
#pragma once

#include <vector>

#include "tools/supportbench/command.h"

namespace supportbench::cli {

std::function<int()> ExtractSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> GroundtruthSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> GenerateSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> SettleSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> ManipulateSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> TableSetup(CLI::App& sub, const HeavyLayers& layers);
// In the full binary only (tools/supportbench/main_full.cc puts them into HeavyLayers).
std::function<int()> RenderSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> PerceiveSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> ReplaySetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> ReportSetup(CLI::App& sub, const HeavyLayers& layers);

// Every subcommand, in --help order; the GL/PCL ones from `heavy` (empty in the light binary).
inline std::vector<CommandInfo> Commands(const HeavyLayers& heavy) {
  return {
      {"extract", "Extract the support graph of a scene with one strategy (paper §III)",
       ExtractSetup},
      {"groundtruth",
       "Ground truth by removal: simulate the scene without each object (Bullet) and record "
       "what moves",
       GroundtruthSetup},
      {"generate",
       "Randomized piles (one heap per scene, or recipe groups) with their ground truth by "
       "removal; scene i has seed S+i",
       GenerateSetup},
      {"settle",
       "Settle a scene in the generator's Bullet world until it is at rest (groundtruth "
       "accepts the result)",
       SettleSetup},
      {"render", "Render depth, label and colour views of a scene with the sensor model",
       heavy.render},
      {"perceive",
       "Fit primitive shapes to scene folders' depth images; match them to the true scenes "
       "(paper §III)",
       heavy.perceive},
      {"manipulate",
       "Lift or push an object with the simulated two-arm robot: the action check decides "
       "between one hand and the safe bimanual strategy (Algorithm 1) with fall detection",
       ManipulateSetup},
      {"table", "Strategy comparison table (paper Table I) on scene sets; default set if no DIR",
       TableSetup},
      {"replay", "Regenerate one pile from its seed with images, graphs and report.html",
       heavy.replay},
      {"report", "DIR/report.html: tables, precision-recall plots and the worst scenes",
       heavy.report},
  };
}

}  // namespace supportbench::cli
