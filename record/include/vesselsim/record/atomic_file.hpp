#pragma once
// Whole-file writes that never leave a half-written file that looks whole (DESIGN.md, outputs), and
// whose every write is checked (issue #11: a full disk once cut a file short and the run exited 0).
#include <stdexcept>
#include <string>

namespace vesselsim::record {

// A file that could not be written: its path and the cause (the system's message: "No space left on
// device", "Read-only file system", ...).
class WriteError : public std::runtime_error {
 public:
  WriteError(const std::string& path, const std::string& cause);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Creates or truncates `path` and writes `content`, checking every write and the close. Throws
// WriteError; a file it could not finish is removed.
void WriteFileChecked(const std::string& path, const std::string& content);

// The content goes to a temporary name unique to this writer in the same folder, then is renamed over
// the target. Throws WriteError when the file cannot be written; the target is then untouched.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace vesselsim::record
