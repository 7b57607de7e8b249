#include "sweep_command.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "command_errors.hpp"
#include "jobs_option.hpp"
#include "progress_line.hpp"
#include "run_command.hpp"
#include "vesselsim/base/work_pool.hpp"
#include "vesselsim/experiments/sweep.hpp"
#include "vesselsim/pictures/sweep_plots.hpp"
#include "vesselsim/record/atomic_file.hpp"
#include "vesselsim/render/image.hpp"
#include "vesselsim/scenario/sweep_spec.hpp"

namespace vesselsim::app {
namespace {

namespace fs = std::filesystem;
using experiments::SweepRun;
using nlohmann::json;

std::string OutputDir(const SweepArgs& a, const scenario::SweepSpec& spec) {
  return a.out_dir.empty() ? (fs::path("runs") / spec.name).string() : a.out_dir;
}

std::string RunDir(const std::string& dir, const SweepRun& r) { return (fs::path(dir) / "runs" / r.id).string(); }

// Before anything runs: the folder can be made and written, and holds no other sweep.
void ProbeFolder(const std::string& dir, const json& plan) {
  const auto refuse = [&](const std::string& expected, const std::string& found) {
    throw scenario::InputError({{{dir, 0, 0, "-o"}, expected, found, {}}});
  };
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "runs", ec);
  if (ec) refuse("a folder that can be created", ec.message());
  const fs::path probe = fs::path(dir) / (".probe-" + std::to_string(::getpid()));
  if (!(std::ofstream(probe) << "probe\n")) refuse("a folder this user can write", "a write failed");
  fs::remove(probe, ec);
  std::ifstream existing(fs::path(dir) / "sweep.json");
  if (!existing) return;
  json old;
  try {
    old = json::parse(existing);
  } catch (const json::exception&) {
    return;  // a torn plan of a dead sweep: rewritten below
  }
  if (old.value("runs", json::array()) != plan["runs"]) {
    refuse("a new folder or this sweep's own (to resume it)", "the folder of another sweep (its sweep.json lists other runs)");
  }
}

// One run, in this process: `vesselsim run` into DIR/runs/<id> with the run's overrides, then its
// outcome, written last.
int RunTask(const scenario::SweepSpec& spec, const SweepRun& run, const std::string& dir, std::ostream& out, std::ostream& err) {
  RunArgs r;
  r.scenario = spec.scenario;
  r.out_dir = RunDir(dir, run);
  r.quiet = true;
  r.no_plots = !spec.run_plots;
  r.overrides = run.overrides;
  experiments::SweepOutcome outcome;
  try {
    outcome.exit_code = DoRun(r, out, err);
  } catch (const scenario::InputError& e) {
    outcome = {{}, kBadInput, e.what()};
  } catch (const std::exception& e) {
    outcome = {{}, kInternal, e.what()};
  }
  outcome.status = experiments::SweepStatusOfExitCode(outcome.exit_code);  // the one mapping, for children too
  fs::create_directories(r.out_dir);
  record::WriteFileAtomically((fs::path(r.out_dir) / "sweep_run.json").string(),
                              experiments::SweepOutcomeJson(run, outcome).dump(2) + "\n");
  if (!outcome.message.empty()) err << outcome.message << "\n";
  return outcome.exit_code;
}

// The last lines of a child's log, for the outcome of a run that died without writing one.
std::string LogTail(const std::string& path) {
  std::ifstream in(path);
  std::string line, tail;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (std::size_t i = lines.size() > 5 ? lines.size() - 5 : 0; i < lines.size(); ++i) tail += lines[i] + "\n";
  return tail;
}

// The pending runs, `jobs` child processes at a time, each reported as it ends.
void RunLocally(const SweepArgs& a, const std::string& dir, const std::vector<SweepRun>& pending, std::size_t total,
               std::ostream& out, std::ostream& err) {
  std::mutex print;
  std::size_t done = 0;
  ProgressLine progress(err, "sweep", "runs", !a.quiet);
  base::WorkPool pool(CheckedJobs(a.jobs));
  const std::string self = SelfExecutable();
  pool.ParallelFor(pending.size(), [&](std::size_t k) {
    const SweepRun& run = pending[k];
    // The child's log waits beside the run folder: the child publishes its folder whole (staged_folder.hpp),
    // which would take a file of ours inside it away. It goes in once the child has ended.
    std::string hidden_log = ".";  // appended: GCC 12 warns falsely (-Wrestrict) on "." + std::string
    hidden_log += run.id;
    hidden_log += ".task.log";
    const std::string run_dir = RunDir(dir, run), pending_log = (fs::path(dir) / "runs" / hidden_log).string();
    const auto start = std::chrono::steady_clock::now();
    const int code = RunChild({self, "sweep", a.sweep_file, "-o", dir, "--task", std::to_string(run.index), "-q"}, pending_log);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fs::create_directories(run_dir);
    const std::string log = (fs::path(run_dir) / "task.log").string();
    fs::rename(pending_log, log);
    std::optional<experiments::SweepOutcome> outcome = experiments::ReadSweepOutcome(run_dir, run);
    if (!outcome) {  // it died before saying how it ended
      outcome = experiments::SweepOutcome{experiments::SweepStatusOfExitCode(code), code, "the run's process ended without an outcome:\n" + LogTail(log)};
      record::WriteFileAtomically((fs::path(run_dir) / "sweep_run.json").string(), experiments::SweepOutcomeJson(run, *outcome).dump(2) + "\n");
    }
    const std::lock_guard<std::mutex> lock(print);
    ++done;
    if (!a.quiet) {
      progress.Clear();  // the run's line goes where the progress line was, which is drawn again below it
      out << "  [" << done << "/" << pending.size() << "] run " << run.id << " (" << run.index + 1 << " of " << total << "): "
          << outcome->status << ", " << std::setprecision(3) << seconds << " s\n" << std::flush;
      progress.Update(static_cast<double>(done), static_cast<double>(pending.size()));
    }
  });
}

// "0-3,5,7-9": the array indices of the pending runs, ranges joined.
std::string ArrayIndices(const std::vector<SweepRun>& pending) {
  std::string s;
  for (std::size_t i = 0; i < pending.size();) {
    std::size_t j = i;
    while (j + 1 < pending.size() && pending[j + 1].index == pending[j].index + 1) ++j;
    if (!s.empty()) s += ",";
    s += std::to_string(pending[i].index);
    if (j > i) s += "-" + std::to_string(pending[j].index);
    i = j + 1;
  }
  return s;
}

// DIR/sweep.sbatch: one array task a pending run, each the same --task command as a local run.
std::string SbatchScript(const SweepArgs& a, const scenario::SweepSpec& spec, const std::string& dir,
                         const std::vector<SweepRun>& pending) {
  const std::string abs_dir = fs::absolute(dir).string();
  std::ostringstream s;
  s << "#!/bin/bash\n# Written by vesselsim sweep --slurm: one array task per pending run of " << spec.path << ".\n"
    << "#SBATCH --job-name=vesselsim-" << spec.name << "\n"
    << "#SBATCH --array=" << ArrayIndices(pending) << (a.array_max > 0 ? "%" + std::to_string(a.array_max) : "") << "\n"
    << "#SBATCH --output=" << abs_dir << "/slurm/%A_%a.out\n"
    << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  if (!a.partition.empty()) s << "#SBATCH --partition=" << a.partition << "\n";
  if (!a.time_limit.empty()) s << "#SBATCH --time=" << a.time_limit << "\n";
  s << "exec " << SelfExecutable() << " sweep " << fs::absolute(a.sweep_file).string() << " -o " << abs_dir
    << " --task \"$SLURM_ARRAY_TASK_ID\" -q\n";
  return s.str();
}

int SubmitToSlurm(const SweepArgs& a, const scenario::SweepSpec& spec, const std::string& dir,
                  const std::vector<SweepRun>& pending, std::ostream& out, std::ostream& err) {
  fs::create_directories(fs::path(dir) / "slurm");
  const std::string script = (fs::path(dir) / "sweep.sbatch").string();
  record::WriteFileAtomically(script, SbatchScript(a, spec, dir, pending));
  if (a.no_submit) {
    if (!a.quiet) out << "  wrote " << script << " (submit it with: sbatch " << script << ")\n";
    return kOk;
  }
  const CapturedOutput r = RunAndCapture({"sbatch", "--parsable", script});
  if (r.code != 0) {
    err << "vesselsim: sbatch failed (exit " << r.code << ") for " << script << "\n" << r.out;
    return kInternal;
  }
  const std::string job = r.out.substr(0, r.out.find_first_of(";\n"));
  record::WriteFileAtomically((fs::path(dir) / "slurm_job.txt").string(), job + "\n");
  if (!a.quiet) {
    out << "  submitted Slurm job " << job << ": " << pending.size() << " array tasks (" << script << ")\n"
        << "  when it is done: vesselsim sweep collect " << dir << "\n";
  }
  return kOk;
}

int Collect(const std::string& dir, const std::string& table_path, bool quiet, std::ostream& out, std::ostream& err) {
  const experiments::SweepTable t = experiments::CollectSweep(dir);
  const std::string table = table_path.empty() ? (fs::path(dir) / "sweep.csv").string() : table_path;
  record::WriteFileAtomically(table, t.ToCsv());
  std::map<std::string, int> statuses;
  const auto status_column = static_cast<std::size_t>(1 + t.axis_columns.size());
  for (const auto& row : t.rows) ++statuses[row[status_column]];
  if (!quiet) {
    out << "  " << t.rows.size() << " runs:";
    for (const auto& [status, n] : statuses) out << " " << n << " " << status;
    out << "\n  wrote " << table << "\n";
  }
  try {
    const auto files = pictures::WriteSweepPlots(t, (fs::path(dir) / "plots").string());
    if (!quiet && !files.empty()) out << "  wrote " << files.size() << " plots to " << (fs::path(dir) / "plots").string() << "\n";
  } catch (const render::RenderError& e) {
    err << "vesselsim: no plots: " << e.what() << "\n";
    return kPicturesFailed;
  }
  return statuses.size() == 1 && statuses.count("ok") ? kOk : kAbnormal;
}

}  // namespace

