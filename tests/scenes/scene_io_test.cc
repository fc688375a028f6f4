// Tests for scenes/scene_io.cc: scene and graph formats, defaults, round trips, validation.
#include "scenes/scene_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "tests/expect_throws.h"

namespace supportbench {
namespace {

using nlohmann::json;
using testing::ExpectMessageHas;

// The bits of a double, so comparisons are exact (and -0.0 differs from 0.0).
std::uint64_t Bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Compares doubles, vectors and quaternions bit by bit.
void ExpectSame(double a, double b, const std::string& what) {
  EXPECT_EQ(Bits(a), Bits(b)) << what << ": " << a << " vs " << b;
}
void ExpectSame(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::string& what) {
  for (int i = 0; i < 3; ++i) ExpectSame(a[i], b[i], what + "[" + std::to_string(i) + "]");
}
void ExpectSame(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, const std::string& what) {
  ExpectSame(a.w(), b.w(), what + ".w");
  ExpectSame(a.vec(), b.vec(), what + ".xyz");
}

// Every field of two scenes, bit-exactly.
void ExpectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  ExpectSame(a.gravity_W, b.gravity_W, "gravity");
  EXPECT_EQ(a.seed, b.seed);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const Object& x = a.objects[i];
    const Object& y = b.objects[i];
    SCOPED_TRACE("object " + x.id);
    EXPECT_EQ(x.id, y.id);
    ASSERT_EQ(x.shape.index(), y.shape.index());
    if (const auto* s = std::get_if<Box>(&x.shape)) {
      ExpectSame(s->size, std::get<Box>(y.shape).size, "size");
    }
    if (const auto* s = std::get_if<Cylinder>(&x.shape)) {
      ExpectSame(s->radius, std::get<Cylinder>(y.shape).radius, "radius");
      ExpectSame(s->height, std::get<Cylinder>(y.shape).height, "height");
    }
    if (const auto* s = std::get_if<Sphere>(&x.shape)) {
      ExpectSame(s->radius, std::get<Sphere>(y.shape).radius, "radius");
    }
    ExpectSame(x.position_WB, y.position_WB, "position");
    ExpectSame(x.orientation_WB, y.orientation_WB, "orientation");
    ExpectSame(x.mass_kg, y.mass_kg, "mass");
    ExpectSame(x.p_BoBcm_B, y.p_BoBcm_B, "center_of_mass");
    ExpectSame(x.friction, y.friction, "friction");
    EXPECT_EQ(x.is_static, y.is_static);
  }
}

// The example scene of FORMAT.md: a static table, a cylinder and a sphere.
constexpr const char* kExample = R"json({
  "format": "supportbench.scene", "version": 1, "name": "fig3b",
  "gravity": [0, 0, -9.81], "seed": 123,
  "objects": [
    { "id": "table", "shape": {"type": "box", "size": [1.0, 1.0, 0.1]},
      "position": [0, 0, -0.05], "orientation_wxyz": [1, 0, 0, 0], "static": true },
    { "id": "A", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
      "position": [0.1, 0, 0.06], "orientation_wxyz": [1, 0, 0, 0],
      "mass": 0.4, "center_of_mass": [0.02, 0, 0], "friction": 0.5 },
    { "id": "s", "shape": {"type": "sphere", "radius": 0.04}, "position": [0.3, 0, 0.04],
      "orientation_wxyz": [1, 0, 0, 0] } ] })json";

