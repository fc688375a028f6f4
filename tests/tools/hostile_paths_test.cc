// Hostile paths at the command line: nothing of the user's is ever lost or silently
// replaced. A file or foreign folder at SUPPORTBENCH_DEFAULT_SET, a device, FIFO, socket or
// symlink at an output path, an endless input (/dev/zero, a FIFO with no writer), NUL bytes,
// a symlink loop in a set and floods of ids: each is exit 2 with a message naming the flag or
// variable and the path, quickly, and leaves every bystander file as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_test.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::Slurp;

const std::string kBundled = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/";
const std::string kFig3b = kBundled + "fig3b.json";

// A fresh folder for one test.
std::string TempFolder(const std::string& name) {
  return testing::FreshFolder("supportbench_paths_", name);
}

// Runs the command line with `env` (NAME=value words, may be empty) in folder `cwd` (empty:
// this one), killed after `limit_s` seconds so that a hang fails the test instead of blocking
// it (exit 137). Output goes to files named after the test and `tag`.
CliResult RunSb(const std::string& args, const std::string& env = "", int limit_s = 60,
                const std::string& cwd = "", const std::string& tag = "run") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string stem = ::testing::TempDir() + "supportbench_paths_" + info->name() + "_" + tag;
  std::string cmd = cwd.empty() ? "" : "cd '" + cwd + "' && ";
  cmd += "env " + env + " timeout -s KILL " + std::to_string(limit_s) + " " + SUPPORTBENCH_CLI +
         " " + args + " </dev/null >" + stem + ".out 2>" + stem + ".err";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = Slurp(stem + ".out");
  r.err = Slurp(stem + ".err");
  return r;
}

// A character device in `dir` with /dev/null's numbers, or "" (a note printed) where mknod is
// not permitted (not root, or a container that forbids it). Never the system's /dev/null.
std::string MakeDevice(const std::string& dir) {
  const std::string path = dir + "/null_device";
  if (::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) return path;
  std::printf("[  NOTE    ] no device node test here: mknod: %s\n", std::strerror(errno));
  return "";
}

// A Unix socket file at `path` ("" if sockets cannot be bound here).
std::string MakeSocket(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (fd < 0 || path.size() >= sizeof(addr.sun_path)) return "";
  std::strcpy(addr.sun_path, path.c_str());
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
  ::close(fd);
  return ok ? path : "";
}

// What a tree holds, entry by entry, without following symlinks or opening special files:
// type, size, mode, inode and mtime; the bytes of regular files; the target of symlinks.
std::map<std::string, std::string> Snapshot(const std::string& root) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    struct stat st {};
    const std::string path = it->path().string();
    ::lstat(path.c_str(), &st);
    std::string entry = std::to_string(st.st_mode) + " " + std::to_string(st.st_ino) + " " +
                        std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
                        std::to_string(st.st_mtim.tv_nsec);
    if (S_ISREG(st.st_mode)) entry += " " + Slurp(path);
    if (S_ISLNK(st.st_mode)) entry += " -> " + fs::read_symlink(it->path()).string();
    out[fs::relative(it->path(), root).string()] = entry;
  }
  return out;
}

// ---- Item 1 and 10: the default-set folder ----

// A file, a folder this program did not create, and a symlink to such a folder at
// SUPPORTBENCH_DEFAULT_SET are refused before any work (exit 2 naming the variable and the
// path) and left byte for byte; an uncreatable path is exit 2 too, not an internal error.
TEST(HostilePaths, DefaultSetPathThatIsNotASetIsRefused) {
  const std::string dir = TempFolder("default_set");
  const std::string file = dir + "/a_file";
  { std::ofstream(file) << "my data"; }
  const std::string folder = dir + "/my_folder";
  fs::create_directories(folder);
  { std::ofstream(folder + "/notes.txt") << "my notes"; }
  const std::string link = dir + "/link_to_my_folder";
  fs::create_directory_symlink(folder, link);
  const auto before = Snapshot(dir);
  const struct {
    std::string path, message;
  } cases[] = {
      {file, "exists and is not a folder"},
      {folder, "is a folder that supportbench did not create"},
      {link, "is a folder that supportbench did not create"},
      {file + "/sub/set", "cannot create its parent folder"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.path);
    const auto r = RunSb("table --robot off", "SUPPORTBENCH_DEFAULT_SET=" + c.path);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("SUPPORTBENCH_DEFAULT_SET "));
    EXPECT_THAT(r.err, HasSubstr(c.message));
    EXPECT_THAT(r.err, Not(HasSubstr("internal error")));
  }
  EXPECT_EQ(Snapshot(dir), before);
}

