#pragma once
// A run folder that is one consistent set (issue #11): the run writes everything into a staging folder
// beside the destination (.NAME.staging.<pid>.<random>), and Publish() puts it in the destination's
// place in one rename (an exchange where a previous run's folder is there: a reader sees the old set
// or the new one, never files of both). A lock file beside it (.NAME.lock, flock) refuses a second
// run into a folder a live run holds; staging folders of runs whose process is gone are removed.
// The checks happen when it is constructed, before the simulation, so that a folder that cannot be
// written costs no simulated time. Every command that writes a folder of results (run, rao,
// calibrate, manoeuvre) writes it so, closed by a summary.json (PublishWithSummary).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vesselsim::app {

// Not copyable or movable: it owns the lock and the staging folder.
class StagedFolder {
 public:
  // Refuses, with a scenario::InputError naming the folder and the cause (exit 2): a destination that
  // is a file, the current folder or one above it, a folder that is neither empty nor a run folder
  // (one with a summary.json or a sweep's sweep_run.json: a new run replaces it whole), a folder a
  // live run holds, a parent that cannot be created or written. `also_replaceable`: files that mark a
  // folder of this command written before it had a summary.json (rao.json), replaced whole too.
  explicit StagedFolder(const std::string& destination, const std::vector<std::string>& also_replaceable = {});
  ~StagedFolder();  // removes the staging folder if it was not published, releases the lock
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::string& destination() const { return destination_; }
  const std::string& staging() const { return staging_; }
  std::string Path(const std::string& name) const;         // staging/name
  std::string FinalPath(const std::string& name) const;    // destination/name, where it will be
  // Writes staging/name; throws WriteError (write_error.hpp) naming the file and the cause.
  void Write(const std::string& name, const std::string& content) const;
  // Puts the staging folder in the destination's place; a previous run's folder there is removed.
  void Publish();
  // Writes summary.json last, `summary` with the folder's `run_id` and every other file in `files`
  // (size, SHA-256: record/run_manifest.hpp), so a reader can check the set; then Publish().
  void PublishWithSummary(nlohmann::json summary);

 private:
  std::string destination_, staging_;
  int lock_fd_ = -1;
  bool published_ = false;
};

// The summary.json of a command's folder that is not a run's (rao, calibrate, manoeuvre): the
// `command` and its `scenario_path` (absolute, as a run's), to which PublishWithSummary adds the rest.
nlohmann::json CommandSummary(const std::string& command, const std::string& scenario_path);

}  // namespace vesselsim::app
