// Subcommand registry of the `supportbench` command line. Each subcommand lives in its
// own file and registers itself with a static SUPPORTBENCH_COMMAND(...) object, so adding
// a command never touches main.cc.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace supportbench::cli {

// A bad flag or argument combination: printed with the subcommand name, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Options are added to `sub`; the returned function runs the command after parsing and
// returns the process exit code. Throw UsageError / InputError for bad input (exit 2).
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandInfo {
  std::string name;
  std::string description;
  int order = 100;  // position in --help
  CommandSetup setup;
};

// Registers a subcommand; returns true so it can initialise a static.
bool RegisterCommand(CommandInfo info);

}  // namespace supportbench::cli
