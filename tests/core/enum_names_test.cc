// One table per enum, both ways: names of values, values of names (exact or any case), the
// message of an unknown name (every name listed in order, the text cut to 40 characters), and
// the project's tables round-tripping every value they list.
#include "core/enum_names.h"

#include <gtest/gtest.h>

#include <string>

#include "core/actions.h"
#include "core/graph.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

enum class Fruit { kApple, kPear, kPlum };
constexpr EnumNames<Fruit, 3> kFruitNames{
    "fruit", {{{Fruit::kApple, "apple"}, {Fruit::kPear, "pear"}, {Fruit::kPlum, "plum"}}}};
constexpr EnumNames<Fruit, 2> kAnyCaseNames{
    "fruit", {{{Fruit::kApple, "apple"}, {Fruit::kPear, "Pear"}}}, NameCase::kAnyCase};

TEST(EnumNames, NamesAndValuesBothWays) {
  static_assert(std::string_view(kFruitNames.Name(Fruit::kPear)) == "pear");
  for (const auto& e : kFruitNames.entries) {
    EXPECT_EQ(kFruitNames.Parse(e.name), e.value);
    EXPECT_STREQ(kFruitNames.Name(e.value), e.name);
  }
  EXPECT_FALSE(kFruitNames.Find("Apple").has_value());  // exact by default
  EXPECT_FALSE(kFruitNames.Find("appl").has_value());
  EXPECT_FALSE(kFruitNames.Find("").has_value());
  EXPECT_EQ(kAnyCaseNames.Parse("APPLE"), Fruit::kApple);
  EXPECT_EQ(kAnyCaseNames.Parse("pEAR"), Fruit::kPear);
  EXPECT_STREQ(kAnyCaseNames.Name(Fruit::kPear), "Pear");
}

TEST(EnumNames, AnUnknownNameListsEveryName) {
  EXPECT_EQ(kFruitNames.Expected(), "apple, pear or plum");
  EXPECT_EQ(kAnyCaseNames.Expected(), "apple or Pear");
  EXPECT_THROWS_WITH(kFruitNames.Parse("kiwi"), std::invalid_argument,
                     "unknown fruit 'kiwi' (expected apple, pear or plum)");
  const std::string long_name(100, 'x');
  EXPECT_THROWS_WITH(kFruitNames.Parse(long_name), std::invalid_argument,
                     "unknown fruit '" + std::string(40, 'x') + "...' (expected");
}

// The tables behind the public Name/Parse pairs agree in both directions.
TEST(EnumNames, ProjectTablesRoundTrip) {
  for (EdgeKind k : {EdgeKind::kCertain, EdgeKind::kUnknown, EdgeKind::kUncertain}) {
    EXPECT_EQ(ParseEdgeKind(EdgeKindName(k)), k);
  }
  for (ActionType t : {ActionType::kPush, ActionType::kLift}) {
    EXPECT_EQ(ParseActionType(ActionTypeName(t)), t);
  }
  EXPECT_EQ(ParseActionType("LIFT"), ActionType::kLift);  // actions are read in any case
  EXPECT_THROWS_WITH(ParseEdgeKind("sure"), std::invalid_argument,
                     "unknown edge kind 'sure' (expected certain, unknown or uncertain)");
}

}  // namespace
}  // namespace supportbench
