// Tests for scenes/file_io.cc: whole-file reads, atomic writes, scene and graph files.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenes/file_io_internal.h"
#include "scenes/scene_io.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test under the system temp folder, removed afterwards.
class FileIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("supportbench_file_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Names of the entries of a folder.
  static std::vector<std::string> Entries(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }

  fs::path dir_;
};

// A small valid scene.
Scene SmallScene() {
  Scene s;
  s.name = "small";
  s.seed = 7;
  Object table;
  table.id = "table";
  table.shape = Box{{1, 1, 0.1}};
  table.position_WB = {0, 0, -0.05};
  table.is_static = true;
  Object ball;
  ball.id = "ball";
  ball.shape = Sphere{0.04};
  ball.position_WB = {0, 0, 0.04};
  ball.mass_kg = 0.1;
  s.objects = {table, ball};
  return s;
}

// Writing replaces existing content and leaves no temporary file behind.
TEST_F(FileIoTest, AtomicWriteReplacesAndLeavesNoTemp) {
  const std::string path = (dir_ / "out.json").string();
  WriteFileAtomic(path, std::string(10000, 'x'));
  EXPECT_EQ(ReadTextFile(path), std::string(10000, 'x'));
  WriteFileAtomic(path, "short\n");
  EXPECT_EQ(ReadTextFile(path), "short\n");
  EXPECT_EQ(Entries(dir_), std::vector<std::string>({"out.json"}));
}

// A run killed mid-write leaves its temporary; the next write of the same file on this
// machine removes it once its process is gone. A live process's temporary, another
// machine's and another file's stay.
TEST_F(FileIoTest, WriteRemovesTheTemporaryOfAKilledRun) {
  const std::string path = (dir_ / "out.json").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);  // `child` no longer runs
  const std::string own = TemporaryPathFor(path);  // path.tmp.<host>.<this pid>
  const std::string stem = own.substr(0, own.rfind('.') + 1);
  const std::string dead = stem + std::to_string(child);
  const std::string live = stem + std::to_string(::getppid());
  const std::string other_host = path + ".tmp.elsewhere." + std::to_string(child);
  const std::string other_file = (dir_ / "other.json").string() + dead.substr(path.size());
  for (const std::string& p : {dead, live, other_host, other_file}) std::ofstream(p) << "{ partial";
  WriteFileAtomic(path, "{}\n");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other_host));
  EXPECT_TRUE(fs::exists(other_file));
  EXPECT_EQ(ReadTextFile(path), "{}\n");
}

// Missing parent folders are created.
TEST_F(FileIoTest, WriteCreatesMissingFolders) {
  const fs::path path = dir_ / "a" / "b" / "c" / "graph.json";
  WriteFileAtomic(path.string(), "{}");
  EXPECT_TRUE(fs::is_regular_file(path));
  EXPECT_EQ(ReadTextFile(path.string()), "{}");
  EXPECT_EQ(Entries(path.parent_path()), std::vector<std::string>({"graph.json"}));
}

// A failed rename (the target is a non-empty folder) throws naming the path, removes the temp.
TEST_F(FileIoTest, FailedWriteThrowsAndRemovesTemp) {
  const fs::path target = dir_ / "occupied";
  fs::create_directories(target / "inside");
  try {
    WriteFileAtomic(target.string(), "data");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(Entries(dir_), std::vector<std::string>({"occupied"}));

  // A parent that is a file cannot become a folder.
  const fs::path file = dir_ / "plain";
  WriteFileAtomic(file.string(), "x");
  EXPECT_THROW(WriteFileAtomic((file / "child.json").string(), "y"), std::runtime_error);
}

// Reading a missing file or a folder is an InputError naming the path.
TEST_F(FileIoTest, ReadErrorsNameThePath) {
  const std::string missing = (dir_ / "missing.json").string();
  try {
    ReadTextFile(missing);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadTextFile(dir_.string()), InputError);
  EXPECT_THROW(ReadSceneFile(missing), InputError);
  EXPECT_THROW(ReadGraphFile(missing), InputError);
}

// Scene files: written, read back equal; errors carry the path as the source.
TEST_F(FileIoTest, SceneFileRoundTrip) {
  const std::string path = (dir_ / "scenes" / "small.json").string();
  const Scene scene = SmallScene();
  WriteSceneFile(scene, path);
  const Scene back = ReadSceneFile(path);
  EXPECT_EQ(SceneToJson(back), SceneToJson(scene));
  EXPECT_EQ(ReadTextFile(path), SceneToJson(scene));

  // A corrupt file names itself in the error.
  WriteFileAtomic(path, "{");
  try {
    ReadSceneFile(path);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": not valid JSON", 0), 0u) << e.what();
  }
}

