// Scene and graph file formats v1 (scenes/FORMAT.md): validating readers whose errors name
// file, object, field and value; writers with sorted keys and round-trip exact doubles.
#include "scenes/scene_io.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "scenes/json_text.h"

namespace supportbench {
namespace {

using nlohmann::json;

constexpr const char* kSceneFormat = "supportbench.scene";
constexpr const char* kGraphFormat = "supportbench.graph";
constexpr int kVersion = 1;

// Where an error happened: the source file and, inside it, the object or edge being read.
class Where {
 public:
  explicit Where(std::string source) : source_(std::move(source)) {}
  Where(const Where& parent, std::string location)
      : source_(parent.source_), location_(std::move(location)) {}

  // Throws "<source>: <location>: field "<field>": <what>, got <value>".
  [[noreturn]] void Fail(const std::string& field, const std::string& what,
                         const json* value = nullptr) const {
    std::string msg = source_ + ": ";
    if (!location_.empty()) msg += location_ + ": ";
    if (!field.empty()) msg += "field \"" + field + "\": ";
    msg += what;
    if (value != nullptr) msg += ", got " + Shown(*value);
    throw InputError(msg);
  }

  // Throws "<source>: <what>" for errors about the whole document.
  [[noreturn]] void FailDocument(const std::string& what) const {
    throw InputError(source_ + ": " + what);
  }

 private:
  // A JSON value as text, shortened so a huge array does not flood the message.
  static std::string Shown(const json& value) { return ShownJson(value); }

