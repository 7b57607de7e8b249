// The folders of rao, calibrate and manoeuvre are one consistent set as a run's are (issue #11):
// filled in a staging folder, published whole, closed by a summary.json with the run_id and every
// other file's size and SHA-256; a command killed on the way publishes nothing, and the next one into
// the same folder clears what it left.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/scenario_fixtures.hpp"
#include "vesselsim/record/run_manifest.hpp"

namespace vesselsim::app {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunBinary;

using testing::ReadJson;

// Every file but summary.json is listed with its true size and SHA-256, and nothing else is.
void ExpectClosedBySummary(const fs::path& dir, const std::string& command) {
  SCOPED_TRACE(command);
  ASSERT_TRUE(fs::exists(dir / "summary.json"));
  const nlohmann::json s = ReadJson(dir / "summary.json");
  EXPECT_EQ(s["command"], command);
  EXPECT_FALSE(s["run_id"].get<std::string>().empty());
  EXPECT_TRUE(fs::path(s["scenario_path"].get<std::string>()).is_absolute());
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "summary.json") continue;
    ++files;
    const std::string name = fs::relative(e.path(), dir).string();
    ASSERT_TRUE(s["files"].contains(name)) << name;
    EXPECT_EQ(s["files"][name]["size_bytes"].get<std::uintmax_t>(), fs::file_size(e.path())) << name;
    EXPECT_EQ(s["files"][name]["sha256"], record::Sha256OfFile(e.path().string())) << name;
  }
  EXPECT_EQ(s["files"].size(), files);
  // Nothing of the staging is left beside it: only the lock.
  std::string lock = ".";  // appended: GCC 12 warns falsely (-Wrestrict) on "." + std::string
  lock += dir.filename().string();
  lock += ".lock";
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name[0] == '.') {
      EXPECT_EQ(name, lock);
    }
  }
}

TEST(StagedFolder, RaoCalibrateAndManoeuvreFoldersAreClosedByASummary) {
  const fs::path dir = testing::FreshTempDir("staged_commands");
  const CliResult rao = RunBinary({"rao", testing::SourcePath("scenarios/box_heave_decay.yaml"), "--periods", "2:8:3", "-o",
                                   (dir / "rao" / "out").string(), "-q"});
  ASSERT_EQ(rao.code, 0) << rao.err;
  ExpectClosedBySummary(dir / "rao" / "out", "rao");
  EXPECT_TRUE(fs::exists(dir / "rao" / "out" / "rao.csv"));  // the contract's names stay
  EXPECT_TRUE(fs::exists(dir / "rao" / "out" / "rao.json"));
  const CliResult calibrate = RunBinary({"calibrate", testing::SourcePath("scenarios/box_roll_decay.yaml"), "--signal", "roll",
                                         "--table-row", "5,2,1,5.3", "--linear-only", "-o", (dir / "calibrate" / "out").string(), "-q"});
  ASSERT_EQ(calibrate.code, 0) << calibrate.err;
  ExpectClosedBySummary(dir / "calibrate" / "out", "calibrate");
  EXPECT_TRUE(fs::exists(dir / "calibrate" / "out" / "damping.yaml"));
  const CliResult step = RunBinary({"manoeuvre", "step", testing::SourcePath("scenarios/swath_zigzag.yaml"), "--duration", "20", "-o",
                                    (dir / "step" / "out").string(), "--json"});
  ASSERT_EQ(step.code, 0) << step.err;
  ExpectClosedBySummary(dir / "step" / "out", "manoeuvre step");
  EXPECT_TRUE(fs::exists(dir / "step" / "out" / "log_1.csv"));
}

TEST(StagedFolder, AFolderOfAnEarlierRaoIsReplacedWholeAndSomeonesFolderIsRefused) {
  const fs::path dir = testing::FreshTempDir("staged_replace");
  const std::string scenario = testing::SourcePath("scenarios/box_heave_decay.yaml");
  // An earlier version's folder: rao.json and no summary.json, a stale file in it.
  fs::create_directories(dir / "old");
  std::ofstream(dir / "old" / "rao.json") << "{}\n";
  std::ofstream(dir / "old" / "rao_from_last_week.csv") << "period_s\n1\n";
  ASSERT_EQ(RunBinary({"rao", scenario, "--periods", "3:3:1", "-o", (dir / "old").string(), "-q"}).code, 0);
  EXPECT_FALSE(fs::exists(dir / "old" / "rao_from_last_week.csv"));  // one set: nothing of the last one
  ExpectClosedBySummary(dir / "old", "rao");
  // A folder of someone's own files is not a result folder: refused before the work, left as it was.
  fs::create_directories(dir / "notes");
  std::ofstream(dir / "notes" / "field_notes.txt") << "river high\n";
  const CliResult refused = RunBinary({"rao", scenario, "--periods", "3:3:1", "-o", (dir / "notes").string(), "-q"});
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("no summary.json"), std::string::npos) << refused.err;
  EXPECT_TRUE(fs::exists(dir / "notes" / "field_notes.txt"));
  EXPECT_FALSE(fs::exists(dir / "notes" / "rao.csv"));
}

TEST(StagedFolder, AKilledRaoPublishesNothingAndTheNextRaoClearsItsStaging) {
  const fs::path dir = testing::FreshTempDir("staged_killed");
  const std::string scenario = testing::SourcePath("scenarios/box_heave_decay.yaml");
  const fs::path out = dir / "out", pid_file = dir / "pid";
  // Many long periods, one at a time: it is still working when it is killed.
  const std::string command = testing::ShellCommand({"rao", scenario, "--periods", "20:40:60", "--jobs", "1", "-o", out.string(), "-q"}) +
                              " >/dev/null 2>&1 & echo $! > " + testing::ShellQuoted(pid_file.string());
  ASSERT_EQ(std::system(command.c_str()), 0);
  const auto staging = [&] {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string().rfind(".out.staging", 0) == 0) return true;
    }
    return false;
  };
  for (int i = 0; i < 200 && !staging(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(staging()) << "the rao never made its staging folder";
  const pid_t pid = static_cast<pid_t>(std::stol(testing::ReadText(pid_file.string())));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  for (int i = 0; i < 100 && ::kill(pid, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(fs::exists(out));  // nothing published, no half set under the folder's name
  const CliResult next = RunBinary({"rao", scenario, "--periods", "3:3:1", "-o", out.string(), "-q"});
  ASSERT_EQ(next.code, 0) << next.err;
  EXPECT_FALSE(staging());  // the dead one's staging folder is gone
  ExpectClosedBySummary(out, "rao");
}

}  // namespace
}  // namespace vesselsim::app