// A scene with every shape type and awkward doubles.
Scene AwkwardScene() {
  Scene s;
  s.name = "awkward \"quoted\" name";
  s.gravity_W = {0.1 + 0.2, -1e-300, -9.80665};
  s.seed = std::numeric_limits<std::uint64_t>::max();
  Object table;
  table.id = "table";
  table.shape = Box{{1.0 / 3.0, 2.0 / 3.0, 0.1 + 0.2}};
  table.position_WB = {-0.0, std::nextafter(1e4, 0.0), -0.05};  // just inside the bound
  table.is_static = true;
  table.mass_kg = 0;
  table.friction = 0.7000000000000001;
  Object cyl;
  cyl.id = "A";
  cyl.shape = Cylinder{0.030000000000000002, 0.12};
  cyl.position_WB = {0.1, 1e-300, 0.06};
  cyl.orientation_WB = Eigen::Quaterniond(0.3, 0.1, -0.7, 0.2).normalized();
  cyl.mass_kg = 0.1 + 0.2;
  cyl.p_BoBcm_B = {0.02, -1.0 / 7.0, 123.456789123456789};
  cyl.friction = 0;
  Object ball;
  ball.id = "ball";
  ball.shape = Sphere{std::sqrt(2.0) / 100};
  ball.position_WB = {std::nextafter(0.3, 1.0), 0, 0.04};
  ball.orientation_WB = Eigen::Quaterniond(-0.5, 0.5, 0.5, -0.5);
  ball.mass_kg = 4.0 / 3.0 * M_PI;
  ball.friction = 1.0 / 3.0;
  s.objects = {table, cyl, ball};
  return s;
}

// A scene round-trips through text with every double bit-identical.
TEST(SceneIo, RoundTripIsBitExact) {
  const Scene scene = AwkwardScene();
  const std::string text = SceneToJson(scene);
  const Scene back = ParseScene(text, "awkward.json");
  ExpectSameScene(scene, back);
  EXPECT_EQ(SceneToJson(back), text);
}

// Writer output: sorted keys, 2-space indent, every field written, seed only when set.
TEST(SceneIo, WriterIsExplicitAndSorted) {
  Scene scene = ParseScene(kExample, "example.json");
  const std::string text = SceneToJson(scene);
  EXPECT_EQ(text.rfind("{\n  \"format\": \"supportbench.scene\",\n  \"gravity\": [\n", 0), 0u)
      << text;
  // Keys in file order (ordered_json keeps it) are sorted at every level.
  const std::function<void(const nlohmann::ordered_json&)> expect_sorted =
      [&](const nlohmann::ordered_json& j) {
        std::string last;
        for (auto it = j.begin(); it != j.end(); ++it) {
          if (j.is_object()) {
            EXPECT_LT(last, it.key());
            last = it.key();
          }
          if (it->is_structured()) expect_sorted(*it);
        }
      };
  expect_sorted(nlohmann::ordered_json::parse(text));
  const json doc = json::parse(text);
  ASSERT_EQ(doc["objects"].size(), 3u);
  for (const json& o : doc["objects"]) {
    for (const char* key : {"id", "shape", "position", "orientation_wxyz", "mass", "center_of_mass",
                            "friction", "static"}) {
      EXPECT_TRUE(o.contains(key)) << key;
    }
  }
  EXPECT_EQ(doc["seed"], 123u);
  scene.seed.reset();
  EXPECT_FALSE(json::parse(SceneToJson(scene)).contains("seed"));
}