  std::string source_;
  std::string location_;
};

// Parses JSON text; a syntax error or number overflow names the parser's position.
json ParseJson(const std::string& text, const Where& where) {
  // The parser stops at a NUL byte and ignores what follows: refuse it instead.
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    where.FailDocument("not valid JSON: a NUL byte at byte " + std::to_string(nul));
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    where.FailDocument("not valid JSON (byte " + std::to_string(e.byte) +
                       "): " + Excerpt(e.what()));
  } catch (const json::exception& e) {
    where.FailDocument("not valid JSON: " + Excerpt(e.what()));
  }
}

// The member `key` of a JSON object, or nullptr if absent.
const json* Find(const json& object, const std::string& key) {
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// The member `key` of a JSON object; absent is an error.
const json& Require(const json& object, const std::string& key, const Where& where,
                    const std::string& field) {
  const json* value = Find(object, key);
  if (value == nullptr) where.Fail(field, "missing");
  return *value;
}

// A finite number.
double Number(const json& value, const Where& where, const std::string& field) {
  if (!value.is_number()) where.Fail(field, "must be a number", &value);
  const double x = value.get<double>();
  if (!std::isfinite(x)) where.Fail(field, "must be finite", &value);
  return x;
}

// A finite number > 0 (sizes, radii, masses).
double Positive(const json& value, const Where& where, const std::string& field) {
  if (!value.is_number() || !std::isfinite(value.get<double>()) || !(value.get<double>() > 0)) {
    where.Fail(field, "must be finite and > 0", &value);
  }
  return value.get<double>();
}

// A finite number >= 0 (friction, static mass).
double NonNegative(const json& value, const Where& where, const std::string& field) {
  if (!value.is_number() || !std::isfinite(value.get<double>()) || !(value.get<double>() >= 0)) {
    where.Fail(field, "must be finite and >= 0", &value);
  }
  return value.get<double>();
}

// "[lo, hi] unit" with the bounds printed exactly.
std::string RangeText(double lo, double hi, const std::string& unit) {
  std::string text = "[" + json(lo).dump() + ", " + json(hi).dump() + "]";
  return unit.empty() ? text : text + " " + unit;
}

// Checks lo <= x <= hi (x already finite), naming the sane bound that is exceeded.
void CheckRange(double x, double lo, double hi, const std::string& unit, const json& value,
                const Where& where, const std::string& field) {
  if (!(x >= lo && x <= hi)) where.Fail(field, "must be in " + RangeText(lo, hi, unit), &value);
}

// A length within the sane bounds (box extents, radii, heights).
double Length(const json& value, const Where& where, const std::string& field) {
  const double x = Positive(value, where, field);
  CheckRange(x, kMinLength_m, kMaxLength_m, "m", value, where, field);
  return x;
}

// A string; `non_empty` rejects "".
std::string String(const json& value, const Where& where, const std::string& field,
                   bool non_empty) {
  if (!value.is_string()) {
    where.Fail(field, non_empty ? "must be a non-empty string" : "must be a string", &value);
  }
  std::string s = value.get<std::string>();
  if (non_empty && s.empty()) where.Fail(field, "must be a non-empty string", &value);
  // "\u0000" decodes to a NUL: C strings, DOT files and terminals cut the text there.
  if (s.find('\0') != std::string::npos) {
    where.Fail(field, "must not contain U+0000 (NUL)", &value);
  }
  return s;
}

// An array of exactly `n` finite numbers.
std::vector<double> Numbers(const json& value, size_t n, const Where& where,
                            const std::string& field) {
  if (!value.is_array() || value.size() != n) {
    where.Fail(field, "must be an array of " + std::to_string(n) + " numbers", &value);
  }
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) {
    out.push_back(Number(value[i], where, field + "[" + std::to_string(i) + "]"));
  }
  return out;
}

// A 3-vector of finite numbers.
Eigen::Vector3d Vector3(const json& value, const Where& where, const std::string& field) {
  const std::vector<double> v = Numbers(value, 3, where, field);
  return {v[0], v[1], v[2]};
}

// A 3-vector of finite numbers whose components are within +-bound metres.
Eigen::Vector3d BoundedVector3(const json& value, double bound, const Where& where,
                               const std::string& field) {
  const Eigen::Vector3d v = Vector3(value, where, field);
  for (int i = 0; i < 3; ++i) {
    CheckRange(v[i], -bound, bound, "m", value[i], where, field + "[" + std::to_string(i) + "]");
  }
  return v;
}

// Checks the "format" and "version" members of a document.
void CheckHeader(const json& doc, const char* format, const Where& where) {
  if (!doc.is_object()) where.Fail("", "the document must be a JSON object", &doc);
  const json& f = Require(doc, "format", where, "format");
  if (!f.is_string() || f.get<std::string>() != format) {
    where.Fail("format", std::string("must be \"") + format + "\"", &f);
  }
  const json& v = Require(doc, "version", where, "version");
  if (!v.is_number_integer() || v.get<long long>() != kVersion) {
    where.Fail("version",
               "unsupported version (this reader knows " + std::to_string(kVersion) + ")", &v);
  }
}

// A shape object {"type": ..., size fields}.
Shape ParseShape(const json& value, const Where& where) {
  if (!value.is_object()) where.Fail("shape", "must be an object", &value);
  const std::string type =
      String(Require(value, "type", where, "shape.type"), where, "shape.type", /*non_empty=*/true);
  if (type == "box") {
    const json& size = Require(value, "size", where, "shape.size");
    const Eigen::Vector3d s = Vector3(size, where, "shape.size");
    for (int i = 0; i < 3; ++i) {
      Length(size[i], where, "shape.size[" + std::to_string(i) + "]");
    }
    return Box{s};
  }
  if (type == "cylinder") {
    Cylinder c;
    c.radius = Length(Require(value, "radius", where, "shape.radius"), where, "shape.radius");
    c.height = Length(Require(value, "height", where, "shape.height"), where, "shape.height");
    return c;
  }
  if (type == "sphere") {
    Sphere s;
    s.radius = Length(Require(value, "radius", where, "shape.radius"), where, "shape.radius");
    return s;
  }
  const json type_value = type;
  where.Fail("shape.type", "unknown shape type (expected box, cylinder or sphere)", &type_value);
}

// A quaternion [w, x, y, z]; non-unit is normalized, zero norm is an error, and so is a
// norm outside the sane bounds (its squared norm could overflow or lose the rotation).
Eigen::Quaterniond ParseOrientation(const json& value, const Where& where) {
  const std::string field = "orientation_wxyz";
  const std::vector<double> q = Numbers(value, 4, where, field);
  Eigen::Quaterniond out(q[0], q[1], q[2], q[3]);
  const double norm = std::hypot(std::hypot(q[0], q[1]), std::hypot(q[2], q[3]));
  if (!(norm > 0)) where.Fail(field, "must have a non-zero norm", &value);
  if (!(norm >= kMinQuaternionNorm && norm <= kMaxQuaternionNorm)) {
    where.Fail(field,
               "must have a norm in " + RangeText(kMinQuaternionNorm, kMaxQuaternionNorm, "") +
                   " (norm " + json(norm).dump() + ")",
               &value);
  }
  const double n2 = out.squaredNorm();
  // Leave a quaternion that is unit to rounding untouched so files round-trip bit-exactly.
  if (std::abs(n2 - 1.0) > 1e-14) out.normalize();
  return out;
}

// One element of "objects".
Object ParseObject(const json& value, size_t index, const Where& file) {
  const std::string at_index = "index " + std::to_string(index);
  Where where(file, "object " + at_index);
  if (!value.is_object()) where.Fail("", "must be a JSON object", &value);
  Object o;
  o.id = String(Require(value, "id", where, "id"), where, "id", /*non_empty=*/true);
  where = Where(file, "object \"" + Excerpt(o.id, 80) + "\" (" + at_index + ")");

  o.shape = ParseShape(Require(value, "shape", where, "shape"), where);
  o.position_WB = BoundedVector3(Require(value, "position", where, "position"), kMaxCoordinate_m,
                                 where, "position");
  o.orientation_WB =
      ParseOrientation(Require(value, "orientation_wxyz", where, "orientation_wxyz"), where);

  // Static objects never move: a given mass is checked, then stored as 0.
  if (const json* s = Find(value, "static")) {
    if (!s->is_boolean()) where.Fail("static", "must be true or false", s);
    o.is_static = s->get<bool>();
  }
  const json* mass = Find(value, "mass");
  if (o.is_static) {
    if (mass != nullptr) NonNegative(*mass, where, "mass");
    o.mass_kg = 0;
  } else {
    o.mass_kg =
        mass != nullptr ? Positive(*mass, where, "mass") : kDefaultDensity * ShapeVolume(o.shape);
    const json mass_value = o.mass_kg;
    CheckRange(o.mass_kg, kMinMass_kg, kMaxMass_kg, "kg", mass != nullptr ? *mass : mass_value,
               where, mass != nullptr ? "mass" : "mass (default: 500 kg/m^3 x volume)");
  }

  // Optional centre of mass (body frame) and friction coefficient.
  if (const json* c = Find(value, "center_of_mass")) {
    o.p_BoBcm_B = BoundedVector3(*c, kMaxLength_m, where, "center_of_mass");
  }
  if (const json* f = Find(value, "friction")) {
    o.friction = NonNegative(*f, where, "friction");
    CheckRange(o.friction, 0, kMaxFriction, "", *f, where, "friction");
  }
  return o;
}

// A vector as a JSON array.
json ToJson(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// A shape as written in scene files.
json ShapeToJson(const Shape& shape) {
  json out = json::object();
  out["type"] = ShapeTypeName(shape);
  if (const auto* b = std::get_if<Box>(&shape)) out["size"] = ToJson(b->size);
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    out["radius"] = c->radius;
    out["height"] = c->height;
  }
  if (const auto* s = std::get_if<Sphere>(&shape)) out["radius"] = s->radius;
  return out;
}

}  // namespace

