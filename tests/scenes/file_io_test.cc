// Tests for scenes/file_io.cc: whole-file reads, atomic writes, scene and graph files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenes/scene_io.h"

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

}  // namespace
}  // namespace supportbench
