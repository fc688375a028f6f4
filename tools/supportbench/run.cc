// RunCommandLine: parse, dispatch to the chosen subcommand or to the full binary, exit codes.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>

#include "scenes/scene_io.h"
#include "tools/supportbench/command.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {

// The subcommand argv names: its first argument that is not a flag (the top level has flags
// only), or "" if none.
std::string NamedCommand(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return "";
}

// Replaces this process by the full binary with the same argv; returns only on failure.
int RunFullBinary(const std::string& full_binary, char** argv) {
  std::cout.flush();
  std::cerr.flush();
  ::execv(full_binary.c_str(), argv);
  std::cerr << "supportbench: internal error: cannot run " << full_binary << ": "
            << std::strerror(errno) << "\n";
  return 1;
}

}  // namespace

int RunCommandLine(int argc, char** argv, const std::vector<CommandInfo>& commands,
                   const HeavyLayers& layers, const std::string& full_binary) {
  // A command only the full binary carries: run that, before parsing anything here.
  const std::string named = NamedCommand(argc, argv);
  for (const CommandInfo& info : commands) {
    if (info.name == named && !info.setup && !full_binary.empty()) {
      return RunFullBinary(full_binary, argv);
    }
  }

  CLI::App app{
      "supportbench: a validation harness for physically plausible support relations "
      "between objects in cluttered piles."};
  app.set_version_flag("--version",
                       std::string("supportbench ") + kProjectVersion + " (" + kGitCommit + ")");
  app.require_subcommand(1);

  // Subcommands in the given order, each with its own options and runner (a command this
  // binary does not carry has its name and description only, for --help).
  std::map<std::string, std::function<int()>> runners;
  for (const CommandInfo& info : commands) {
    CLI::App* sub = app.add_subcommand(info.name, info.description);
    if (info.setup) runners[info.name] = info.setup(*sub, layers);
  }

  // Parse: usage errors exit 2 with CLI11's message; --help and --version exit 0.
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  // Run the chosen subcommand; bad input exits 2, anything unexpected 1, never a crash.
  const std::string name = app.get_subcommands().front()->get_name();
  try {
    const auto runner = runners.find(name);
    if (runner == runners.end()) throw NeedsFullBinary(name);
    return runner->second();
  } catch (const NeedsFullBinary& e) {
    if (full_binary.empty()) {
      std::cerr << "supportbench " << name << ": internal error: " << e.what()
                << " is not in this binary\n";
      return 1;
    }
    return RunFullBinary(full_binary, argv);
  } catch (const UsageError& e) {
    std::cerr << "supportbench " << name << ": usage error: " << e.what() << "\n"
              << "Run 'supportbench " << name << " --help' for the options.\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "supportbench " << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "supportbench " << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "supportbench " << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace supportbench::cli