// Validates a scene document and fills in defaults.
Scene ParseScene(const std::string& json_text, const std::string& source) {
  const Where where(source);
  const json doc = ParseJson(json_text, where);
  CheckHeader(doc, kSceneFormat, where);

  // Name, gravity and seed.
  Scene scene;
  scene.name = String(Require(doc, "name", where, "name"), where, "name", /*non_empty=*/false);
  if (const json* g = Find(doc, "gravity")) {
    scene.gravity_W = Vector3(*g, where, "gravity");
    const double norm =
        std::hypot(std::hypot(scene.gravity_W.x(), scene.gravity_W.y()), scene.gravity_W.z());
    if (norm == 0) where.Fail("gravity", "must be non-zero", g);
    if (!(norm >= kMinGravity_mps2 && norm <= kMaxGravity_mps2)) {
      where.Fail("gravity",
                 "must have a norm in " + RangeText(kMinGravity_mps2, kMaxGravity_mps2, "m/s^2") +
                     " (norm " + json(norm).dump() + ")",
                 g);
    }
  }
  if (const json* s = Find(doc, "seed")) {
    if (!s->is_number_unsigned()) where.Fail("seed", "must be an unsigned integer", s);
    scene.seed = s->get<std::uint64_t>();
  }

  // Objects, with unique ids.
  const json& objects = Require(doc, "objects", where, "objects");
  if (!objects.is_array() || objects.empty()) {
    where.Fail("objects", "must be a non-empty array", &objects);
  }
  if (objects.size() > kMaxObjects) {
    where.Fail("objects", "holds " + std::to_string(objects.size()) + " objects, at most " +
                              std::to_string(kMaxObjects) + " are supported");
  }
  std::map<std::string, size_t> first_index;
  for (size_t i = 0; i < objects.size(); ++i) {
    Object o = ParseObject(objects[i], i, where);
    auto [it, inserted] = first_index.emplace(o.id, i);
    if (!inserted) {
      const json id = o.id;
      Where(where, "object \"" + Excerpt(o.id, 80) + "\" (index " + std::to_string(i) + ")")
          .Fail("id",
                "duplicate id (first used by object index " + std::to_string(it->second) + ")",
                &id);
    }
    scene.objects.push_back(std::move(o));
  }
  return scene;
}

