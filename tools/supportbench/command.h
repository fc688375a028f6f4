// What a subcommand of the `supportbench` command line is, and what it is given. The list of
// subcommands is passed to RunCommandLine explicitly (tools/supportbench/commands.h).
//
// The command comes as four binaries behind one name, as git's commands do, so that each
// process loads only the libraries its command needs (the dynamic loader is most of the start-up
// time; tools/CMakeLists.txt, tools/supportbench/routes.h):
//   supportbench       a dispatcher in C (dispatch.c): prints --version itself and runs one of
//                      the others beside it, with the same argv, for everything else;
//   supportbench-core  extract (supportbench::core and scenes: no Bullet, KDL, GL or PCL);
//   supportbench-sim   every command that needs neither GL nor PCL;
//   supportbench-full  every command, with OSMesa (libLLVM alone costs ~80 ms and ~90 MB before
//                      main) and PCL.
// A binary runs the one that can when it lacks a command (render, perceive, replay and report
// are in supportbench-full only) or when the command finds it needs more (generate with views;
// table when it must build the default set). Every binary has the whole command line for
// --help, so the user sees one command with one set of options.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace supportbench {
struct RunInfo;  // bench/dataset.h
struct Scene;    // core/geometry.h
}  // namespace supportbench

namespace supportbench::cli {

// A bad flag or argument combination: printed with the subcommand name, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by a command that finds, before it writes anything, that it needs a layer this
// binary does not have: the binary then runs the full one with the same arguments.
class NeedsFullBinary : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HeavyLayers;

// Options are added to `sub`; the returned function runs the command after parsing and
// returns the process exit code. Throw UsageError / InputError for bad input (exit 2).
using CommandSetup = std::function<std::function<int()>(CLI::App& sub, const HeavyLayers&)>;

// What the full binary has and the others lack (all empty there): the layers that commands
// other than render, perceive, replay and report call only sometimes.
struct HeavyLayers {
  // The writer of K rendered views (noise on or off) per scene (a bench/scene_folder.h
  // ViewWriter); throws std::invalid_argument for unusable options. Empty: throw
  // NeedsFullBinary before writing anything.
  std::function<std::function<void(const Scene&, const std::string&)>(int views, bool noise)>
      view_writer;
  // bench/views.h EnsureDefaultSet. Empty: throw NeedsFullBinary when the cache is not usable.
  std::function<std::string(const RunInfo& info, int threads, bool progress)> ensure_default_set;
  // In-process runs (the Python bindings, RunInProcess): where the commands' progress goes,
  // as (what is counted, done, total), in place of the bar on a terminal. Called with a lock
  // held, from worker threads. Empty: the bar (or nothing) as on the command line.
  std::function<void(const std::string& label, long done, long total)> progress;
  // Every subcommand's --quiet, set by parsing (RunCommandLine and RunInProcess point it at
  // their own flag): no progress on stderr. Null: not quiet.
  const bool* quiet = nullptr;
};

struct CommandInfo {
  std::string name;
  std::string description;
  CommandSetup setup;  // empty: the command is in the full binary only
};

// The path of the binary that runs `command` when this one cannot: it does not carry the
// command, or the command threw NeedsFullBinary. Empty function: none (the full binary).
using OtherBinary = std::function<std::string(const std::string& command)>;

// Parses argv against `commands` (in --help order) and runs the chosen one: exit 0 on success,
// 2 for bad input or usage, 1 for an internal error. `elsewhere(command)` is executed with the
// same argv for a command this binary does not carry (before parsing anything) or that throws
// NeedsFullBinary.
int RunCommandLine(int argc, char** argv, const std::vector<CommandInfo>& commands,
                   const HeavyLayers& layers, const OtherBinary& elsewhere);

// Runs one subcommand in this process, for callers that are not `main` (the Python bindings):
// parses `args` (what follows the program name) against `commands`, all of which must carry
// their setup, and runs the chosen one. Nothing is caught or printed: bad flags, CLI11's parse
// errors included, throw UsageError with the message the command line prints after "usage
// error: "; the command's InputError and std::invalid_argument come through as thrown.
// --help and --version write to std::cout and return 0. Returns the command's exit code.
int RunInProcess(const std::vector<std::string>& args, const std::vector<CommandInfo>& commands,
                 const HeavyLayers& layers);

// `name` in this executable's folder (/proc/self/exe), or `name` alone if that is unknown.
std::string SiblingBinary(const std::string& name);

}  // namespace supportbench::cli