// A build killed by SIGTERM left its temporary set folder (default-v2.tmp.<host>.<pid>): the
// next run removes it once its process is gone. Only marked folders of dead processes on this
// machine go; a folder with the same name pattern that this program did not mark stays.
TEST(HostilePaths, DeadDefaultSetTemporariesAreRemoved) {
  const std::string dir = TempFolder("dead_tmp");
  const std::string set = dir + "/default-v2";
  { std::ofstream(set) << "a file where the set would go"; }  // so the run stops before work
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  const std::string own = TemporaryPathFor(set);
  const std::string stem = own.substr(0, own.rfind('.') + 1);  // default-v2.tmp.<host>.
  const std::string dead = stem + std::to_string(child);
  fs::create_directories(dead + "/scenes/000000");
  { std::ofstream(dead + "/scenes/000000/scene.json") << std::string(100000, 'x'); }
  MarkFolderOwned(dead, "a killed default-set build");
  const std::string old_stem = TemporaryPathFor(set + ".old");
  const std::string dead_old = old_stem.substr(0, old_stem.rfind('.') + 1) + "999999998";
  fs::create_directories(dead_old);
  MarkFolderOwned(dead_old, "a stale set being replaced");
  const std::string foreign = stem + "999999999";
  fs::create_directories(foreign);
  { std::ofstream(foreign + "/notes.txt") << "mine"; }
  const std::string live = stem + std::to_string(::getpid());
  fs::create_directories(live);
  MarkFolderOwned(live, "a build still running");

  const auto r = RunSb("table --robot off", "SUPPORTBENCH_DEFAULT_SET=" + set);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(dead_old));
  EXPECT_EQ(Slurp(foreign + "/notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(live));
  EXPECT_EQ(Slurp(set), "a file where the set would go");
}

// ---- Item 2: outputs never replace special files ----

// At every output flag, a FIFO, a symlink (to a bystander file), a socket and (where mknod is
// permitted) a device node are refused by flag and path, exit 2, and stay exactly as they were.
TEST(HostilePaths, OutputFlagsNeverReplaceSpecialFiles) {
  const std::string dir = TempFolder("special_outputs");
  const std::string bystander = dir + "/bystander.txt";
  { std::ofstream(bystander) << "keep me"; }
  std::vector<std::string> specials;
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  specials.push_back(fifo);
  const std::string link = dir + "/link";
  fs::create_symlink(bystander, link);
  specials.push_back(link);
  if (const std::string s = MakeSocket(dir + "/sock"); !s.empty()) specials.push_back(s);
  if (const std::string d = MakeDevice(dir); !d.empty()) specials.push_back(d);

  // A tiny rendered scene folder and a one-scene set, for perceive and table.
  const std::string work = TempFolder("special_outputs_work");
  ASSERT_EQ(RunSb("render " + kFig3b + " --views 1 --out " + work + "/views").exit_code, 0);
  fs::copy_file(kFig3b, work + "/views/scene.json");
  const auto gen =
      RunSb("generate --count 1 --seed 3 --objects 3:3 --views 0 --out " + work + "/set");
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const auto before = Snapshot(dir);

  const struct {
    std::string command, flag;
  } cases[] = {
      {"extract " + kFig3b, "--dot"},
      {"extract " + kFig3b, "--details"},
      {"groundtruth " + kFig3b + " --t-gt 0.2", "--details"},
      {"settle " + kFig3b, "--out"},
      {"perceive " + work + "/views", "--out"},
      {"table " + work + "/set --robot off", "--csv"},
      {"table " + work + "/set --robot off", "--json"},
  };
  for (const auto& c : cases) {
    for (const std::string& target : specials) {
      SCOPED_TRACE(c.command + " " + c.flag + " " + target);
      const auto r = RunSb(c.command + " " + c.flag + " " + target, "", 30);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_THAT(r.err, HasSubstr(c.flag + " " + target + ": is a"));
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
  // Folder outputs: a FIFO or device is no folder (a symlink to a file neither).
  for (const std::string& target : specials) {
    const std::vector<std::string> commands = {
        "render " + kFig3b + " --views 1", "generate --count 1 --views 0",
        "manipulate " + kFig3b + " --action lift --target B", "replay --seed 5"};
    for (const std::string& command : commands) {
      SCOPED_TRACE(command + " --out " + target);
      const auto r = RunSb(command + " --out " + target, "", 30);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_THAT(r.err, HasSubstr("--out " + target));
    }
  }
  EXPECT_EQ(Snapshot(dir), before);
  EXPECT_EQ(Slurp(bystander), "keep me");
}

// ---- Item 4: endless inputs ----

// /dev/zero, a FIFO with no writer and a depth PNG that links to /dev/zero are exit 2 naming
// the file, at once: never a hang (RunSb's kill would end it with exit 137) and never a read
// of gigabytes (the message names the kind of file, which only the check before any read
// gives).
TEST(HostilePaths, EndlessInputsAreRefusedAtOnce) {
  const std::string dir = TempFolder("endless");
  const std::string fifo = dir + "/scene_fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string views = dir + "/views";
  ASSERT_EQ(RunSb("render " + kFig3b + " --views 1 --out " + views).exit_code, 0);
  fs::copy_file(kFig3b, views + "/scene.json");
  const std::string depth = views + "/depth/000000.png";
  ASSERT_TRUE(fs::is_regular_file(depth));
  fs::remove(depth);
  fs::create_symlink("/dev/zero", depth);
  const struct {
    std::string args, path, what;
  } cases[] = {
      {"extract /dev/zero", "/dev/zero", "is a character device"},
      {"groundtruth /dev/zero", "/dev/zero", "is a character device"},
      {"extract " + fifo, fifo, "is a FIFO"},
      {"settle " + fifo + " --out " + dir + "/settled.json", fifo, "is a FIFO"},
      {"perceive " + views, depth, "is a character device"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = RunSb(c.args, "", 20);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.path + ": " + c.what));
    EXPECT_THAT(r.err, HasSubstr("only regular files are read"));
  }
  EXPECT_FALSE(fs::exists(dir + "/settled.json"));
  EXPECT_FALSE(fs::exists(views + "/perceived_scene.json"));
}

// ---- Item 9: NUL bytes ----

// A valid scene followed by "\0 garbage" and an id holding U+0000 are exit 2 naming the file
// and the byte or field; nothing is written (no DOT file that graphviz would reject).
TEST(HostilePaths, NulBytesAreRefused) {
  const std::string dir = TempFolder("nul");
  const std::string text = Slurp(kFig3b);
  const std::string trailing = dir + "/trailing.json";
  { std::ofstream(trailing, std::ios::binary) << text << std::string("\0 garbage", 9); }
  auto r = RunSb("extract " + trailing);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err,
              HasSubstr(trailing + ": contains a NUL byte at byte " + std::to_string(text.size())));
  nlohmann::json doc = nlohmann::json::parse(text);
  doc["objects"][1]["id"] = std::string("B\0x", 3);
  const std::string id = dir + "/id.json";
  { std::ofstream(id, std::ios::binary) << doc.dump(); }
  r = RunSb("extract " + id + " --dot " + dir + "/g.dot");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(id + ": object index 1: field \"id\": must not contain U+0000"));
  EXPECT_FALSE(fs::exists(dir + "/g.dot"));
}