// Defaults: density mass, centroid, friction 0.5, not static, gravity -9.81 z, no seed;
// static objects store mass 0; unknown keys are ignored.
TEST(SceneIo, DefaultsApplied) {
  const Scene scene = ParseScene(R"json({
    "format": "supportbench.scene", "version": 1, "name": "d", "comment": "ignored",
    "objects": [
      {"id": "t", "shape": {"type": "box", "size": [1, 1, 0.1]}, "position": [0, 0, 0],
       "orientation_wxyz": [1, 0, 0, 0], "static": true, "colour": "red"},
      {"id": "b", "shape": {"type": "box", "size": [0.1, 0.2, 0.3]}, "position": [0, 0, 1],
       "orientation_wxyz": [1, 0, 0, 0]},
      {"id": "c", "shape": {"type": "cylinder", "radius": 0.1, "height": 0.2},
       "position": [1, 0, 1], "orientation_wxyz": [1, 0, 0, 0]},
      {"id": "s", "shape": {"type": "sphere", "radius": 0.1}, "position": [2, 0, 1],
       "orientation_wxyz": [1, 0, 0, 0]},
      {"id": "heavy", "shape": {"type": "box", "size": [1, 1, 1]}, "position": [0, 0, 3],
       "orientation_wxyz": [1, 0, 0, 0], "static": true, "mass": 7}]})json",
                                 "d.json");
  EXPECT_EQ(scene.gravity_W, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_FALSE(scene.seed.has_value());
  ASSERT_EQ(scene.objects.size(), 5u);
  EXPECT_TRUE(scene.objects[0].is_static);
  EXPECT_EQ(scene.objects[0].mass_kg, 0);
  EXPECT_EQ(scene.objects[4].mass_kg, 0) << "a static object's given mass is stored as 0";
  EXPECT_DOUBLE_EQ(scene.objects[1].mass_kg, 500 * 0.1 * 0.2 * 0.3);
  EXPECT_DOUBLE_EQ(scene.objects[2].mass_kg, 500 * M_PI * 0.01 * 0.2);
  EXPECT_DOUBLE_EQ(scene.objects[3].mass_kg, 500 * 4.0 / 3.0 * M_PI * 1e-3);
  for (int i = 1; i < 4; ++i) {
    const Object& o = scene.objects[i];
    EXPECT_FALSE(o.is_static);
    EXPECT_EQ(o.p_BoBcm_B, Eigen::Vector3d::Zero());
    EXPECT_EQ(o.friction, kDefaultFriction);
  }
}

// The example file reads as documented.
TEST(SceneIo, ExampleFields) {
  const Scene scene = ParseScene(kExample, "example.json");
  EXPECT_EQ(scene.name, "fig3b");
  EXPECT_EQ(scene.seed, 123u);
  ASSERT_EQ(scene.objects.size(), 3u);
  const Object& a = scene.objects[scene.IndexOf("A")];
  EXPECT_EQ(a.mass_kg, 0.4);
  EXPECT_EQ(a.p_BoBcm_B, Eigen::Vector3d(0.02, 0, 0));
  EXPECT_EQ(std::get<Cylinder>(a.shape).radius, 0.03);
  EXPECT_EQ(std::get<Cylinder>(a.shape).height, 0.12);
  EXPECT_EQ(std::get<Box>(scene.objects[0].shape).size, Eigen::Vector3d(1, 1, 0.1));
  EXPECT_EQ(std::get<Sphere>(scene.objects[2].shape).radius, 0.04);
}

