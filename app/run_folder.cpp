#include "run_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "command_errors.hpp"

namespace vesselsim::app {

namespace fs = std::filesystem;

std::string OutputFolder(const std::string& output, const std::string& default_name) {
  return output.empty() ? (fs::path("runs") / default_name).string() : output;
}

void ProbeOutputFolder(const std::string& dir) {
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec).lexically_normal();
  while (!fs::exists(fs::status(existing, ec)) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(fs::status(existing, ec))) {
    throw OutputFolderError(dir, "a folder (or a name to create one)", "'" + existing.string() + "', a file, not a folder");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw OutputFolderError(dir, "a folder this user can write", "'" + existing.string() + "': " + std::strerror(errno));
  }
}

}  // namespace vesselsim::app