// ---- Item 10: a symlink loop in a set ----

// A set folder whose scenes/ holds a symlink loop, or whose scenes/ is itself a loop: exit 2
// naming the path from table, report and perceive (was "internal error: filesystem error").
TEST(HostilePaths, SymlinkLoopInASetFolder) {
  const std::string set = TempFolder("loop");
  fs::create_directories(set + "/scenes");
  fs::create_directory_symlink(set + "/scenes/b", set + "/scenes/a");
  fs::create_directory_symlink(set + "/scenes/a", set + "/scenes/b");
  const std::string whole = TempFolder("loop_whole");
  fs::create_directory_symlink(whole + "/scenes", whole + "/scenes");
  for (const std::string& folder : {set, whole}) {
    for (const std::string& command : std::vector<std::string>{"table ", "report ", "perceive "}) {
      SCOPED_TRACE(command + folder);
      const auto r =
          RunSb(command + folder + " --threads 1" + (command == "perceive " ? "" : " --robot off"),
                "", 60);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_THAT(r.err, HasSubstr(folder + "/scenes"));
      EXPECT_THAT(r.err, Not(HasSubstr("internal error")));
    }
  }
}

// ---- Item 11: bounded messages ----

// Two falling objects with 100 kB ids and 30 more falling boxes: "not at rest" shows at most
// 10 objects, each id cut to ~200 characters, and says how many more moved.
TEST(HostilePaths, NotAtRestListIsBounded) {
  nlohmann::json doc = {{"format", "supportbench.scene"}, {"version", 1}, {"name", "rain"}};
  doc["objects"] = nlohmann::json::array();
  doc["objects"].push_back({{"id", "table"},
                            {"shape", {{"type", "box"}, {"size", {4, 4, 0.1}}}},
                            {"position", {0, 0, -0.05}},
                            {"orientation_wxyz", {1, 0, 0, 0}},
                            {"static", true}});
  for (int i = 0; i < 32; ++i) {
    const std::string id =
        i < 2 ? std::string(100000, static_cast<char>('a' + i)) : "box" + std::to_string(i);
    doc["objects"].push_back({{"id", id},
                              {"shape", {{"type", "box"}, {"size", {0.05, 0.05, 0.05}}}},
                              {"position", {-1.5 + 0.4 * (i % 8), -1.5 + 0.4 * (i / 8), 0.5}},
                              {"orientation_wxyz", {1, 0, 0, 0}}});
  }
  const std::string path = TempFolder("flood_ids") + "/rain.json";
  WriteFileAtomic(path, doc.dump());
  const auto r = RunSb("groundtruth " + path + " --t-gt 0.5 --threads 1");
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 500);
  EXPECT_THAT(r.err, HasSubstr("scene is not at rest"));
  EXPECT_THAT(r.err, HasSubstr("(100000 characters)"));
  EXPECT_THAT(r.err, HasSubstr(" and 22 more"));
  EXPECT_LT(r.err.size(), 4000u) << r.err.substr(0, 4000);
}

