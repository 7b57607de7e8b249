#pragma once
// `vesselsim firmware build DIR [-o ELF]`: builds an Arduino Mega 2560 sketch folder into an ELF with
// the Debian toolchain (tools/build_firmware.sh: gcc-avr, avr-libc, arduino-core-avr), the ELF a
// scenario's `autopilot: {firmware: ELF}` flies on the emulated board.
#include <ostream>
#include <string>

#include "command.hpp"

namespace vesselsim::app {

struct FirmwareBuildArgs {
  std::string sketch;  // the sketch folder
  std::string output;  // the ELF (default: DIR/build/<folder name>.elf)
};

void AddFirmwareCommand(CLI::App& app, Command& selected);

// kOk with the ELF written and checked; kBadInput with the compiler's messages when it does not build.
int DoFirmwareBuild(const FirmwareBuildArgs& a, std::ostream& out, std::ostream& err);

}  // namespace vesselsim::app