void AddSweepCommand(CLI::App& app, Command& selected) {
  const auto a = std::make_shared<SweepArgs>();  // owned by the callbacks, so they live as long as app
  const auto c = std::make_shared<SweepCollectArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "the runs of a sweep file, N at a time or on Slurm; `sweep collect DIR` tabulates them");
  cmd->add_option("sweep", a->sweep_file, "sweep YAML file (sweeps/*.yaml)");
  cmd->add_option("-o,--output", a->out_dir, "sweep folder (default runs/<sweep name>)");
  AddJobsOption(*cmd, a->jobs);
  cmd->add_flag("-q,--quiet", a->quiet, "print nothing on success");
  cmd->add_option("--task", a->task, "run only run I of the plan (what each Slurm array task runs)");
  cmd->add_flag("--slurm", a->slurm, "write DIR/sweep.sbatch, an array job of the pending runs, and submit it");
  cmd->add_flag("--no-submit", a->no_submit, "with --slurm: write the script only");
  cmd->add_option("--partition", a->partition, "with --slurm: sbatch --partition");
  cmd->add_option("--time", a->time_limit, "with --slurm: sbatch --time (e.g. 00:30:00)");
  cmd->add_option("--array-max", a->array_max, "with --slurm: at most M array tasks at once");
  CLI::App* collect = cmd->add_subcommand("collect", "DIR/sweep.csv (one row a run) and plots of a sweep folder");
  collect->add_option("dir", c->dir, "sweep folder")->required();
  collect->add_option("-o,--output", c->table, "the table (default DIR/sweep.csv)");
  collect->add_flag("-q,--quiet", c->quiet, "print nothing on success");
  SelectWhenParsed(*collect, selected, [c](std::ostream& out, std::ostream& err) { return DoSweepCollect(*c, out, err); });
  cmd->callback([&selected, a, collect] {
    if (collect->parsed()) return;  // `sweep collect` selected its own work
    selected = [a](std::ostream& out, std::ostream& err) { return DoSweep(*a, out, err); };
  });
}

