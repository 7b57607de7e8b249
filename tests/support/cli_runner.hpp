#pragma once
// The built `vesselsim` in a child process, as a user runs it (the CLI suites never link app/):
// its exit code, stdout and stderr. VESSELSIM_BINARY is the binary's path, set by tests/CMakeLists.txt.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "support/scenario_fixtures.hpp"

namespace vesselsim::testing {

struct CliResult {
  int code;
  std::string out, err;
};

// A new, empty folder under gtest's temporary folder for one test: vesselsim_<name>.
inline std::filesystem::path FreshTempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("vesselsim_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// `text` as one word for sh, in single quotes.
inline std::string ShellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The binary and its arguments as one shell command line, each quoted.
inline std::string ShellCommand(const std::vector<std::string>& args) {
  std::string command = ShellQuoted(VESSELSIM_BINARY);
  for (const std::string& a : args) {
    command += ' ';
    command += ShellQuoted(a);
  }
  return command;
}

inline CliResult RunBinary(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const std::string command = ShellCommand(args);
  static int calls = 0;
  const fs::path base = fs::path(::testing::TempDir()) / ("vesselsim_cli_io_" + std::to_string(::getpid()) + "_" +
                                                           std::to_string(calls++));
  const fs::path out = base.string() + ".out", err = base.string() + ".err";
  const int status = std::system((command + " </dev/null >'" + out.string() + "' 2>'" + err.string() + "'").c_str());
  CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), ReadText(out.string()),
              ReadText(err.string())};
  fs::remove(out);
  fs::remove(err);
  return r;
}

// The binary on a terminal, as script(1) gives it one: everything the terminal showed (stdout and
// stderr together), kept in `typescript`. Fails the test where the command exits non-zero.
inline std::string RunOnTerminal(const std::vector<std::string>& args, const std::filesystem::path& typescript) {
  std::string command = "script -qec ";  // appended: GCC 12 warns falsely (-Wrestrict) on "text" + std::string
  command += ShellQuoted(ShellCommand(args));
  command += " /dev/null > ";
  command += ShellQuoted(typescript.string());
  command += " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return ReadText(typescript.string());
}

// A JSON file a command wrote (summary.json, rao.json, ...).
inline nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace vesselsim::testing
