#include "sim/mujoco/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <regex>
#include <stdexcept>

namespace supportbench {

MujocoSizes MujocoSizesFor(int moving, int geoms) {
  MujocoSizes s;
  s.nconmax = std::max(64, kMujocoContactsPerBody * moving + 4 * geoms);
  s.njmax = kMujocoRowsPerContact * s.nconmax;
  return s;
}

namespace {

// Shortest text that reads back as the same double.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

// MuJoCo's quaternion order is w x y z.
std::string Quat(const Eigen::Quaterniond& q) {
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

// type="..." size="..." of a shape (MuJoCo sizes are half-extents, a cylinder's half height).
// A box is the convex mesh of its eight corners (mesh "m<index>", BoxMesh): MuJoCo 2.2.2's
// box-box collider (mjc_BoxBox) returned a contact 0.3 m deep for a board tilting over a box
// edge (bundled fig3b, the board once its counterweight is removed), which threw both into the
// air; the general convex collider (MPR, with multiccd) has no such case on the bundled scenes.
std::string GeomShape(const Shape& shape, int index) {
  if (std::holds_alternative<Box>(shape)) {
    return "type=\"mesh\" mesh=\"m" + std::to_string(index) + "\"";
  }
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    return "type=\"cylinder\" size=\"" + Num(cyl->radius) + " " + Num(0.5 * cyl->height) + "\"";
  }
  return "type=\"sphere\" size=\"" + Num(std::get<Sphere>(shape).radius) + "\"";
}

bool IsRoundShape(const Shape& shape) { return !std::holds_alternative<Box>(shape); }

// What MuJoCo's compiler refuses of a moving body: mass or a principal moment not above
// mjMINVAL. Throws std::invalid_argument naming the object and field.
void CheckLoadable(const Object& o, int index, const Eigen::Vector3d& inertia) {
  const std::string who = "object '" + o.id + "' (index " + std::to_string(index) + ")";
  if (!(o.mass_kg > mjMINVAL)) {
    throw std::invalid_argument(who + ": field 'mass': MuJoCo cannot simulate a body of mass " +
                                Num(o.mass_kg) + " kg (must exceed mjMINVAL = 1e-15)");
  }
  if (!(inertia.minCoeff() > mjMINVAL)) {
    throw std::invalid_argument(who + ": field 'shape': MuJoCo cannot simulate this " +
                                ShapeTypeName(o.shape) +
                                ": its smallest principal moment of inertia is " +
                                Num(inertia.minCoeff()) + " kg m^2 (mass " + Num(o.mass_kg) +
                                " kg), and MuJoCo's compiler needs more than "
                                "mjMINVAL = 1e-15");
  }
}

// Bullet's combined rolling (or spinning) friction of a pair: each body's coefficient times
// the other's friction, summed; a body's friction is sqrt(mu) (sim/world.cc) and only round
// shapes have rolling and spinning friction.
double CombinedRolling(const Object& a, const Object& b, double coefficient_m) {
  const double ra = IsRoundShape(a.shape) ? coefficient_m : 0.0;
  const double rb = IsRoundShape(b.shape) ? coefficient_m : 0.0;
  return std::min(10.0, ra * std::sqrt(b.friction) + rb * std::sqrt(a.friction));
}

// The MJCF text, one line at a time, with the scene object each line describes.
class MjcfWriter {
 public:
  explicit MjcfWriter(std::vector<int>* line_object) : line_object_(line_object) {}
  void Line(const std::string& text, int object = -1) {
    xml_ += text;
    xml_ += '\n';
    line_object_->push_back(object);
  }
  const std::string& text() const { return xml_; }

