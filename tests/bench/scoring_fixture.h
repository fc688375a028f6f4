// Scoring tests' scene folders: a three-object stack written as a complete scene folder
// (scene.json and the three ground truths) under a per-test temporary root.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/scoring.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace testing {

namespace fs = std::filesystem;

// Table, box a on it, box b on a: the extractor finds table->a, a->b.
inline Scene Stack(std::uint64_t seed) {
  Scene s;
  s.name = "stack-" + std::to_string(seed);
  s.seed = seed;
  auto box = [](const std::string& id, double z, bool is_static) {
    Object o;
    o.id = id;
    o.shape = Box{is_static ? Eigen::Vector3d(1, 1, 0.1) : Eigen::Vector3d(0.1, 0.1, 0.1)};
    o.position_WB = Eigen::Vector3d(0, 0, z);
    o.is_static = is_static;
    o.mass_kg = is_static ? 0 : 0.5;
    return o;
  };
  s.objects = {box("table", -0.05, true), box("a", 0.05, false), box("b", 0.15, false)};
  return s;
}

// Ground-truth graph file text over the scene's ids.
inline std::string GtJson(const Scene& scene, const std::vector<NamedEdge>& edges,
                          const char* mode) {
  std::vector<std::string> ids;
  for (const Object& o : scene.objects) ids.push_back(o.id);
  GraphDocument doc;
  doc.graph = SupportGraph(ids);
  for (const auto& [f, t] : edges)
    doc.graph.AddEdge(doc.graph.IndexOf(f), doc.graph.IndexOf(t), EdgeKind::kCertain);
  doc.kind = "ground_truth";
  doc.gt_mode = mode;
  return GraphToJson(doc);
}

class ScoringTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("supportbench_scoring_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Writes a complete scene folder; returns its path.
  std::string WriteScene(const std::string& rel, std::uint64_t seed) {
    const std::string dir = (root_ / rel).string();
    const Scene s = Stack(seed);
    WriteSceneFile(s, dir + "/scene.json");
    const std::vector<NamedEdge> direct = {{"a", "b"}, {"table", "a"}};
    WriteFileAtomic(dir + "/groundtruth.json", GtJson(s, direct, "direct"));
    WriteFileAtomic(dir + "/groundtruth_reduced.json", GtJson(s, direct, "reduced"));
    WriteFileAtomic(dir + "/groundtruth_closure.json",
                    GtJson(s, {{"a", "b"}, {"table", "a"}, {"table", "b"}}, "closure"));
    return dir;
  }

  fs::path root_;
};

inline TableOptions Only(const std::string& strategies) {
  TableOptions o;
  o.strategies = ParseStrategyList(strategies);
  o.threads = 1;
  return o;
}

}  // namespace testing
}  // namespace supportbench
