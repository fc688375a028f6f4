// `supportbench-full`: every subcommand, with the OSMesa renderer and PCL perception
// (tools/supportbench/full.h). The other binaries run it for the commands that need them
// (tools/supportbench/command.h).
#include "tools/supportbench/full.h"

int main(int argc, char** argv) {
  using namespace supportbench::cli;
  return RunCommandLine(argc, argv, Commands(FullSetups()), FullLayers(), OtherBinary());
}
