// The scene file format v1 (docs: scenes/FORMAT.md) and the graph file format:
// readers with validation that names file, object, field and value; writers that
// sort keys and round-trip every double exactly; atomic file output.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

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
// A list of ids or values for an error message: at most `max_items` of them, each an Excerpt
// of `max_chars`, joined by `separator`, then " and N more" ("a, b and 1990 more").
std::string ExcerptList(const std::vector<std::string>& items, std::size_t max_items = 10,
                        std::size_t max_chars = 200, const std::string& separator = ", ");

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

// ---- Files (scenes/file_io.cc) ----
//
// Inputs: only regular files are read (a symlink to one is followed); a FIFO, device, socket
// or folder is an InputError naming the path, found before the file is opened, so nothing
// blocks or reads forever. A file larger than the cap is refused before it is read.
// Outputs: a file is written atomically and only over a regular file or an absent path
// (CheckOutputPath); a folder this program may replace or delete carries kOwnedFolderMarker.

// The most an input file may hold (JSON; PNG and PCD files are bounded by their headers too).
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{256} << 20;  // 256 MiB

// Reads a whole regular file of at most max_bytes; throws InputError naming the path.
std::string ReadBinaryFile(const std::string& path, std::uintmax_t max_bytes = kMaxInputFileBytes);
// The first max_bytes of a regular file (fewer if it is shorter), with ReadBinaryFile's checks.
std::string ReadFileHead(const std::string& path, std::size_t max_bytes);
// ReadBinaryFile with kMaxInputFileBytes, refusing a NUL byte anywhere (CheckNoNul).
std::string ReadTextFile(const std::string& path);
// InputError "<source>: [field "<field>": ]contains a NUL byte at byte N" if `text` has one.
void CheckNoNul(const std::string& text, const std::string& source, const std::string& field = "");

// Whether an input path exists (following symlinks): false if absent; InputError naming the
// path for anything that cannot be told (a symlink loop, no permission), which
// std::filesystem::exists would throw as a bare filesystem_error.
bool InputExists(const std::string& path);
// Whether an input path is a folder (following symlinks), with InputExists's errors.
bool InputIsFolder(const std::string& path);

// OutputError unless `path` is absent or a regular file (checked with symlink_status: a
// symlink, device, FIFO, socket or folder is refused and left as it is). The message starts
// "<flag> <path>" when `flag` is given, else "<path>". A path the user named (`flag` given)
// that is absent must be in a folder that exists: only what is named is ever created.
void CheckOutputPath(const std::string& path, const std::string& flag = "");
// OutputError unless `path` is absent or a folder (or a symlink to one); with `flag`, an
// absent path's parent folder must exist, as for CheckOutputPath.
void CheckOutputFolder(const std::string& path, const std::string& flag = "");
// CheckOutputFolder, then creates the folder (and, without `flag`, its parents); OutputError
// naming the flag and path and the reason if it cannot (a file in the way, no permission, a
// symlink loop).
void CreateOutputFolder(const std::string& path, const std::string& flag = "");
// Writes `content` to `path` atomically: temp file beside it, fsync, rename. Creates
// missing parent folders. Refuses (OutputError) a target that is not a regular file or
// absent, before writing and in the rename itself (renameat2 RENAME_EXCHANGE: a special file
// that appears meanwhile is swapped back untouched). Throws OutputError naming the path
// and the reason on failure; no temporary file is left behind. Temporaries of `path` that a
// process of this machine left when it was killed mid-write are removed first
// (RemoveDeadTemporaries).
void WriteFileAtomic(const std::string& path, const std::string& content);
// The private temporary name for `path`: path.tmp.<host>.<pid>. The host name keeps two
// processes with the same pid on different machines (Slurm nodes sharing a folder) apart.
std::string TemporaryPathFor(const std::string& path);
// Removes the temporaries of `path` (files or folders named path.tmp.<this host>.<pid>) whose
// process no longer runs on this machine. A file is removed if regular; a folder only if it is
// a real folder holding kOwnedFolderMarker, or empty. Other machines' temporaries (a folder
// shared between Slurm nodes) and live processes' stay.
void RemoveDeadTemporaries(const std::string& path);

// The file that marks a folder as created by this program (the default set, its temporaries):
// only such a folder is ever renamed over or removed as a whole.
inline constexpr const char* kOwnedFolderMarker = ".supportbench-folder";
// Writes the marker into `dir` (which must exist); `what` says what the folder is.
void MarkFolderOwned(const std::string& dir, const std::string& what);
// True if `dir` is a real folder (not a symlink) holding the marker as a regular file.
bool IsOwnedFolder(const std::string& dir);

}  // namespace supportbench
