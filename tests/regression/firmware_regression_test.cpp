// Firmware in the loop (issue #14): the boat's Arduino Mega sketch (firmware/paper_autopilot) on the
// emulated ATmega2560 against the built-in autopilot with the same gains and mission, and the
// firmware's faults. Every test here builds a sketch with avr-gcc and skips, saying so, without the
// AVR toolchain.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/avr_toolchain.hpp"
#include "support/scenario_fixtures.hpp"
#include "vesselsim/record/run.hpp"
#include "vesselsim/scenario/input_error.hpp"
#include "vesselsim/sim/firmware_board.hpp"

namespace vesselsim::sim {
namespace {

namespace fs = std::filesystem;
using testing::SourcePath;

// The shipped firmware scenario, flown by the sketch and (firmware removed) by the built-in autopilot.
struct Pair {
  record::RunResult firmware, builtin;
};
Pair RunBoth(const std::string& name, const std::vector<scenario::Override>& overrides = {}) {
  scenario::Scenario s = scenario::LoadScenario(SourcePath("scenarios/" + name + ".yaml"), overrides);
  Pair p{record::Run(Compile(s)), {}};
  s.autopilot.firmware.clear();
  p.builtin = record::Run(Compile(s));
  return p;
}

// Tolerances, sketch against built-in, for the 30 deg step (same gains, rate from the differenced
// compass, same noise stream): the sketch computes in 32-bit floats, has its fix and compass one I2C
// read later (under 1 ms), and its thrust reaches the water on the ESC's next 50 Hz pulse (0-20 ms
// after the built-in's, which acts at once); the rise time differs by less than 0.15 s and the
// overshoot by less than 3 percentage points. Settling into +-2 deg is decided by when the compass
// noise last carries the heading out of the band, so it is compared within 4 s.
TEST(FirmwareRegression, HeadingStepAgreesWithTheBuiltInAutopilot) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const Pair p = RunBoth("swath_firmware_heading_step");
  ASSERT_EQ(p.firmware.summary["status"], "ok") << p.firmware.summary.value("reason", "");
  const auto& f = p.firmware.summary["autopilot"]["heading_steps"].at(0)["measured"];
  const auto& b = p.builtin.summary["autopilot"]["heading_steps"].at(0)["measured"];
  EXPECT_TRUE(f["settled"].get<bool>());
  EXPECT_NEAR(f["rise_time_s"].get<double>(), b["rise_time_s"].get<double>(), 0.15);
  EXPECT_NEAR(f["overshoot_pct"].get<double>(), b["overshoot_pct"].get<double>(), 3.0);
  EXPECT_NEAR(f["settling_time_s"].get<double>(), b["settling_time_s"].get<double>(), 4.0);
  EXPECT_LT(std::abs(f["final_error_deg"].get<double>()), 2.0);
  // summary.json's firmware section and DIR/firmware.log.
  const auto& fw = p.firmware.summary["firmware"];
  EXPECT_EQ(fw["mcu"], "atmega2560");
  EXPECT_DOUBLE_EQ(fw["f_cpu_hz"].get<double>(), 16e6);
  EXPECT_NEAR(fw["cycles"].get<double>(), 40 * 16e6, 1000);  // lockstep: f_cpu dt cycles a step
  EXPECT_EQ(fw["sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(fw["i2c_naks"], 0);
  EXPECT_EQ(fw["serial_overruns"], 0);
  EXPECT_NE(p.firmware.firmware_log.find("paper_autopilot: heading test"), std::string::npos);
  EXPECT_FALSE(p.builtin.summary.contains("firmware"));
}

// The mission to the last point's sample: every point reached by both, the times of arrival within
// 2 s (the sketch has each fix some 0.15 s later, after its NMEA bytes have crossed the 9600 baud
// line) and the closest approaches within 0.5 m; the sketch's own events (its XBee $EVT lines) arrive
// and sample at each point.
TEST(FirmwareRegression, MissionAgreesWithTheBuiltInAutopilot) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const Pair p = RunBoth("swath_firmware_mission", {{"simulation.duration_s", "260", {}}});
  ASSERT_EQ(p.firmware.summary["status"], "ok") << p.firmware.summary.value("reason", "");
  const auto& f = p.firmware.summary["mission"]["waypoints"];
  const auto& b = p.builtin.summary["mission"]["waypoints"];
  ASSERT_EQ(f.size(), 3u);
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_TRUE(f[i]["reached"].get<bool>()) << f[i]["name"];
    ASSERT_TRUE(b[i]["reached"].get<bool>()) << b[i]["name"];
    EXPECT_NEAR(f[i]["time_s"].get<double>(), b[i]["time_s"].get<double>(), 2.0) << f[i]["name"];
    EXPECT_NEAR(f[i]["closest_approach_m"].get<double>(), b[i]["closest_approach_m"].get<double>(), 0.5) << f[i]["name"];
    EXPECT_TRUE(f[i].contains("autopilot_arrived_s")) << f[i]["name"];
    EXPECT_TRUE(f[i].contains("autopilot_sampled_s")) << f[i]["name"];
  }
  EXPECT_EQ(p.firmware.summary["firmware"]["serial_overruns"], 0);
}

// A scenario flying the firmware at `path` (absolute) in heading mode for `duration` seconds.
std::string FirmwareScenario(const std::string& path, double duration = 4) {
  return testing::AutopilotScenario("{firmware: " + path + ", mode: heading, rate_sensor: compass, "
                                    "heading: {kp: 35.6, ki: 7.1, kd: 31.1}, heading_steps: [{t_s: 1, heading_deg: 10}]}",
                                    duration);
}

fs::path SketchFolder(const std::string& name, const std::string& ino) {
  const fs::path dir = fs::temp_directory_path() / "vesselsim_firmware_test" / name;
  fs::create_directories(dir);
  std::ofstream(dir / (name + ".ino")) << ino;
  return dir;
}

std::string InputErrorOf(const std::string& yaml) {
  try {
    Compile(scenario::LoadScenarioFromString(yaml, "test.yaml"));
  } catch (const scenario::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FirmwareInput, MissingFileIsAnInputErrorNamingTheKey) {
  const std::string e = InputErrorOf(FirmwareScenario("/nonexistent/sketch.elf"));
  EXPECT_NE(e.find("autopilot.firmware"), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
}

TEST(FirmwareInput, HostElfIsRefusedAsNotAvr) {
  const std::string e = InputErrorOf(FirmwareScenario(fs::canonical("/proc/self/exe").string()));
  EXPECT_NE(e.find("AVR ELF"), std::string::npos) << e;
}

TEST(FirmwareInput, SketchThatDoesNotBuildShowsTheCompilersMessage) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const fs::path dir = SketchFolder("broken", "void setup() { undeclared_thing(); }\nvoid loop() {}\n");
  const std::string e = InputErrorOf(FirmwareScenario(dir.string()));
  EXPECT_NE(e.find("undeclared_thing"), std::string::npos) << e;
  EXPECT_NE(e.find("error"), std::string::npos) << e;
}

record::RunResult RunSketch(const std::string& name, const std::string& ino, double duration) {
  return record::Run(Compile(scenario::LoadScenarioFromString(FirmwareScenario(SketchFolder(name, ino).string(), duration), "test.yaml")));
}

TEST(FirmwareFaults, SketchWithoutServoPulsesEndsTheRunAfterTwoSeconds) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const record::RunResult r = RunSketch("silent", "void setup() {}\nvoid loop() {}\n", 5);
  EXPECT_EQ(r.summary["status"], "firmware");
  EXPECT_NE(r.summary["reason"].get<std::string>().find("no servo pulse for 2 s"), std::string::npos) << r.summary["reason"];
  EXPECT_NEAR(r.summary["sim_time_s"].get<double>(), 2.0, 0.01);
}

TEST(FirmwareFaults, SketchThatSleepsWithInterruptsOffStops) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const record::RunResult r = RunSketch("stuck", "#include <avr/sleep.h>\nvoid setup() { cli(); sleep_enable(); sleep_cpu(); }\nvoid loop() {}\n", 3);
  EXPECT_EQ(r.summary["status"], "firmware");
  EXPECT_NE(r.summary["reason"].get<std::string>().find("at pc 0x"), std::string::npos) << r.summary["reason"];
}

TEST(FirmwareFaults, WatchdogResetEndsTheRun) {
  VESSELSIM_REQUIRE_AVR_TOOLCHAIN();
  const record::RunResult r = RunSketch("watchdog", "#include <avr/wdt.h>\nvoid setup() { wdt_enable(WDTO_60MS); }\nvoid loop() {}\n", 3);
  EXPECT_EQ(r.summary["status"], "firmware");
  EXPECT_NE(r.summary["reason"].get<std::string>().find("reset"), std::string::npos) << r.summary["reason"];
  EXPECT_LT(r.summary["sim_time_s"].get<double>(), 0.5);
}

}  // namespace
}  // namespace vesselsim::sim
