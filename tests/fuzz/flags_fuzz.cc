// Fuzz target: the strict flag-value parser (tools/supportbench/flag_values.h), which every
// numeric flag of every subcommand goes through. The input is read three ways:
//   - whole, as a value of each flag type, checked against a reference reading (a regular
//     grammar and strtod / strtoll / strtoull): accepted exactly when the reference accepts,
//     with the same value; refusals name the flag and stay short;
//   - whole, by the vector (--direction), --shard and --objects parsers;
//   - split at '\n' into an argv for a CLI11 app holding options of every kind, as the
//     subcommands add them: only CLI11's ParseError or the parser's UsageError may come out,
//     and accepted values lie in their ranges.
#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_check.h"
#include "tools/supportbench/flag_values.h"

namespace supportbench::cli {
namespace {

constexpr std::size_t kMaxMessage = 600;  // flag, a ~200-character excerpt, the reason

// A refusal must name the flag first and quote a bounded part of the value.
void CheckRefusal(const UsageError& e, const std::string& flag) {
  const std::string message = e.what();
  if (message.rfind(flag + " '", 0) != 0)
    fuzz::Finding("refusal does not name the flag: " + message);
  if (message.size() > kMaxMessage) fuzz::Finding("refusal over 600 characters");
}

// Digits from `i` on; returns how many (the reference grammar, without std::regex, whose
// recursion overflows the stack on long inputs).
std::size_t Digits(const std::string& text, std::size_t* i) {
  const std::size_t start = *i;
  while (*i < text.size() && text[*i] >= '0' && text[*i] <= '9') ++*i;
  return *i - start;
}

// -?[0-9]+ (with the sign only when `allow_sign`).
bool IsIntegerText(const std::string& text, bool allow_sign) {
  std::size_t i = allow_sign && !text.empty() && text[0] == '-' ? 1 : 0;
  return Digits(text, &i) > 0 && i == text.size();
}

// -?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?
bool IsDecimalText(const std::string& text) {
  std::size_t i = !text.empty() && text[0] == '-' ? 1 : 0;
  std::size_t mantissa = Digits(text, &i);
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += Digits(text, &i);
  }
  if (mantissa == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    if (Digits(text, &i) == 0) return false;
  }
  return i == text.size();
}

// ParseNumber<T>, or nullopt with the refusal checked.
template <typename T>
std::optional<T> TryParse(const std::string& text, NumberRange<T> range = {}) {
  try {
    return ParseNumber<T>("--flag", text, range);
  } catch (const UsageError& e) {
    CheckRefusal(e, "--flag");
    return std::nullopt;
  }
}

// Integers: accepted iff the text is an optional '-' (signed types) and digits whose value
// fits, with strto(u)ll's value.
template <typename T>
void CheckInteger(const std::string& text) {
  const std::optional<T> got = TryParse<T>(text);
  const bool grammar = IsIntegerText(text, std::is_signed_v<T>);
  errno = 0;
  bool fits = false;
  if (grammar) {
    if constexpr (std::is_signed_v<T>) {
      const long long v = std::strtoll(text.c_str(), nullptr, 10);
      fits =
          errno == 0 && v >= std::numeric_limits<T>::lowest() && v <= std::numeric_limits<T>::max();
      if (fits && got && *got != v) fuzz::Finding("integer value differs from strtoll: " + text);
    } else {
      const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
      fits = errno == 0 && v <= std::numeric_limits<T>::max();
      if (fits && got && *got != v) fuzz::Finding("integer value differs from strtoull: " + text);
    }
  }
  if (got.has_value() != (grammar && fits)) {
    fuzz::Finding(std::string(got ? "accepted" : "refused") + " integer text '" + text + "'");
  }
}

// Doubles: accepted only for decimal or scientific text with strtod's finite value; such text
// is accepted whenever strtod reads a normal number (underflow to subnormals or 0 may go either
// way).
void CheckDouble(const std::string& text) {
  const std::optional<double> got = TryParse<double>(text);
  const bool grammar = IsDecimalText(text);
  errno = 0;
  const double reference = grammar ? std::strtod(text.c_str(), nullptr) : 0;
  const bool normal = grammar && errno == 0 && std::isfinite(reference) &&
                      (reference == 0 || std::abs(reference) >= DBL_MIN);
  if (got && (!grammar || !std::isfinite(*got) || *got != reference)) {
    fuzz::Finding("accepted double text '" + text + "'");
  }
  if (!got && normal) fuzz::Finding("refused double text '" + text + "'");
}

// The structured parsers: a value or a UsageError naming their flag.
void CheckStructured(const std::string& text) {
  try {
    const Eigen::Vector3d v = ParseVectorFlag("--direction", text, {-1e6, 1e6});
    if (!v.allFinite() || v.cwiseAbs().maxCoeff() > 1e6) fuzz::Finding("vector out of range");
  } catch (const UsageError& e) {
    CheckRefusal(e, "--direction");
  }
  try {
    const auto [index, total] = ParseShardFlag(text);
    if (index < 0 || index >= total || total > 999999) fuzz::Finding("shard out of range");
  } catch (const UsageError& e) {
    CheckRefusal(e, "--shard");
  }
  try {
    const auto [lo, hi] = ParseObjectRangeFlag(text);
    if (lo < 1 || hi < lo || hi > 500) fuzz::Finding("object range out of range");
  } catch (const UsageError& e) {
    CheckRefusal(e, "--objects");
  }
}

// The options of the subcommands, kind by kind, parsed from `tokens` (argv without argv[0]).
void CheckCommandLine(const std::vector<std::string>& tokens) {
  double margin = 0.01, distance = 1.1;
  int threads = 0, views = 3;
  long long count = 1;
  std::uint64_t seed = 0;
  std::optional<std::uint64_t> noise_seed;
  CLI::App app;
  AddNumberOption(app, "--contact-margin", &margin, "metres");
  AddNumberOption(app, "--distance", &distance, "metres", NumberRange<double>{0.01, 100});
  AddThreadsOption(app, &threads, "threads");
  AddNumberOption(app, "--views", &views, "views", NumberRange<int>{0, 999});
  AddNumberOption(app, "--count", &count, "scenes", NumberRange<long long>{1, 1000000});
  AddSeedOption(app, "--seed", &seed, "seed");
  AddSeedOption(app, "--noise-seed", &noise_seed, "seed");
  std::vector<std::string> reversed(tokens.rbegin(), tokens.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError&) {
    return;  // CLI11's own usage errors (unknown flag, missing value): exit 2 as well
  } catch (const UsageError& e) {
    if (std::string(e.what()).size() > kMaxMessage) fuzz::Finding("refusal over 600 characters");
    return;
  }
  if (!std::isfinite(margin) || !(distance >= 0.01 && distance <= 100) || threads < 0 ||
      threads > kMaxThreads || views < 0 || views > 999 || count < 1 || count > 1000000) {
    fuzz::Finding("an accepted option is out of its range");
  }
}

}  // namespace
}  // namespace supportbench::cli

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace supportbench::cli;
  if (size > 4096) return 0;  // longer values only cost time (the excerpt is cut at 200)
  const std::string text(reinterpret_cast<const char*>(data), size);
  CheckInteger<int>(text);
  CheckInteger<long long>(text);
  CheckInteger<std::uint64_t>(text);
  CheckDouble(text);
  CheckStructured(text);
  std::vector<std::string> tokens;
  std::size_t start = 0;
  while (start <= text.size() && tokens.size() < 16) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    tokens.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  CheckCommandLine(tokens);
  return 0;
}
