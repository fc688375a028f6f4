// Portable draws (core/random.h): the values are pinned, since raw std::mt19937_64 output is
// standardised and nothing else enters them.
#include "core/random.h"

#include <gtest/gtest.h>

#include <vector>

namespace supportbench {
namespace {

TEST(Random, Uniform01IsTheTop53Bits) {
  std::mt19937_64 rng(5489), raw(5489);
  for (int i = 0; i < 1000; ++i) {
    const double u = Uniform01(rng);
    EXPECT_EQ(u, static_cast<double>(raw() >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Random, UniformInStaysInItsRange) {
  std::mt19937_64 rng(7), raw(7);
  for (int i = 0; i < 1000; ++i) {
    const double x = UniformIn(rng, -0.2, 0.5);
    EXPECT_EQ(x, -0.2 + 0.7 * Uniform01(raw));
    EXPECT_GE(x, -0.2);
    EXPECT_LT(x, 0.5);
  }
}

TEST(Random, UniformIntCoversItsClosedRange) {
  std::mt19937_64 rng(5), raw(5);
  std::vector<int> seen(3, 0);
  for (int i = 0; i < 1000; ++i) {
    const int k = UniformInt(rng, 2, 4);
    EXPECT_EQ(k, 2 + static_cast<int>(Uniform01(raw) * 3));
    ASSERT_GE(k, 2);
    ASSERT_LE(k, 4);
    ++seen[k - 2];
  }
  for (int n : seen) EXPECT_GT(n, 250);
}

TEST(Random, ChanceIsOneDrawBelowP) {
  std::mt19937_64 rng(11), raw(11);
  int hits = 0;
  for (int i = 0; i < 10000; ++i) {
    const bool hit = Chance(rng, 0.3);
    EXPECT_EQ(hit, Uniform01(raw) < 0.3);
    hits += hit;
  }
  EXPECT_NEAR(hits / 10000.0, 0.3, 0.02);
  EXPECT_FALSE(Chance(rng, 0.0));
  EXPECT_TRUE(Chance(rng, 1.0));
}

TEST(Random, StandardNormalIsStandard) {
  std::mt19937_64 rng(5);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = StandardNormal(rng);
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0, 0.01);
  EXPECT_NEAR(sum2 / n, 1, 0.01);
  // The same value on every standard library.
  std::mt19937_64 fixed(42);
  EXPECT_NEAR(StandardNormal(fixed), -0.48121769980184492, 1e-12);
}

}  // namespace
}  // namespace supportbench
