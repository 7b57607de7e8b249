// The shipped sketch on the emulated board: these need the AVR toolchain (the ELF is built by the
// vesselsim_firmware target) and skip, saying so, when it is absent.
#include "vesselsim/board/avr_board.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "vesselsim/board/firmware_elf.hpp"

namespace vesselsim::board {
namespace {

constexpr double kF = 16e6;
const std::filesystem::path kElf = VESSELSIM_FIRMWARE_ELF;

#define REQUIRE_FIRMWARE()                                                                          \
  if (!std::filesystem::exists(kElf)) GTEST_SKIP() << "no " << kElf << ": the AVR toolchain (gcc-avr, " \
                                                      "arduino-core-avr; tools/setup.sh) is not installed"

// The compass field of a boat heading `heading` [rad] (chip flat, x to the bow, y to port).
void Point(AvrBoard& b, double heading) { b.SetCompassField(0.40 * std::cos(heading), 0.40 * std::sin(heading), 0.035); }

TEST(AvrBoard, HeadingTestModeHoldsCruiseThrustOnAllFourEscsAt50Hz) {
  REQUIRE_FIRMWARE();
  AvrBoard b({kElf, kF, 9600});
  b.SetPin('A', 0, false);  // mode switch: heading test
  for (int k = 1; k <= 30; ++k) {  // 1.5 s, the compass fed at 20 Hz
    Point(b, 0.0);
    ASSERT_TRUE(b.RunTo(static_cast<std::uint64_t>(k * 0.05 * kF))) << b.reason();
  }
  const std::string serial = b.TakeSerial();
  EXPECT_NE(serial.find("heading test"), std::string::npos) << serial;
  // 20 N cruise over four thrusters at heading error 0: 5 N each, 1528 + 372 sqrt(5 / 21.575) us.
  const double expected = 1528 + 372 * std::sqrt(5 / 21.575);
  for (int i = 0; i < AvrBoard::kEscs; ++i) {
    ASSERT_TRUE(b.esc(i).width_us()) << "esc " << i;
    EXPECT_NEAR(*b.esc(i).width_us(), std::round(expected), 1.0) << "esc " << i;
    EXPECT_NEAR(*b.esc(i).period_us(), 20000, 1) << "esc " << i;
  }
  EXPECT_EQ(b.counters().i2c_naks, 0);
  EXPECT_NE(b.TakeXbee().find("$TLM,"), std::string::npos);
}

TEST(AvrBoard, HeadingErrorToStarboardDrivesThePortThrustersHarder) {
  REQUIRE_FIRMWARE();
  AvrBoard b({kElf, kF, 9600});
  b.SetPin('A', 0, false);
  // The start heading is north; then the boat is found 10 deg to port of it (heading 350).
  for (int k = 1; k <= 40; ++k) {
    Point(b, k < 20 ? 0.0 : -10 * M_PI / 180);
    ASSERT_TRUE(b.RunTo(static_cast<std::uint64_t>(k * 0.05 * kF))) << b.reason();
  }
  for (int i = 0; i < AvrBoard::kEscs; ++i) ASSERT_TRUE(b.esc(i).width_us()) << "esc " << i;
  EXPECT_GT(*b.esc(0).width_us(), *b.esc(1).width_us() + 20);  // port fore vs starboard fore
  EXPECT_GT(*b.esc(2).width_us(), *b.esc(3).width_us() + 20);
}

TEST(AvrBoard, MissionModeWithoutAFixWaitsWithTheThrustersNeutral) {
  REQUIRE_FIRMWARE();
  AvrBoard b({kElf, kF, 9600});
  b.SetPin('A', 0, true);
  for (int k = 1; k <= 20; ++k) {
    Point(b, 1.0);
    ASSERT_TRUE(b.RunTo(static_cast<std::uint64_t>(k * 0.05 * kF))) << b.reason();
  }
  EXPECT_NE(b.TakeSerial().find("mission"), std::string::npos);
  for (int i = 0; i < AvrBoard::kEscs; ++i) {
    ASSERT_TRUE(b.esc(i).width_us()) << "esc " << i;
    EXPECT_NEAR(*b.esc(i).width_us(), 1500, 1.0) << "esc " << i;
  }
}

TEST(AvrBoard, CompassSilentStopsTheThrusters) {
  REQUIRE_FIRMWARE();
  AvrBoard b({kElf, kF, 9600});
  b.SetPin('A', 0, false);
  for (int k = 1; k <= 20; ++k) {
    Point(b, 0.0);
    ASSERT_TRUE(b.RunTo(static_cast<std::uint64_t>(k * 0.05 * kF)));
  }
  ASSERT_TRUE(b.esc(0).width_us());
  EXPECT_GT(*b.esc(0).width_us(), 1600);
  // The part stops measuring (mode idle is what the sketch would see from a dead chip: RDY never
  // sets again); here the simplest dead part: overflow readings.
  for (int k = 21; k <= 60; ++k) {
    b.SetCompassField(5, 5, 5);  // -4096 on every axis
    ASSERT_TRUE(b.RunTo(static_cast<std::uint64_t>(k * 0.05 * kF)));
  }
  EXPECT_NE(b.TakeSerial().find("FAILSAFE: compass lost"), std::string::npos);
  EXPECT_NEAR(*b.esc(0).width_us(), 1500, 1.0);
}

TEST(FirmwareElf, RefusesMissingNonElfAndOtherMcuFiles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vesselsim_elf_test";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(CheckFirmwareElf(dir / "none.elf"), FirmwareError);
  std::ofstream(dir / "text.elf") << "not an elf";
  try {
    CheckFirmwareElf(dir / "text.elf");
    FAIL() << "a text file passed";
  } catch (const FirmwareError& e) {
    EXPECT_NE(std::string(e.what()).find("another kind of file"), std::string::npos) << e.what();
  }
  // The host's own executable: an ELF, but not AVR.
  try {
    CheckFirmwareElf("/proc/self/exe");
    FAIL() << "a host ELF passed";
  } catch (const FirmwareError& e) {
    EXPECT_NE(std::string(e.what()).find("AVR ELF"), std::string::npos) << e.what();
  }
}

TEST(FirmwareElf, ShippedSketchPassesAndHasItsSha256) {
  REQUIRE_FIRMWARE();
  const FirmwareInfo info = CheckFirmwareElf(kElf);
  EXPECT_EQ(info.mcu, "atmega2560");
  EXPECT_EQ(info.sha256.size(), 64u);
  EXPECT_EQ(Sha256("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");  // FIPS 180-2 B.1
}

}  // namespace
}  // namespace vesselsim::board
