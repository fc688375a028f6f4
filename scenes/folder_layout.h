// The on-disk layout of scene sets and scene folders, in one place (scenes/FORMAT.md
// describes each file): SET/manifest.json, SET/scenes/NNNNNN/ per scene, and inside a scene
// folder the files below plus depth/, label/ and rgb/ holding NNNNNN.png per view.
#pragma once

#include <cstdio>
#include <string>

namespace supportbench {

// A set folder.
inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kScenesDir = "scenes";

// A scene folder: the scene, its ground truth, statistics, perception and robot runs.
inline constexpr const char* kSceneFile = "scene.json";
inline constexpr const char* kGroundTruthDirectFile = "groundtruth.json";
inline constexpr const char* kGroundTruthReducedFile = "groundtruth_reduced.json";
inline constexpr const char* kGroundTruthClosureFile = "groundtruth_closure.json";
inline constexpr const char* kGroundTruthDetailsFile = "groundtruth_details.json";
inline constexpr const char* kSceneStatsFile = "stats.json";
inline constexpr const char* kCameraFile = "scene_camera.json";
inline constexpr const char* kCloudFile = "cloud.pcd";
inline constexpr const char* kPerceivedSceneFile = "perceived_scene.json";
inline constexpr const char* kPerceptionReportFile = "perception_report.json";
inline constexpr const char* kRobotRunsFile = "robot_runs.json";

// The files `generate` writes per scene without views, in writing order: scene.json last,
// so its presence marks a complete scene folder.
inline constexpr const char* kGeneratedSceneFiles[] = {
    kGroundTruthDirectFile,  kGroundTruthReducedFile, kGroundTruthClosureFile,
    kGroundTruthDetailsFile, kSceneStatsFile,         kSceneFile};

// Rendered views: one NNNNNN.png per view in each of these folders.
inline constexpr const char* kDepthDir = "depth";
inline constexpr const char* kLabelDir = "label";
inline constexpr const char* kRgbDir = "rgb";

// "000042": the folder name of scene `index` under SET/scenes/.
inline std::string SceneFolderName(long long index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06lld", index);
  return name;
}

// "SET/scenes/000042".
inline std::string SceneFolderPath(const std::string& set_dir, long long index) {
  return set_dir + "/" + kScenesDir + "/" + SceneFolderName(index);
}

// "000003.png": the image file of view `view_index` in depth/, label/ and rgb/.
inline std::string ViewFileName(int view_index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", view_index);
  return name;
}

}  // namespace supportbench
