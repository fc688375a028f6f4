// Whole-file reads and atomic writes (temp file beside the target, fsync, rename).
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

// "<what> <path>: <strerror(errno)>".
std::string ErrnoMessage(const std::string& what, const std::string& path, int err) {
  return what + " " + path + ": " + std::strerror(err);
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

}  // namespace

// The first max_chars characters, then "... (N characters)".
std::string Excerpt(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars) + "... (" + std::to_string(text.size()) + " characters)";
}

// Reads the file in binary mode; a missing file or a folder is an InputError.
std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("cannot read " + path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(ErrnoMessage("cannot open", path, errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(ErrnoMessage("cannot read", path, errno));
  return text.str();
}

void CreateOutputFolder(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw OutputError("cannot create folder " + path + ": " + ec.message());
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

// Removes the temporaries of the file whose own temporary is `tmp` (TemporaryPathFor) that
// processes of this machine left when they were killed mid-write: the same name with
// another pid that no longer runs. Temporaries of other machines (a folder shared between
// Slurm nodes) and of live processes stay.
void RemoveDeadTemporaries(const fs::path& tmp) {
  const std::string own = tmp.filename().string();
  const std::string prefix = own.substr(0, own.rfind('.') + 1);  // <name>.tmp.<host>.
  const fs::path dir = tmp.has_parent_path() ? tmp.parent_path() : fs::path(".");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove(entry.path(), ignored);
    }
  }
}

}  // namespace

std::string TemporaryPathFor(const std::string& path) {
  return path + ".tmp." + HostField() + "." + std::to_string(::getpid());
}

// Creates the parent folder, writes TemporaryPathFor(path), fsyncs, renames over the target.
void WriteFileAtomic(const std::string& path, const std::string& content) {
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
  RemoveDeadTemporaries(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw OutputError(ErrnoMessage("cannot create temporary file for", path, errno));
  const bool written = WriteAll(fd, content) && ::fsync(fd) == 0;
  const int write_errno = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    const int err = written ? errno : write_errno;
    ::unlink(tmp.c_str());
    throw OutputError(ErrnoMessage("cannot write", path, err));
  }

  // Replace the target in one step.
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError(ErrnoMessage("cannot replace", path, err));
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
