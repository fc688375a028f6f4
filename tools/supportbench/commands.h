// The subcommands of `supportbench`: one Setup per tools/supportbench/<name>.cc, and the one
// list of them. Adding a subcommand: its file, its Setup here, a field in CommandSetups, one
// line in Commands, the binary that carries it (its main and routes.h).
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
// In the full binary only.
std::function<int()> RenderSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> PerceiveSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> ReplaySetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> ReportSetup(CLI::App& sub, const HeavyLayers& layers);
std::function<int()> ExportSetup(CLI::App& sub, const HeavyLayers& layers);

// The commands a binary carries; an empty one runs in another binary (routes.h).
struct CommandSetups {
  CommandSetup extract, groundtruth, generate, settle, render, perceive, manipulate, table, replay,
      report, exports;
};

// supportbench-core's commands: extract (supportbench::core and scenes only).
inline CommandSetups CoreSetups() {
  CommandSetups s;
  s.extract = ExtractSetup;
  return s;
}

// supportbench-sim's: every command that needs neither GL nor PCL. (Inline and not called in
// supportbench-core, so that binary does not link them.)
inline CommandSetups SimSetups() {
  CommandSetups s = CoreSetups();
  s.groundtruth = GroundtruthSetup;
  s.generate = GenerateSetup;
  s.settle = SettleSetup;
  s.manipulate = ManipulateSetup;
  s.table = TableSetup;
  return s;
}

// Every subcommand, in --help order, with the setups a binary has.
inline std::vector<CommandInfo> Commands(const CommandSetups& setups) {
  return {
      {"extract", "Extract the support graph of a scene with one strategy (paper §III)",
       setups.extract},
      {"groundtruth",
       "Ground truth by removal: simulate the scene without each object (Bullet) and record "
       "what moves",
       setups.groundtruth},
      {"generate",
       "Randomized piles (one heap per scene, or recipe groups) with their ground truth by "
       "removal; scene i has seed S+i",
       setups.generate},
      {"settle",
       "Settle a scene in the generator's Bullet world until it is at rest (groundtruth "
       "accepts the result)",
       setups.settle},
      {"render", "Render depth, label and colour views of a scene with the sensor model",
       setups.render},
      {"perceive",
       "Fit primitive shapes to scene folders' depth images; match them to the true scenes "
       "(paper §III)",
       setups.perceive},
      {"manipulate",
       "Lift or push an object with the simulated two-arm robot: the action check decides "
       "between one hand and the safe bimanual strategy (Algorithm 1) with fall detection",
       setups.manipulate},
      {"table", "Strategy comparison table (paper Table I) on scene sets; default set if no DIR",
       setups.table},
      {"replay", "Regenerate one pile from its seed with images, graphs and report.html",
       setups.replay},
      {"report", "DIR/report.html: tables, precision-recall plots and the worst scenes",
       setups.report},
      {"export",
       "A set as a BOP dataset (--format bop), or a scene as PLY, OBJ, URDF or glTF meshes "
       "with poses",
       setups.exports},
  };
}

}  // namespace supportbench::cli
