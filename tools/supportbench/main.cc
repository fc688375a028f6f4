// The `supportbench` command line: subcommands registered by tools/supportbench/*.cc.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>
#include <vector>

#include "scenes/scene_io.h"
#include "tools/supportbench/command.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {
std::vector<CommandInfo>& Registry() {
  static std::vector<CommandInfo> registry;
  return registry;
}
}  // namespace

bool RegisterCommand(CommandInfo info) {
  Registry().push_back(std::move(info));
  return true;
}

}  // namespace supportbench::cli

int main(int argc, char** argv) {
  using namespace supportbench;
  using namespace supportbench::cli;
  CLI::App app{"supportbench: a validation harness for physically plausible support relations "
               "between objects in cluttered piles."};
  app.set_version_flag("--version", std::string("supportbench ") + kProjectVersion + " (" +
                                        kGitCommit + ")");
  app.require_subcommand(1);

  // Subcommands in a stable order, each with its own options and runner.
  std::vector<CommandInfo> commands = Registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const CommandInfo& a, const CommandInfo& b) { return a.order < b.order; });
  std::map<std::string, std::function<int()>> runners;
  for (const CommandInfo& info : commands) {
    CLI::App* sub = app.add_subcommand(info.name, info.description);
    runners[info.name] = info.setup(*sub);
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
    return runners.at(name)();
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
