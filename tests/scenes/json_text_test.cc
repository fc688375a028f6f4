// Tests for scenes/json_text.cc: bounded JSON text in error messages, and the readers that use
// it on values too deep for nlohmann's recursive dump().
#include "scenes/json_text.h"

#include <gtest/gtest.h>

#include <string>

#include "scenes/image_io.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

using nlohmann::json;

TEST(ShownJson, SmallValuesReadAsDump) {
  for (const char* text : {R"(1)", R"("x")", R"([1,2.5,"a",null,true])",
                           R"({"a":[1,{"b":2}],"c":{}})", R"([[[[[[[[[[[[]]]]]]]]]]]])"}) {
    const json value = json::parse(text);
    EXPECT_EQ(ShownJson(value), value.dump()) << text;
  }
}

TEST(ShownJson, LongValuesAreCutAfterMaxChars) {
  json big = json::array();
  for (int i = 0; i < 10000; ++i) big.push_back(i);
  const std::string dumped = big.dump();
  EXPECT_EQ(ShownJson(big), dumped.substr(0, 80) + "...");
  EXPECT_EQ(ShownJson(big, 10), dumped.substr(0, 10) + "...");
}

TEST(ShownJson, DeepValuesNeverRecursePastTheLimit) {
  const int levels = 200000;
  const json deep = json::parse(std::string(levels, '[') + std::string(levels, ']'));
  EXPECT_EQ(ShownJson(deep), std::string(80, '[') + "...");
}

// A document nested 200000 levels deep is an error naming the source, not a stack overflow.
TEST(ShownJson, ReadersRejectDeepDocuments) {
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  try {
    ParseScene(deep, "deep.json");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("deep.json: the document must be a JSON object, got [[[", 0),
        0u)
        << e.what();
  }
  EXPECT_THROW(ParseGraph(deep, "deep.json"), InputError);
  EXPECT_THROW(ParseCameraJson(deep, "scene_camera.json"), InputError);
  const std::string deep_view = R"({"0": )" + deep + "}";
  EXPECT_THROW(ParseCameraJson(deep_view, "scene_camera.json"), InputError);
}

}  // namespace
}  // namespace supportbench
