#include "scenes/export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <variant>

#include "core/escape.h"
#include "core/overloaded.h"

namespace supportbench {
namespace {

// A float as short text that parses back to the same float ("25", "0.1").
std::string Float(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", static_cast<float>(value));
  return text;
}
// A double as text that parses back to the same double.
std::string Double(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}
std::string Triple(const Eigen::Vector3d& v, std::string (*format)(double)) {
  return format(v.x()) + " " + format(v.y()) + " " + format(v.z());
}

// The mesh of `object` posed in W.
TriangleMesh WorldMesh(const Object& object) {
  TriangleMesh mesh = TessellateShape(object.shape);
  const Eigen::Isometry3d X_WB = object.X_WB();
  for (Eigen::Vector3d& p : mesh.p_B) p = X_WB * p;
  for (Eigen::Vector3d& n : mesh.n_B) n = X_WB.linear() * n;
  return mesh;  // p_B now holds p_W
}

// ---- URDF ----

// URDF's <geometry> of a primitive (same conventions: full box extents, cylinder along z).
std::string UrdfGeometry(const Shape& shape) {
  return std::visit(
      Overloaded{[](const Box& b) { return "<box size=\"" + Triple(b.size, Double) + "\"/>"; },
                 [](const Cylinder& c) {
                   return "<cylinder radius=\"" + Double(c.radius) + "\" length=\"" +
                          Double(c.height) + "\"/>";
                 },
                 [](const Sphere& s) { return "<sphere radius=\"" + Double(s.radius) + "\"/>"; }},
      shape);
}

// The principal moments of inertia (kg m^2) of the uniform shape of mass m about its centroid.
Eigen::Vector3d UniformInertia(const Shape& shape, double m) {
  return std::visit(
      Overloaded{[m](const Box& b) {
                   const Eigen::Vector3d s2 = b.size.cwiseProduct(b.size);
                   return Eigen::Vector3d(m / 12 * (s2.y() + s2.z()), m / 12 * (s2.x() + s2.z()),
                                          m / 12 * (s2.x() + s2.y()));
                 },
                 [m](const Cylinder& c) {
                   const double r2 = c.radius * c.radius;
                   const double side = m / 12 * (3 * r2 + c.height * c.height);
                   return Eigen::Vector3d(side, side, m / 2 * r2);
                 },
                 [m](const Sphere& s) {
                   return Eigen::Vector3d::Constant(0.4 * m * s.radius * s.radius).eval();
                 }},
      shape);
}

// "xyz=... rpy=..." of a pose (URDF's fixed-axis roll, pitch, yaw: R = Rz(y) Ry(p) Rx(r)).
std::string UrdfOrigin(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(R(2, 0)) < 1 - 1e-12) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: yaw absorbs roll
    roll = 0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return "xyz=\"" + Triple(X.translation(), Double) + "\" rpy=\"" + Double(roll) + " " +
         Double(pitch) + " " + Double(yaw) + "\"";
}

std::string UrdfLink(const Object& o) {
  const std::string id = XmlEscape(o.id);
  const std::string geometry = "<geometry>" + UrdfGeometry(o.shape) + "</geometry>";
  std::string link = "  <link name=\"" + id + "\">\n";
  if (!o.is_static) {
    const Eigen::Vector3d I = UniformInertia(o.shape, o.mass_kg);
    link += "    <inertial>\n      <origin xyz=\"" + Triple(o.p_BoBcm_B, Double) +
            "\" rpy=\"0 0 0\"/>\n      <mass value=\"" + Double(o.mass_kg) +
            "\"/>\n      <inertia ixx=\"" + Double(I.x()) + "\" ixy=\"0\" ixz=\"0\" iyy=\"" +
            Double(I.y()) + "\" iyz=\"0\" izz=\"" + Double(I.z()) + "\"/>\n    </inertial>\n";
  }
  link += "    <visual>" + geometry + "</visual>\n";
  link += "    <collision>" + geometry + "</collision>\n  </link>\n";
  link += "  <joint name=\"world_to_" + id + "\" type=\"" +
          std::string(o.is_static ? "fixed" : "floating") + "\">\n    <parent link=\"world\"/>\n" +
          "    <child link=\"" + id + "\"/>\n    <origin " + UrdfOrigin(o.X_WB()) +
          "/>\n  </joint>\n";
  return link;
}

// ---- glTF ----

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t chunk = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      chunk = chunk << 8 | (k < n ? static_cast<std::uint8_t>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(chunk >> (18 - 6 * k)) & 63] : '=';
    }
  }
  return out;
}

