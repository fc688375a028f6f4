/* Which of the binaries behind `supportbench` runs a subcommand (tools/supportbench/command.h).
   C, for the dispatcher (dispatch.c), and C++ for the binaries that pass a command on. A wrong
   answer costs start-up time, never a result: every binary runs the one that can for a
   command it does not carry. */
#ifndef SUPPORTBENCH_TOOLS_SUPPORTBENCH_ROUTES_H_
#define SUPPORTBENCH_TOOLS_SUPPORTBENCH_ROUTES_H_

#include <string.h>
#include <unistd.h>

#define SUPPORTBENCH_CORE_BINARY "supportbench-core"
#define SUPPORTBENCH_SIM_BINARY "supportbench-sim"
#define SUPPORTBENCH_FULL_BINARY "supportbench-full"

/* The binary (one of the names above) for a subcommand name; "" (no subcommand, a flag only)
   and unknown names go to supportbench-sim, which prints the help or the usage error. */
static inline const char* SupportbenchBinaryFor(const char* command) {
  static const char* const kFullOnly[] = {"render", "perceive", "replay", "report", "export"};
  if (strcmp(command, "extract") == 0) return SUPPORTBENCH_CORE_BINARY;
  for (unsigned i = 0; i < sizeof(kFullOnly) / sizeof(kFullOnly[0]); ++i) {
    if (strcmp(command, kFullOnly[i]) == 0) return SUPPORTBENCH_FULL_BINARY;
  }
  return SUPPORTBENCH_SIM_BINARY;
}

/* The subcommand argv names: its first argument that is not a flag (the top level has flags
   only), or "" if none. */
static inline const char* SupportbenchNamedCommand(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return "";
}

/* Writes to `path` (`size` bytes) the file `name` in this executable's folder
   (/proc/self/exe), or `name` alone if that folder is unknown or the result too long. */
static inline void SupportbenchSiblingPath(const char* name, char* path, size_t size) {
  size_t dir = 0;
  const ssize_t n = readlink("/proc/self/exe", path, size - 1);
  if (n > 0) {
    path[n] = '\0';
    const char* slash = strrchr(path, '/');
    if (slash) dir = (size_t)(slash - path) + 1;
  }
  if (dir + strlen(name) + 1 > size) dir = 0;
  memcpy(path + dir, name, strlen(name) + 1);
}

#endif /* SUPPORTBENCH_TOOLS_SUPPORTBENCH_ROUTES_H_ */
