// The strict flag-value parser (tools/supportbench/flag_values.h): every numeric flag of every
// subcommand goes through it, so what it refuses here no subcommand takes.
#include "tools/supportbench/flag_values.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "tests/expect_throws.h"

namespace supportbench::cli {
namespace {

// The message of the UsageError that ParseNumber<T> throws for `text` ("" if none).
template <typename T>
std::string Refusal(const std::string& text, NumberRange<T> range = {}) {
  try {
    ParseNumber<T>("--flag", text, range);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(FlagValues, DoublesAreWholeFiniteNumbers) {
  EXPECT_EQ(ParseNumber<double>("--rs-min", "0.7"), 0.7);
  EXPECT_EQ(ParseNumber<double>("--rs-min", "-2.5e-3"), -2.5e-3);
  EXPECT_EQ(ParseNumber<double>("--rs-min", ".5"), 0.5);
  EXPECT_EQ(ParseNumber<double>("--rs-min", "1e308"), 1e308);
  // CLI11 2.1.2 read "" as 0; partial numbers, words, blanks and non-finite values are refused.
  for (const char* bad : {"", "1e", "3x", "1.2.3", " 1", "1 ", "+1", "0x10", "inf", "-inf", "nan",
                          "NaN", "infinity", "1e400", "-1e400", "1,5", "e5", "-", "."}) {
    SCOPED_TRACE(std::string("'") + bad + "'");
    const std::string message = Refusal<double>(bad);
    EXPECT_NE(message, "") << "accepted";
    EXPECT_EQ(message.rfind(std::string("--flag '") + bad + "': ", 0), 0u) << message;
  }
  EXPECT_NE(Refusal<double>("").find("empty"), std::string::npos);
  EXPECT_NE(Refusal<double>("inf").find("not finite"), std::string::npos);
  EXPECT_NE(Refusal<double>("1e400").find("out of range"), std::string::npos);
}

TEST(FlagValues, IntegersHaveNoSignOrFractionTheyCannotHold) {
  EXPECT_EQ(ParseNumber<int>("--views", "007"), 7);
  EXPECT_EQ(ParseNumber<int>("--views", "-3"), -3);
  EXPECT_EQ(ParseNumber<long long>("--count", "1000000"), 1000000);
  for (const char* bad :
       {"", "1.0", "1e3", "2x", "+2", " 2", "0x1f", "2147483648", "-2147483649"}) {
    SCOPED_TRACE(bad);
    EXPECT_NE(Refusal<int>(bad), "") << "accepted";
  }
  EXPECT_NE(Refusal<int>("2147483648").find("out of range"), std::string::npos);
}

// Seeds as the scene reader reads them: "-1" and 2^64 were 2^64 - 1 through CLI11.
TEST(FlagValues, SeedsAreUnsigned64BitIntegers) {
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(ParseNumber<std::uint64_t>("--seed", "18446744073709551615"), max);
  EXPECT_EQ(ParseNumber<std::uint64_t>("--seed", "0"), 0u);
  EXPECT_THROWS_WITH(ParseNumber<std::uint64_t>("--seed", "-1"), UsageError,
                     "--seed '-1': ", "an unsigned integer in [0, 18446744073709551615]");
  EXPECT_THROWS_WITH(ParseNumber<std::uint64_t>("--seed", "18446744073709551616"), UsageError,
                     "--seed '18446744073709551616': out of range");
}

TEST(FlagValues, RangesAreClosedAndNamed) {
  const NumberRange<int> threads{0, kMaxThreads};
  EXPECT_EQ(ParseNumber<int>("--threads", "1024", threads), 1024);
  EXPECT_EQ(ParseNumber<int>("--threads", "0", threads), 0);
  EXPECT_THROWS_WITH(ParseNumber<int>("--threads", "100000", threads), UsageError,
                     "--threads '100000': must be in [0, 1024]");
  EXPECT_THROWS_WITH(ParseNumber<int>("--threads", "-1", threads), UsageError,
                     "--threads '-1': must be in [0, 1024]");
  EXPECT_THROWS_WITH(ParseNumber<double>("--distance", "1e308", {0.01, 100}), UsageError,
                     "--distance '1e308': must be in [0.01, 100]");
}

// An 800-digit number is quoted in about 200 characters, with its length.
TEST(FlagValues, LongValuesAreCutInMessages) {
  const std::string huge(800, '9');
  const std::string message = Refusal<double>(huge);
  EXPECT_NE(message.find("(800 characters)"), std::string::npos) << message;
  EXPECT_LT(message.size(), 320u) << message;
  EXPECT_LT(Refusal<double>(huge + "x").size(), 320u);
}

// Options added with AddNumberOption parse while CLI11 parses: the error names the flag,
// defaults stay when the flag is absent, and --help shows them.
TEST(FlagValues, OptionsParseStrictlyInsideCli11) {
  const auto parse = [](std::vector<std::string> args, double* rs_min, int* threads) {
    CLI::App app;
    AddNumberOption(app, "--rs-min", rs_min, "help");
    AddThreadsOption(app, threads, "help");
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  };
  double rs_min = 0.7;
  int threads = 0;
  parse({}, &rs_min, &threads);
  EXPECT_EQ(rs_min, 0.7);
  EXPECT_EQ(threads, 0);
  parse({"--rs-min", "0.25", "--threads", "3"}, &rs_min, &threads);
  EXPECT_EQ(rs_min, 0.25);
  EXPECT_EQ(threads, 3);
  EXPECT_THROWS_WITH(parse({"--rs-min", ""}, &rs_min, &threads), UsageError, "--rs-min '': empty");
  EXPECT_THROWS_WITH(parse({"--rs-min=1e"}, &rs_min, &threads), UsageError, "--rs-min '1e': ");
  EXPECT_THROWS_WITH(parse({"--threads", "100000"}, &rs_min, &threads), UsageError,
                     "--threads '100000': must be in [0, 1024]");
  CLI::App app;
  AddNumberOption(app, "--rs-min", &rs_min, "UD threshold");
  EXPECT_NE(app.help().find("--rs-min FLOAT=0.25"), std::string::npos) << app.help();
}

TEST(FlagValues, SeedRangesMustFit) {
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  CheckSeedRange(0, 1000000);
  CheckSeedRange(max, 1);
  CheckSeedRange(max - 3, 4);
  EXPECT_THROWS_WITH(CheckSeedRange(max - 3, 5), UsageError, "--seed 18446744073709551612",
                     "--count 5", "passes the largest seed");
  EXPECT_THROWS_WITH(CheckSeedRange(max, 2), UsageError, "--count 2");
}

TEST(FlagValues, VectorsShardsAndObjectRanges) {
  EXPECT_EQ(ParseVectorFlag("--direction", "1,-2,0.5", {-1e6, 1e6}), Eigen::Vector3d(1, -2, 0.5));
  EXPECT_THROWS_WITH(ParseVectorFlag("--direction", "1e300,1e300,0", {-1e6, 1e6}), UsageError,
                     "--direction '1e300,1e300,0': component 1: must be in [-1000000, 1000000]");
  for (const char* bad : {"", "1,2", "1,2,3,4", "1,,3", "1,2,", "1, 2,3", "1,2,nan", "a,b,c"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(ParseVectorFlag("--direction", bad, {-1e6, 1e6}), UsageError);
  }
  EXPECT_EQ(ParseShardFlag("1/3"), std::make_pair(1, 3));
  for (const char* bad : {"", "3/3", "0/0", "-1/2", "1/", "/2", "1/2/3", "0.5/2", "1 /2"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROWS_WITH(ParseShardFlag(bad), UsageError, "--shard '");
  }
  EXPECT_EQ(ParseObjectRangeFlag("5:15"), std::make_pair(5, 15));
  EXPECT_EQ(ParseObjectRangeFlag("7"), std::make_pair(7, 7));
  for (const char* bad : {"", ":", "5:", ":5", "0", "6:5", "501", "5:15:20", "5-15", "x"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROWS_WITH(ParseObjectRangeFlag(bad), UsageError, "--objects '");
  }
}

}  // namespace
}  // namespace supportbench::cli
