// A second removal engine: a scene as a MuJoCo 2.2 model, built in memory as
// MJCF and loaded from a virtual file system, behind the ground truth's RunWorld interface
// (sim/run_world.h). The removal ground truth, its thresholds, early end and bounded removal
// scope are the engine-independent code of sim/groundtruth.cc; only the world differs.
//
// Contract (sim/README.md, "MuJoCo removal engine"):
//  * Shapes: box, sphere and cylinder as MuJoCo geoms of the same size (cylinder axis body z in
//    both). Static and frozen objects are geoms of the world body at their scene pose; dynamic
//    ones a body with a free joint at the scene pose (body frame = scene frame B).
//  * Mass and inertia exactly as Bullet gets them: the scene's mass, the uniform shape's
//    principal moments (UniformInertia, sim/world.h) about the scene's centre of mass, in the
//    body axes. A dynamic object whose mass or a principal moment MuJoCo's compiler refuses
//    (not above mjMINVAL = 1e-15) is std::invalid_argument naming the object and the field.
//  * Contacts only from explicit <pair>s, one per pair of geoms of which one at least moves,
//    with the pair friction of Bullet's rule, the geometric mean sqrt(mu_a mu_b) (MuJoCo's own
//    rule for geom friction is the maximum); round shapes get Bullet's combined rolling and
//    spinning friction (condim 6), box-box pairs condim 3. Elliptic cones, impratio 10, the
//    Newton solver with WorldOptions' iterations and time step, multi-point convex collision
//    (multiccd) so that a cylinder standing on a box gets a contact patch, not one point.
//  * The contact buffer is sized from the object count (MujocoSizes); a step that fills it, or
//    any other MuJoCo warning (constraint buffer full, bad qpos/qvel/qacc: MuJoCo would reset
//    the state) throws std::runtime_error: no run ever continues with dropped contacts.
//  * Deterministic: the same scene and options give bit-identical trajectories.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "sim/run_world.h"
#include "sim/world.h"

namespace supportbench {

// Buffer sizes of one model (the MJCF <size> element).
struct MujocoSizes {
  int nconmax = 0;  // contacts
  int njmax = 0;    // constraint rows
};
// The buffers for `moving` dynamic bodies and `geoms` geoms in all: kContactsPerBody contacts
// per moving body (a box resting on four others with 4 points each is 16; multiccd gives at
// most 4 per convex pair), kRowsPerContact rows each (elliptic condim 6).
inline constexpr int kMujocoContactsPerBody = 24;
inline constexpr int kMujocoRowsPerContact = 6;
MujocoSizes MujocoSizesFor(int moving, int geoms);

// The MJCF text of the scene (masks as in RunWorld). `line_object`, if given, receives for
// every line of the text (index 0 = line 1) the scene index it describes, or -1. `sizes`:
// the buffers, MujocoSizesFor the world when left zero. Throws std::invalid_argument naming
// the object and field of a dynamic object MuJoCo cannot take.
std::string SceneToMjcf(const Scene& scene, const WorldOptions& options,
                        const std::vector<bool>& include, const std::vector<bool>& frozen,
                        std::vector<int>* line_object = nullptr, MujocoSizes sizes = {});

class MujocoWorld final : public RunWorld {
 public:
  // Throws std::invalid_argument naming the object when MuJoCo cannot load the scene.
  // `sizes` as in SceneToMjcf (tests give small buffers to see a full one fail).
  MujocoWorld(const Scene& scene, const WorldOptions& options,
              const std::vector<bool>& include = {}, const std::vector<bool>& frozen = {},
              MujocoSizes sizes = {});
  ~MujocoWorld() override;
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  // One mj_step; throws std::runtime_error on any MuJoCo warning (see the contract).
  void Step() override;
  Eigen::Isometry3d X_WB(int index) const override;
  std::vector<SimWorld::PairImpulse> LastStepNormalImpulses() const override;
  // Pairs with a detected contact at most distance_m apart: MuJoCo detects contacts only at
  // penetration (geom margin 0), so this sees touching pairs, not pairs within a margin.
  std::vector<std::pair<int, int>> TouchingPairs(double distance_m) const override;

  // The model's buffer sizes and the most the run has used so far (for tests and sizing).
  MujocoSizes sizes() const;
  int max_contacts_used() const;
  int max_rows_used() const;
  double time_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The engine for GroundTruthOptions::engine: name "mujoco", MujocoWorld as the factory, no
// local removals.
RemovalEngine MujocoEngine();
// The engine named `name`: "bullet" or "mujoco"; anything else is std::invalid_argument
// naming the value.
RemovalEngine EngineNamed(const std::string& name);
// "2.2.2" (mj_versionString()).
std::string MujocoVersion();
// Sends MuJoCo's warnings and errors to stderr (MuJoCo's own handlers print to stdout and
// append to MUJOCO_LOG.TXT in the working directory). The handlers are process-wide: a
// command-line program calls this once at start; a library never does.
void RouteMujocoMessagesToStderr();

}  // namespace supportbench
