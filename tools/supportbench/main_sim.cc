// `supportbench`: the light binary (no OSMesa, no PCL). Commands that need them run in
// `supportbench-full`, found beside this executable (tools/supportbench/command.h).
#include <unistd.h>

#include <climits>
#include <string>

#include "tools/supportbench/commands.h"

namespace {

// The full binary in this executable's folder.
std::string FullBinaryPath() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (n <= 0) return "supportbench-full";
  const std::string self(path, static_cast<std::size_t>(n));
  return self.substr(0, self.rfind('/') + 1) + "supportbench-full";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace supportbench::cli;
  const HeavyLayers none;
  return RunCommandLine(argc, argv, Commands(none), none, FullBinaryPath());
}
