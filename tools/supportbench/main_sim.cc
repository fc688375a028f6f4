// `supportbench-sim`: every command that needs neither GL nor PCL (no OSMesa, no PCL); the
// ones that do run in `supportbench-full`, found beside this executable
// (tools/supportbench/command.h).
#include "tools/supportbench/commands.h"
#include "tools/supportbench/routes.h"

int main(int argc, char** argv) {
  using namespace supportbench::cli;
  const HeavyLayers none;
  return RunCommandLine(argc, argv, Commands(SimSetups()), none,
                        [](const std::string&) { return SiblingBinary(SUPPORTBENCH_FULL_BINARY); });
}
