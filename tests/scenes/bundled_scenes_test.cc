// The bundled paper scenes give, for every strategy, the graphs the paper describes.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "core/extractor.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

using Named = std::set<std::tuple<std::string, std::string, EdgeKind>>;
constexpr EdgeKind C = EdgeKind::kCertain;
constexpr EdgeKind U = EdgeKind::kUnknown;
constexpr EdgeKind X = EdgeKind::kUncertain;

Named Extract(const std::string& name, const std::string& strategy) {
  const Scene scene = ReadSceneFile(std::string(SUPPORTBENCH_BUNDLED_SCENES_DIR) + "/" + name + ".json");
  ExtractorOptions options;
  options.strategy = Strategy::Parse(strategy);
  const SupportGraph g = ExtractSupport(scene, options).graph;
  Named out;
  for (const Edge& e : g.Edges()) out.insert({g.nodes()[e.from], g.nodes()[e.to], e.kind});
  return out;
}

Named Union(Named a, const Named& b) {
  a.insert(b.begin(), b.end());
  return a;
}

TEST(BundledScenes, Fig3aOnlyBottomUpSupportForEveryStrategy) {
  const Named expected{{"table", "C", C}, {"table", "D", C}, {"C", "A", C}, {"D", "A", C}, {"A", "B", C}};
  for (const Strategy& s : PaperStrategies()) EXPECT_EQ(Extract("fig3a", s.Name()), expected) << s.Name();
}

TEST(BundledScenes, Fig3bUncertainTopDownEdgeWithUd) {
  const Named base{{"table", "C", C}, {"C", "A", C}, {"A", "B", C}};
  for (const Strategy& s : PaperStrategies()) {
    EXPECT_EQ(Extract("fig3b", s.Name()),
              s.uncertainty_detection ? Union(base, {{"B", "A", X}}) : base)
        << s.Name();
  }
}

TEST(BundledScenes, Fig3cVerticalPlanes) {
  const Named base{{"table", "A", C}, {"A", "B", C}, {"table", "C", C}, {"table", "P", C}, {"table", "Q", C}};
  // a0 reads the 6.4-degree plane between P and Q as P supporting Q; a10N drops it; a10S
  // marks both vertical-ish pairs unknown both ways. UD adds nothing: all rest on the table.
  const Named a0 = Union(base, {{"P", "Q", C}});
  const Named s = Union(base, {{"A", "C", U}, {"C", "A", U}, {"P", "Q", U}, {"Q", "P", U}});
  const std::map<std::string, Named> expected{{"a0", a0},   {"a0+UD", a0},  {"a10N", base},
                                              {"a10N+UD", base}, {"a10S", s}, {"a10S+UD", s}};
  for (const auto& [name, edges] : expected) EXPECT_EQ(Extract("fig3c", name), edges) << name;
}

TEST(BundledScenes, Fig4SupportPolygonHullCoversHalf) {
  const Named base{{"table", "C", C}, {"table", "D", C}, {"C", "A", C}, {"D", "A", C}, {"A", "B", C}};
  for (const Strategy& s : PaperStrategies()) {
    EXPECT_EQ(Extract("fig4", s.Name()), s.uncertainty_detection ? Union(base, {{"B", "A", X}}) : base)
        << s.Name();
  }
  // r_s is exactly the hull over [-0.13, 0.02] of A's [-0.15, 0.15]: 0.5.
  const Scene scene = ReadSceneFile(std::string(SUPPORTBENCH_BUNDLED_SCENES_DIR) + "/fig4.json");
  const Extraction ex = ExtractSupport(scene, ExtractorOptions{});
  bool found = false;
  for (const UdCheck& u : ex.ud_checks) {
    if (scene.objects[u.a].id == "A") {
      EXPECT_NEAR(u.support_ratio, 0.5, 1e-9);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(BundledScenes, EveryBundledSceneLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SUPPORTBENCH_BUNDLED_SCENES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(ReadSceneFile(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 4);
}

}  // namespace
}  // namespace supportbench
