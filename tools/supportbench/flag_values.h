// The one strict parser of numeric flag values, for every subcommand.
//
// CLI11 2.1.2 reads "" as 0 and saturates integers; here a flag's text must be a whole number
// of its type, nothing before or after it: no empty value, no partial number ("1e", "3x"), no
// value outside the type or the flag's range, no inf or nan. Anything else is a UsageError
// (exit 2) naming the flag and the value, the value cut to ~200 characters. Options registered
// with AddNumberOption run this parser as their CLI11 callback, so the error comes while the
// command line is parsed, before any file is read.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>

#include "scenes/scene_io.h"
#include "tools/supportbench/command.h"

namespace supportbench::cli {

// --threads: 0 (all cores) up to this many.
inline constexpr int kMaxThreads = 1024;

// A flag's value quoted for a message: at most ~200 characters of it.
inline std::string QuotedValue(const std::string& text) { return "'" + Excerpt(text) + "'"; }

// The shortest of %.15g and %.17g that reads back to `v` (0.7, not 0.69999999999999996).
inline std::string ShortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// A number of a flag's type as text (ShortNumber for doubles).
template <typename T>
std::string NumberText(T v) {
  if constexpr (std::is_floating_point_v<T>) {
    return ShortNumber(v);
  } else {
    return std::to_string(v);
  }
}

// What a flag of type T takes, for messages: "an integer", "an unsigned integer", "a number".
template <typename T>
const char* NumberKind() {
  if constexpr (std::is_floating_point_v<T>) {
    return "a number";
  } else if constexpr (std::is_unsigned_v<T>) {
    return "an unsigned integer";
  } else {
    return "an integer";
  }
}

// The closed range [lo, hi] a flag's value must lie in; the default is the whole (finite)
// type.
template <typename T>
struct NumberRange {
  T lo = std::numeric_limits<T>::lowest();
  T hi = std::numeric_limits<T>::max();
};

// Reads the whole of `text` as a T in `range` into `*value` (std::from_chars: decimal digits
// with an optional '-' for signed integers; decimal or scientific notation for doubles, which
// must be finite). Returns why it is not one ("empty; expected a number in [0, 1]"), or "".
template <typename T>
std::string ReadNumber(const std::string& text, NumberRange<T> range, T* value) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  const std::string bounds = "[" + NumberText(range.lo) + ", " + NumberText(range.hi) + "]";
  // A double flag without a range of its own takes any finite number (its library validates it).
  const bool any_double = std::is_floating_point_v<T> &&
                          range.lo == std::numeric_limits<T>::lowest() &&
                          range.hi == std::numeric_limits<T>::max();
  const std::string expected =
      any_double ? "a finite number" : std::string(NumberKind<T>()) + " in " + bounds;
  if (text.empty()) return "empty; expected " + expected;
  const char* end = text.data() + text.size();
  std::from_chars_result r;
  if constexpr (std::is_floating_point_v<T>) {
    r = std::from_chars(text.data(), end, *value, std::chars_format::general);
  } else {
    r = std::from_chars(text.data(), end, *value, 10);
  }
  if (r.ec == std::errc::result_out_of_range) return "out of range; expected " + expected;
  if (r.ec != std::errc() || r.ptr != end) return "expected " + expected + ", nothing else";
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(*value)) return "not finite; expected " + expected;
  }
  if (!(*value >= range.lo && *value <= range.hi)) return "must be in " + bounds;
  return "";
}

// ReadNumber, or a UsageError "FLAG 'TEXT': why" naming the flag and the value.
template <typename T>
T ParseNumber(const std::string& flag, const std::string& text, NumberRange<T> range = {}) {
  T value{};
  const std::string why = ReadNumber(text, range, &value);
  if (!why.empty()) throw UsageError(flag + " " + QuotedValue(text) + ": " + why);
  return value;
}

// Adds `flag` to `sub`, its text parsed by ParseNumber<T> and handed to `store`, with the
// type name --help shows. The two AddNumberOption forms below are this with their stores.
template <typename T, typename Store>
CLI::Option* AddParsedNumberOption(CLI::App& sub, const std::string& flag, Store store,
                                   const std::string& help, NumberRange<T> range) {
  CLI::Option* option = sub.add_option_function<std::string>(
      flag,
      [flag, store, range](const std::string& text) { store(ParseNumber<T>(flag, text, range)); },
      help);
  option->type_name(std::is_floating_point_v<T> ? "FLOAT" : std::is_unsigned_v<T> ? "UINT" : "INT");
  return option;
}

// Adds `flag` to `sub`, parsed by ParseNumber into `*value` (whose current value is the
// default shown in --help). Returns the option for further settings (->required()).
template <typename T>
CLI::Option* AddNumberOption(CLI::App& sub, const std::string& flag, T* value,
                             const std::string& help, NumberRange<T> range = {}) {
  CLI::Option* option = AddParsedNumberOption<T>(
      sub, flag, [value](T v) { *value = v; }, help, range);
  option->default_str(NumberText(*value));
  return option;
}

