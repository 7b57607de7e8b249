// `vesselsim firmware build` and a run flying firmware, as a user meets them: exit codes, files
// written or not. They build sketches with avr-gcc and skip, saying so, without the AVR toolchain.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/avr_toolchain.hpp"
#include "support/scenario_fixtures.hpp"

namespace vesselsim::app {
namespace {

namespace fs = std::filesystem;

fs::path Sketch(const fs::path& dir, const std::string& name, const std::string& ino) {
  fs::create_directories(dir / name);
  std::ofstream(dir / name / (name + ".ino")) << ino;
  return dir / name;
}

TEST(FirmwareCli, BuildsTheShippedSketchIntoAnAtmega2560Elf) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const fs::path dir = testing::FreshTempDir("fw_build");
  const testing::CliResult r = testing::RunBinary(
      {"firmware", "build", testing::SourcePath("firmware/paper_autopilot"), "-o", (dir / "boat.elf").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "boat.elf"));
  EXPECT_NE(r.out.find("atmega2560, sha256 "), std::string::npos) << r.out;
}

TEST(FirmwareCli, ASketchThatDoesNotBuildExitsWith2ShowingTheCompiler) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const fs::path dir = testing::FreshTempDir("fw_broken");
  const fs::path sketch = Sketch(dir, "broken", "void setup() { not_declared(); }\nvoid loop() {}\n");
  const testing::CliResult b = testing::RunBinary({"firmware", "build", sketch.string(), "-o", (dir / "x.elf").string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("not_declared"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(dir / "x.elf"));
  // The same sketch named by a scenario: exit 2 and no run folder.
  std::ofstream(dir / "run.yaml") << testing::AutopilotScenario("{firmware: " + sketch.string() + ", mode: heading, "
                                                                "heading: {kp: 35.6, ki: 7.1, kd: 31.1}}", 2);
  const testing::CliResult r = testing::RunBinary({"run", (dir / "run.yaml").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("autopilot.firmware"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(FirmwareCli, ASketchThatNeverPulsesEndsWithExit3AndTheMeasuredPartWritten) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const fs::path dir = testing::FreshTempDir("fw_silent");
  const fs::path sketch = Sketch(dir, "silent", "void setup() { Serial.begin(115200); Serial.println(\"hello\"); }\nvoid loop() {}\n");
  std::ofstream(dir / "run.yaml") << testing::AutopilotScenario("{firmware: " + sketch.string() + ", mode: heading, "
                                                                "heading: {kp: 35.6, ki: 7.1, kd: 31.1}}", 5);
  const testing::CliResult r = testing::RunBinary({"run", (dir / "run.yaml").string(), "-o", (dir / "out").string(), "-q"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("no servo pulse for 2 s"), std::string::npos) << r.err;
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "firmware");
  EXPECT_EQ(j["firmware"]["mcu"], "atmega2560");
  EXPECT_TRUE(fs::exists(dir / "out" / "log.csv"));
  EXPECT_EQ(testing::ReadText((dir / "out" / "firmware.log").string()), "hello\r\n");
}

}  // namespace
}  // namespace vesselsim::app
