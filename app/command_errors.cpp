#include "command_errors.hpp"

#include "command.hpp"

namespace vesselsim::app {

scenario::InputError CommandLineError(const std::string& flag, const std::string& expected, const std::string& found) {
  return scenario::InputError({{{"command line", 0, 0, flag}, expected, found, {}}});
}

scenario::InputError OutputFolderError(const std::string& folder, const std::string& expected, const std::string& found) {
  return scenario::InputError({{{folder, 0, 0, "output folder"}, expected, found, {}}});
}

int ReportBadInput(std::ostream& err, const std::string& command, const std::string& message) {
  err << "vesselsim" << (command.empty() ? "" : " " + command) << ": " << message << "\n";
  return kBadInput;
}

}  // namespace vesselsim::app
