// Tests for scenes/extraction_io.cc: the extraction details file of a bundled paper scene.
#include "scenes/extraction_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "scenes/scene_io.h"

namespace supportbench {
namespace {

using nlohmann::json;

// Paper Fig. 3b: board A on C, 3/4 overhanging, held down by B: r_s(A) = 0.25, UD adds (B, A).
TEST(ExtractionDetailsJson, Fig3bNamesContactsAnglesAndTheUdRatio) {
  const Scene scene = ReadSceneFile(std::string(SUPPORTBENCH_BUNDLED_SCENES_DIR) + "/fig3b.json");
  const Extraction ex = ExtractSupport(scene, ExtractorOptions{});
  const std::string text = ExtractionDetailsJson(scene, ex);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const json j = json::parse(text);
  EXPECT_EQ(j["format"], "supportbench.extraction_details");
  EXPECT_EQ(j["version"], 1);
  ASSERT_EQ(j["contacts"].size(), ex.contacts.size());
  bool found_ab = false;
  for (const json& c : j["contacts"]) {
    EXPECT_EQ(c["normal_a_to_b_W"].size(), 3u);
    if (c["a"] == "A" && c["b"] == "B") {
      found_ab = true;
      EXPECT_NEAR(c["plane_angle_deg"].get<double>(), 90.0, 1e-6);  // horizontal plane
      EXPECT_EQ(c["acting"], "B");                                  // B above A
      EXPECT_FALSE(c["unknown"].get<bool>());
      EXPECT_LE(std::abs(c["distance_m"].get<double>()), 0.01);
    }
  }
  EXPECT_TRUE(found_ab);
  bool found_ud = false;
  for (const json& u : j["ud_checks"]) {
    if (u["a"] == "A" && u["b"] == "B") {
      found_ud = true;
      EXPECT_TRUE(u["added"].get<bool>());
      EXPECT_NEAR(u["support_ratio"].get<double>(), 0.25, 0.02);
    }
  }
  EXPECT_TRUE(found_ud);
}

}  // namespace
}  // namespace supportbench
