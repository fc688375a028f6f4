#include "core/scene_correspondence.h"

#include "core/check.h"

namespace supportbench {

int SceneCorrespondence::SeenOf(int j) const {
  return j >= 0 && j < static_cast<int>(seen_of_true.size()) ? seen_of_true[j] : -1;
}

int SceneCorrespondence::TrueOf(int i) const {
  return i >= 0 && i < static_cast<int>(true_of_seen.size()) ? true_of_seen[i] : -1;
}

// i <-> i for every object.
SceneCorrespondence IdentityCorrespondence(const Scene& scene) {
  SceneCorrespondence out;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    out.true_of_seen.push_back(i);
    out.seen_of_true.push_back(i);
  }
  return out;
}

// Each seen id looked up in the truth; the inverse filled from it (one-to-one by unique ids).
SceneCorrespondence CorrespondenceById(const Scene& truth, const Scene& seen) {
  SceneCorrespondence out;
  out.seen_of_true.assign(truth.objects.size(), -1);
  for (int i = 0; i < static_cast<int>(seen.objects.size()); ++i) {
    const int j = truth.IndexOf(seen.objects[i].id);
    out.true_of_seen.push_back(j);
    if (j < 0) continue;
    SUPPORTBENCH_ASSERT(out.seen_of_true[j] < 0);
    out.seen_of_true[j] = i;
  }
  return out;
}

}  // namespace supportbench
