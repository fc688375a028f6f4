// Flag parsing that several subcommands share; errors are UsageError (exit 2) naming the
// flag and the value.
#pragma once

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "bench/dataset.h"
#include "bench/progress.h"
#include "core/format.h"
#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "sim/ensemble.h"
#include "sim/mujoco/mujoco_world.h"
#include "sim/pile.h"
#include "tools/supportbench/command.h"
#include "tools/supportbench/flag_values.h"

namespace supportbench::cli {

// Scene folders reached more than once (`table A A`, `perceive A A`) are taken once: said on
// stderr ("supportbench COMMAND: warning: N scene folder(s) given more than once, each VERB
// once: ..."), with at most 10 of them named.
inline void WarnRepeated(const std::string& command, const std::string& verb,
                         const std::vector<std::string>& repeated) {
  if (repeated.empty()) return;
  std::cerr << "supportbench " << command << ": warning: " << repeated.size()
            << " scene folder(s) given more than once, each " << verb
            << " once: " << ExcerptList(repeated, 10, 200, " ") << "\n";
}

// A library parser run on a flag's value: its std::invalid_argument, which names the value but
// not the flag, becomes a UsageError naming the flag first ("--input: input kinds 'x': ...").
template <typename Parse>
auto ParseFlag(const std::string& flag, Parse&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const std::invalid_argument& e) {
    throw UsageError(flag + ": " + e.what());
  }
}

// Whether the command runs with --quiet.
inline bool Quiet(const HeavyLayers& layers) { return layers.quiet != nullptr && *layers.quiet; }

// How every command shows its progress: to the in-process sink when there is one
// (HeavyLayers::progress, the Python bindings' callback), else on stderr (the live line on a
// terminal, plain lines every 10 s or $SUPPORTBENCH_PROGRESS_EVERY_S in a log, with the heartbeat),
// nothing with --quiet. `Progress p(label, total, CommandProgress(layers))` for a loop of the
// command's own; MakeProgressFactory(CommandProgress(layers)) for the library's.
inline ProgressOptions CommandProgress(const HeavyLayers& layers) {
  ProgressOptions options;
  if (layers.progress) {
    options.sink = layers.progress;
    return options;
  }
  options.quiet = Quiet(layers);
  if (const std::optional<double> every_s = ProgressEverySeconds())
    options.plain_every_s = *every_s;
  return options;
}

// --gt-ensemble K (1 to kMaxEnsembleMembers perturbed removal ground truths, sim/ensemble.h)
// and --no-gt-ensemble (the nominal run alone), as groundtruth and generate take them. The
// strict parser refuses 0, negative and absurd K while the command line is parsed.
struct EnsembleFlags {
  int members = kDefaultEnsembleMembers;
  bool none = false;
  std::string engines;                          // --gt-engines, as given (ResolveGtEnginesFlag)
  const CLI::Option* members_option = nullptr;  // to tell a given K from the default

  // The members to run: 0 with --no-gt-ensemble; both flags given is a usage error.
  int Resolve() const {
    if (none && members_option != nullptr && members_option->count() > 0) {
      throw UsageError("--no-gt-ensemble: cannot be combined with --gt-ensemble " +
                       std::to_string(members));
    }
    return none ? 0 : members;
  }
};

// --engine NAME: the engine of the nominal removal ground truth, "bullet" or "mujoco"
// (sim/mujoco/mujoco_world.h); anything else is a UsageError naming the flag and the value.
inline RemovalEngine ResolveEngineFlag(const std::string& name) {
  return ParseFlag("--engine", [&] { return EngineNamed(name); });
}

