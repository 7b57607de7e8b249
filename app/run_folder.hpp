#pragma once
// A command's output folder: -o DIR, or runs/<default name>. Every file in it is written whole or not
// at all (record::WriteFileAtomically), so an interrupted command never leaves a file that looks whole.
#include <string>

namespace vesselsim::app {

// The folder a command writes: `output` (the -o value), or runs/<default_name> when it is empty.
std::string OutputFolder(const std::string& output, const std::string& default_name);

// Checks, writing nothing, that `dir` can be a command's output folder: it, or the nearest of its
// parents that exists, is a folder this user can write (a read-only file system is found too). Throws
// OutputFolderError (exit 2) naming the folder and the cause. Commands call it before their work.
void ProbeOutputFolder(const std::string& dir);

// Copyable.
class RunFolder {
 public:
  // Creates the folder: `output` (the -o value), or runs/<default_name> when it is empty. Commands
  // construct it only once their work has succeeded, so bad input writes nothing (and probe it first:
  // ProbeOutputFolder). Throws record::WriteError when it cannot be created.
  RunFolder(const std::string& output, const std::string& default_name);

  const std::string& dir() const { return dir_; }
  std::string Path(const std::string& name) const;  // dir/name
  // Writes dir/name atomically; returns its path. Throws record::WriteError when it cannot.
  std::string Write(const std::string& name, const std::string& content) const;

 private:
  std::string dir_;
};

}  // namespace vesselsim::app