 private:
  std::string xml_;
  std::vector<int>* line_object_;
};

// Header: compiler (explicit inertia, nothing bounded), buffers and solver options.
void WriteHeader(const Scene& scene, const WorldOptions& options, const MujocoSizes& sizes,
                 MjcfWriter* w) {
  w->Line("<mujoco model=\"supportbench\">");
  w->Line(
      "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
      "boundinertia=\"0\"/>");
  w->Line("  <size nconmax=\"" + std::to_string(sizes.nconmax) + "\" njmax=\"" +
          std::to_string(sizes.njmax) + "\"/>");
  w->Line("  <option timestep=\"" + Num(options.time_step_s) + "\" gravity=\"" +
          Vec(scene.gravity_W) + "\" iterations=\"" + std::to_string(options.solver_iterations) +
          "\" tolerance=\"1e-10\" solver=\"Newton\" cone=\"elliptic\" impratio=\"10\" "
          "integrator=\"Euler\">");
  w->Line("    <flag multiccd=\"enable\" warmstart=\"enable\"/>");
  w->Line("  </option>");
}

// Boxes as convex meshes of their eight corners (see GeomShape).
void WriteBoxMeshes(const Scene& scene, const std::vector<int>& in_world, MjcfWriter* w) {
  w->Line("  <asset>");
  for (int i : in_world) {
    const auto* box = std::get_if<Box>(&scene.objects[i].shape);
    if (box == nullptr) continue;
    const Eigen::Vector3d h = 0.5 * box->size;
    std::string corners;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(),
                              k & 4 ? h.z() : -h.z());
      corners += (k > 0 ? " " : "") + Vec(c);
    }
    w->Line("    <mesh name=\"m" + std::to_string(i) + "\" vertex=\"" + corners + "\"/>", i);
  }
  w->Line("  </asset>");
}

// Static and frozen objects on the world body, dynamic ones as bodies with a free joint and
// Bullet's mass properties.
void WriteBodies(const Scene& scene, const std::vector<int>& in_world,
                 const std::vector<bool>& moving, MjcfWriter* w) {
  w->Line("  <worldbody>");
  for (int i : in_world) {
    const Object& o = scene.objects[i];
    const std::string pose =
        "pos=\"" + Vec(o.position_WB) + "\" quat=\"" + Quat(o.orientation_WB) + "\"";
    const std::string geom = "<geom name=\"g" + std::to_string(i) + "\" " + GeomShape(o.shape, i) +
                             " contype=\"0\" conaffinity=\"0\"";
    if (!moving[i]) {
      w->Line("    " + geom + " " + pose + "/>", i);
      continue;
    }
    const Eigen::Vector3d inertia = UniformInertia(o.shape, o.mass_kg);
    CheckLoadable(o, i, inertia);
    w->Line("    <body name=\"b" + std::to_string(i) + "\" " + pose + ">", i);
    w->Line("      <freejoint/>", i);
    w->Line("      <inertial pos=\"" + Vec(o.p_BoBcm_B) + "\" mass=\"" + Num(o.mass_kg) +
                "\" diaginertia=\"" + Vec(inertia) + "\"/>",
            i);
    w->Line("      " + geom + "/>", i);
    w->Line("    </body>", i);
  }
  w->Line("  </worldbody>");
}

// The <contact> element: one <pair> per geom pair with a moving side (see the contract).
// Contacts as stiff as MuJoCo allows (time constant two steps, critically damped): with the
// default 0.02 s a 2 kg box sinks 4 mm into a board in the rest check (bundled fig3b).
void WritePairs(const Scene& scene, const WorldOptions& options, const std::vector<int>& in_world,
                const std::vector<bool>& moving, MjcfWriter* w) {
  const std::string solref = Num(2 * options.time_step_s) + " 1";
  w->Line("  <contact>");
  for (std::size_t p = 0; p < in_world.size(); ++p) {
    for (std::size_t q = p + 1; q < in_world.size(); ++q) {
      const int a = in_world[p], b = in_world[q];
      if (!moving[a] && !moving[b]) continue;
      const Object& oa = scene.objects[a];
      const Object& ob = scene.objects[b];
      const std::string mu = Num(std::sqrt(oa.friction * ob.friction));
      const double spin = CombinedRolling(oa, ob, options.spinning_friction_m);
      const double roll = CombinedRolling(oa, ob, options.rolling_friction_m);
      const bool torques = spin > 0 || roll > 0;
      w->Line("    <pair geom1=\"g" + std::to_string(a) + "\" geom2=\"g" + std::to_string(b) +
                  "\" condim=\"" + (torques ? "6" : "3") + "\" friction=\"" + mu + " " + mu + " " +
                  Num(spin) + " " + Num(roll) + " " + Num(roll) + "\" solref=\"" + solref + "\"/>",
              b);
    }
  }
  w->Line("  </contact>");
}

}  // namespace