// The same for a flag without a default (unset: nullopt).
template <typename T>
CLI::Option* AddNumberOption(CLI::App& sub, const std::string& flag, std::optional<T>* value,
                             const std::string& help, NumberRange<T> range = {}) {
  return AddParsedNumberOption<T>(
      sub, flag, [value](T v) { *value = v; }, help, range);
}

// --threads N, 0 (all cores) to kMaxThreads, for every subcommand that has it.
inline CLI::Option* AddThreadsOption(CLI::App& sub, int* threads, const std::string& help) {
  return AddNumberOption(sub, "--threads", threads, help, NumberRange<int>{0, kMaxThreads});
}

// A seed flag (--seed): an unsigned 64-bit integer, as the scene reader reads a scene's seed
// ("-1" and 2^64 are errors, never 2^64-1).
template <typename Seed>
CLI::Option* AddSeedOption(CLI::App& sub, const std::string& flag, Seed* seed,
                           const std::string& help) {
  return AddNumberOption(sub, flag, seed, help, NumberRange<std::uint64_t>{});
}

// Seeds first .. first + count - 1 of a set must all be seeds: a UsageError naming both flags
// when the last one passes 2^64 - 1.
inline void CheckSeedRange(std::uint64_t first, long long count) {
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  if (count > 0 && static_cast<std::uint64_t>(count - 1) > max - first) {
    throw UsageError("--seed " + std::to_string(first) + " with --count " + std::to_string(count) +
                     ": scene seeds run from --seed to --seed + --count " +
                     "- 1, which passes the largest seed " + std::to_string(max) +
                     "; use a smaller --seed or --count");
  }
}

// "X,Y,Z" (three ReadNumber doubles, each in `range`) for a vector flag like --direction.
inline Eigen::Vector3d ParseVectorFlag(const std::string& flag, const std::string& text,
                                       NumberRange<double> range) {
  const auto fail = [&](const std::string& why) -> Eigen::Vector3d {
    throw UsageError(flag + " " + QuotedValue(text) + ": " + why);
  };
  Eigen::Vector3d v;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2 && comma == std::string::npos) || (i == 2 && comma != std::string::npos)) {
      return fail("expected X,Y,Z (three numbers)");
    }
    const std::string part = text.substr(start, i < 2 ? comma - start : std::string::npos);
    const std::string why = ReadNumber(part, range, &v[i]);
    if (!why.empty()) return fail("component " + std::to_string(i + 1) + ": " + why);
    start = comma + 1;
  }
  return v;
}

// "I/K" with 0 <= I < K <= 999999 (--shard).
inline std::pair<int, int> ParseShardFlag(const std::string& text) {
  const std::size_t slash = text.find('/');
  int index = 0, total = 0;
  if (slash == std::string::npos ||
      !ReadNumber(text.substr(0, slash), {0, 999999}, &index).empty() ||
      !ReadNumber(text.substr(slash + 1), {1, 999999}, &total).empty() || index >= total) {
    throw UsageError("--shard " + QuotedValue(text) +
                     ": expected I/K with 0 <= I < K <= 999999 (e.g. 0/2)");
  }
  return {index, total};
}

// "MIN:MAX" or "N" with 1 <= MIN <= MAX <= 500 (--objects).
inline std::pair<int, int> ParseObjectRangeFlag(const std::string& text) {
  const std::size_t colon = text.find(':');
  int lo = 0, hi = 0;
  if (!ReadNumber(text.substr(0, colon), {0, 9999}, &lo).empty() ||
      (colon != std::string::npos && !ReadNumber(text.substr(colon + 1), {0, 9999}, &hi).empty())) {
    throw UsageError("--objects " + QuotedValue(text) + ": expected MIN:MAX (e.g. 5:15) or N");
  }
  if (colon == std::string::npos) hi = lo;
  if (lo < 1 || hi < lo || hi > 500) {
    throw UsageError("--objects " + QuotedValue(text) + ": need 1 <= MIN <= MAX <= 500");
  }
  return {lo, hi};
}

// Off a terminal, the seconds between plain progress lines (bench/progress.h), when
// $SUPPORTBENCH_PROGRESS_EVERY_S is set and not empty: 0.01 to 86400, anything else a
// UsageError naming the variable and the value. Unset: nullopt (every 10 s). Checked before
// every command runs (RunCommandLine, RunInProcess), so a bad value stops it before any work.
inline std::optional<double> ProgressEverySeconds() {
  const char* text = std::getenv("SUPPORTBENCH_PROGRESS_EVERY_S");
  if (text == nullptr || *text == '\0') return std::nullopt;
  return ParseNumber<double>("SUPPORTBENCH_PROGRESS_EVERY_S", text, {0.01, 86400});
}

}  // namespace supportbench::cli
