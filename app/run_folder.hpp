#pragma once
// A command's output folder: -o DIR, or runs/<default name>, and its probe. The folder itself is a
// StagedFolder (staged_folder.hpp): filled beside it and published whole.
#include <string>

namespace vesselsim::app {

// The folder a command writes: `output` (the -o value), or runs/<default_name> when it is empty.
std::string OutputFolder(const std::string& output, const std::string& default_name);

// Checks, writing nothing, that `dir` can be a command's output folder: it, or the nearest of its
// parents that exists, is a folder this user can write (a read-only file system is found too). Throws
// OutputFolderError (exit 2) naming the folder and the cause. Commands call it before their work.
void ProbeOutputFolder(const std::string& dir);

}  // namespace vesselsim::app
