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

/* The subcommand argv names: its first argument that is not a flag (the top level has flags
   only), or "" if none. The rule of run.cc's NamedCommand. */
static const char* NamedCommand(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return "";
}

int main(int argc, char** argv) {
  /* What CLI11 prints for the top level's --version flag (run.cc), without loading it. */
  if (argc == 2 && strcmp(argv[1], "--version") == 0) {
    fputs("supportbench " SUPPORTBENCH_PROJECT_VERSION " (" SUPPORTBENCH_GIT_COMMIT ")\n", stdout);
    return 0;
  }
  const char* name = SupportbenchBinaryFor(NamedCommand(argc, argv));
  /* The binary in this executable's folder, or the bare name if that is unknown. */
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  size_t dir = 0;
  if (n > 0) {
    path[n] = '\0';
    const char* slash = strrchr(path, '/');
    if (slash) dir = (size_t)(slash - path) + 1;
  }
  if (dir + strlen(name) + 1 > sizeof(path)) dir = 0;
  memcpy(path + dir, name, strlen(name) + 1);
  execv(path, argv);
  fprintf(stderr, "supportbench: internal error: cannot run %s: %s\n", path, strerror(errno));
  return 1;
}