// --gt-engines LIST: the engines of the ensemble, comma-separated, each once, the nominal
// engine among them; the nominal engine's members are the K perturbed ones, every other engine
// adds its nominal run as one member (sim/ensemble.h). Empty: the nominal engine alone.
// Returns the other engines; anything malformed is a UsageError naming the flag and value.
inline std::vector<RemovalEngine> ResolveGtEnginesFlag(const std::string& list,
                                                       const std::string& nominal) {
  std::vector<RemovalEngine> others;
  if (list.empty()) return others;
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    names.push_back(list.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  bool has_nominal = false;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const RemovalEngine engine = ParseFlag("--gt-engines", [&] { return EngineNamed(names[i]); });
    if (std::find(names.begin(), names.begin() + i, names[i]) != names.begin() + i) {
      throw UsageError("--gt-engines: engine '" + names[i] + "' given twice in " +
                       QuotedValue(list));
    }
    if (engine.name == nominal) {
      has_nominal = true;
    } else {
      others.push_back(engine);
    }
  }
  if (!has_nominal) {
    throw UsageError("--gt-engines: " + QuotedValue(list) + " leaves out the nominal engine '" +
                     nominal + "' (its perturbed members are the ensemble's K)");
  }
  return others;
}

inline void AddEnsembleOptions(CLI::App& sub, EnsembleFlags* flags) {
  flags->members_option = AddNumberOption(
      sub, "--gt-ensemble", &flags->members,
      "Removal ensemble: K perturbed worlds (friction and mass x[0.8, 1.25] per object, centre "
      "of mass up to 5 mm, solver iterations and time step) give every pair the fraction of "
      "members in which its edge holds",
      NumberRange<int>{1, kMaxEnsembleMembers});
  sub.add_flag("--no-gt-ensemble", flags->none,
               "Nominal ground truth alone (no confidences; the files of earlier versions)");
  sub.add_option("--gt-engines", flags->engines,
                 "Engines of the ensemble, comma-separated (bullet, mujoco): the K perturbed "
                 "members run in the nominal engine, each other engine adds its nominal run as "
                 "one member (default: the nominal engine alone)");
}

// With perceived input, every scene folder must have been perceived: an InputError naming the
// first file missing and the command that writes it. `input` is the --input value.
inline void CheckPerceived(const std::vector<std::string>& scene_dirs, const std::string& input) {
  for (const std::string& dir : scene_dirs) {
    const std::string path = dir + "/" + kPerceivedSceneFile;
    if (!std::filesystem::exists(path)) {
      throw InputError(path + ": missing; --input " + input +
                       " needs the perception output (run `supportbench perceive " + dir +
                       "` first)");
    }
  }
}

// --objects "MIN:MAX" or "N", 1 <= MIN <= MAX <= 500, into the pile options.
inline void ParseObjects(const std::string& text, PileOptions* options) {
  std::tie(options->min_objects, options->max_objects) = ParseObjectRangeFlag(text);
}

// A text flag whose absence means a default: unset stays nullopt, and an empty value is kept
// as "" (CLI11 would read "" as unset), so the flag's parser can refuse it.
inline CLI::Option* AddOptionalText(CLI::App& sub, const std::string& flag,
                                    std::optional<std::string>* value, const std::string& help) {
  return sub.add_option_function<std::string>(
      flag, [value](const std::string& text) { *value = text; }, help);
}

// --family, --objects and --heap-fill together, as generate and replay take them: the family
// (heap, groups or mixed), MIN:MAX, by default the family's (8:20 for heap and mixed, 5:15
// for groups), and the heap's drop-region fill, checked against what the family supports.
inline void ParseFamilyAndObjects(const std::string& family,
                                  const std::optional<std::string>& objects, double heap_fill,
                                  PileOptions* options) {
  try {
    options->family = ParseFamilyChoice(family);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--family: ") + e.what());
  }
  const std::string range = objects                                    ? *objects
                            : options->family == FamilyChoice::kGroups ? "5:15"
                                                                       : "8:20";
  ParseObjects(range, options);
  options->heap.fill = heap_fill;
  try {
    options->heap.Validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError("--heap-fill " + ExactNumber(heap_fill) + ": " + e.what());
  }
  try {
    options->Validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError("--objects " + QuotedValue(range) + " with --family " + family + ": " +
                     e.what());
  }
}

}  // namespace supportbench::cli
