// The scene file format v1 (docs: scenes/FORMAT.md) and the graph file format:
// readers with validation that names file, object, field and value; writers that
// sort keys and round-trip every double exactly; atomic file output.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/geometry.h"
#include "core/graph.h"

namespace supportbench {

// Bad input: the message names the file, the object (id or index), the field and the value.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output path that cannot be written (a file in the way, no permission, no space): the
// user's to fix like bad input, so the command line treats it as InputError (exit 2).
class OutputError : public InputError {
 public:
  using InputError::InputError;
};

// Sane bounds of scene values (scenes/FORMAT.md, "Bounds"). Outside them the contact
// geometry, the support polygons and Bullet overflow or lose all precision, so readers
// reject the value (InputError naming file, object, field and value) instead of computing.
inline constexpr double kMinLength_m = 1e-4;      // box extents, radii, heights
inline constexpr double kMaxLength_m = 1e3;       // same; also |center_of_mass| components
inline constexpr double kMaxCoordinate_m = 1e4;   // |position| components
inline constexpr double kMinGravity_mps2 = 1e-3;  // norm of gravity
inline constexpr double kMaxGravity_mps2 = 1e3;
inline constexpr double kMinQuaternionNorm = 1e-3;  // norm of orientation_wxyz before normalizing
inline constexpr double kMaxQuaternionNorm = 1e3;
inline constexpr double kMinMass_kg = 1e-10;  // covers the default mass of every allowed shape
inline constexpr double kMaxMass_kg = 1e13;
inline constexpr double kMaxFriction = 100;
inline constexpr std::size_t kMaxObjects = 1000000;

// At most `max_chars` of `text` for an error message; a longer text is cut and says how long
// it was, so a 10 MB token never floods stderr.
std::string Excerpt(const std::string& text, std::size_t max_chars = 200);

// Parses scene JSON text; `source` (a file name) prefixes every error message.
Scene ParseScene(const std::string& json_text, const std::string& source);
// Reads and validates a scene file. Throws InputError.
Scene ReadSceneFile(const std::string& path);
// Scene JSON with sorted keys, 2-space indent, doubles that parse back bit-identically.
std::string SceneToJson(const Scene& scene);
// Writes atomically (temporary file in the same folder, then rename).
void WriteSceneFile(const Scene& scene, const std::string& path);

// A graph file: {"format": "supportbench.graph", "version": 1, "kind": ..., "strategy": ...,
// "nodes": [...], "edges": [{"from", "to", "kind"}]} with edges sorted by (from, to).
struct GraphDocument {
  SupportGraph graph;
  std::string kind = "hypothesis";  // "hypothesis" or "ground_truth"
  std::string strategy;             // for hypotheses, e.g. "a10N+UD"
  std::string gt_mode;              // for ground truth: "direct", "reduced", "closure"
};
std::string GraphToJson(const GraphDocument& doc);
GraphDocument ParseGraph(const std::string& json_text, const std::string& source);
GraphDocument ReadGraphFile(const std::string& path);

// Reads a whole file; throws InputError naming the path if it cannot be read.
std::string ReadTextFile(const std::string& path);
// Creates a folder and its parents; OutputError naming the path and the reason if it cannot
// (a file in the way, no permission, a symlink loop).
void CreateOutputFolder(const std::string& path);
// Writes `content` to `path` atomically: temp file beside it, fsync, rename. Creates
// missing parent folders. Throws OutputError naming the path and the reason on failure;
// no temporary file is left behind. Temporaries of `path` that a process of this machine
// left when it was killed mid-write (its pid no longer runs) are removed first.
void WriteFileAtomic(const std::string& path, const std::string& content);
// The private temporary name for `path`: path.tmp.<host>.<pid>. The host name keeps two
// processes with the same pid on different machines (Slurm nodes sharing a folder) apart.
std::string TemporaryPathFor(const std::string& path);

}  // namespace supportbench
