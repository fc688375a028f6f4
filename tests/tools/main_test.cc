// The light `supportbench` binary (tools/supportbench/main.cc): what it loads, and that the
// commands needing GL or PCL still run, through supportbench-full, with the same CLI.
// Libraries actually loaded are read from the dynamic loader itself (LD_DEBUG=libs lists every
// library each process loads, an exec'd full binary included).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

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

void ExpectNoHeavyLibrary(const CliResult& r) {
  // The listing is there (Bullet is loaded by every command), so its absence would show.
  ASSERT_THAT(r.err, HasSubstr("libBullet"));
  for (const char* lib : kHeavyLibraries) EXPECT_THAT(r.err, Not(HasSubstr(lib))) << lib;
}

TEST(LightBinary, LinksNoGlOrPcl) {
  const std::string ldd = Shell(std::string("ldd ") + SUPPORTBENCH_CLI);
  ASSERT_THAT(ldd, HasSubstr("libc.so"));
  for (const char* lib : kHeavyLibraries) EXPECT_THAT(ldd, Not(HasSubstr(lib))) << lib;
}

TEST(LightBinary, GroundtruthAndExtractLoadNoGlOrPcl) {
  const CliResult gt = RunListingLibraries("groundtruth " + kFig3b + " --threads 1");
  ASSERT_EQ(gt.exit_code, 0) << gt.err.substr(0, 2000);
  ExpectNoHeavyLibrary(gt);
  const CliResult ex = RunListingLibraries("extract " + kFig3b);
  ASSERT_EQ(ex.exit_code, 0);
  ExpectNoHeavyLibrary(ex);
}

TEST(LightBinary, GenerateWithoutViewsAndTableOnASetLoadNoGlOrPcl) {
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

TEST(LightBinary, CommandsNeedingGlRunInTheFullBinary) {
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

TEST(LightBinary, SameCommandLineAsTheFullBinary) {
  const std::string full =
      std::filesystem::path(SUPPORTBENCH_CLI).parent_path() / "supportbench-full";
  for (const std::string args : {"--help", "--version", "extract --help", "table --help",
                                 "generate --help", "nosuchcommand", ""}) {
    const std::string light_out = Shell(std::string(SUPPORTBENCH_CLI) + " " + args + " 2>&1");
    // The full binary as the light one runs it: with the light one's argv[0].
    const std::string full_out = Shell("bash -c 'exec -a " + std::string(SUPPORTBENCH_CLI) + " " +
                                       full + " " + args + "' 2>&1");
    EXPECT_EQ(light_out, full_out) << args;
  }
  EXPECT_THAT(Shell(std::string(SUPPORTBENCH_CLI) + " --help"), HasSubstr("replay"));
}

}  // namespace
}  // namespace supportbench
