#include "staged_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "command_errors.hpp"
#include "run_folder.hpp"
#include "vesselsim/base/unique_name.hpp"
#include "vesselsim/record/atomic_file.hpp"
#include "vesselsim/record/run_manifest.hpp"

namespace vesselsim::app {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Refuse(const std::string& folder, const std::string& expected, const std::string& found) {
  throw OutputFolderError(folder, expected, found);
}

// ".NAME<kind>": the hidden names beside the destination (built by appending: GCC 12 warns falsely,
// -Wrestrict, on "." + std::string).
std::string Hidden(const std::string& name, const std::string& kind) {
  std::string hidden = ".";
  hidden += name;
  hidden += kind;
  return hidden;
}

// "'PATH': CAUSE", appended for the same reason.
std::string Quoted(const std::string& path, const std::string& cause) {
  std::string text = "'";
  text += path;
  text += "': ";
  text += cause;
  return text;
}

// The destination as an absolute path without a trailing separator ("out/" is "out").
fs::path Normalised(const std::string& destination) {
  fs::path p = fs::absolute(destination).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  if (!p.has_filename() || p == p.root_path()) Refuse(destination, "a folder that a run may fill", "the root folder");
  return p;
}

// What may be replaced by a run: nothing, an empty folder, or a run folder (a run's summary.json, a
// sweep's sweep_run.json). Anything else is someone's folder, which a run never removes.
void CheckReplaceable(const fs::path& dest, const std::vector<std::string>& also_replaceable) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(dest, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) Refuse(dest.string(), "a folder (or a name to create one)", "a file or a link, not a plain folder");
  const fs::path here = fs::current_path().lexically_normal();
  const auto [end, rest] = std::mismatch(dest.begin(), dest.end(), here.begin(), here.end());
  if (end == dest.end()) Refuse(dest.string(), "a folder other than the current one or one above it", Quoted(here.string(), "the current folder is inside it"));
  if (fs::is_empty(dest, ec) || fs::exists(dest / "summary.json") || fs::exists(dest / "sweep_run.json")) return;
  for (const std::string& marker : also_replaceable) {
    if (fs::exists(dest / marker)) return;
  }
  Refuse(dest.string(), "a new folder, an empty one or a run folder (a new run replaces it whole)",
         "a folder with other files and no summary.json");
}

// The pid in ".NAME.staging.<pid>.<count>.<random>" (and ".NAME.replaced.<pid>..."); 0 if there is none.
long PidOf(const std::string& entry, const std::string& prefix) {
  if (entry.rfind(prefix, 0) != 0) return 0;
  return std::strtol(entry.c_str() + prefix.size() + 1, nullptr, 10);  // + 1: the suffix's leading dot
}

// Staging folders of runs into this destination whose process is gone (a kill -9, a power cut).
void RemoveStaleStaging(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string file = entry.path().filename().string();
    for (const char* kind : {".staging", ".replaced"}) {
      const std::string prefix = Hidden(name, kind);
      const long pid = PidOf(file, prefix);
      if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
    }
  }
}

// flock on parent/.NAME.lock, held as long as the file descriptor is open; -1 thrown as a refusal.
int Lock(const fs::path& parent, const std::string& name, const std::string& dest) {
  const fs::path lock_path = parent / Hidden(name, ".lock");
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) Refuse(dest, "a folder this user can write", Quoted(lock_path.string(), std::strerror(errno)));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {};
    const ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
    ::close(fd);
    const std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "?";
    Refuse(dest, "a folder no other run is writing", "a live run (pid " + pid.substr(0, pid.find('\n')) + ") holds it");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const std::string cause = std::strerror(errno);
    ::close(fd);
    Refuse(dest, "a folder this user can write", Quoted(lock_path.string(), cause));
  }
  return fd;
}

}  // namespace

StagedFolder::StagedFolder(const std::string& destination, const std::vector<std::string>& also_replaceable) : destination_(fs::path(destination).lexically_normal().string()) {
  if (destination_.size() > 1 && destination_.back() == '/') destination_.pop_back();
  ProbeOutputFolder(destination);
  const fs::path dest = Normalised(destination);
  const fs::path parent = dest.parent_path();
  const std::string name = dest.filename().string();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) Refuse(destination, "a folder that can be created", Quoted(parent.string(), ec.message()));
  lock_fd_ = Lock(parent, name, destination);
  try {
    CheckReplaceable(dest, also_replaceable);
    RemoveStaleStaging(parent, name);
    const fs::path staging = parent / Hidden(name, ".staging" + base::UniqueSuffix());
    if (!fs::create_directory(staging, ec)) Refuse(destination, "a folder this user can write", Quoted(staging.string(), ec.message()));
    staging_ = staging.string();
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
}

StagedFolder::~StagedFolder() {
  std::error_code ignored;
  if (!published_) fs::remove_all(staging_, ignored);
  ::close(lock_fd_);
}

std::string StagedFolder::Path(const std::string& name) const { return (fs::path(staging_) / name).string(); }

std::string StagedFolder::FinalPath(const std::string& name) const { return (fs::path(destination_) / name).string(); }

void StagedFolder::Write(const std::string& name, const std::string& content) const { record::WriteFileChecked(Path(name), content); }

nlohmann::json CommandSummary(const std::string& command, const std::string& scenario_path) {
  return {{"command", command}, {"scenario_path", fs::absolute(scenario_path).string()}};
}

void StagedFolder::PublishWithSummary(nlohmann::json summary) {
  summary["run_id"] = record::NewRunId();
  summary["files"] = record::FileManifest(staging_, "summary.json");
  Write("summary.json", summary.dump(2) + "\n");
  Publish();
}

void StagedFolder::Publish() {
  const fs::path dest = Normalised(destination_);
  // Where a previous run's folder is, the two are exchanged in one step (Linux renameat2), and the old
  // one, now under the staging name, is removed; a file system without the exchange gets two renames.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dest.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno == ENOENT) {
      if (::rename(staging_.c_str(), dest.c_str()) != 0) throw record::WriteError(dest.string(), std::strerror(errno));
      published_ = true;
      return;
    }
    const fs::path replaced = dest.parent_path() / Hidden(dest.filename().string(), ".replaced" + base::UniqueSuffix());
    if (::rename(dest.c_str(), replaced.c_str()) != 0 || ::rename(staging_.c_str(), dest.c_str()) != 0) {
      throw record::WriteError(dest.string(), std::strerror(errno));
    }
    published_ = true;
    std::error_code ignored;
    fs::remove_all(replaced, ignored);
    return;
  }
  published_ = true;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);  // the previous run's folder, now under the staging name
}

}  // namespace vesselsim::app