int DoSweep(const SweepArgs& a, std::ostream& out, std::ostream& err) {
  if (a.sweep_file.empty()) throw CommandLineError("sweep", "a sweep file (or: sweep collect DIR)", "none");
  const scenario::SweepSpec spec = scenario::LoadSweep(a.sweep_file);
  const std::vector<SweepRun> runs = experiments::ExpandSweep(spec);
  const std::string dir = OutputDir(a, spec);
  if (a.task) {
    if (*a.task < 0 || static_cast<std::size_t>(*a.task) >= runs.size()) {
      throw CommandLineError("--task", "a run index in 0.." + std::to_string(runs.size() - 1), std::to_string(*a.task));
    }
    return RunTask(spec, runs[static_cast<std::size_t>(*a.task)], dir, out, err);
  }
  if (a.array_max < 0) throw CommandLineError("--array-max", "0 (no limit) or more", std::to_string(a.array_max));
  CheckedJobs(a.jobs);
  experiments::CheckSweep(spec, runs);
  const json plan = experiments::SweepPlanJson(spec, runs);
  ProbeFolder(dir, plan);
  record::WriteFileAtomically((fs::path(dir) / "sweep.json").string(), plan.dump(2) + "\n");
  std::vector<SweepRun> pending;
  for (const SweepRun& r : runs) {
    const auto outcome = experiments::ReadSweepOutcome(RunDir(dir, r), r);
    if (!outcome || outcome->status == "crashed") pending.push_back(r);
  }
  if (!a.quiet) {
    out << "vesselsim sweep: " << spec.name << ", " << runs.size() << " runs of " << spec.scenario << " into " << dir << ": "
        << runs.size() - pending.size() << " done before, " << pending.size() << " to run\n";
  }
  if (a.slurm) return pending.empty() ? Collect(dir, "", a.quiet, out, err) : SubmitToSlurm(a, spec, dir, pending, out, err);
  RunLocally(a, dir, pending, runs.size(), out, err);
  return Collect(dir, "", a.quiet, out, err);
}

int DoSweepCollect(const SweepCollectArgs& a, std::ostream& out, std::ostream& err) {
  return Collect(a.dir, a.table, a.quiet, out, err);
}

}  // namespace vesselsim::app
