// Whole-file reads with a size cap (regular files only), atomic writes (temp file beside the
// target, fsync, rename) that never replace anything but a regular file, folders marked as this
// program's, and the cleanup of the temporaries that killed processes left.
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "scenes/file_io_internal.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

// "<what> <path>: <strerror(errno)>".
std::string ErrnoMessage(const std::string& what, const std::string& path, int err) {
  return what + " " + path + ": " + std::strerror(err);
}

// "--flag path" when the command line knows the flag, else the path alone.
std::string Named(const std::string& flag, const std::string& path) {
  return flag.empty() ? path : flag + " " + path;
}

// Writes all bytes to a file descriptor, retrying short writes and EINTR.
bool WriteAll(int fd, const std::string& content) {
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  return true;
}

// What a non-regular stat() mode is, for messages ("a FIFO").
std::string ModeName(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symlink";
  return "not a regular file";
}

// Reads at most max_bytes from an open regular file; InputError if it holds more (it grew
// after fstat) or a read fails.
std::string ReadCapped(int fd, const std::string& path, std::uintmax_t max_bytes,
                       std::uintmax_t expected) {
  std::string data;
  data.reserve(static_cast<std::size_t>(expected));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(ErrnoMessage("cannot read", path, errno));
    }
    if (n == 0) return data;
    if (data.size() + static_cast<std::size_t>(n) > max_bytes) {
      throw InputError("cannot read " + path + ": larger than the " + std::to_string(max_bytes) +
                       " bytes this input may have");
    }
    data.append(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace

// The first max_chars characters, then "... (N characters)".
std::string Excerpt(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars) + "... (" + std::to_string(text.size()) + " characters)";
}

// "a, b, c and 7 more": at most max_items items, each cut to max_chars.
std::string ExcerptList(const std::vector<std::string>& items, std::size_t max_items,
                        std::size_t max_chars, const std::string& separator) {
  std::string out;
  const std::size_t shown = std::min(items.size(), max_items);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out += separator;
    out += Excerpt(items[i], max_chars);
  }
  if (items.size() > shown) out += " and " + std::to_string(items.size() - shown) + " more";
  return out;
}

namespace {

// Opens a regular file for reading: stat() first, so that a FIFO or device is refused before
// it is opened (opening a FIFO without a writer blocks); then opens without blocking and checks
// the opened file again. Returns the fd, with its size in *size_bytes; throws InputError.
int OpenRegularFile(const std::string& path, std::uintmax_t* size_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(ErrnoMessage("cannot open", path, errno));
  if (S_ISDIR(st.st_mode)) throw InputError("cannot read " + path + ": is a directory");
  if (!S_ISREG(st.st_mode)) {
    throw InputError("cannot read " + path + ": is " + ModeName(st.st_mode) +
                     ", and only regular files are read");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw InputError(ErrnoMessage("cannot open", path, errno));
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError("cannot read " + path + ": changed into " + ModeName(st.st_mode) +
                     " while opened, and only regular files are read");
  }
  *size_bytes = static_cast<std::uintmax_t>(st.st_size);
  return fd;
}

}  // namespace

