// JSON archives over Serialize visitors: a struct written and read back is equal, nested
// structs nest, enums go by name, and every bad field (missing, of another type, unknown, an
// enum name no table has, a field the struct lacks) is InputError naming its path and value.
#include "scenes/json_archive.h"

#include <gtest/gtest.h>

#include "core/enum_names.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

enum class Colour { kRed, kBlue };
constexpr EnumNames<Colour, 2> kColourNames{"colour",
                                            {{{Colour::kRed, "red"}, {Colour::kBlue, "blue"}}}};

struct Inner {
  double width_m = 0.5;
  bool on = true;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(SB_NVP(width_m));
    a->Visit(SB_NVP(on));
  }
};

struct Outer {
  int count = 3;
  Colour colour = Colour::kRed;
  Inner inner;
  double unrecorded = 7;  // not visited: neither written nor read
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(SB_NVP(count));
    a->Visit(NamedEnum<Colour, decltype(kColourNames)>{"colour", &colour, &kColourNames});
    a->Visit(SB_NVP(inner));
  }
};

TEST(JsonArchive, WritesEveryVisitedFieldAndReadsItBack) {
  Outer o;
  o.count = -4;
  o.colour = Colour::kBlue;
  o.inner.width_m = 0.125;
  o.inner.on = false;
  o.unrecorded = 9;
  const nlohmann::json j = ToJson(o);
  EXPECT_EQ(j.dump(), R"({"colour":"blue","count":-4,"inner":{"on":false,"width_m":0.125}})");
  const Outer back = FromJson<Outer>(j, "t.json");
  EXPECT_EQ(back.count, -4);
  EXPECT_EQ(back.colour, Colour::kBlue);
  EXPECT_EQ(back.inner.width_m, 0.125);
  EXPECT_FALSE(back.inner.on);
  EXPECT_EQ(back.unrecorded, 7);  // the default: unvisited fields are not read
}

TEST(JsonArchive, BadFieldsNameTheirPathAndValue) {
  const nlohmann::json good = ToJson(Outer{});
  const auto with = [&](const char* pointer, const nlohmann::json& value) {
    nlohmann::json j = good;
    j[nlohmann::json::json_pointer(pointer)] = value;
    return j;
  };
  EXPECT_THROWS_WITH(FromJson<Outer>(with("/count", 2.5), "t.json"), InputError,
                     "field 't.json.count' must be an integer, got 2.5");
  EXPECT_THROWS_WITH(FromJson<Outer>(with("/inner/on", "yes"), "t.json"), InputError,
                     "field 't.json.inner.on' must be true or false, got \"yes\"");
  EXPECT_THROWS_WITH(FromJson<Outer>(with("/inner/width_m", nullptr), "t.json"), InputError,
                     "field 't.json.inner.width_m' must be a number, got null");
  EXPECT_THROWS_WITH(FromJson<Outer>(with("/colour", "green"), "t.json"), InputError,
                     "field 't.json.colour' must be one of red or blue, got \"green\"");
  EXPECT_THROWS_WITH(FromJson<Outer>(with("/inner/depth_m", 1), "t.json"), InputError,
                     "field 't.json.inner.depth_m' is no field here");
  EXPECT_THROWS_WITH(FromJson<Outer>(with("/inner", 3), "t.json"), InputError,
                     "field 't.json.inner' must be an object, got 3");
  nlohmann::json missing = good;
  missing.erase("count");
  EXPECT_THROWS_WITH(FromJson<Outer>(missing, "t.json"), InputError,
                     "field 't.json.count' is missing");
}

}  // namespace
}  // namespace supportbench
