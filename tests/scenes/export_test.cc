// Scene exports: each format's structure, poses and units, read back with the parsers at
// hand (nlohmann for glTF, plain text for PLY, OBJ and URDF). Other tools load them in
// tests/tools/export_cli_test.py.
#include "scenes/export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scenes/scene_io.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

// A table, a rotated box and a cylinder.
Scene ThreeObjects() {
  Scene scene;
  scene.name = "three";
  Object table;
  table.id = "table";
  table.shape = Box{{1.0, 0.8, 0.1}};
  table.position_WB = {0, 0, -0.05};
  table.is_static = true;
  Object box;
  box.id = "b&1";  // escaped in XML
  box.shape = Box{{0.1, 0.2, 0.3}};
  box.position_WB = {0.1, -0.2, 0.15};
  box.orientation_WB =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  box.mass_kg = 2;
  Object cyl;
  cyl.id = "c";
  cyl.shape = Cylinder{0.04, 0.1};
  cyl.position_WB = {-0.2, 0.1, 0.05};
  cyl.mass_kg = 0.5;
  scene.objects = {table, box, cyl};
  return scene;
}

TEST(SceneExport, PlyHoldsEveryObjectInTheWorldFrame) {
  const Scene scene = ThreeObjects();
  std::size_t vertices = 0, triangles = 0;
  for (const Object& o : scene.objects) {
    const TriangleMesh m = TessellateShape(o.shape);
    vertices += m.p_B.size();
    triangles += m.triangle_count();
  }
  const std::string ply = ScenePly(scene);
  EXPECT_NE(ply.find("format ascii 1.0\n"), std::string::npos);
  EXPECT_NE(ply.find("element vertex " + std::to_string(vertices) + "\n"), std::string::npos);
  EXPECT_NE(ply.find("element face " + std::to_string(triangles) + "\n"), std::string::npos);
  // The first vertex is the table's first corner, in W.
  const std::string body = ply.substr(ply.find("end_header\n") + 11);
  std::istringstream first(body.substr(0, body.find('\n')));
  Eigen::Vector3d p;
  first >> p.x() >> p.y() >> p.z();
  EXPECT_TRUE(
      p.isApprox(scene.objects[0].X_WB() * TessellateShape(scene.objects[0].shape).p_B[0], 1e-6));
}

TEST(SceneExport, MeshPlyScalesToMillimetres) {
  const std::string ply = MeshPly(TessellateShape(Box{{0.05, 0.05, 0.05}}), 1000.0);
  const std::string body = ply.substr(ply.find("end_header\n") + 11);
  EXPECT_EQ(body.substr(0, body.find('\n')), "-25 -25 -25 -1 0 0");
}

TEST(SceneExport, ObjNamesEachObject) {
  const std::string obj = SceneObj(ThreeObjects());
  EXPECT_NE(obj.find("\no table\n"), std::string::npos);
  EXPECT_NE(obj.find("\no b&1\n"), std::string::npos);
  EXPECT_NE(obj.find("\no c\n"), std::string::npos);
}

TEST(SceneExport, UrdfJointsHoldThePoses) {
  const Scene scene = ThreeObjects();
  const std::string urdf = SceneUrdf(scene);
  EXPECT_NE(urdf.find("<link name=\"b&amp;1\">"), std::string::npos);
  EXPECT_NE(urdf.find("<joint name=\"world_to_table\" type=\"fixed\">"), std::string::npos);
  EXPECT_NE(urdf.find("<joint name=\"world_to_c\" type=\"floating\">"), std::string::npos);
  EXPECT_NE(urdf.find("<cylinder radius=\"0.040000000000000001\" length=\"0.10000000000000001\"/>"),
            std::string::npos);
  // The box's rpy gives back its rotation: R = Rz(yaw) Ry(pitch) Rx(roll).
  const std::string key = "<joint name=\"world_to_b&amp;1\"";
  const std::string joint = urdf.substr(urdf.find(key));
  const std::string rpy_text = joint.substr(joint.find("rpy=\"") + 5);
  std::istringstream rpy(rpy_text.substr(0, rpy_text.find('"')));
  double roll, pitch, yaw;
  rpy >> roll >> pitch >> yaw;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_TRUE(R.isApprox(scene.objects[1].orientation_WB.toRotationMatrix(), 1e-12));
}

TEST(SceneExport, GltfNodesAndBuffers) {
  const Scene scene = ThreeObjects();
  const nlohmann::json doc = nlohmann::json::parse(SceneGltf(scene));
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  ASSERT_EQ(doc["nodes"].size(), 4u);
  EXPECT_EQ(doc["nodes"][0]["children"], nlohmann::json({1, 2, 3}));
  const nlohmann::json& c = doc["nodes"][3];
  EXPECT_EQ(c["name"], "c");
  EXPECT_EQ(c["translation"], nlohmann::json({-0.2, 0.1, 0.05}));
  // The buffer's declared length matches the base64 payload's.
  const std::string uri = doc["buffers"][0]["uri"];
  const std::string payload = uri.substr(uri.find(',') + 1);
  const std::size_t pad = std::count(payload.begin(), payload.end(), '=');
  EXPECT_EQ(doc["buffers"][0]["byteLength"].get<std::size_t>(), payload.size() / 4 * 3 - pad);
  // Accessors count the tessellation's vertices and indices.
  const TriangleMesh m = TessellateShape(scene.objects[2].shape);
  const int first = doc["meshes"][2]["primitives"][0]["attributes"]["POSITION"];
  EXPECT_EQ(doc["accessors"][first]["count"].get<std::size_t>(), m.p_B.size());
  EXPECT_EQ(doc["accessors"][first + 2]["count"].get<std::size_t>(), m.triangles.size());
}

TEST(SceneExport, UnknownFormatIsRefused) {
  EXPECT_THROWS_WITH(SceneExportText(ThreeObjects(), "stl"), std::invalid_argument, "stl",
                     "ply, obj, urdf or gltf");
}

}  // namespace
}  // namespace supportbench
