#include "firmware_command.hpp"

#include <filesystem>
#include <memory>

#include "command_errors.hpp"
#include "vesselsim/board/firmware_elf.hpp"

namespace vesselsim::app {

void AddFirmwareCommand(CLI::App& app, Command& selected) {
  CLI::App* firmware = app.add_subcommand("firmware", "the boat's Arduino Mega sketch for the emulated board");
  firmware->require_subcommand(1);
  CLI::App* build = firmware->add_subcommand("build", "build a sketch folder into an ATmega2560 ELF (Debian's Arduino core)");
  auto a = std::make_shared<FirmwareBuildArgs>();
  build->add_option("DIR", a->sketch, "the sketch folder (its .ino, .h, .c, .cpp)")->required();
  build->add_option("-o,--output", a->output, "the ELF to write (default: DIR/build/<folder>.elf)");
  SelectWhenParsed(*build, selected, [a](std::ostream& out, std::ostream& err) { return DoFirmwareBuild(*a, out, err); });
}

int DoFirmwareBuild(const FirmwareBuildArgs& a, std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  const fs::path sketch = fs::absolute(a.sketch).lexically_normal();
  if (!fs::is_directory(sketch)) return ReportBadInput(err, "firmware build", "expected a sketch folder, found no folder " + a.sketch);
  const fs::path name = sketch.filename().empty() ? sketch.parent_path().filename() : sketch.filename();
  const fs::path elf = a.output.empty() ? sketch / "build" / (name.string() + ".elf") : fs::absolute(a.output);
  try {
    if (!elf.parent_path().empty()) fs::create_directories(elf.parent_path());
    board::BuildSketch(sketch, elf);
    const board::FirmwareInfo info = board::CheckFirmwareElf(elf);
    out << elf.string() << "\n" << info.mcu << ", sha256 " << info.sha256 << "\n";
  } catch (const board::FirmwareError& e) {
    return ReportBadInput(err, "firmware build", e.what());
  }
  return kOk;
}

}  // namespace vesselsim::app