// Appends little-endian floats or uint32s to the buffer (this machine is little-endian, as
// glTF's buffers are).
template <typename T>
void AppendRaw(std::string* buffer, const T* data, std::size_t count) {
  static_assert(sizeof(float) == 4 && sizeof(std::uint32_t) == 4);
  buffer->append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

// Adds one object's mesh (body frame) to the glTF document: buffer views, accessors, mesh.
void AddGltfMesh(const Object& o, nlohmann::json* doc, std::string* buffer) {
  using nlohmann::json;
  const TriangleMesh mesh = TessellateShape(o.shape);
  std::vector<float> positions, normals;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (std::size_t k = 0; k < mesh.p_B.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      positions.push_back(static_cast<float>(mesh.p_B[k][i]));
      normals.push_back(static_cast<float>(mesh.n_B[k][i]));
    }
    lo = lo.cwiseMin(mesh.p_B[k].cast<float>().cast<double>());
    hi = hi.cwiseMax(mesh.p_B[k].cast<float>().cast<double>());
  }
  const std::size_t first_view = (*doc)["bufferViews"].size();
  auto add_view = [&](const std::string& bytes, int target) {
    (*doc)["bufferViews"].push_back({{"buffer", 0},
                                     {"byteOffset", buffer->size()},
                                     {"byteLength", bytes.size()},
                                     {"target", target}});
    *buffer += bytes;
  };
  std::string p_bytes, n_bytes, i_bytes;
  AppendRaw(&p_bytes, positions.data(), positions.size());
  AppendRaw(&n_bytes, normals.data(), normals.size());
  AppendRaw(&i_bytes, mesh.triangles.data(), mesh.triangles.size());
  add_view(p_bytes, 34962);  // ARRAY_BUFFER
  add_view(n_bytes, 34962);
  add_view(i_bytes, 34963);  // ELEMENT_ARRAY_BUFFER
  const std::size_t first_accessor = (*doc)["accessors"].size();
  const std::size_t vertices = mesh.p_B.size();
  (*doc)["accessors"].push_back({{"bufferView", first_view},
                                 {"componentType", 5126},  // FLOAT
                                 {"count", vertices},
                                 {"type", "VEC3"},
                                 {"min", {lo.x(), lo.y(), lo.z()}},
                                 {"max", {hi.x(), hi.y(), hi.z()}}});
  (*doc)["accessors"].push_back({{"bufferView", first_view + 1},
                                 {"componentType", 5126},
                                 {"count", vertices},
                                 {"type", "VEC3"}});
  (*doc)["accessors"].push_back({{"bufferView", first_view + 2},
                                 {"componentType", 5125},  // UNSIGNED_INT
                                 {"count", mesh.triangles.size()},
                                 {"type", "SCALAR"}});
  (*doc)["meshes"].push_back(
      {{"name", o.id},
       {"primitives",
        {{{"attributes", {{"POSITION", first_accessor}, {"NORMAL", first_accessor + 1}}},
          {"indices", first_accessor + 2},
          {"mode", 4}}}}});  // TRIANGLES
}

}  // namespace

