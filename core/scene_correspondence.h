// Which object of a seen scene (perceived shapes) is which object of its true scene, by scene
// index. Perception's files carry the correspondence in object ids (a matched perceived object
// takes its true object's id, the others `unmatched_K`); CorrespondenceById reads it there,
// once, where a perceived scene is loaded beside its true scene, and everything after looks
// objects up by index.
#pragma once

#include <vector>

#include "core/geometry.h"

namespace supportbench {

struct SceneCorrespondence {
  std::vector<int> true_of_seen;  // seen object i is true object true_of_seen[i], or -1
  std::vector<int> seen_of_true;  // true object j is seen object seen_of_true[j], or -1

  // The seen index of true object `j`, or -1 (not seen, or j < 0).
  int SeenOf(int j) const;
  // The true index of seen object `i`, or -1 (unmatched, or i < 0).
  int TrueOf(int i) const;
};

// Every object of `scene` is itself: the true scene seen as it is.
SceneCorrespondence IdentityCorrespondence(const Scene& scene);

// The correspondence object ids encode: seen object i is the true object with its id, if any.
// @pre ids are unique within each scene (ParseScene refuses duplicates), so it is one-to-one.
SceneCorrespondence CorrespondenceById(const Scene& truth, const Scene& seen);

// A scene as a decision source sees it (perceived shapes, or the true scene itself) and which
// of its objects is which true object. A view: both must outlive it.
struct SeenScene {
  const Scene& scene;
  const SceneCorrespondence& match;
};

}  // namespace supportbench
