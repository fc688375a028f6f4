// `supportbench extract`: the support-relation extractor on one scene file.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/deadline.h"
#include "core/extractor.h"
#include "scenes/extraction_io.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"

namespace supportbench::cli {
namespace {

struct ExtractArgs {
  std::string scene_path;
  std::string strategy = "a10N+UD";
  double contact_margin_m = 0.01;
  double rs_min = 0.7;
  int lp_iteration_limit = SeaOptions{}.lp_iteration_limit;
  int threads = 0;
  double time_limit_s = 0;
  std::string dot_path;
  std::string details_path;
  bool summary = false;
};

// The extract subcommand's options, bound to *args.
void AddExtractOptions(CLI::App& sub, ExtractArgs* args) {
  sub.add_option("scene", args->scene_path, "Scene file (supportbench.scene JSON)")->required();
  sub.add_option("--strategy", args->strategy,
                 "a<deg><N|S>[+UD]: a0 a10N a10S a0+UD a10N+UD a10S+UD, or sea, sea-certain "
                 "(static equilibrium analysis); case-insensitive")
      ->capture_default_str();
  AddNumberOption(sub, "--contact-margin", &args->contact_margin_m,
                  "Contact margin delta_c in metres");
  AddNumberOption(sub, "--rs-min", &args->rs_min, "UD threshold r_s,min on the support area ratio");
  AddNumberOption(sub, "--lp-iteration-limit", &args->lp_iteration_limit,
                  "sea: simplex iterations allowed per LP solve (dual, then primal); reaching it "
                  "twice fails the strategy");
  AddThreadsOption(sub, &args->threads,
                   "sea only: how many of its 11 samples (friction and centre-of-mass variants) "
                   "to analyse in parallel; 0 = all cores. Results do not depend on it");
  AddNumberOption(sub, "--time-limit", &args->time_limit_s,
                  "sea only: stop after this many seconds (0 = none), or refuse once the first "
                  "sample shows the rest cannot finish in time: exit 2 saying how far it got; "
                  "nothing is written");
  sub.add_option("--dot", args->dot_path, "Also write the graph as GraphViz DOT to this file");
  sub.add_option("--details", args->details_path,
                 "Also write contacts, plane angles and UD ratios as JSON to this file (sea: also "
                 "contact regions, LP status, object slacks, removals)");
  sub.add_flag("--summary", args->summary, "Print one summary line instead of the graph JSON");
}

// The extractor options from the flags; throws UsageError (or the strategy's and options'
// own errors) naming the flag for a bad value.
ExtractorOptions ResolveExtractorOptions(const ExtractArgs& args) {
  ExtractorOptions options;
  options.strategy = Strategy::Parse(args.strategy);
  options.contact_margin_m = args.contact_margin_m;
  options.rs_min = args.rs_min;
  options.sea.lp_iteration_limit = args.lp_iteration_limit;
  options.sea.threads = args.threads;
  try {
    options.sea.deadline = Deadline::After(args.time_limit_s);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--time-limit: ") + e.what());
  }
  options.Validate();
  return options;
}

// One summary line: scene name, object and contact counts, the strategy, and its edges by
// kind.
std::string ExtractionSummaryLine(const Scene& scene, const Extraction& ex,
                                  const std::string& strategy) {
  int counts[3] = {0, 0, 0};
  for (const Edge& e : ex.graph.Edges()) ++counts[static_cast<int>(e.kind)];
  return fmt::format(
      "{:<12} {:>3} objects {:>4} contacts  {}: {} edges ({} certain, "
      "{} unknown, {} uncertain)\n",
      scene.name, scene.objects.size(), ex.contacts.size(), strategy, ex.graph.num_edges(),
      counts[0], counts[1], counts[2]);
}

}  // namespace

std::function<int()> ExtractSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<ExtractArgs>();
  AddExtractOptions(sub, args.get());
  return [args]() {
    const ExtractorOptions options = ResolveExtractorOptions(*args);
    // A device, FIFO or symlink at an output path is exit 2 naming the flag, before any work.
    if (!args->dot_path.empty()) CheckOutputPath(args->dot_path, "--dot");
    if (!args->details_path.empty()) CheckOutputPath(args->details_path, "--details");
    const Scene scene = ReadSceneFile(args->scene_path);
    Extraction ex;
    try {
      ex = ExtractSupport(scene, options);
    } catch (const DeadlineExceeded& e) {
      throw InputError(args->scene_path + ": stopped at --time-limit " +
                       SecondsText(args->time_limit_s) + " s after " + e.finished() +
                       "; nothing written");
    }

    // Optional files first, so stdout is only written once everything succeeded.
    GraphDocument doc;
    doc.graph = ex.graph;
    doc.kind = "hypothesis";
    doc.strategy = options.strategy.Name();
    if (!args->dot_path.empty()) {
      WriteFileAtomic(args->dot_path, ex.graph.ToDot(scene.name + " " + doc.strategy));
    }
    if (!args->details_path.empty())
      WriteFileAtomic(args->details_path, ExtractionDetailsJson(scene, ex));
    // A failed strategy (e.g. the LP solver's iteration limit) is a result, not a crash of
    // the tool: said plainly, exit 1, no graph on stdout.
    if (ex.failed) {
      std::cerr << "supportbench extract: " << args->scene_path << ": strategy " << doc.strategy
                << " failed: " << ex.failure << "\n";
      return 1;
    }
    std::cout << (args->summary ? ExtractionSummaryLine(scene, ex, doc.strategy)
                                : GraphToJson(doc));
    return 0;
  };
}

}  // namespace supportbench::cli