std::string ReadBinaryFile(const std::string& path, std::uintmax_t max_bytes) {
  std::uintmax_t size = 0;
  const int fd = OpenRegularFile(path, &size);
  try {
    if (size > max_bytes) {
      throw InputError("cannot read " + path + ": " + std::to_string(size) +
                       " bytes, more than the " + std::to_string(max_bytes) +
                       " bytes this input may have");
    }
    std::string data = ReadCapped(fd, path, max_bytes, size);
    ::close(fd);
    return data;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

std::string ReadFileHead(const std::string& path, std::size_t max_bytes) {
  std::uintmax_t size = 0;
  const int fd = OpenRegularFile(path, &size);
  std::string head(max_bytes, '\0');
  std::size_t got = 0;
  while (got < max_bytes) {
    const ssize_t n = ::read(fd, &head[got], max_bytes - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw InputError(ErrnoMessage("cannot read", path, err));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  head.resize(got);
  return head;
}

// A capped binary read that also refuses NUL bytes: text formats never hold one, and JSON
// parsers stop at it (a valid scene followed by "\0 garbage" would be accepted).
std::string ReadTextFile(const std::string& path) {
  std::string text = ReadBinaryFile(path, kMaxInputFileBytes);
  CheckNoNul(text, path);
  return text;
}

void CheckNoNul(const std::string& text, const std::string& source, const std::string& field) {
  const std::size_t at = text.find('\0');
  if (at == std::string::npos) return;
  std::string msg = source + ": ";
  if (!field.empty()) msg += "field \"" + field + "\": ";
  msg += "contains a NUL byte at byte " + std::to_string(at);
  throw InputError(msg);
}

namespace {

// The type of an input path (followed), file_type::not_found if absent; InputError otherwise.
fs::file_type InputType(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return st.type();
  if (ec) throw InputError("cannot read " + path + ": " + ec.message());
  return st.type();
}

}  // namespace

bool InputExists(const std::string& path) { return InputType(path) != fs::file_type::not_found; }

bool InputIsFolder(const std::string& path) { return InputType(path) == fs::file_type::directory; }

namespace {

// A path the user named (a flag is given) goes into a folder that exists: the program creates
// the file or folder named, never the folders above it, so a mistyped parent is an error and
// not a stray tree. A permission error is left for the write to report.
void CheckNamedParent(const std::string& path, const std::string& flag) {
  if (flag.empty()) return;
  fs::path p(path);
  if (!p.has_filename()) p = p.parent_path();  // "out/" names the folder out
  const fs::path parent = p.parent_path();
  if (parent.empty()) return;  // the current folder
  std::error_code ec;
  const fs::file_type type = fs::status(parent, ec).type();
  if (type == fs::file_type::directory || (ec && type != fs::file_type::not_found)) return;
  throw OutputError(Named(flag, path) + ": the folder " + parent.string() +
                    (type == fs::file_type::not_found ? " does not exist" : " is not a folder") +
                    " (only the file or folder named is created, never the folders above it)");
}

}  // namespace

void CheckOutputPath(const std::string& path, const std::string& flag) {
  // "-" names standard output in many tools; here it would become a file named "-".
  if (path == "-") {
    throw OutputError(Named(flag, path) +
                      ": standard output is not an output file here; give a file path");
  }
  // symlink_status: a symlink is refused as such, not judged by what it points at.
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (st.type() == fs::file_type::not_found) CheckNamedParent(path, flag);
  if (st.type() == fs::file_type::not_found || st.type() == fs::file_type::regular) return;
  if (ec) return;  // unknown (no permission on a parent): the write reports the real error
  std::string kind;
  switch (st.type()) {
    case fs::file_type::directory:
      kind = "a directory";
      break;
    case fs::file_type::symlink:
      kind = "a symlink";
      break;
    case fs::file_type::block:
      kind = "a block device";
      break;
    case fs::file_type::character:
      kind = "a character device";
      break;
    case fs::file_type::fifo:
      kind = "a FIFO";
      break;
    case fs::file_type::socket:
      kind = "a socket";
      break;
    default:
      kind = "not a regular file";
      break;
  }
  throw OutputError(Named(flag, path) + ": is " + kind +
                    "; an output file is written only over a regular file or a new path, so " +
                    "it is left as it is");
}

void CheckOutputFolder(const std::string& path, const std::string& flag) {
  // A folder, or a symlink to one (what is written goes inside it and replaces nothing).
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) CheckNamedParent(path, flag);
  if (st.type() == fs::file_type::not_found || st.type() == fs::file_type::directory) return;
  if (ec) {
    throw OutputError("cannot use " + Named(flag, path) + " as an output folder: " + ec.message());
  }
  throw OutputError(Named(flag, path) +
                    ": exists and is not a folder; an output folder must be a folder or a new "
                    "path, so it is left as it is");
}

void CreateOutputFolder(const std::string& path, const std::string& flag) {
  CheckOutputFolder(path, flag);
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw OutputError("cannot create folder " + Named(flag, path) + ": " + ec.message());
}

namespace {

// This machine's name as one dot-free path field.
std::string HostField() {
  char host[256] = {0};
  if (::gethostname(host, sizeof(host) - 1) != 0 || host[0] == '\0') std::strcpy(host, "host");
  for (char* c = host; *c; ++c) {
    if (*c == '/' || *c == '.') *c = '_';  // one path component, one dot-free field
  }
  return host;
}

// Removes one dead temporary: a regular file; or a real folder (not a symlink) that holds
// this program's marker or nothing at all (killed between creating and marking it). Anything
// else with the name is left alone: this program did not create it.
void RemoveTemporary(const fs::path& p) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (st.type() == fs::file_type::regular) {
    fs::remove(p, ec);
  } else if (st.type() == fs::file_type::directory) {
    if (IsOwnedFolder(p.string())) {
      fs::remove_all(p, ec);
    } else if (fs::is_empty(p, ec)) {
      fs::remove(p, ec);
    }
  }
}

}  // namespace

std::string TemporaryPathFor(const std::string& path) {
  return path + ".tmp." + HostField() + "." + std::to_string(::getpid());
}

// Entries named <path>.tmp.<this host>.<pid> with a pid that no longer runs here.
void RemoveDeadTemporaries(const std::string& path) {
  const fs::path own = fs::path(TemporaryPathFor(path));
  const std::string own_name = own.filename().string();
  const std::string prefix = own_name.substr(0, own_name.rfind('.') + 1);  // <name>.tmp.<host>.
  const fs::path dir = own.has_parent_path() ? own.parent_path() : fs::path(".");
  std::error_code ec;
  std::vector<fs::path> dead;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.size() > 9 ||
        pid_text.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) dead.push_back(entry.path());
  }
  for (const fs::path& p : dead) RemoveTemporary(p);
}

