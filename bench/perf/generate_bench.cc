// `generate` throughput and per-scene cost against object count.
//   bench_generate_bench [--family heap|groups|mixed] [--count N] [--threads T]
//                        [--sizes 5,10,15,20] [--per-size K]
// Part 1: N scenes (default 100) of the family (default heap; 8-20 objects for heap and
// mixed, 5-15 for groups), T threads, all files but images written to a temp folder as
// `supportbench generate --views 0` does. Part 2: for each size, a child process generates K
// scenes of exactly that size with one thread; wall time per scene and the child's peak RSS
// (wait4).
#include <sys/resource.h>
#include <sys/wait.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench/scene_folder.h"
#include "scenes/scene_io.h"
#include "sim/groundtruth.h"
#include "sim/pile.h"

using namespace supportbench;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Generates and writes one scene as the CLI does.
int WriteScene(const std::string& out, std::uint64_t seed, const PileOptions& options) {
  const GeneratedPile p = GeneratePile(seed, options);
  WriteSceneFolder(p, options.gt, {}, out + "/scenes/" + std::to_string(seed));
  return p.attempts - 1;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 100, threads = 2, per_size = 3;
  std::vector<int> sizes = {5, 10, 15, 20};
  FamilyChoice family = FamilyChoice::kHeap;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--count")) count = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--per-size")) per_size = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--family")) family = ParseFamilyChoice(argv[i + 1]);
    if (!std::strcmp(argv[i], "--sizes")) {
      sizes.clear();
      std::stringstream ss(argv[i + 1]);
      for (std::string s; std::getline(ss, s, ',');) sizes.push_back(std::stoi(s));
    }
  }
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("supportbench_generate_bench_" + std::to_string(::getpid())))
                              .string();

  // Part 1: a set of `count` scenes of the family.
  if (count > 0) {
    PileOptions options;
    options.family = family;
    if (family != FamilyChoice::kGroups) {
      options.min_objects = 8;
      options.max_objects = 20;
    }
    options.gt.threads = threads;
    std::vector<int> redraws(count, 0);
    const double t0 = Now();
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(0, count, [&](int i) { redraws[i] = WriteScene(out, 1000 + i, options); });
    });
    const double seconds = Now() - t0;
    int total = 0;
    for (int r : redraws) total += r;
    std::printf(
        "generate %d %s scenes (%d-%d objects), %d threads: %.1f s (%.3f s/scene), %d "
        "redraws\n",
        count, FamilyChoiceName(family), options.min_objects, options.max_objects, threads, seconds,
        seconds / count, total);
  }

  // Part 2: per-scene time and peak memory against object count, one child per size.
  std::printf("%s, one thread: objects  s/scene  peak_rss_MB  redraws\n", FamilyChoiceName(family));
  for (int n : sizes) {
    int fds[2];
    if (pipe(fds) != 0) return 1;
    const pid_t pid = fork();
    if (pid == 0) {
      close(fds[0]);
      PileOptions options;
      options.family = family;
      options.min_objects = options.max_objects = n;
      options.gt.threads = 1;
      int redraws = 0;
      const double t0 = Now();
      for (int k = 0; k < per_size; ++k) redraws += WriteScene(out, 5000 + 100 * n + k, options);
      const double per = (Now() - t0) / per_size;
      char buf[64];
      const int len = std::snprintf(buf, sizeof(buf), "%f %d", per, redraws);
      if (write(fds[1], buf, len) != len) _exit(1);
      _exit(0);
    }
    close(fds[1]);
    char buf[64] = {0};
    const ssize_t got = read(fds[0], buf, sizeof(buf) - 1);
    close(fds[0]);
    int status = 0;
    struct rusage usage {};
    wait4(pid, &status, 0, &usage);
    double per = 0;
    int redraws = 0;
    if (got > 0) std::sscanf(buf, "%lf %d", &per, &redraws);
    std::printf("%7d  %7.3f  %11.1f  %7d\n", n, per, usage.ru_maxrss / 1024.0, redraws);
  }
  std::filesystem::remove_all(out);
  return 0;
}