// A non-unit quaternion is normalized silently, keeping its direction.
TEST(SceneIo, NonUnitQuaternionIsNormalized) {
  json doc = json::parse(kExample);
  doc["objects"][1]["orientation_wxyz"] = {0, 3, 4, 0};
  doc["objects"][2]["orientation_wxyz"] = {2, 0, 0, 0};
  const Scene scene = ParseScene(doc.dump(), "q.json");
  const Eigen::Quaterniond& q = scene.objects[1].orientation_WB;
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  EXPECT_NEAR(q.w(), 0.0, 1e-15);
  EXPECT_NEAR(q.x(), 0.6, 1e-15);
  EXPECT_NEAR(q.y(), 0.8, 1e-15);
  EXPECT_NEAR(q.z(), 0.0, 1e-15);
  EXPECT_EQ(scene.objects[2].orientation_WB.coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

// Seeded random unit quaternions survive write and read bit-exactly.
TEST(SceneIo, UnitQuaternionsRoundTripBitExactly) {
  std::mt19937_64 rng(20261213);
  Scene scene = ParseScene(kExample, "example.json");
  for (int trial = 0; trial < 2000; ++trial) {
    // Raw draws mapped to [-1, 1] by hand (distributions differ between standard libraries).
    double c[4];
    for (double& x : c) x = static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0;
    scene.objects[1].orientation_WB = Eigen::Quaterniond(c[0], c[1], c[2], c[3]).normalized();
    const Scene back = ParseScene(SceneToJson(scene), "q.json");
    ExpectSame(scene.objects[1].orientation_WB, back.objects[1].orientation_WB, "q");
    if (HasFailure()) break;
  }
}

// One validation case: a change to the example document and the message parts it must cause.
struct BadCase {
  std::string what;
  std::function<void(json&)> change;
  std::vector<std::string> message;
};

// Every rejected input names file, object, field and value.
TEST(SceneIo, ValidationErrors) {
  const std::string A = "scene.json: object \"A\" (index 1): ";
  const std::vector<BadCase> cases = {
      // Document and header.
      {"not an object", [](json& d) { d = json::array({1}); }, {"scene.json: ", "JSON object"}},
      {"missing format", [](json& d) { d.erase("format"); }, {"field \"format\": missing"}},
      {"wrong format",
       [](json& d) { d["format"] = "supportbench.graph"; },
       {"scene.json: field \"format\": must be \"supportbench.scene\", got "
        "\"supportbench.graph\""}},
      {"missing version", [](json& d) { d.erase("version"); }, {"field \"version\": missing"}},
      {"version 2", [](json& d) { d["version"] = 2; }, {"field \"version\": unsupported", "got 2"}},
      {"version string", [](json& d) { d["version"] = "1"; }, {"field \"version\"", "got \"1\""}},
      {"missing name", [](json& d) { d.erase("name"); }, {"field \"name\": missing"}},
      {"name number", [](json& d) { d["name"] = 3; }, {"field \"name\": must be a string, got 3"}},
      // Gravity and seed.
      {"zero gravity",
       [](json& d) {
         d["gravity"] = {0, 0, 0};
       },
       {"scene.json: field \"gravity\": must be non-zero, got [0,0,0]"}},
      {"gravity length",
       [](json& d) {
         d["gravity"] = {0, -9.81};
       },
       {"field \"gravity\": must be an array of 3 numbers, got [0,-9.81]"}},
      {"gravity string",
       [](json& d) {
         d["gravity"] = {0, 0, "down"};
       },
       {"field \"gravity[2]\": must be a number, got \"down\""}},
      {"negative seed",
       [](json& d) { d["seed"] = -1; },
       {"field \"seed\": must be an unsigned integer, got -1"}},
      {"fractional seed", [](json& d) { d["seed"] = 1.5; }, {"field \"seed\"", "got 1.5"}},
      {"string seed", [](json& d) { d["seed"] = "7"; }, {"field \"seed\"", "got \"7\""}},
      // The objects array.
      {"missing objects", [](json& d) { d.erase("objects"); }, {"field \"objects\": missing"}},
      {"empty objects",
       [](json& d) { d["objects"] = json::array(); },
       {"field \"objects\": must be a non-empty array, got []"}},
      {"objects not array",
       [](json& d) { d["objects"] = json::object(); },
       {"field \"objects\": must be a non-empty array"}},
      {"object not object",
       [](json& d) { d["objects"][1] = 5; },
       {"scene.json: object index 1: must be a JSON object, got 5"}},
      // Ids.
      {"missing id",
       [](json& d) { d["objects"][1].erase("id"); },
       {"scene.json: object index 1: field \"id\": missing"}},
      {"empty id",
       [](json& d) { d["objects"][1]["id"] = ""; },
       {"object index 1: field \"id\": must be a non-empty string, got \"\""}},
      {"numeric id",
       [](json& d) { d["objects"][1]["id"] = 7; },
       {"object index 1: field \"id\": must be a non-empty string, got 7"}},
      {"duplicate id",
       [](json& d) { d["objects"][2]["id"] = "A"; },
       {"scene.json: object \"A\" (index 2): field \"id\": duplicate id (first used by object "
        "index 1), got \"A\""}},
      // Shapes.
      {"missing shape",
       [](json& d) { d["objects"][1].erase("shape"); },
       {A + "field \"shape\": missing"}},
      {"shape not object",
       [](json& d) { d["objects"][1]["shape"] = "cylinder"; },
       {A + "field \"shape\": must be an object, got \"cylinder\""}},
      {"missing shape type",
       [](json& d) { d["objects"][1]["shape"].erase("type"); },
       {A + "field \"shape.type\": missing"}},
      {"unknown shape type",
       [](json& d) { d["objects"][1]["shape"]["type"] = "cone"; },
       {A + "field \"shape.type\": unknown shape type", "got \"cone\""}},
      {"negative radius",
       [](json& d) { d["objects"][1]["shape"]["radius"] = -0.03; },
       {"scene.json: object \"A\" (index 1): field \"shape.radius\": must be finite and > 0, "
        "got -0.03"}},
      {"zero height",
       [](json& d) { d["objects"][1]["shape"]["height"] = 0; },
       {A + "field \"shape.height\": must be finite and > 0, got 0"}},
      {"missing height",
       [](json& d) { d["objects"][1]["shape"].erase("height"); },
       {A + "field \"shape.height\": missing"}},
      {"sphere radius string",
       [](json& d) { d["objects"][2]["shape"]["radius"] = "big"; },
       {"object \"s\" (index 2): field \"shape.radius\": must be finite and > 0, got \"big\""}},
      {"box size length",
       [](json& d) {
         d["objects"][0]["shape"]["size"] = {1, 1};
       },
       {"object \"table\" (index 0): field \"shape.size\": must be an array of 3 numbers, got "
        "[1,1]"}},
      {"box size negative",
       [](json& d) {
         d["objects"][0]["shape"]["size"] = {1, -1, 0.1};
       },
       {"object \"table\" (index 0): field \"shape.size[1]\": must be finite and > 0, got -1"}},
      {"box size null",
       [](json& d) {
         d["objects"][0]["shape"]["size"] = {1, 1, nullptr};
       },
       {"field \"shape.size[2]\": must be a number, got null"}},
      // Pose.
      {"missing position",
       [](json& d) { d["objects"][1].erase("position"); },
       {A + "field \"position\": missing"}},
      {"position length",
       [](json& d) {
         d["objects"][1]["position"] = {0, 0, 0, 0};
       },
       {A + "field \"position\": must be an array of 3 numbers, got [0,0,0,0]"}},
      {"position bool",
       [](json& d) {
         d["objects"][1]["position"] = {0, true, 0};
       },
       {A + "field \"position[1]\": must be a number, got true"}},
      {"missing orientation",
       [](json& d) { d["objects"][1].erase("orientation_wxyz"); },
       {A + "field \"orientation_wxyz\": missing"}},
      {"zero orientation",
       [](json& d) {
         d["objects"][1]["orientation_wxyz"] = {0, 0, 0, 0};
       },
       {A + "field \"orientation_wxyz\": must have a non-zero norm, got [0,0,0,0]"}},
      {"orientation length",
       [](json& d) {
         d["objects"][1]["orientation_wxyz"] = {1, 0, 0};
       },
       {A + "field \"orientation_wxyz\": must be an array of 4 numbers, got [1,0,0]"}},
      // Mass, centre of mass, friction, static.
      {"zero mass",
       [](json& d) { d["objects"][1]["mass"] = 0; },
       {A + "field \"mass\": must be finite and > 0, got 0"}},
      {"negative mass",
       [](json& d) { d["objects"][1]["mass"] = -0.4; },
       {A + "field \"mass\": must be finite and > 0, got -0.4"}},
      {"string mass",
       [](json& d) { d["objects"][1]["mass"] = "heavy"; },
       {A + "field \"mass\": must be finite and > 0, got \"heavy\""}},
      {"negative static mass",
       [](json& d) { d["objects"][0]["mass"] = -1; },
       {"object \"table\" (index 0): field \"mass\": must be finite and >= 0, got -1"}},
      {"center of mass length",
       [](json& d) {
         d["objects"][1]["center_of_mass"] = {0.02, 0};
       },
       {A + "field \"center_of_mass\": must be an array of 3 numbers, got [0.02,0]"}},
      {"center of mass string",
       [](json& d) {
         d["objects"][1]["center_of_mass"] = {0.02, 0, "x"};
       },
       {A + "field \"center_of_mass[2]\": must be a number, got \"x\""}},
      {"negative friction",
       [](json& d) { d["objects"][1]["friction"] = -0.1; },
       {A + "field \"friction\": must be finite and >= 0, got -0.1"}},
      {"string friction",
       [](json& d) { d["objects"][1]["friction"] = "high"; },
       {A + "field \"friction\": must be finite and >= 0, got \"high\""}},
      {"static string",
       [](json& d) { d["objects"][0]["static"] = "yes"; },
       {"object \"table\" (index 0): field \"static\": must be true or false, got \"yes\""}},
      {"static number",
       [](json& d) { d["objects"][0]["static"] = 1; },
       {"field \"static\": must be true or false, got 1"}},
      // Sane bounds (scenes/FORMAT.md "Bounds"): finite but far too large or small.
      {"position beyond bound",
       [](json& d) {
         d["objects"][1]["position"] = {0.1, 1e308, 0};
       },
       {A + "field \"position[1]\": must be in [-10000.0, 10000.0] m, got 1e+308"}},
      {"box size beyond bound",
       [](json& d) {
         d["objects"][0]["shape"]["size"] = {1e300, 1e300, 1e300};
       },
       {"object \"table\" (index 0): field \"shape.size[0]\": must be in [0.0001, 1000.0] m, "
        "got 1e+300"}},
      {"box size denormal",
       [](json& d) {
         d["objects"][0]["shape"]["size"] = {1, 5e-324, 1};
       },
       {"field \"shape.size[1]\": must be in [0.0001, 1000.0] m, got 5e-324"}},
      {"sphere radius beyond bound",
       [](json& d) { d["objects"][2]["shape"]["radius"] = 1e154; },
       {"object \"s\" (index 2): field \"shape.radius\": must be in [0.0001, 1000.0] m, got "
        "1e+154"}},
      {"gravity norm overflows",
       [](json& d) {
         d["gravity"] = {0, 0, -1e308};
       },
       {"scene.json: field \"gravity\": must have a norm in [0.001, 1000.0] m/s^2 (norm 1e+308), "
        "got [0,0,-1e+308]"}},
      {"gravity tiny",
       [](json& d) {
         d["gravity"] = {0, 0, -1e-200};
       },
       {"field \"gravity\": must have a norm in [0.001, 1000.0] m/s^2"}},
      {"quaternion norm huge",
       [](json& d) {
         d["objects"][1]["orientation_wxyz"] = {1e200, 0, 0, 0};
       },
       {A + "field \"orientation_wxyz\": must have a norm in [0.001, 1000.0] (norm 1e+200), got "
            "[1e+200,0,0,0]"}},
      {"mass beyond bound",
       [](json& d) { d["objects"][1]["mass"] = 1e300; },
       {A + "field \"mass\": must be in [1e-10, 10000000000000.0] kg, got 1e+300"}},
      {"center of mass beyond bound",
       [](json& d) {
         d["objects"][1]["center_of_mass"] = {0, 0, -1e5};
       },
       {A + "field \"center_of_mass[2]\": must be in [-1000.0, 1000.0] m, got -100000.0"}},
      {"friction beyond bound",
       [](json& d) { d["objects"][1]["friction"] = 1e9; },
       {A + "field \"friction\": must be in [0.0, 100.0], got 1000000000.0"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    json doc = json::parse(kExample);
    c.change(doc);
    const std::string text = doc.dump();
    EXPECT_THROWS_WITH(ParseScene(text, "scene.json"), InputError, c.message);
  }
}

// Text that is not JSON names the parser's position; overflowing numbers are rejected too.
TEST(SceneIo, NotJson) {
  EXPECT_THROWS_WITH(ParseScene("{\"format\": ", "scene.json"), InputError,
                     "scene.json: not valid JSON (byte 12)", "line 1, column 12");
  EXPECT_THROWS_WITH(ParseScene("", "empty.json"), InputError, "empty.json: not valid JSON");
  std::string text = kExample;
  text.replace(text.find("0.4"), 3, "4e400");
  EXPECT_THROWS_WITH(ParseScene(text, "scene.json"), InputError, "scene.json: not valid JSON",
                     "overflow", "4e400");
  // An unterminated 1 MB string is quoted in at most ~200 characters.
  const std::string flood =
      R"({"format": "supportbench.scene", "name": ")" + std::string(1 << 20, 'a');
  try {
    ParseScene(flood, "flood.json");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
    ExpectMessageHas(e.what(), {"flood.json: not valid JSON", "characters)"});
  }
}

// NUL bytes: text after one is not ignored, and no string field (ids above all: DOT files and
// C strings cut there) may hold U+0000.
TEST(SceneIo, NulBytesAreRefused) {
  const std::string text = kExample;
  EXPECT_NO_THROW(ParseScene(text, "scene.json"));
  EXPECT_THROWS_WITH(
      ParseScene(text + std::string("\0 garbage", 9), "scene.json"), InputError,
      "scene.json: not valid JSON: a NUL byte at byte " + std::to_string(text.size()));
  json doc = json::parse(text);
  doc["objects"][1]["id"] = std::string("A\0B", 3);
  EXPECT_THROWS_WITH(ParseScene(doc.dump(), "scene.json"), InputError,
                     "scene.json: object index 1: field \"id\": must not contain U+0000 (NUL)",
                     "got \"A\\u0000B\"");
  doc = json::parse(text);
  doc["name"] = std::string("\0", 1);
  EXPECT_THROWS_WITH(ParseScene(doc.dump(), "scene.json"), InputError,
                     "field \"name\": must not contain U+0000");
  const std::string graph = R"({"format": "supportbench.graph", "version": 1, "kind": "hypothesis",
    "strategy": "a10N+UD", "nodes": ["table", "A\u0000"], "edges": []})";
  EXPECT_THROWS_WITH(ParseGraph(graph, "g.json"), InputError, "g.json", "U+0000");
}

// A hypothesis and a ground-truth graph round-trip; edges are written sorted by name.
TEST(GraphIo, RoundTrip) {
  GraphDocument doc;
  doc.kind = "hypothesis";
  doc.strategy = "a10N+UD";
  doc.graph = SupportGraph({"table", "C", "A", "B"});
  doc.graph.AddEdge(0, 3, EdgeKind::kCertain);
  doc.graph.AddEdge(0, 2, EdgeKind::kUnknown);
  doc.graph.AddEdge(2, 1, EdgeKind::kUncertain);
  doc.graph.AddEdge(1, 2, EdgeKind::kCertain);
  const std::string text = GraphToJson(doc);
  const GraphDocument back = ParseGraph(text, "g.json");
  EXPECT_EQ(back.kind, "hypothesis");
  EXPECT_EQ(back.strategy, "a10N+UD");
  EXPECT_EQ(back.gt_mode, "");
  EXPECT_EQ(back.graph, doc.graph);
  EXPECT_EQ(GraphToJson(back), text);

  // File order of edges: (from name, to name); node order as given; no gt_mode.
  const json j = json::parse(text);
  EXPECT_EQ(j["nodes"], json({"table", "C", "A", "B"}));
  EXPECT_FALSE(j.contains("gt_mode"));
  const json expected_edges = json::parse(R"([
    {"from": "A", "to": "C", "kind": "uncertain"},
    {"from": "C", "to": "A", "kind": "certain"},
    {"from": "table", "to": "A", "kind": "unknown"},
    {"from": "table", "to": "B", "kind": "certain"}])");
  EXPECT_EQ(j["edges"], expected_edges);

  // Ground truth carries gt_mode, not strategy.
  GraphDocument gt;
  gt.kind = "ground_truth";
  gt.gt_mode = "direct";
  gt.graph = doc.graph;
  const std::string gt_text = GraphToJson(gt);
  EXPECT_FALSE(json::parse(gt_text).contains("strategy"));
  const GraphDocument gt_back = ParseGraph(gt_text, "gt.json");
  EXPECT_EQ(gt_back.kind, "ground_truth");
  EXPECT_EQ(gt_back.gt_mode, "direct");
  EXPECT_EQ(gt_back.graph, gt.graph);

  // An empty graph is valid.
  GraphDocument empty;
  EXPECT_EQ(ParseGraph(GraphToJson(empty), "e.json").graph, SupportGraph());
}

