// The last step of WriteFileAtomic (scenes/scene_io.h), declared for its test.
#pragma once

#include <string>

namespace supportbench {

// Renames the file `tmp` over `path` if `path` is absent or a regular file, atomically: a
// device, FIFO, socket, symlink or folder that appears at `path` at any moment is never
// replaced (it is swapped back and refused with OutputError, and `tmp` is still there).
void MoveOverRegularOrAbsent(const std::string& tmp, const std::string& path);

}  // namespace supportbench
