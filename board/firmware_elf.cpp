#include "vesselsim/board/firmware_elf.hpp"

#include "elf_firmware_memory.hpp"

#include <openssl/evp.h>
#include <simavr/sim_elf.h>

#include <algorithm>
#include <array>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#ifndef VESSELSIM_SOURCE_DIR
#error "VESSELSIM_SOURCE_DIR names the source tree (tools/build_firmware.sh)"
#endif

namespace vesselsim::board {
namespace {

constexpr int kEmAvr = 83;
constexpr unsigned kAvr6 = 6;

std::string ReadBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FirmwareError("firmware " + file.string() + ": expected a readable ELF file, found none");
  return {std::istreambuf_iterator<char>(in), {}};
}

unsigned Le(const std::string& b, std::size_t at, int bytes) {
  unsigned v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}

void QuietElfLogger(avr_t*, const int level, const char* format, va_list ap) {
  if (level <= LOG_ERROR) std::vfprintf(stderr, format, ap);
}

std::string Quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q.append("'\\''");
    else q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

}  // namespace

void FreeElfFirmware(elf_firmware_t& fw) {
  std::free(fw.flash);
  std::free(fw.eeprom);
  for (std::uint32_t i = 0; i < fw.symbolcount; ++i) std::free(fw.symbol[i]);
  std::free(fw.symbol);
  fw.flash = fw.eeprom = nullptr;
  fw.symbol = nullptr;
  fw.symbolcount = 0;
}

std::string Sha256(const std::string& bytes) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int n = 0;
  EVP_Digest(bytes.data(), bytes.size(), md.data(), &n, EVP_sha256(), nullptr);
  std::string hex;
  char buf[3];
  for (unsigned i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", md[i]);
    hex.append(buf);
  }
  return hex;
}

std::string Sha256File(const std::filesystem::path& file) { return Sha256(ReadBytes(file)); }

FirmwareInfo CheckFirmwareElf(const std::filesystem::path& elf) {
  const std::string where = "firmware " + elf.string() + ": ";
  if (!std::filesystem::is_regular_file(elf)) throw FirmwareError(where + "expected an ELF file, found no such file");
  const std::string b = ReadBytes(elf);
  if (b.size() < 52 || b.compare(0, 4, "\x7f" "ELF") != 0) {
    throw FirmwareError(where + "expected an ELF file (built for atmega2560), found another kind of file");
  }
  if (b[4] != 1 || b[5] != 1) throw FirmwareError(where + "expected a 32-bit little-endian AVR ELF, found another class");
  const unsigned machine = Le(b, 18, 2), flags = Le(b, 36, 4);
  if (machine != kEmAvr) {
    throw FirmwareError(where + "expected an AVR ELF (e_machine 83), found e_machine " + std::to_string(machine));
  }
  if ((flags & 0x7f) != kAvr6) {
    throw FirmwareError(where + "expected firmware for the ATmega2560 (AVR architecture avr6), found avr" +
                        std::to_string(flags & 0x7f) + " (another MCU: build it for the Arduino Mega 2560)");
  }
  avr_global_logger_set(QuietElfLogger);
  elf_firmware_t fw{};
  if (elf_read_firmware(elf.c_str(), &fw) != 0) throw FirmwareError(where + "expected a loadable AVR ELF, simavr could not read it");
  FreeElfFirmware(fw);
  FirmwareInfo info;
  if (fw.mmcu[0] && std::string(fw.mmcu) != "atmega2560") {
    throw FirmwareError(where + "expected firmware for atmega2560, its .mmcu section names " + std::string(fw.mmcu));
  }
  info.sha256 = Sha256(b);
  return info;
}

void BuildSketch(const std::filesystem::path& sketch, const std::filesystem::path& elf) {
  const std::filesystem::path script = std::filesystem::path(VESSELSIM_SOURCE_DIR) / "tools" / "build_firmware.sh";
  const std::string command = "sh " + Quoted(script.string()) + " " + Quoted(sketch.string()) + " " + Quoted(elf.string()) + " 2>&1";
  FILE* p = popen(command.c_str(), "r");
  if (!p) throw FirmwareError("firmware " + sketch.string() + ": could not start " + script.string());
  std::string output;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) output.append(buf.data(), n);
  const int status = pclose(p);
  if (status != 0) {
    throw FirmwareError("firmware " + sketch.string() + ": expected a sketch that builds for the Arduino Mega 2560, "
                        "found compiler errors:\n" + output);
  }
}

std::filesystem::path CachedSketchElf(const std::filesystem::path& sketch, const std::filesystem::path& cache) {
  if (!std::filesystem::is_directory(sketch)) throw FirmwareError("firmware " + sketch.string() + ": expected a sketch folder, found none");
  std::vector<std::filesystem::path> sources;
  for (const auto& e : std::filesystem::directory_iterator(sketch)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".ino" || ext == ".h" || ext == ".hpp" || ext == ".c" || ext == ".cpp")) sources.push_back(e.path());
  }
  std::sort(sources.begin(), sources.end());
  std::string all = std::filesystem::absolute(sketch).string();
  for (const auto& s : sources) all += s.filename().string() + '\0' + ReadBytes(s) + '\0';
  const std::filesystem::path elf = cache / (Sha256(all).substr(0, 16) + ".elf");
  if (std::filesystem::exists(elf)) return elf;
  std::filesystem::create_directories(cache);
  BuildSketch(sketch, elf);
  return elf;
}

}  // namespace vesselsim::board
