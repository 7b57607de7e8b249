#pragma once
// Frees what simavr's elf_read_firmware allocated into `fw` (flash, EEPROM, symbols). Private to board/.
#include <simavr/sim_elf.h>

namespace vesselsim::board {

void FreeElfFirmware(elf_firmware_t& fw);

}  // namespace vesselsim::board
