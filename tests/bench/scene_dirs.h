// Scene folders for the robot tests: scene.json plus the three ground-truth graphs the
// generator writes, made from a bundled scene or any scene.
#pragma once

#include <filesystem>
#include <string>

#include "scenes/scene_io.h"
#include "sim/groundtruth.h"

namespace supportbench::testing {

inline const std::string kBundledScenes = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/";

// ROOT/NAME with `scene_text` as scene.json and the direct, reduced and closure ground truth
// of `scene` (the scene that text holds).
inline std::string WriteSceneDir(const std::filesystem::path& root, const std::string& name,
                                 const Scene& scene, const std::string& scene_text) {
  const std::filesystem::path dir = root / name;
  std::filesystem::create_directories(dir);
  WriteFileAtomic((dir / kSceneFile).string(), scene_text);
  const GroundTruth gt = ComputeGroundTruth(scene, GroundTruthOptions{});
  for (GtMode mode : {GtMode::kDirect, GtMode::kReduced, GtMode::kClosure}) {
    WriteFileAtomic((dir / GroundTruthFileName(mode)).string(), GroundTruthGraphJson(gt, mode));
  }
  return dir.string();
}

// A scene folder for `scene` (any scene).
inline std::string MakeSceneDirFor(const std::filesystem::path& root, const std::string& name,
                                   const Scene& scene) {
  return WriteSceneDir(root, name, scene, SceneToJson(scene));
}

// A scene folder for the bundled scene NAME, its file copied as it is.
inline std::string MakeSceneDir(const std::filesystem::path& root, const std::string& name) {
  const std::string path = kBundledScenes + name + ".json";
  return WriteSceneDir(root, name, ReadSceneFile(path), ReadTextFile(path));
}

}  // namespace supportbench::testing