// An invalid in-memory scene is refused before anything is written.
TEST_F(FileIoTest, InvalidSceneIsNotWritten) {
  Scene scene = SmallScene();
  scene.objects[1].mass_kg = 0;  // dynamic objects need mass > 0
  const std::string path = (dir_ / "bad.json").string();
  try {
    WriteSceneFile(scene, path);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("object \"ball\" (index 1): field \"mass\""), std::string::npos)
        << message;
  }
  EXPECT_TRUE(Entries(dir_).empty());
}

// Graph files read back equal.
TEST_F(FileIoTest, GraphFileRoundTrip) {
  GraphDocument doc;
  doc.kind = "ground_truth";
  doc.gt_mode = "reduced";
  doc.graph = SupportGraph({"table", "ball"});
  doc.graph.AddEdge(0, 1, EdgeKind::kCertain);
  const std::string path = (dir_ / "gt.json").string();
  WriteFileAtomic(path, GraphToJson(doc));
  const GraphDocument back = ReadGraphFile(path);
  EXPECT_EQ(back.graph, doc.graph);
  EXPECT_EQ(back.gt_mode, "reduced");
}

// The temporary name carries the host and the pid (processes on two Slurm nodes sharing a
// folder can have the same pid), as one file-name field after ".tmp.".
TEST(FileIo, TemporaryPathNamesHostAndPid) {
  char host[256] = {0};
  ASSERT_EQ(::gethostname(host, sizeof(host) - 1), 0);
  std::string expected_host = host;
  std::replace(expected_host.begin(), expected_host.end(), '.', '_');
  const std::string tmp = TemporaryPathFor("/some/dir/scene.json");
  EXPECT_EQ(tmp, "/some/dir/scene.json.tmp." + expected_host + "." + std::to_string(::getpid()));
  EXPECT_EQ(fs::path(tmp).parent_path(), fs::path("/some/dir"));
}

// ---- Special files: nothing but a regular file is read or replaced ----

// A character device node made in `dir` (as root: a copy of /dev/null's numbers), or "" with
// the reason in *why when mknod is not permitted here.
std::string MakeCharDevice(const fs::path& dir, std::string* why) {
  const std::string path = (dir / "null").string();
  if (::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
    *why = std::string("mknod not permitted: ") + std::strerror(errno);
    return "";
  }
  return path;
}

// A Unix socket bound at `path` (the socket file stays after the fd is closed).
bool MakeSocketFile(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.size() >= sizeof(addr.sun_path)) return ::close(fd), false;
  std::strcpy(addr.sun_path, path.c_str());
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
  ::close(fd);
  return ok;
}

