#include "scenes/mesh.h"

#include <cmath>
#include <variant>

#include "core/overloaded.h"

namespace supportbench {
namespace {

// Box: six faces of four vertices with the face normal.
void AppendBox(const Box& box, TriangleMesh* mesh) {
  const Eigen::Vector3d h = 0.5 * box.size;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const auto first = static_cast<std::uint32_t>(mesh->p_B.size());
      const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        p[a1] = c[0] * h[a1];
        p[a2] = c[1] * h[a2];
        mesh->p_B.push_back(p);
        mesh->n_B.push_back(n);
      }
      // Counter-clockwise seen from outside.
      const std::uint32_t q[2][3] = {{0, 1, 2}, {0, 2, 3}};
      for (const auto& t : q) {
        mesh->triangles.insert(
            mesh->triangles.end(),
            {first + t[0], first + (sign > 0 ? t[1] : t[2]), first + (sign > 0 ? t[2] : t[1])});
      }
    }
  }
}

// Cylinder: smooth side of kRoundSegments quads, two flat fan caps.
void AppendCylinder(const Cylinder& cyl, TriangleMesh* mesh) {
  const int S = kRoundSegments;
  const double hz = 0.5 * cyl.height;
  auto add = [mesh](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    mesh->p_B.push_back(p);
    mesh->n_B.push_back(n);
  };
  auto tri = [mesh](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh->triangles.insert(mesh->triangles.end(), {a, b, c});
  };
  const auto side = static_cast<std::uint32_t>(mesh->p_B.size());
  for (int s = 0; s <= S; ++s) {
    const double phi = 2 * M_PI * s / S;
    const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0);
    add(Eigen::Vector3d(cyl.radius * n.x(), cyl.radius * n.y(), -hz), n);
    add(Eigen::Vector3d(cyl.radius * n.x(), cyl.radius * n.y(), hz), n);
  }
  for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(S); ++s) {
    const std::uint32_t b0 = side + 2 * s, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    tri(b0, b1, t1);
    tri(b0, t1, t0);
  }
  for (int sign = -1; sign <= 1; sign += 2) {
    const Eigen::Vector3d n(0, 0, sign);
    const auto centre = static_cast<std::uint32_t>(mesh->p_B.size());
    add(Eigen::Vector3d(0, 0, sign * hz), n);
    for (int s = 0; s <= S; ++s) {
      const double phi = 2 * M_PI * s / S;
      add(Eigen::Vector3d(cyl.radius * std::cos(phi), cyl.radius * std::sin(phi), sign * hz), n);
    }
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(S); ++s) {
      if (sign > 0) {
        tri(centre, centre + 1 + s, centre + 2 + s);
      } else {
        tri(centre, centre + 2 + s, centre + 1 + s);
      }
    }
  }
}

// Sphere: kSphereRings latitude rings by kRoundSegments longitudes, smooth normals.
void AppendSphere(const Sphere& sphere, TriangleMesh* mesh) {
  const int S = kRoundSegments, R = kSphereRings;
  const auto base = static_cast<std::uint32_t>(mesh->p_B.size());
  for (int r = 0; r <= R; ++r) {
    const double theta = M_PI * r / R;
    for (int s = 0; s <= S; ++s) {
      const double phi = 2 * M_PI * s / S;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      mesh->p_B.push_back(sphere.radius * n);
      mesh->n_B.push_back(n);
    }
  }
  for (int r = 0; r < R; ++r) {
    for (int s = 0; s < S; ++s) {
      const std::uint32_t a = base + r * (S + 1) + s, b = a + 1, c = a + (S + 1), d = c + 1;
      if (r > 0) mesh->triangles.insert(mesh->triangles.end(), {a, c, b});
      if (r < R - 1) mesh->triangles.insert(mesh->triangles.end(), {b, c, d});
    }
  }
}

}  // namespace

TriangleMesh TessellateShape(const Shape& shape) {
  TriangleMesh mesh;
  std::visit(Overloaded{[&](const Box& box) { AppendBox(box, &mesh); },
                        [&](const Cylinder& cyl) { AppendCylinder(cyl, &mesh); },
                        [&](const Sphere& sphere) { AppendSphere(sphere, &mesh); }},
             shape);
  return mesh;
}

double MeshVolume(const TriangleMesh& mesh) {
  // Sum of signed tetrahedra (origin, a, b, c): a . (b x c) / 6.
  double six_volume = 0;
  for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
    const Eigen::Vector3d& a = mesh.p_B[mesh.triangles[t]];
    const Eigen::Vector3d& b = mesh.p_B[mesh.triangles[t + 1]];
    const Eigen::Vector3d& c = mesh.p_B[mesh.triangles[t + 2]];
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6;
}

}  // namespace supportbench
