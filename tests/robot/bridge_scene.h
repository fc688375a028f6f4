// The bridge of the extraction tests, shared by extraction_test and manipulate_cli_test: on a
// static 1 x 1 m table (top at z = 0), board S (20 x 6 x 2 cm, 0.15 kg) lies on brick T
// (16 x 12 x 6 cm, 0.3 kg) over T's last 3 cm toward +x and on cube U (6 cm); lifting T straight
// up (or tilted) lifts S with it.
#pragma once

#include <Eigen/Geometry>

#include "core/geometry.h"
#include "tests/core/test_scenes.h"

namespace supportbench::testing {

// The static table alone.
inline Scene TableOnly() {
  Scene scene;
  Object table =
      MakeBoxOfMass("table", Eigen::Vector3d(1.0, 1.0, 0.04), Eigen::Vector3d(0, 0, -0.02), 0);
  table.is_static = true;
  scene.objects.push_back(table);
  return scene;
}

// The table, then T, U and S (scene indices 1, 2, 3).
inline Scene Bridge() {
  Scene scene = TableOnly();
  scene.objects.push_back(
      MakeBoxOfMass("T", Eigen::Vector3d(0.16, 0.12, 0.06), {0.05, 0.12, 0.03}, 0.3));
  scene.objects.push_back(MakeBoxOfMass("U", Eigen::Vector3d::Constant(0.06), {0.26, 0.12, 0.03}));
  scene.objects.push_back(
      MakeBoxOfMass("S", Eigen::Vector3d(0.20, 0.06, 0.02), {0.20, 0.12, 0.07}, 0.15));
  return scene;
}

}  // namespace supportbench::testing