Scene ReadSceneFile(const std::string& path) { return ParseScene(ReadTextFile(path), path); }

// Every field written, defaults included; nlohmann's object keeps keys sorted.
std::string SceneToJson(const Scene& scene) {
  json doc = json::object();
  doc["format"] = kSceneFormat;
  doc["version"] = kVersion;
  doc["name"] = scene.name;
  doc["gravity"] = ToJson(scene.gravity_W);
  if (scene.seed) doc["seed"] = *scene.seed;
  json objects = json::array();
  for (const Object& o : scene.objects) {
    const Eigen::Quaterniond& q = o.orientation_WB;
    objects.push_back({{"id", o.id},
                       {"shape", ShapeToJson(o.shape)},
                       {"position", ToJson(o.position_WB)},
                       {"orientation_wxyz", json::array({q.w(), q.x(), q.y(), q.z()})},
                       {"mass", o.mass_kg},
                       {"center_of_mass", ToJson(o.p_BoBcm_B)},
                       {"friction", o.friction},
                       {"static", o.is_static}});
  }
  doc["objects"] = std::move(objects);
  return doc.dump(2) + "\n";
}

// Checks the scene by reading back its own text, so an invalid scene never reaches a file.
void WriteSceneFile(const Scene& scene, const std::string& path) {
  const std::string text = SceneToJson(scene);
  ParseScene(text, path + " (scene being written)");
  WriteFileAtomic(path, text);
}

// Header, kind-specific fields, nodes, then edges sorted by (from name, to name).
std::string GraphToJson(const GraphDocument& doc) {
  const SupportGraph& g = doc.graph;
  json out = json::object();
  out["format"] = kGraphFormat;
  out["version"] = kVersion;
  out["kind"] = doc.kind;
  if (doc.kind == "hypothesis") out["strategy"] = doc.strategy;
  if (doc.kind == "ground_truth") out["gt_mode"] = doc.gt_mode;
  out["nodes"] = g.nodes();
  json edges = json::array();
  for (const Edge& e : g.EdgesByName()) {
    edges.push_back(
        {{"from", g.nodes()[e.from]}, {"to", g.nodes()[e.to]}, {"kind", EdgeKindName(e.kind)}});
  }
  out["edges"] = std::move(edges);
  return out.dump(2) + "\n";
}

