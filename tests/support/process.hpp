// Running a command as a user would (tests of the CLI, the demo and the
// generated-code sync): its exit code and its output; the text of a file it
// wrote; a test's own temporary directory. The one copy of each for every test.
#pragma once

#include <sys/wait.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace test_support {

struct ProcessResult {
  int code = -1;    // exit code, -1 when it did not exit normally
  std::string out;  // standard output (and standard error when merged)
};

inline ProcessResult run_process(const std::string& command) {
  ProcessResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// The whole text of a file (a report, an output the command wrote); "" when it cannot be read.
inline std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// An empty directory of its own for a test: TempDir()/kinegen_<suite>_<name>, made afresh.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("kinegen_" + std::string(test ? test->test_suite_name() : "test") + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

#ifdef KINEGEN_CLI
// `kinegen ARGS` as a user types it, with its standard error in the output (or dropped).
inline ProcessResult kinegen(const std::string& args, bool merge_stderr = true) {
  return run_process(std::string(KINEGEN_CLI) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null"));
}
// The same with the shell redirections given (" 2>&1 >/dev/null": its standard error alone).
inline ProcessResult kinegen(const std::string& args, const char* redirections) {
  return run_process(std::string(KINEGEN_CLI) + " " + args + redirections);
}
#endif

}  // namespace test_support