// A FIFO with no writer, /dev/zero and a symlink to it are refused at once, naming the path
// and what it is: the kind of file is checked before any open (a blocking open or an endless
// read would hang here, which ctest's --timeout reports; a read that stopped at the size cap
// would throw another message).
TEST_F(FileIoTest, ReadRefusesSpecialFilesWithoutBlocking) {
  const std::string fifo = (dir_ / "fifo.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string link = (dir_ / "zero.json").string();
  fs::create_symlink("/dev/zero", link);
  EXPECT_THROWS_WITH(ReadTextFile(fifo), InputError, fifo, "is a FIFO", "only regular files");
  EXPECT_THROWS_WITH(ReadTextFile("/dev/zero"), InputError, "/dev/zero", "a character device");
  EXPECT_THROWS_WITH(ReadSceneFile(link), InputError, link, "a character device");
  EXPECT_THROWS_WITH(ReadBinaryFile(link), InputError, link, "a character device");
  EXPECT_THROWS_WITH(ReadFileHead(fifo, 24), InputError, fifo, "is a FIFO");
}

// A file larger than the cap is refused before it is read (a sparse file: no disk used).
TEST_F(FileIoTest, ReadRefusesFilesLargerThanTheCap) {
  const std::string big = (dir_ / "big.json").string();
  std::ofstream(big) << "{}";
  fs::resize_file(big, kMaxInputFileBytes + 1);
  EXPECT_THROWS_WITH(ReadTextFile(big), InputError, big,
                     std::to_string(kMaxInputFileBytes + 1) + " bytes, more than the " +
                         std::to_string(kMaxInputFileBytes));
  const std::string small = (dir_ / "small.bin").string();
  std::ofstream(small) << "12345";
  EXPECT_EQ(ReadBinaryFile(small, 5), "12345");
  EXPECT_THROWS_WITH(ReadBinaryFile(small, 4), InputError, small, "more than the 4 bytes");
  EXPECT_EQ(ReadFileHead(small, 3), "123");
  EXPECT_EQ(ReadFileHead(small, 10), "12345");
}

// Text after a NUL byte is not ignored: the read names the file and the byte.
TEST_F(FileIoTest, ReadTextRefusesNulBytes) {
  const std::string path = (dir_ / "scene.json").string();
  WriteSceneFile(SmallScene(), path);
  std::string text = ReadTextFile(path);
  text += std::string("\0 garbage", 9);
  WriteFileAtomic(path, text);
  EXPECT_THROWS_WITH(ReadSceneFile(path), InputError, path,
                     "NUL byte at byte " + std::to_string(text.size() - 9));
  EXPECT_THROWS_WITH(ParseScene(text, "mem"), InputError, "mem: not valid JSON: a NUL byte");
}

// A FIFO, a symlink, a socket, a folder and (where mknod is permitted) a device at an output
// path are refused by name and left exactly as they were; nothing else appears.
TEST_F(FileIoTest, AtomicWriteRefusesSpecialFiles) {
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string victim = (dir_ / "victim.txt").string();
  std::ofstream(victim) << "keep";
  const std::string link = (dir_ / "link").string();
  fs::create_symlink(victim, link);
  const std::string folder = (dir_ / "folder").string();
  fs::create_directory(folder);
  std::vector<std::string> targets = {fifo, link, folder};
  const std::string socket = (dir_ / "sock").string();
  if (MakeSocketFile(socket)) targets.push_back(socket);
  std::string why;
  const std::string device = MakeCharDevice(dir_, &why);
  if (!device.empty()) targets.push_back(device);
  if (device.empty()) std::printf("[  NOTE    ] device node not tested: %s\n", why.c_str());
  const std::vector<std::string> before = Entries(dir_);

  for (const std::string& target : targets) {
    const fs::file_type type = fs::symlink_status(target).type();
    EXPECT_THROWS_WITH(WriteFileAtomic(target, "replaced"), OutputError, target,
                       "is written only over a regular file or a new path");
    EXPECT_EQ(fs::symlink_status(target).type(), type) << target;
  }
  EXPECT_THROWS_WITH(CheckOutputPath(fifo, "--details"), OutputError,
                     "--details " + fifo + ": is a FIFO");
  EXPECT_THROWS_WITH(CheckOutputPath(link, "--csv"), OutputError,
                     "--csv " + link + ": is a symlink");
  EXPECT_EQ(Entries(dir_), before);
  EXPECT_EQ(ReadTextFile(victim), "keep");
  EXPECT_EQ(fs::read_symlink(link), victim);
  // "-" is not standard output here: refused rather than written as a file named "-".
  EXPECT_THROWS_WITH(CheckOutputPath("-", "--json"), OutputError,
                     "--json -: standard output is not an output file here");
  CheckOutputPath(victim, "--csv");                        // a regular file may be replaced
  CheckOutputPath((dir_ / "new.json").string(), "--csv");  // so may a new path
  // A named path's folder must exist (only what is named is created); unnamed paths (files
  // inside folders this program makes) may be new all the way down.
  EXPECT_THROWS_WITH(CheckOutputPath((dir_ / "a" / "b.json").string(), "--csv"), OutputError,
                     "--csv " + (dir_ / "a" / "b.json").string() + ": the folder " +
                         (dir_ / "a").string() + " does not exist");
  CheckOutputPath((dir_ / "a" / "b.json").string());
  EXPECT_FALSE(fs::exists(dir_ / "a"));
}

// The rename step alone, as if a special file appeared at the target after every check:
// it is swapped back untouched and the temporary stays; regular and absent targets are taken.
TEST_F(FileIoTest, MoveOverKeepsASpecialFileThatAppearsLate) {
  const std::string tmp = (dir_ / "out.json.tmp").string();
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string folder = (dir_ / "folder").string();
  fs::create_directory(folder);
  std::ofstream(folder + "/notes.txt") << "mine";
  const std::string link = (dir_ / "link").string();
  fs::create_symlink(folder, link);
  for (const std::string& target : {fifo, folder, link}) {
    std::ofstream(tmp) << "new";
    const fs::file_type type = fs::symlink_status(target).type();
    EXPECT_THROWS_WITH(MoveOverRegularOrAbsent(tmp, target), OutputError, target);
    EXPECT_EQ(fs::symlink_status(target).type(), type) << target;
    EXPECT_EQ(ReadTextFile(tmp), "new") << target;
  }
  EXPECT_EQ(ReadTextFile(folder + "/notes.txt"), "mine");

  const std::string regular = (dir_ / "regular.json").string();
  std::ofstream(regular) << "old";
  MoveOverRegularOrAbsent(tmp, regular);
  EXPECT_EQ(ReadTextFile(regular), "new");
  EXPECT_FALSE(fs::exists(tmp));
  std::ofstream(tmp) << "fresh";
  const std::string absent = (dir_ / "absent.json").string();
  MoveOverRegularOrAbsent(tmp, absent);
  EXPECT_EQ(ReadTextFile(absent), "fresh");
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_EQ(fs::symlink_status(fifo).type(), fs::file_type::fifo);
}

// An output folder may be a folder, a symlink to one or a new path, never a file or FIFO.
TEST_F(FileIoTest, OutputFolderRefusesFilesAndSpecialFiles) {
  const std::string file = (dir_ / "file").string();
  std::ofstream(file) << "keep";
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROWS_WITH(CreateOutputFolder(file, "--out"), OutputError, "--out " + file,
                     "not a folder");
  EXPECT_THROWS_WITH(CreateOutputFolder(fifo, "--out"), OutputError, "--out " + fifo);
  EXPECT_EQ(ReadTextFile(file), "keep");
  EXPECT_EQ(fs::symlink_status(fifo).type(), fs::file_type::fifo);
  fs::create_directory(dir_ / "real");
  fs::create_directory_symlink(dir_ / "real", dir_ / "to_real");
  CreateOutputFolder((dir_ / "to_real").string(), "--out");
  EXPECT_THROWS_WITH(CreateOutputFolder((dir_ / "new" / "deep").string(), "--out"), OutputError,
                     "the folder " + (dir_ / "new").string() + " does not exist");
  EXPECT_FALSE(fs::exists(dir_ / "new"));
  CreateOutputFolder((dir_ / "new").string(), "--out");
  CreateOutputFolder((dir_ / "new" / "deep").string(), "--out");
  EXPECT_TRUE(fs::is_directory(dir_ / "new" / "deep"));
  CreateOutputFolder((dir_ / "made" / "for" / "us").string());  // no flag: parents too
  EXPECT_TRUE(fs::is_directory(dir_ / "made" / "for" / "us"));
}

// Dead temporaries that are folders go too, but only marked (or empty) real folders: an
// unmarked folder, a symlink to a folder and live processes' folders with the same name stay.
TEST_F(FileIoTest, DeadTemporaryFoldersAreRemovedOnlyIfMarked) {
  const std::string path = (dir_ / "default-v2").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  const std::string own = TemporaryPathFor(path);
  const std::string stem = own.substr(0, own.rfind('.') + 1);
  const std::string dead_marked = stem + std::to_string(child);
  fs::create_directories(dead_marked + "/scenes/000000");
  std::ofstream(dead_marked + "/scenes/000000/scene.json") << "{}";
  MarkFolderOwned(dead_marked, "test");
  EXPECT_TRUE(IsOwnedFolder(dead_marked));
  const std::string live_marked = stem + std::to_string(::getppid());
  fs::create_directories(live_marked);
  MarkFolderOwned(live_marked, "test");
  const std::string dead_empty = stem + "999999997";  // above any pid_max: no such process
  fs::create_directories(dead_empty);
  const std::string dead_foreign = stem + "999999999";
  fs::create_directories(dead_foreign);
  std::ofstream(dead_foreign + "/notes.txt") << "mine";
  const std::string user_dir = (dir_ / "user").string();
  fs::create_directories(user_dir);
  MarkFolderOwned(user_dir, "test");  // even marked, it is reached only through a symlink
  const std::string dead_link = stem + "999999998";
  fs::create_directory_symlink(user_dir, dead_link);

  RemoveDeadTemporaries(path);
  EXPECT_FALSE(fs::exists(dead_marked));
  EXPECT_FALSE(fs::exists(dead_empty));
  EXPECT_TRUE(fs::exists(live_marked));
  EXPECT_EQ(ReadTextFile(dead_foreign + "/notes.txt"), "mine");
  EXPECT_TRUE(fs::is_symlink(dead_link));
  EXPECT_TRUE(IsOwnedFolder(user_dir));
  EXPECT_FALSE(IsOwnedFolder(dead_link));  // a symlink is never an owned folder
}

// Lists in messages: at most max_items, each cut to max_chars, then how many were left out.
TEST(FileIo, ExcerptListBoundsItemsAndLength) {
  std::vector<std::string> ids;
  for (int i = 0; i < 2000; ++i) ids.push_back("box_" + std::to_string(i));
  EXPECT_EQ(ExcerptList(ids, 3), "box_0, box_1, box_2 and 1997 more");
  EXPECT_EQ(ExcerptList({"a", "b"}), "a, b");
  EXPECT_EQ(ExcerptList({}), "");
  const std::string huge(100000, 'x');
  const std::string shown = ExcerptList({huge, huge});
  EXPECT_LT(shown.size(), 500u);
  EXPECT_NE(shown.find("(100000 characters)"), std::string::npos);
  EXPECT_LT(ExcerptList(ids).size(), 200u);
}

}  // namespace
}  // namespace supportbench
