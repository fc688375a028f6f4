// What a subcommand of the `supportbench` command line is, and what it is given. The list of
// subcommands is passed to RunCommandLine explicitly (tools/supportbench/commands.h).
//
// The command comes as two binaries behind one name, as git's commands do: `supportbench`
// itself links no OSMesa or PCL (libLLVM alone costs ~80 ms and ~90 MB before main), and runs
// the full binary `supportbench-full` beside it, with the same arguments, for a command that
// needs them: render, perceive, replay and report always; generate with views; table when it
// must build the default set. The user sees one command with one set of options.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/dataset.h"
#include "bench/scene_folder.h"

namespace supportbench::cli {

// A bad flag or argument combination: printed with the subcommand name, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by a command that finds, before it writes anything, that it needs a layer this
// binary does not have: the light binary then runs the full one with the same arguments.
class NeedsFullBinary : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HeavyLayers;

// Options are added to `sub`; the returned function runs the command after parsing and
// returns the process exit code. Throw UsageError / InputError for bad input (exit 2).
using CommandSetup = std::function<std::function<int()>(CLI::App& sub, const HeavyLayers&)>;

// What the full binary has and the light one lacks (all empty there): the commands that
// always render or perceive, and the layers other commands call only sometimes.
struct HeavyLayers {
  CommandSetup render, perceive, replay, report;
  // The writer of K rendered views (noise on or off) per scene; throws std::invalid_argument
  // for unusable options. Empty: throw NeedsFullBinary before writing anything.
  std::function<ViewWriter(int views, bool noise)> view_writer;
  // bench/views.h EnsureDefaultSet. Empty: throw NeedsFullBinary when the cache is not usable.
  std::function<std::string(const RunInfo& info, int threads, bool progress)> ensure_default_set;
};

struct CommandInfo {
  std::string name;
  std::string description;
  CommandSetup setup;  // empty: the command is in the full binary only
};

// Parses argv against `commands` (in --help order) and runs the chosen one: exit 0 on success,
// 2 for bad input or usage, 1 for an internal error. `full_binary` (empty in the full binary
// itself) is executed with the same argv for a command this binary does not carry or that
// throws NeedsFullBinary.
int RunCommandLine(int argc, char** argv, const std::vector<CommandInfo>& commands,
                   const HeavyLayers& layers, const std::string& full_binary);

}  // namespace supportbench::cli
