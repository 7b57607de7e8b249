// The corpus of bad scenarios (tests/data/bad_scenarios/, one mistake a file, each written the way
// users get it wrong: out of range, wrong type, unknown or doubled keys, a name that escapes runs/, a
// missing vessel file, broken YAML, an empty file) through `vesselsim validate` and `vesselsim run` as
// a user starts them: every one exits 2 with file:line:column and, where its first line says so, the key
// it must name, and the run leaves nothing behind in its output folder's parent.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace vesselsim::testing {
namespace {

namespace fs = std::filesystem;

// "# bad input (...); the error must name: KEY" on the first line, else "" (the empty file).
std::string KeyTheErrorMustName(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string marker = "the error must name: ";
  const auto at = first.find(marker);
  return at == std::string::npos ? "" : first.substr(at + marker.size());
}

TEST(BadInputCorpus, EveryFileExits2NamingFileLineAndKeyAndWritesNothing) {
  const fs::path corpus = fs::path(VESSELSIM_SOURCE_DIR) / "tests" / "data" / "bad_scenarios";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(corpus)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 40u);
  const fs::path parent = FreshTempDir("bad_input_corpus");
  for (const fs::path& file : files) {
    const std::string key = KeyTheErrorMustName(file);
    for (const std::string command : {"validate", "run"}) {
      std::vector<std::string> args{command, file.string()};
      if (command == "run") args.insert(args.end(), {"-o", (parent / "out").string()});
      const CliResult r = RunBinary(args);
      EXPECT_EQ(r.code, 2) << command << " " << file.filename() << "\n" << r.err;
      // The first line starts with the file (or the vessel file it names) and its line and column.
      const std::regex located("^[^\\n]*\\.yaml:[0-9]+:[0-9]+: ");
      EXPECT_TRUE(std::regex_search(r.err, located)) << file.filename() << ": " << r.err;
      EXPECT_NE(r.err.find(file.filename().string()), std::string::npos) << r.err;
      if (!key.empty()) {
        EXPECT_NE(r.err.find(key), std::string::npos) << file.filename() << " must name " << key << ": " << r.err;
      }
    }
    EXPECT_TRUE(fs::is_empty(parent)) << file.filename() << " left " << fs::directory_iterator(parent)->path();
  }
}

}  // namespace
}  // namespace vesselsim::testing
