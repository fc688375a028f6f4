// RunCommandLine: parse, dispatch to the chosen subcommand or to another binary, exit codes.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "scenes/scene_io.h"
#include "tools/supportbench/command.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/routes.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {

// Replaces this process by `binary` with the same argv; returns only on failure.
int RunBinary(const std::string& binary, char** argv) {
  std::cout.flush();
  std::cerr.flush();
  ::execv(binary.c_str(), argv);
  std::cerr << "supportbench: internal error: cannot run " << binary << ": " << std::strerror(errno)
            << "\n";
  return 1;
}

// The edit distance of two words (insertions, deletions, substitutions, and swaps of two
// neighbours: "extrct" and "exrtact" are both one from "extract").
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// For a first word that names no subcommand: "unknown subcommand 'extrct'; did you mean
// 'extract'?" (the nearest within 2 edits, or that the word begins), else the list. Empty
// when `word` is a subcommand or empty.
std::string UnknownCommandMessage(const std::string& word,
                                  const std::vector<CommandInfo>& commands) {
  if (word.empty()) return "";
  std::string nearest, all;
  std::size_t best = 3;
  for (const CommandInfo& info : commands) {
    if (info.name == word) return "";
    all += (all.empty() ? "" : ", ") + info.name;
    const std::size_t d = info.name.rfind(word, 0) == 0 ? 1 : EditDistance(word, info.name);
    if (d < best) best = d, nearest = info.name;
  }
  std::string message = "unknown subcommand '" + Excerpt(word) + "'";
  message += nearest.empty() ? "; the subcommands are " + all : "; did you mean '" + nearest + "'?";
  return message;
}

constexpr const char* kAppDescription =
    "supportbench: a validation harness for physically plausible support relations between "
    "objects in cluttered piles.";

// The top-level app with every command's options added, the layers as the commands see them
// (with every subcommand's --quiet, which parsing sets), and the runners of the commands that
// carry a setup, by name. Not copyable: the commands hold `layers` by reference, CLI11 holds
// `quiet`.
struct CommandApp {
  CommandApp(const std::vector<CommandInfo>& commands, const HeavyLayers& base) : layers(base) {
    layers.quiet = &quiet;
    app.set_version_flag("--version",
                         std::string("supportbench ") + kProjectVersion + " (" + kGitCommit + ")");
    app.require_subcommand(1);
    // Subcommands in the given order, each with its own options and runner (a command this
    // binary does not carry has its name and description only, for --help).
    for (const CommandInfo& info : commands) {
      CLI::App* sub = app.add_subcommand(info.name, info.description);
      sub->add_flag("--quiet", quiet,
                    "No progress lines on stderr (errors and warnings stay). Off a terminal "
                    "they come every 10 s, or every $SUPPORTBENCH_PROGRESS_EVERY_S seconds");
      if (info.setup) runners[info.name] = info.setup(*sub, layers);
    }
  }
  CommandApp(const CommandApp&) = delete;
  CommandApp& operator=(const CommandApp&) = delete;

  CLI::App app{kAppDescription};
  bool quiet = false;
  HeavyLayers layers;
  std::map<std::string, std::function<int()>> runners;
};

}  // namespace

std::string SiblingBinary(const std::string& name) {
  char path[PATH_MAX];
  SupportbenchSiblingPath(name.c_str(), path, sizeof(path));
  return path;
}

int RunCommandLine(int argc, char** argv, const std::vector<CommandInfo>& commands,
                   const HeavyLayers& layers, const OtherBinary& elsewhere) {
  // A command this binary does not carry: run the one that does, before parsing anything here.
  const std::string named = SupportbenchNamedCommand(argc, argv);
  if (const std::string unknown = UnknownCommandMessage(named, commands); !unknown.empty()) {
    std::cerr << "supportbench: usage error: " << unknown << "\n"
              << "Run 'supportbench --help' for the subcommands.\n";
    return 2;
  }
  for (const CommandInfo& info : commands) {
    if (info.name == named && !info.setup && elsewhere) return RunBinary(elsewhere(named), argv);
  }

  CommandApp cli(commands, layers);
  CLI::App& app = cli.app;
  const std::map<std::string, std::function<int()>>& runners = cli.runners;

  // Parse: usage errors exit 2 with CLI11's message, or with the strict number parser's
  // (tools/supportbench/flag_values.h, run as option callbacks); --help and --version exit 0.
  try {
    app.parse(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "supportbench " << named << ": usage error: " << e.what() << "\n"
              << "Run 'supportbench " << named << " --help' for the options.\n";
    return 2;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own message ("The following argument was not expected: --bogus"), with the
    // prefix every other message has.
    const std::string who = named.empty() ? "supportbench" : "supportbench " + named;
    std::cerr << who << ": usage error: " << e.what() << "\n"
              << "Run '" << who << " --help' for the options.\n";
    return 2;
  }

  // Run the chosen subcommand; bad input exits 2, anything unexpected 1, never a crash.
  const std::string name = app.get_subcommands().front()->get_name();
  try {
    const auto runner = runners.find(name);
    if (runner == runners.end()) throw NeedsFullBinary(name);
    ProgressEverySeconds();  // a bad $SUPPORTBENCH_PROGRESS_EVERY_S: exit 2 before any work
    return runner->second();
  } catch (const NeedsFullBinary& e) {
    if (!elsewhere) {
      std::cerr << "supportbench " << name << ": internal error: " << e.what()
                << " is not in this binary\n";
      return 1;
    }
    return RunBinary(elsewhere(name), argv);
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

int RunInProcess(const std::vector<std::string>& args, const std::vector<CommandInfo>& commands,
                 const HeavyLayers& layers) {
  for (const std::string& arg : args) {
    if (arg.empty() || arg[0] == '-') continue;
    if (const std::string unknown = UnknownCommandMessage(arg, commands); !unknown.empty()) {
      throw UsageError(unknown);
    }
    break;
  }
  CommandApp cli(commands, layers);
  CLI::App& app = cli.app;
  const std::map<std::string, std::function<int()>>& runners = cli.runners;
  // CLI11 takes the arguments last first.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, std::cout, std::cout);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, std::cout, std::cout);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, std::cout, std::cout);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  const std::string name = app.get_subcommands().front()->get_name();
  const auto runner = runners.find(name);
  if (runner == runners.end()) throw std::logic_error(name + " is not in this module");
  ProgressEverySeconds();  // a bad $SUPPORTBENCH_PROGRESS_EVERY_S: UsageError before any work
  return runner->second();
}

}  // namespace supportbench::cli
