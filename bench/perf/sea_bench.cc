// The sea strategy on real scene files (<= 50 ms per 20-object heap on one core,
// every removal under every sample included):
//   build/bench/bench_sea_bench SCENE.json|SCENES_DIR... [--repeats N]
//   bench/perf/sea_heap_bench.sh      (generates 10 heaps of 20 objects, then runs this)
// A folder is searched for */scene.json. Per scene: the median CPU time (this thread, over N
// repeats, default 5) of ExtractSupport with the sea strategy (contacts, contact regions, the
// rest LP and every removal of every sample), its LP solves and simplex iterations. Last line:
// the median and the largest of the per-scene medians.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/extractor.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// Scene files named on the command line: files as they are, folders searched for scene.json.
std::vector<std::string> SceneFiles(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    if (!std::filesystem::is_directory(a)) {
      out.push_back(a);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::recursive_directory_iterator(a)) {
      if (e.path().filename() == "scene.json") found.push_back(e.path().string());
    }
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

int Run(int argc, char** argv) {
  int repeats = 5;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else {
      args.push_back(a);
    }
  }
  const std::vector<std::string> files = SceneFiles(args);
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s SCENE.json|SCENES_DIR... [--repeats N]\n", argv[0]);
    return 2;
  }
  ExtractorOptions options;
  options.strategy = Strategy::Parse("sea");
  std::vector<double> medians;
  std::printf("%-40s %7s %8s %7s %10s %6s\n", "scene", "objects", "cpu_ms", "solves", "iterations",
              "edges");
  for (const std::string& file : files) {
    const Scene scene = ReadSceneFile(file);
    std::vector<double> times;
    Extraction ex;
    for (int r = 0; r < repeats; ++r) {
      const double t0 = ThreadCpuMs();
      ex = ExtractSupport(scene, options);
      times.push_back(ThreadCpuMs() - t0);
    }
    medians.push_back(Median(times));
    std::printf("%-40s %7zu %8.1f %7d %10ld %6d%s\n", scene.name.c_str(), scene.objects.size(),
                medians.back(), ex.sea->lp_solves, ex.sea->lp_iterations, ex.graph.num_edges(),
                ex.failed ? "  FAILED" : "");
  }
  std::printf("%zu scenes: median %.1f ms, largest %.1f ms CPU per scene (%d repeats each)\n",
              medians.size(), Median(medians), *std::max_element(medians.begin(), medians.end()),
              repeats);
  return 0;
}

}  // namespace
}  // namespace supportbench

int main(int argc, char** argv) { return supportbench::Run(argc, argv); }