std::string SceneToMjcf(const Scene& scene, const WorldOptions& options,
                        const std::vector<bool>& include, const std::vector<bool>& frozen,
                        std::vector<int>* line_object, MujocoSizes sizes) {
  const int n = static_cast<int>(scene.objects.size());
  for (const auto* mask : {&include, &frozen}) {
    if (!mask->empty() && static_cast<int>(mask->size()) != n) {
      throw std::invalid_argument("MujocoWorld: a mask has " + std::to_string(mask->size()) +
                                  " entries for " + std::to_string(n) + " objects");
    }
  }
  // Objects in the world, and which of them move (dynamic and not frozen).
  std::vector<int> in_world;
  std::vector<bool> moving(n, false);
  for (int i = 0; i < n; ++i) {
    if (!include.empty() && !include[i]) continue;
    in_world.push_back(i);
    moving[i] = !scene.objects[i].is_static && (frozen.empty() || !frozen[i]);
  }
  const int num_moving = static_cast<int>(std::count(moving.begin(), moving.end(), true));

  std::vector<int> lines;
  MjcfWriter w(line_object != nullptr ? line_object : &lines);
  if (line_object != nullptr) line_object->clear();
  if (sizes.nconmax <= 0 || sizes.njmax <= 0) {
    sizes = MujocoSizesFor(num_moving, static_cast<int>(in_world.size()));
  }
  WriteHeader(scene, options, sizes, &w);
  WriteBoxMeshes(scene, in_world, &w);
  WriteBodies(scene, in_world, moving, &w);
  WritePairs(scene, options, in_world, moving, &w);
  w.Line("</mujoco>");
  return w.text();
}

struct MujocoWorld::Impl {
  Scene scene;
  double time_step_s = 0;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::vector<int> body_of;    // scene index -> MuJoCo body id, -1 if not a moving body
  std::vector<int> object_of;  // MuJoCo geom id -> scene index
  int max_contacts = 0;
  int max_rows = 0;

  ~Impl() {
    if (data != nullptr) mj_deleteData(data);
    if (model != nullptr) mj_deleteModel(model);
  }
};

namespace {

// mj_loadXML from a one-file virtual file system. MuJoCo's XML compiler is not documented as
// thread-safe in 2.2: one load at a time. Returns null and fills `error` on failure.
mjModel* LoadMjcf(const std::string& text, std::string* error) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "supportbench_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0) {
    *error = "cannot create the in-memory MJCF file";
    return nullptr;
  }
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], text.data(), text.size());
  char buf[1000] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), buf, sizeof(buf));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) *error = buf;
  return model;
}

// MuJoCo's compile error, with the scene object its line describes when it names one.
std::string LoadErrorMessage(const Scene& scene, const std::string& error,
                             const std::vector<int>& line_object) {
  std::smatch m;
  const std::regex line_re("line ([0-9]+)");
  if (std::regex_search(error, m, line_re)) {
    const long line = std::strtol(m[1].str().c_str(), nullptr, 10);
    if (line >= 1 && line <= static_cast<long>(line_object.size()) && line_object[line - 1] >= 0) {
      const int i = line_object[line - 1];
      return "object '" + scene.objects[i].id + "' (index " + std::to_string(i) +
             "): MuJoCo cannot load it: " + error;
    }
  }
  return "MuJoCo cannot load the scene '" + scene.name + "': " + error;
}

}  // namespace

MujocoWorld::MujocoWorld(const Scene& scene, const WorldOptions& options,
                         const std::vector<bool>& include, const std::vector<bool>& frozen,
                         MujocoSizes sizes)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.scene = scene;
  d.time_step_s = options.time_step_s;
  std::vector<int> line_object;
  const std::string text = SceneToMjcf(scene, options, include, frozen, &line_object, sizes);
  std::string error;
  d.model = LoadMjcf(text, &error);
  if (d.model == nullptr) throw std::invalid_argument(LoadErrorMessage(scene, error, line_object));
  d.data = mj_makeData(d.model);
  if (d.data == nullptr) throw std::runtime_error("MuJoCo: cannot allocate mjData");

  // Names map MuJoCo ids back to scene indices: g<i> for geoms, b<i> for bodies.
  const int n = static_cast<int>(scene.objects.size());
  d.body_of.assign(n, -1);
  d.object_of.assign(d.model->ngeom, -1);
  for (int i = 0; i < n; ++i) {
    const int g = mj_name2id(d.model, mjOBJ_GEOM, ("g" + std::to_string(i)).c_str());
    if (g >= 0) d.object_of[g] = i;
    d.body_of[i] = mj_name2id(d.model, mjOBJ_BODY, ("b" + std::to_string(i)).c_str());
  }
  mj_forward(d.model, d.data);
}

MujocoWorld::~MujocoWorld() = default;

