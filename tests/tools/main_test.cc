// The binaries behind `supportbench` (tools/supportbench/command.h): what each command loads,
// and that every command runs, through whichever binary carries it, with the same CLI.
// Libraries actually loaded are read from the dynamic loader itself (LD_DEBUG=libs lists every
// library each process loads, an exec'd binary included).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli_test.h"

namespace supportbench {
namespace {

using testing::CliResult;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunCli;

const std::string kFig3b = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/fig3b.json";

// The libraries that mean GL (OSMesa and the libLLVM it brings, glvnd) or PCL (and its VTK).
const char* const kHeavyLibraries[] = {"libOSMesa", "libLLVM", "libGL", "libpcl_", "libvtk"};
// What simulation and the robot bring (Bullet, KDL and urdfdom, TBB): not for extract.
const char* const kSimLibraries[] = {"libBullet", "liborocos-kdl", "liburdfdom", "libtbb"};

// Runs the command line with the loader listing what each process loads (on stderr).
CliResult RunListingLibraries(const std::string& args) {
  ::setenv("LD_DEBUG", "libs", 1);
  const CliResult r = RunCli(args);
  ::unsetenv("LD_DEBUG");
  return r;
}

// stdout of a shell command.
std::string Shell(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  std::array<char, 4096> buffer;
  while (pipe && std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

// `present`: a library the command does load, so that the listing is known to be there.
void ExpectNoHeavyLibrary(const CliResult& r, const char* present = "libBullet") {
  ASSERT_THAT(r.err, HasSubstr(present));
  for (const char* lib : kHeavyLibraries) EXPECT_THAT(r.err, Not(HasSubstr(lib))) << lib;
}

void ExpectNoSimLibrary(const CliResult& r) {
  for (const char* lib : kSimLibraries) EXPECT_THAT(r.err, Not(HasSubstr(lib))) << lib;
}

std::string Sibling(const std::string& name) {
  return std::filesystem::path(SUPPORTBENCH_CLI).parent_path() / name;
}

// The sanitizer build links the dispatcher dynamically, against the sanitizer runtimes (which
// bring libstdc++): the checks that hold for it still run there, the libc-only ones are skipped.
#ifdef SUPPORTBENCH_SANITIZED
#define SKIP_IN_SANITIZER_BUILD()                                                            \
  GTEST_SKIP() << "sanitizer build: the dispatcher is linked dynamically, with libasan and " \
                  "libubsan (and their libstdc++), by design (tools/CMakeLists.txt)"
#else
#define SKIP_IN_SANITIZER_BUILD() (void)0
#endif

// Every suite's scratch files live in its own build tree (TEST_TMPDIR, set by
// supportbench_add_test), so suites of two build trees running at once never share a file.
TEST(TestScratch, TempDirIsInsideTheBuildTree) {
  const std::string want = std::string(SUPPORTBENCH_BINARY_DIR) + "/test_tmp/";
  EXPECT_EQ(::testing::TempDir(), want);
  EXPECT_TRUE(std::filesystem::is_directory(want));
}

TEST(Dispatcher, LinksLibcOnly) {
  // Statically (ldd: "not a dynamic executable").
  const std::string ldd = Shell(std::string("ldd ") + SUPPORTBENCH_CLI + " 2>&1");
  ASSERT_THAT(ldd, ::testing::AnyOf(HasSubstr("libc.so"), HasSubstr("not a dynamic executable")));
  for (const char* lib : kHeavyLibraries) EXPECT_THAT(ldd, Not(HasSubstr(lib))) << lib;
  for (const char* lib : kSimLibraries) EXPECT_THAT(ldd, Not(HasSubstr(lib))) << lib;
  SKIP_IN_SANITIZER_BUILD();
  EXPECT_THAT(ldd, HasSubstr("not a dynamic executable"));
  EXPECT_THAT(ldd, Not(HasSubstr("libstdc++")));
}

TEST(LightBinaries, LinkNoGlOrPcl) {
  for (const char* binary : {"supportbench-core", "supportbench-sim"}) {
    const std::string ldd = Shell("ldd " + Sibling(binary));
    ASSERT_THAT(ldd, HasSubstr("libc.so")) << binary;
    for (const char* lib : kHeavyLibraries) EXPECT_THAT(ldd, Not(HasSubstr(lib))) << binary << lib;
  }
  // supportbench-core: no simulation, no robot, and Clp only when an LP is solved.
  const std::string ldd = Shell("ldd " + Sibling("supportbench-core"));
  for (const char* lib : kSimLibraries) EXPECT_THAT(ldd, Not(HasSubstr(lib))) << lib;
  EXPECT_THAT(ldd, Not(HasSubstr("libClp")));
}

TEST(LightBinaries, VersionLoadsNothingButLibc) {
  // The dispatcher answers it: no other binary runs (the static dispatcher lists nothing).
  const CliResult r = RunListingLibraries("--version");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("supportbench 0."));
  for (const char* lib : {"libfcl", "libBullet", "libClp"}) {
    EXPECT_THAT(r.err, Not(HasSubstr(lib))) << lib;
  }
  SKIP_IN_SANITIZER_BUILD();
  EXPECT_THAT(r.err, Not(HasSubstr("libstdc++")));
}

TEST(LightBinaries, ExtractLoadsNoSimulationAndClpOnlyForAnLp) {
  const CliResult ex = RunListingLibraries("extract " + kFig3b);
  ASSERT_EQ(ex.exit_code, 0);
  ExpectNoHeavyLibrary(ex, "libfcl");
  ExpectNoSimLibrary(ex);
  EXPECT_THAT(ex.err, Not(HasSubstr("libClp")));
  // The static equilibrium analysis loads Clp when it solves its first LP.
  const CliResult sea = RunListingLibraries("extract " + kFig3b + " --strategy sea --summary");
  ASSERT_EQ(sea.exit_code, 0) << sea.err.substr(0, 2000);
  EXPECT_THAT(sea.err, HasSubstr("libClp"));
  ExpectNoSimLibrary(sea);
  EXPECT_THAT(sea.out, HasSubstr("sea:"));
}

TEST(LightBinaries, GroundtruthLoadsNoGlOrPcl) {
  const CliResult gt = RunListingLibraries("groundtruth " + kFig3b + " --threads 1");
  ASSERT_EQ(gt.exit_code, 0) << gt.err.substr(0, 2000);
  ExpectNoHeavyLibrary(gt);
}

TEST(LightBinaries, GenerateWithoutViewsAndTableOnASetLoadNoGlOrPcl) {
  const std::string set = ::testing::TempDir() + "supportbench_main_test_set";
  std::filesystem::remove_all(set);
  const CliResult gen =
      RunListingLibraries("generate --count 1 --seed 3 --objects 2 --views 0 --out " + set);
  ASSERT_EQ(gen.exit_code, 0) << gen.err.substr(0, 2000);
  ExpectNoHeavyLibrary(gen);
  const CliResult table = RunListingLibraries("table " + set + " --robot off");
  ASSERT_EQ(table.exit_code, 0) << table.err.substr(0, 2000);
  EXPECT_THAT(table.out, HasSubstr("a10N+UD"));
  ExpectNoHeavyLibrary(table);
  std::filesystem::remove_all(set);
}

TEST(LightBinaries, CommandsNeedingGlRunInTheFullBinary) {
  // The check above can fail: render loads OSMesa, through the full binary.
  const CliResult render = RunListingLibraries("render --help");
  ASSERT_EQ(render.exit_code, 0);
  EXPECT_THAT(render.err, HasSubstr("libOSMesa"));
  EXPECT_THAT(render.out, HasSubstr("--views"));
  // Its usage errors are the same as ever: exit 2 and the message.
  const CliResult bad = RunCli("render " + kFig3b);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--out"));
}

TEST(LightBinaries, SameCommandLineAsTheFullBinary) {
  // Output and exit code of `binary args`, run with the command's argv[0] (as the dispatcher
  // runs it).
  const auto run = [](const std::string& binary, const std::string& args) {
    return Shell("bash -c 'exec -a " + std::string(SUPPORTBENCH_CLI) + " " + binary + " " + args +
                 "' 2>&1; echo \"exit $?\"");
  };
  const std::string full = Sibling("supportbench-full");
  for (const std::string& args : std::vector<std::string>{
           "--help", "--version", "", "nosuchcommand", "--version extract", "-h extract",
           "extract --help", "extract", "extract " + kFig3b + " --strategy nosuch",
           "groundtruth --help", "generate --help", "settle --help", "manipulate --help",
           "table --help", "render --help", "perceive --help", "replay --help", "report --help"}) {
    const std::string expected = run(full, args);
    for (const std::string& binary : {std::string(SUPPORTBENCH_CLI), Sibling("supportbench-core"),
                                      Sibling("supportbench-sim")}) {
      EXPECT_EQ(run(binary, args), expected) << binary << " " << args;
    }
  }
  EXPECT_THAT(Shell(std::string(SUPPORTBENCH_CLI) + " --help"), HasSubstr("replay"));
}

}  // namespace
}  // namespace supportbench