// Validates a graph document: kind, unique nodes, edges between known nodes.
GraphDocument ParseGraph(const std::string& json_text, const std::string& source) {
  const Where where(source);
  const json doc = ParseJson(json_text, where);
  CheckHeader(doc, kGraphFormat, where);

  // Kind and its own field: strategy for hypotheses, gt_mode for ground truth.
  GraphDocument out;
  const json& kind = Require(doc, "kind", where, "kind");
  if (!kind.is_string() || (kind != "hypothesis" && kind != "ground_truth")) {
    where.Fail("kind", "must be \"hypothesis\" or \"ground_truth\"", &kind);
  }
  out.kind = kind.get<std::string>();
  if (out.kind == "hypothesis") {
    if (const json* s = Find(doc, "strategy")) {
      out.strategy = String(*s, where, "strategy", /*non_empty=*/false);
    }
  } else {
    const json& mode = Require(doc, "gt_mode", where, "gt_mode");
    if (!mode.is_string() || (mode != "direct" && mode != "reduced" && mode != "closure")) {
      where.Fail("gt_mode", "must be \"direct\", \"reduced\" or \"closure\"", &mode);
    }
    out.gt_mode = mode.get<std::string>();
  }

  // Nodes: unique non-empty names.
  const json& nodes = Require(doc, "nodes", where, "nodes");
  if (!nodes.is_array()) where.Fail("nodes", "must be an array of node names", &nodes);
  std::vector<std::string> names;
  std::map<std::string, size_t> first_index;
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string field = "nodes[" + std::to_string(i) + "]";
    std::string name = String(nodes[i], where, field, /*non_empty=*/true);
    auto [it, inserted] = first_index.emplace(name, i);
    if (!inserted) {
      where.Fail(field, "duplicate node (first at index " + std::to_string(it->second) + ")",
                 &nodes[i]);
    }
    names.push_back(std::move(name));
  }
  out.graph = SupportGraph(names);

  // Edges: known endpoints, no self-loops, one edge per ordered pair.
  const json& edges = Require(doc, "edges", where, "edges");
  if (!edges.is_array()) where.Fail("edges", "must be an array", &edges);
  for (size_t i = 0; i < edges.size(); ++i) {
    const std::string field = "edges[" + std::to_string(i) + "]";
    const json& e = edges[i];
    if (!e.is_object()) where.Fail(field, "must be an object {from, to, kind}", &e);
    int ends[2];
    const char* keys[2] = {"from", "to"};
    for (int k = 0; k < 2; ++k) {
      const std::string f = field + "." + keys[k];
      const json& v = Require(e, keys[k], where, f);
      ends[k] = out.graph.IndexOf(String(v, where, f, /*non_empty=*/true));
      if (ends[k] < 0) where.Fail(f, "unknown node", &v);
    }
    const json& k = Require(e, "kind", where, field + ".kind");
    if (!k.is_string() || (k != "certain" && k != "unknown" && k != "uncertain")) {
      where.Fail(field + ".kind", "must be \"certain\", \"unknown\" or \"uncertain\"", &k);
    }
    if (ends[0] == ends[1]) where.Fail(field, "self-loop", &e);
    if (out.graph.HasEdge(ends[0], ends[1])) where.Fail(field, "duplicate edge", &e);
    out.graph.AddEdge(ends[0], ends[1], ParseEdgeKind(k.get<std::string>()));
  }
  return out;
}

GraphDocument ReadGraphFile(const std::string& path) {
  return ParseGraph(ReadTextFile(path), path);
}

}  // namespace supportbench
