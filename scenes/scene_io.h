// The scene file format v1 (docs: scenes/FORMAT.md) and the graph file format:
// readers with validation that names file, object, field and value; writers that
// sort keys and round-trip every double exactly; atomic file output.
#pragma once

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
// Writes `content` to `path` atomically: temp file beside it, fsync, rename. Creates
// missing parent folders. Throws std::runtime_error naming the path on failure.
void WriteFileAtomic(const std::string& path, const std::string& content);

}  // namespace supportbench