void MujocoWorld::Step() {
  Impl& d = *impl_;
  mj_step(d.model, d.data);
  d.max_contacts = std::max(d.max_contacts, d.data->ncon);
  d.max_rows = std::max(d.max_rows, d.data->nefc);
  // Any warning voids the run: a full buffer dropped contacts, a bad number made MuJoCo reset
  // the state to the initial poses.
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d.data->warning[w].number == 0) continue;
    char buf[300];
    std::snprintf(buf, sizeof(buf),
                  "MuJoCo run of scene '%s' stopped at t = %.4f s: %s (nconmax %d, njmax %d, "
                  "%d contacts and %d constraint rows in this step); the run is void",
                  d.scene.name.c_str(), d.data->time,
                  mju_warningText(w, d.data->warning[w].lastinfo), d.model->nconmax, d.model->njmax,
                  d.data->ncon, d.data->nefc);
    throw std::runtime_error(buf);
  }
}

Eigen::Isometry3d MujocoWorld::X_WB(int index) const {
  const Impl& d = *impl_;
  const int b = d.body_of.at(index);
  if (b < 0) return d.scene.objects.at(index).X_WB();
  const mjtNum* p = d.data->xpos + 3 * b;
  const mjtNum* q = d.data->xquat + 4 * b;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return X;
}

std::vector<SimWorld::PairImpulse> MujocoWorld::LastStepNormalImpulses() const {
  // The step's contact forces (normal first in the contact frame) times the time step.
  const Impl& d = *impl_;
  std::map<std::pair<int, int>, double> sum;
  for (int c = 0; c < d.data->ncon; ++c) {
    const mjContact& con = d.data->contact[c];
    if (con.efc_address < 0) continue;
    const int a = d.object_of.at(con.geom1), b = d.object_of.at(con.geom2);
    if (a < 0 || b < 0 || a == b) continue;
    mjtNum force[6];
    mj_contactForce(d.model, d.data, c, force);
    if (force[0] > 0) sum[{std::min(a, b), std::max(a, b)}] += force[0] * d.time_step_s;
  }
  std::vector<SimWorld::PairImpulse> out;
  out.reserve(sum.size());
  for (const auto& [key, value] : sum) out.push_back({key.first, key.second, value});
  return out;
}

std::vector<std::pair<int, int>> MujocoWorld::TouchingPairs(double distance_m) const {
  const Impl& d = *impl_;
  std::vector<std::pair<int, int>> out;
  for (int c = 0; c < d.data->ncon; ++c) {
    const mjContact& con = d.data->contact[c];
    const int a = d.object_of.at(con.geom1), b = d.object_of.at(con.geom2);
    if (a < 0 || b < 0 || a == b || con.dist > distance_m) continue;
    out.emplace_back(std::min(a, b), std::max(a, b));
  }
  return out;
}

MujocoSizes MujocoWorld::sizes() const { return {impl_->model->nconmax, impl_->model->njmax}; }
int MujocoWorld::max_contacts_used() const { return impl_->max_contacts; }
int MujocoWorld::max_rows_used() const { return impl_->max_rows; }
double MujocoWorld::time_s() const { return impl_->data->time; }

RemovalEngine MujocoEngine() {
  RemovalEngine e;
  e.name = "mujoco";
  e.local_removals = false;
  e.make_world = [](const Scene& scene, const WorldOptions& options,
                    const std::vector<bool>& include,
                    const std::vector<bool>& frozen) -> std::unique_ptr<RunWorld> {
    return std::make_unique<MujocoWorld>(scene, options, include, frozen);
  };
  return e;
}

RemovalEngine EngineNamed(const std::string& name) {
  if (name == "bullet") return RemovalEngine{};
  if (name == "mujoco") return MujocoEngine();
  throw std::invalid_argument("unknown engine '" + name + "' (expected bullet or mujoco)");
}

std::string MujocoVersion() { return mj_versionString(); }

namespace {

void WarningToStderr(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

// MuJoCo's errors are fatal (the engine cannot continue); say so on stderr and exit.
[[noreturn]] void ErrorToStderr(const char* message) {
  std::fprintf(stderr, "MuJoCo error: %s\n", message);
  std::fflush(stderr);
  std::_Exit(1);
}

}  // namespace

void RouteMujocoMessagesToStderr() {
  mju_user_warning = WarningToStderr;
  mju_user_error = ErrorToStderr;
}

}  // namespace supportbench