std::string MeshPly(const TriangleMesh& mesh, double scale) {
  std::string out = "ply\nformat ascii 1.0\ncomment supportbench primitive model\n";
  out += "element vertex " + std::to_string(mesh.p_B.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "element face " + std::to_string(mesh.triangle_count()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  for (std::size_t k = 0; k < mesh.p_B.size(); ++k) {
    out += Triple(scale * mesh.p_B[k], Float) + " " + Triple(mesh.n_B[k], Float) + "\n";
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 3) {
    out += "3 " + std::to_string(mesh.triangles[t]) + " " + std::to_string(mesh.triangles[t + 1]) +
           " " + std::to_string(mesh.triangles[t + 2]) + "\n";
  }
  return out;
}

std::string ScenePly(const Scene& scene) {
  TriangleMesh all;
  for (const Object& o : scene.objects) {
    const TriangleMesh mesh = WorldMesh(o);
    const auto base = static_cast<std::uint32_t>(all.p_B.size());
    all.p_B.insert(all.p_B.end(), mesh.p_B.begin(), mesh.p_B.end());
    all.n_B.insert(all.n_B.end(), mesh.n_B.begin(), mesh.n_B.end());
    for (const std::uint32_t i : mesh.triangles) all.triangles.push_back(base + i);
  }
  return MeshPly(all, 1.0);
}

std::string SceneObj(const Scene& scene) {
  std::string out = "# supportbench scene \"" + scene.name + "\": metres, world frame, +z up\n";
  std::size_t base = 1;  // OBJ indices count from 1 over the whole file
  for (const Object& o : scene.objects) {
    const TriangleMesh mesh = WorldMesh(o);
    out += "o " + o.id + "\n";
    for (const Eigen::Vector3d& p : mesh.p_B) out += "v " + Triple(p, Double) + "\n";
    for (const Eigen::Vector3d& n : mesh.n_B) out += "vn " + Triple(n, Float) + "\n";
    for (std::size_t t = 0; t < mesh.triangles.size(); t += 3) {
      out += "f";
      for (int k = 0; k < 3; ++k) {
        const std::string i = std::to_string(base + mesh.triangles[t + k]);
        out += " " + i + "//" + i;
      }
      out += "\n";
    }
    base += mesh.p_B.size();
  }
  return out;
}

std::string SceneUrdf(const Scene& scene) {
  const std::string name = scene.name.empty() ? "scene" : scene.name;
  std::string out =
      "<?xml version=\"1.0\"?>\n<!-- supportbench scene: metres, kg, world frame "
      "+z up; dynamic objects on floating joints at their rest poses -->\n";
  out += "<robot name=\"" + XmlEscape(name) + "\">\n  <link name=\"world\"/>\n";
  for (const Object& o : scene.objects) out += UrdfLink(o);
  return out + "</robot>\n";
}

std::string SceneGltf(const Scene& scene) {
  using nlohmann::json;
  json doc = {{"asset", {{"version", "2.0"}, {"generator", "supportbench export"}}},
              {"scene", 0},
              {"bufferViews", json::array()},
              {"accessors", json::array()},
              {"meshes", json::array()}};
  std::string buffer;
  // Root: the world frame W (+z up) seen in glTF's +y-up frame, a -90 degree turn about x.
  json nodes = json::array();
  nodes.push_back({{"name", "world"},
                   {"rotation", {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}},
                   {"children", json::array()}});
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    AddGltfMesh(o, &doc, &buffer);
    const Eigen::Quaterniond& q = o.orientation_WB;
    nodes.push_back({{"name", o.id},
                     {"mesh", i},
                     {"translation", {o.position_WB.x(), o.position_WB.y(), o.position_WB.z()}},
                     {"rotation", {q.x(), q.y(), q.z(), q.w()}}});  // glTF: x, y, z, w
    nodes[0]["children"].push_back(i + 1);
  }
  doc["nodes"] = nodes;
  doc["scenes"] = {{{"name", scene.name}, {"nodes", {0}}}};
  doc["buffers"] = {{{"byteLength", buffer.size()},
                     {"uri", "data:application/octet-stream;base64," + Base64(buffer)}}};
  return doc.dump(1) + "\n";
}

std::string SceneExportText(const Scene& scene, const std::string& format) {
  if (format == "ply") return ScenePly(scene);
  if (format == "obj") return SceneObj(scene);
  if (format == "urdf") return SceneUrdf(scene);
  if (format == "gltf") return SceneGltf(scene);
  throw std::invalid_argument("scene export format must be ply, obj, urdf or gltf, got \"" +
                              format + "\"");
}

}  // namespace supportbench
