// Flag parsing that several subcommands share; errors are UsageError (exit 2) naming the
// flag and the value.
#pragma once

#include <filesystem>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/format.h"
#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "sim/pile.h"
#include "tools/supportbench/command.h"

namespace supportbench::cli {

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

// --threads: 0 (all cores) up to 1024.
inline void CheckThreads(int threads) {
  if (threads < 0 || threads > 1024) {
    throw UsageError("--threads " + std::to_string(threads) + ": must be in [0, 1024]");
  }
}

// --objects "MIN:MAX" or "N", 1 <= MIN <= MAX <= 500, into the pile options.
inline void ParseObjects(const std::string& text, PileOptions* options) {
  std::smatch m;
  if (std::regex_match(text, m, std::regex(R"((\d{1,4}):(\d{1,4}))"))) {
    options->min_objects = std::stoi(m[1]);
    options->max_objects = std::stoi(m[2]);
  } else if (std::regex_match(text, m, std::regex(R"((\d{1,4}))"))) {
    options->min_objects = options->max_objects = std::stoi(m[1]);
  } else {
    throw UsageError("--objects '" + text + "': expected MIN:MAX (e.g. 5:15) or N");
  }
  if (options->min_objects < 1 || options->max_objects < options->min_objects ||
      options->max_objects > 500) {
    throw UsageError("--objects '" + text + "': need 1 <= MIN <= MAX <= 500");
  }
}

// --family, --objects and --heap-fill together, as generate and replay take them: the family
// (heap, groups or mixed), MIN:MAX, by default the family's (8:20 for heap and mixed, 5:15
// for groups), and the heap's drop-region fill, checked against what the family supports.
inline void ParseFamilyAndObjects(const std::string& family, const std::string& objects,
                                  double heap_fill, PileOptions* options) {
  try {
    options->family = ParseFamilyChoice(family);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
  const std::string range = !objects.empty()                           ? objects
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
    throw UsageError("--objects '" + range + "' with --family " + family + ": " + e.what());
  }
}

}  // namespace supportbench::cli
