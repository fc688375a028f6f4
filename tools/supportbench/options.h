// Flag parsing that several subcommands share; errors are UsageError (exit 2) naming the
// flag and the value.
#pragma once

#include <regex>
#include <string>

#include "sim/pile.h"
#include "tools/supportbench/command.h"

namespace supportbench::cli {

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

}  // namespace supportbench::cli
