/* Which of the binaries behind `supportbench` runs a subcommand (tools/supportbench/command.h).
   C, for the dispatcher (dispatch.c), and C++ for the binaries that pass a command on. A wrong
   answer costs start-up time, never a result: every binary runs the one that can for a
   command it does not carry. */
#ifndef SUPPORTBENCH_TOOLS_SUPPORTBENCH_ROUTES_H_
#define SUPPORTBENCH_TOOLS_SUPPORTBENCH_ROUTES_H_

#include <string.h>

#define SUPPORTBENCH_CORE_BINARY "supportbench-core"
#define SUPPORTBENCH_SIM_BINARY "supportbench-sim"
#define SUPPORTBENCH_FULL_BINARY "supportbench-full"

/* The binary (one of the names above) for a subcommand name; "" (no subcommand, a flag only)
   and unknown names go to supportbench-sim, which prints the help or the usage error. */
static inline const char* SupportbenchBinaryFor(const char* command) {
  static const char* const kFullOnly[] = {"render", "perceive", "replay", "report"};
  if (strcmp(command, "extract") == 0) return SUPPORTBENCH_CORE_BINARY;
  for (unsigned i = 0; i < sizeof(kFullOnly) / sizeof(kFullOnly[0]); ++i) {
    if (strcmp(command, kFullOnly[i]) == 0) return SUPPORTBENCH_FULL_BINARY;
  }
  return SUPPORTBENCH_SIM_BINARY;
}

#endif /* SUPPORTBENCH_TOOLS_SUPPORTBENCH_ROUTES_H_ */
