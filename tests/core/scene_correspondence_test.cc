// core/scene_correspondence.h: the correspondence object ids encode, read once (matched,
// unmatched, a static object, another order), the identity, and out-of-range lookups.
#include "core/scene_correspondence.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace supportbench {
namespace {

Scene SceneOf(const std::vector<std::string>& ids) {
  Scene scene;
  for (const std::string& id : ids) {
    scene.objects.push_back(MakeObject(id, Sphere{0.01}, Eigen::Vector3d::Zero(),
                                       Eigen::Quaterniond::Identity(), id == "table"));
  }
  return scene;
}

TEST(SceneCorrespondence, ByIdInEitherOrderWithUnmatchedObjects) {
  const Scene truth = SceneOf({"table", "a", "b", "c"});
  const Scene seen = SceneOf({"b", "unmatched_0", "table", "a"});
  const SceneCorrespondence m = CorrespondenceById(truth, seen);
  EXPECT_EQ(m.true_of_seen, (std::vector<int>{2, -1, 0, 1}));
  EXPECT_EQ(m.seen_of_true, (std::vector<int>{2, 3, 0, -1}));  // c was not seen
  EXPECT_EQ(m.SeenOf(1), 3);
  EXPECT_EQ(m.TrueOf(1), -1);
}

TEST(SceneCorrespondence, IdentityAndLookupsOutOfRange) {
  const Scene scene = SceneOf({"table", "a"});
  const SceneCorrespondence m = IdentityCorrespondence(scene);
  EXPECT_EQ(m.true_of_seen, (std::vector<int>{0, 1}));
  EXPECT_EQ(m.seen_of_true, (std::vector<int>{0, 1}));
  EXPECT_EQ(m.SeenOf(-1), -1);
  EXPECT_EQ(m.SeenOf(2), -1);
  EXPECT_EQ(m.TrueOf(-1), -1);
  EXPECT_EQ(m.TrueOf(2), -1);
  EXPECT_TRUE(CorrespondenceById(scene, Scene()).true_of_seen.empty());
  EXPECT_EQ(CorrespondenceById(scene, Scene()).seen_of_true, (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace supportbench
