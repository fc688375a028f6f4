// Runs the supportbench command line in tests: exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace supportbench::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A whole file, byte for byte ("" if it cannot be read).
inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh, empty folder ::testing::TempDir() + prefix + name for one test (removed first if a
// run before left it).
inline std::string FreshFolder(const std::string& prefix, const std::string& name) {
  const std::string dir = ::testing::TempDir() + prefix + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Every file under `root` with its content, by relative path (empty if root is missing).
inline std::map<std::string, std::string> FileTree(const std::filesystem::path& root) {
  std::map<std::string, std::string> out;
  if (!std::filesystem::exists(root)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) {
      out[std::filesystem::relative(e.path(), root).string()] = Slurp(e.path().string());
    }
  }
  return out;
}

// `args` is appended to the binary path as shell words (quote them yourself).
// Output goes to files named after the running test, so tests may run in parallel.
inline CliResult RunCli(const std::string& args, const std::string& tag = "cli") {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string stem = ::testing::TempDir() + "supportbench_" +
                           (info ? std::string(info->test_suite_name()) + "_" + info->name() : "") +
                           "_" + tag;
  const std::string out = stem + ".out";
  const std::string err = stem + ".err";
  const std::string cmd = std::string(SUPPORTBENCH_CLI) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

}  // namespace supportbench::testing
