// Triangle meshes of the primitive shapes, in the body frame (metres): the one tessellation
// that the renderer draws (sim/render/renderer.h) and the exporters write (scenes/export.h,
// sim/render/bop_export.h), so an exported model is exactly the rendered surface.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace supportbench {

// Tessellation of round shapes: segments around the axis and sphere latitude rings.
inline constexpr int kRoundSegments = 64;
inline constexpr int kSphereRings = 32;

// An indexed triangle mesh in the body frame B: one normal per vertex, triangles
// counter-clockwise seen from outside. Flat faces (box faces, cylinder caps) have vertices
// of their own, so normals are exact per face; seams and poles repeat vertices.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> p_B;      // vertex positions, m
  std::vector<Eigen::Vector3d> n_B;      // unit vertex normals
  std::vector<std::uint32_t> triangles;  // 3 vertex indices per triangle
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

// The mesh of a shape centred on its body origin (core/geometry.h conventions: box full
// extents, cylinder axis along z). Round shapes are inscribed polygons: their volume is a
// little less than ShapeVolume (-0.16 % for a cylinder at 64 segments).
TriangleMesh TessellateShape(const Shape& shape);

// Enclosed volume (m^3) by the divergence theorem; exact for any closed, outward mesh.
double MeshVolume(const TriangleMesh& mesh);

}  // namespace supportbench