// ---- Done when: no file outside the named outputs is created, changed or removed ----

// Top-level entries of `dir` and every ".tmp." name anywhere below it.
std::set<std::string> TopLevel(const std::string& dir, std::vector<std::string>* temporaries) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos) {
      temporaries->push_back(e.path().string());
    }
  }
  return out;
}

// Every subcommand once, tiny (bundled scenes, one scene, one view or none, --robot off),
// from a working folder of its own, with HOME there too and SUPPORTBENCH_DEFAULT_SET at a
// regular file among bystanders (a file, a folder, a FIFO, symlinks, a device node where
// mknod is permitted). After each run the bystanders are as they were (type, inode, size,
// mtime, bytes, link target), the working folder is empty, and the output folder holds only
// the outputs named so far, with no temporary left.
TEST(HostilePaths, EveryCommandLeavesBystandersAlone) {
  const std::string by = TempFolder("bystanders");
  { std::ofstream(by + "/notes.txt") << "notes"; }
  fs::create_directories(by + "/folder");
  { std::ofstream(by + "/folder/inside.txt") << "inside"; }
  ASSERT_EQ(::mkfifo((by + "/pipe").c_str(), 0600), 0);
  fs::create_symlink(by + "/notes.txt", by + "/link");
  fs::create_symlink(by + "/nowhere", by + "/dangling");
  MakeDevice(by);
  { std::ofstream(by + "/default-set") << "not a set"; }
  const auto before = Snapshot(by);
  const std::string out = TempFolder("bystander_outputs");
  const std::string cwd = TempFolder("bystander_cwd");
  const std::string env =
      "-u XDG_CACHE_HOME HOME=" + cwd + "/home SUPPORTBENCH_DEFAULT_SET=" + by + "/default-set";

  const struct {
    std::string args;
    int exit_code;
    std::set<std::string> outputs;  // top-level entries of `out` after this run
  } runs[] = {
      {"extract " + kFig3b + " --dot " + out + "/g.dot --details " + out + "/x.json",
       0,
       {"g.dot", "x.json"}},
      {"groundtruth " + kFig3b + " --t-gt 0.2 --details " + out + "/gt.json", 0, {"gt.json"}},
      {"settle " + kFig3b + " --out " + out + "/settled.json", 0, {"settled.json"}},
      {"render " + kFig3b + " --views 1 --out " + out + "/views", 0, {"views"}},
      {"perceive " + out + "/views --out " + out + "/perceived.json",
       0,
       {"perceived.json", "perception_report.json"}},  // the report beside --out, as documented
      {"generate --count 1 --seed 3 --objects 3:3 --views 0 --out " + out + "/set", 0, {"set"}},
      {"table " + out + "/set --robot off --csv " + out + "/t.csv --json " + out + "/t.json",
       0,
       {"t.csv", "t.json"}},
      {"report " + out + "/set --robot off", 0, {}},
      {"replay --seed 5 --objects 3:3 --out " + out + "/replay", 0, {"replay"}},
      {"manipulate " + kFig3b + " --action lift --target B --out " + out + "/manip", 0, {"manip"}},
      {"table --robot off", 2, {}},
  };
  std::set<std::string> expected;
  for (const auto& run : runs) {
    SCOPED_TRACE(run.args);
    if (run.args.rfind("perceive", 0) == 0) fs::copy_file(kFig3b, out + "/views/scene.json");
    const auto r = RunSb(run.args, env, 120, cwd);
    EXPECT_EQ(r.exit_code, run.exit_code) << r.err.substr(0, 2000);
    expected.insert(run.outputs.begin(), run.outputs.end());
    std::vector<std::string> temporaries;
    EXPECT_EQ(TopLevel(out, &temporaries), expected);
    EXPECT_THAT(temporaries, ::testing::IsEmpty());
    EXPECT_TRUE(fs::is_empty(cwd)) << "a file appeared in the working folder";
    EXPECT_EQ(Snapshot(by), before);
  }
}

}  // namespace
}  // namespace supportbench
