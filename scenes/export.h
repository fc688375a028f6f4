// Scenes as meshes for other tools (docs/export.md): PLY and OBJ (every object's mesh posed
// in the world frame W, metres), URDF (one link per object with its primitive, mass and
// inertia, joined to a `world` link) and glTF 2.0 (one node per object with its pose, meshes
// in the body frame, under a root node that turns the scene's +z up into glTF's +y up).
// Meshes are the renderer's tessellation (scenes/mesh.h). Every writer returns the file's
// text, for WriteFileAtomic.
#pragma once

#include <string>

#include "core/geometry.h"
#include "scenes/mesh.h"

namespace supportbench {

// ASCII PLY of one mesh with vertex normals, positions multiplied by `scale` (1000: mm, as
// BOP's models): "element vertex" x y z nx ny nz (float), "element face" vertex_indices.
std::string MeshPly(const TriangleMesh& mesh, double scale);

// The scene's formats accepted by SceneExportText.
inline constexpr const char* kSceneExportFormats[] = {"ply", "obj", "urdf", "gltf"};

// Every object (the static ones, such as the table, included) in W, metres.
std::string ScenePly(const Scene& scene);
// One `o ID` group per object, positions and normals in W, metres.
std::string SceneObj(const Scene& scene);
// A robot named after the scene: link `world`; per object a link named by its id (visual and
// collision: its primitive; inertial: mass, centre of mass and inertia about it) joined to
// `world` by a joint `world_to_ID` at its pose: fixed for static objects, floating for
// dynamic ones.
std::string SceneUrdf(const Scene& scene);
// glTF 2.0 with the buffer embedded (base64 data URI).
std::string SceneGltf(const Scene& scene);

// The text of `format` (one of kSceneExportFormats); std::invalid_argument for another.
std::string SceneExportText(const Scene& scene, const std::string& format);

}  // namespace supportbench
