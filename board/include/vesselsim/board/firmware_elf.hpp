#pragma once
// Checks on a firmware file before it is loaded into the emulated board: an ELF (magic 0x7F 'E' 'L'
// 'F'), 32-bit little-endian, machine EM_AVR (83), and built for the ATmega2560's core: the AVR ELF
// flags' architecture (e_flags & 0x7F) must be avr6 (6: 256 KB flash, 3-byte program counter;
// binutils include/elf/avr.h), and a simavr ".mmcu" section, when the sketch has one, must name
// "atmega2560". Also builds an Arduino sketch folder with tools/build_firmware.sh.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace vesselsim::board {

// Bad firmware input: what was expected and what was found, for an exit-2 message.
class FirmwareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FirmwareInfo {
  std::string mcu = "atmega2560";
  std::string sha256;   // of the ELF file, hex
};

// Throws FirmwareError for a missing, unreadable, non-ELF, non-AVR or wrong-MCU file.
// (What simavr's elf_read_firmware allocates, flash, EEPROM and the symbol table, is freed here and in
// the board; simavr's own IRQ names and hooks are never freed by avr_terminate: .ci/lsan.supp.)
FirmwareInfo CheckFirmwareElf(const std::filesystem::path& elf);

// The SHA-256 of a file's bytes, hex (FIPS 180-4).
std::string Sha256File(const std::filesystem::path& file);
std::string Sha256(const std::string& bytes);

// Builds the sketch folder into `elf` with the Debian Arduino core (tools/build_firmware.sh); throws
// FirmwareError with the compiler's messages when it does not build.
void BuildSketch(const std::filesystem::path& sketch_dir, const std::filesystem::path& elf);

// A sketch folder's ELF in `cache_dir` (created when needed), keyed by the SHA-256 of the folder's path
// and its source files: built when the sources changed.
std::filesystem::path CachedSketchElf(const std::filesystem::path& sketch_dir, const std::filesystem::path& cache_dir);

}  // namespace vesselsim::board
