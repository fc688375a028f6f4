// `supportbench-core`: extract, with supportbench::core and scenes only (FCL, CGAL; Clp is
// loaded when an LP is first solved): no Bullet, KDL, TBB, GL or PCL. Any other command runs
// in the binary beside this executable that carries it (tools/supportbench/routes.h).
#include <cstring>

#include "tools/supportbench/commands.h"
#include "tools/supportbench/routes.h"

int main(int argc, char** argv) {
  using namespace supportbench::cli;
  const HeavyLayers none;
  return RunCommandLine(argc, argv, Commands(CoreSetups()), none, [](const std::string& command) {
    const char* binary = SupportbenchBinaryFor(command.c_str());
    // A command of this binary that needs more (NeedsFullBinary) goes to the full one.
    if (std::strcmp(binary, SUPPORTBENCH_CORE_BINARY) == 0) binary = SUPPORTBENCH_FULL_BINARY;
    return SiblingBinary(binary);
  });
}
