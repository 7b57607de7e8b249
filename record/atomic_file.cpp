#include "vesselsim/record/atomic_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "vesselsim/base/unique_name.hpp"
#include "vesselsim/record/streamed_file.hpp"

namespace vesselsim::record {

WriteError::WriteError(const std::string& path, const std::string& cause)
    : std::runtime_error("cannot write '" + path + "': " + cause), path_(path) {}

void WriteFileChecked(const std::string& path, const std::string& content) {
  StreamedFile file(path);  // throws before anything is created
  try {
    file.Append(content);
    file.Close();
  } catch (const WriteError&) {
    ::unlink(path.c_str());  // a file cut short must not stay
    throw;
  }
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::string hidden = ".";  // a dot-file, so a crashed run's leftover never looks like output
  hidden += target.filename().string();
  hidden += ".tmp" + base::UniqueSuffix();
  const fs::path temporary = target.parent_path() / hidden;
  WriteFileChecked(temporary.string(), content);
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw WriteError(path, "cannot rename " + temporary.string() + " onto it: " + ec.message());
  }
}

}  // namespace vesselsim::record