void MarkFolderOwned(const std::string& dir, const std::string& what) {
  WriteFileAtomic(
      dir + "/" + kOwnedFolderMarker,
      "This folder (" + what + ") was created by supportbench, which may replace or delete it.\n");
}

bool IsOwnedFolder(const std::string& dir) {
  std::error_code ec;
  if (fs::symlink_status(dir, ec).type() != fs::file_type::directory) return false;
  return fs::symlink_status(dir + "/" + kOwnedFolderMarker, ec).type() == fs::file_type::regular;
}

namespace {

// Opens the private temporary for writing: created if absent, never through a symlink, never
// blocking on a FIFO, and only a regular file. Returns the fd or throws OutputError.
int OpenTemporary(const std::string& tmp, const std::string& path) {
  const int fd =
      ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0666);
  if (fd < 0) throw OutputError(ErrnoMessage("cannot create temporary file for", path, errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw OutputError("cannot create temporary file for " + path + ": " + tmp + " is " +
                      ModeName(st.st_mode));
  }
  return fd;
}

}  // namespace

// RENAME_EXCHANGE swaps the names atomically and what came back to `tmp` is inspected; anything
// but a regular file is swapped back. An absent target is taken with RENAME_NOREPLACE, so one
// created meanwhile is judged by the exchange again. Without renameat2's flags (EINVAL):
// check, then rename.
void MoveOverRegularOrAbsent(const std::string& tmp, const std::string& path) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, path.c_str(), RENAME_EXCHANGE) == 0) {
      struct stat st {};
      if (::lstat(tmp.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
        ::unlink(tmp.c_str());  // the old regular file, now under the temporary's name
        return;
      }
      // Something else appeared at the target: put it back, and refuse as CheckOutputPath does.
      ::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, path.c_str(), RENAME_EXCHANGE);
      CheckOutputPath(path);
      throw OutputError("cannot replace " + path + ": it is " + ModeName(st.st_mode));
    }
    if (errno == ENOENT) {
      if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) == 0) return;
      if (errno == EEXIST) continue;  // created meanwhile: judge it by the exchange
    }
    if (errno != EINVAL && errno != ENOSYS)
      throw OutputError(ErrnoMessage("cannot replace", path, errno));
    break;  // the file system has no renameat2 flags
  }
  CheckOutputPath(path);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    throw OutputError(ErrnoMessage("cannot replace", path, errno));
  }
}

// Refuses a special file at the target, creates the parent folder, writes
// TemporaryPathFor(path), fsyncs, checks the target again and renames over it.
void WriteFileAtomic(const std::string& path, const std::string& content) {
  CheckOutputPath(path);
  const fs::path target(path);
  if (target.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec) {
      throw OutputError("cannot create folder " + target.parent_path().string() + " for " + path +
                        ": " + ec.message());
    }
  }

  // A run killed while writing this file left its temporary: remove it now. Then write and
  // flush our own; on any failure remove it.
  const std::string tmp = TemporaryPathFor(path);
  RemoveDeadTemporaries(path);
  const int fd = OpenTemporary(tmp, path);
  const bool written = WriteAll(fd, content) && ::fsync(fd) == 0;
  const int write_errno = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    const int err = written ? errno : write_errno;
    ::unlink(tmp.c_str());
    throw OutputError(ErrnoMessage("cannot write", path, err));
  }

  // Replace the target in one step, if it is still a regular file or absent.
  try {
    MoveOverRegularOrAbsent(tmp, path);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }

  // Persist the rename itself (best effort: some file systems refuse fsync on folders).
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

}  // namespace supportbench
