// Two levels of checking, as Drake's DRAKE_THROW_UNLESS and DRAKE_ASSERT:
//  - ThrowUnless: validation of what a user passed in (options, configs). Throws
//    std::invalid_argument "<what> must be <requirement>, got <value>", the value printed so
//    that it reads back exactly (core/format.h). The command line turns it into exit 2.
//  - SUPPORTBENCH_ASSERT(condition): an internal invariant the code relies on (a normalised
//    quaternion, sorted edges, a non-empty hull). Checked in Debug builds and wherever
//    SUPPORTBENCH_ENABLE_ASSERTS is defined (CMake -DSUPPORTBENCH_ASSERTS=ON: the sanitizer
//    and fuzz builds); compiled out of Release. A failure prints the condition and its place
//    and aborts: it is a bug, not bad input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/format.h"

namespace supportbench {

// A value as it appears in a validation message: integers as integers, floating point
// exactly (%.17g), strings quoted.
template <typename T>
std::string CheckedValueText(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else if constexpr (std::is_floating_point_v<T>) {
    return ExactNumber(static_cast<double>(value));
  } else {
    return "\"" + std::string(value) + "\"";
  }
}

// Throws std::invalid_argument("<what> must be <requirement>, got <value>") unless `ok`.
template <typename T>
void ThrowUnless(bool ok, std::string_view what, std::string_view requirement, const T& value) {
  if (ok) return;
  throw std::invalid_argument(std::string(what) + " must be " + std::string(requirement) +
                              ", got " + CheckedValueText(value));
}

// Prints the failed invariant and aborts (used by SUPPORTBENCH_ASSERT).
[[noreturn]] inline void AssertionFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "supportbench: internal invariant failed: %s (%s:%d)\n", condition, file,
               line);
  std::abort();
}

}  // namespace supportbench

#if !defined(NDEBUG) || defined(SUPPORTBENCH_ENABLE_ASSERTS)
#define SUPPORTBENCH_ASSERT(condition) \
  ((condition) ? (void)0 : ::supportbench::AssertionFailed(#condition, __FILE__, __LINE__))
#else
#define SUPPORTBENCH_ASSERT(condition) ((void)0)
#endif
