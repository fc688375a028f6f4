/* `supportbench`: the command users run. It links libc only, so that it starts in about a
   millisecond; it prints --version itself and, for everything else, replaces itself by the
   binary beside it that runs the command, with argv unchanged (routes.h;
   tools/supportbench/command.h describes the binaries). Exit code 1 if that binary cannot
   be run. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "tools/supportbench/routes.h"
#include "tools/supportbench/version.h"

int main(int argc, char** argv) {
  /* What CLI11 prints for the top level's --version flag (run.cc), without loading it. */
  if (argc == 2 && strcmp(argv[1], "--version") == 0) {
    fputs("supportbench " SUPPORTBENCH_PROJECT_VERSION " (" SUPPORTBENCH_GIT_COMMIT ")\n", stdout);
    return 0;
  }
  char path[PATH_MAX];
  SupportbenchSiblingPath(SupportbenchBinaryFor(SupportbenchNamedCommand(argc, argv)), path,
                          sizeof(path));
  execv(path, argv);
  fprintf(stderr, "supportbench: internal error: cannot run %s: %s\n", path, strerror(errno));
  return 1;
}
