#pragma once
// Firmware-in-the-loop tests build sketches with avr-gcc and Debian's Arduino core; without them the
// test is skipped (ctest reports it SKIPPED, never passed), saying what is missing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace vesselsim::testing {

inline bool HaveAvrToolchain() {
  return std::system("command -v avr-gcc >/dev/null 2>&1") == 0 &&
         std::filesystem::exists("/usr/share/arduino/hardware/arduino/avr/cores/arduino/Arduino.h");
}

}  // namespace vesselsim::testing

#define VESSELSIM_REQUIRE_AVR_TOOLCHAIN()                                                               \
  if (!::vesselsim::testing::HaveAvrToolchain())                                                        \
  GTEST_SKIP() << "the AVR toolchain (gcc-avr, arduino-core-avr; tools/setup.sh) is not installed: the " \
                  "sketch cannot be built"