// Every rejected graph input names file, field and value.
TEST(GraphIo, ValidationErrors) {
  const char* base = R"({"format": "supportbench.graph", "version": 1, "kind": "hypothesis",
    "strategy": "a10N+UD", "nodes": ["table", "A", "B"],
    "edges": [{"from": "table", "to": "A", "kind": "certain"},
              {"from": "A", "to": "B", "kind": "unknown"}]})";
  EXPECT_NO_THROW(ParseGraph(base, "g.json"));
  const std::vector<BadCase> cases = {
      {"not an object", [](json& d) { d = 1; }, {"g.json: ", "JSON object"}},
      {"wrong format",
       [](json& d) { d["format"] = "supportbench.scene"; },
       {"g.json: field \"format\": must be \"supportbench.graph\", got \"supportbench.scene\""}},
      {"version 0", [](json& d) { d["version"] = 0; }, {"field \"version\"", "got 0"}},
      {"missing kind", [](json& d) { d.erase("kind"); }, {"field \"kind\": missing"}},
      {"bad kind",
       [](json& d) { d["kind"] = "guess"; },
       {"g.json: field \"kind\": must be \"hypothesis\" or \"ground_truth\", got \"guess\""}},
      {"strategy number",
       [](json& d) { d["strategy"] = 10; },
       {"field \"strategy\": must be a string, got 10"}},
      {"ground truth without gt_mode",
       [](json& d) { d["kind"] = "ground_truth"; },
       {"g.json: field \"gt_mode\": missing"}},
      {"bad gt_mode",
       [](json& d) {
         d["kind"] = "ground_truth";
         d["gt_mode"] = "physics";
       },
       {"field \"gt_mode\": must be \"direct\", \"reduced\" or \"closure\", got \"physics\""}},
      {"nodes not array",
       [](json& d) { d["nodes"] = "table"; },
       {"field \"nodes\": must be an array of node names, got \"table\""}},
      {"duplicate node",
       [](json& d) {
         d["nodes"] = {"table", "A", "B", "A"};
       },
       {"g.json: field \"nodes[3]\": duplicate node (first at index 1), got \"A\""}},
      {"empty node name",
       [](json& d) { d["nodes"][2] = ""; },
       {"field \"nodes[2]\": must be a non-empty string, got \"\""}},
      {"missing edges", [](json& d) { d.erase("edges"); }, {"field \"edges\": missing"}},
      {"edge not object",
       [](json& d) {
         d["edges"][1] = {"A", "B"};
       },
       {"field \"edges[1]\": must be an object {from, to, kind}, got [\"A\",\"B\"]"}},
      {"unknown node in edge",
       [](json& d) { d["edges"][1]["to"] = "Z"; },
       {"g.json: field \"edges[1].to\": unknown node, got \"Z\""}},
      {"missing edge end",
       [](json& d) { d["edges"][0].erase("from"); },
       {"field \"edges[0].from\": missing"}},
      {"bad edge kind",
       [](json& d) { d["edges"][0]["kind"] = "maybe"; },
       {"field \"edges[0].kind\": must be \"certain\", \"unknown\" or \"uncertain\", got "
        "\"maybe\""}},
      {"self-loop", [](json& d) { d["edges"][1]["to"] = "A"; }, {"field \"edges[1]\": self-loop"}},
      {"duplicate edge",
       [](json& d) {
         d["edges"][1] = {{"from", "table"}, {"to", "A"}, {"kind", "unknown"}};
       },
       {"field \"edges[1]\": duplicate edge"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    json doc = json::parse(base);
    c.change(doc);
    const std::string text = doc.dump();
    EXPECT_THROWS_WITH(ParseGraph(text, "g.json"), InputError, c.message);
  }
  EXPECT_THROWS_WITH(ParseGraph("nodes: []", "g.json"), InputError, "g.json: not valid JSON",
                     "line 1, column 2");
}

}  // namespace
}  // namespace supportbench
