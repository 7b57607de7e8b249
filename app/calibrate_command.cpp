#include "calibrate_command.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command_errors.hpp"
#include "jobs_option.hpp"
#include "progress_line.hpp"
#include "run_folder.hpp"
#include "staged_folder.hpp"
#include "vesselsim/experiments/damping_calibration.hpp"
#include "vesselsim/record/csv_table.hpp"
#include "vesselsim/scenario/scenario.hpp"

namespace vesselsim::app {
namespace {

// "n,first,last,elapsed": a row of the paper's Table 1.
experiments::MeasuredDecay ReadTableRow(const std::string& row) {
  std::istringstream in(row);
  double n = 0, first = 0, last = 0, elapsed = 0;
  char c1 = 0, c2 = 0, c3 = 0;
  in >> n >> c1 >> first >> c2 >> last >> c3 >> elapsed;
  if (!in || c1 != ',' || c2 != ',' || c3 != ',' || n < 1 || n != std::floor(n) || !(first > last) || !(last > 0) ||
      !(elapsed > 0)) {
    throw CommandLineError("--table-row", "n,first,last,elapsed with n a whole number >= 1 and first > last > 0, elapsed > 0",
                           "'" + row + "'");
  }
  return experiments::FromTableRow(static_cast<int>(n), first, last, elapsed);
}

// A CSV of same-sign peaks: time [s], value; one cycle apart.
experiments::MeasuredDecay ReadPeaks(const std::string& csv) {
  const record::CsvTable t = record::ReadCsv(csv);
  if (t.columns.size() < 2 || t.rows.size() < 2) {
    throw scenario::InputError({{{csv, 1, 1, ""}, "a header and at least two rows: time, peak value", "fewer", {}}});
  }
  const std::vector<double> time = t.Column(0), value = t.Column(1);  // throw at a cell that is not a number
  experiments::MeasuredDecay m;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    m.peaks.push_back({time[i], value[i]});
    m.cycle.push_back(static_cast<int>(i));
  }
  return m;
}

experiments::MeasuredDecay ReadMeasured(const CalibrateArgs& a) {
  if (a.peaks.empty() == a.table_row.empty()) {
    throw CommandLineError("--peaks/--table-row", "exactly one of --peaks CSV or --table-row n,first,last,elapsed", "both or neither");
  }
  return a.table_row.empty() ? ReadPeaks(a.peaks) : ReadTableRow(a.table_row);
}

void PrintCalibration(const CalibrateArgs& a, const std::string& name, const experiments::CalibrationResult& r,
                      const StagedFolder& folder, std::ostream& out) {
  out << "vesselsim calibrate: " << name << ", " << a.signal << ", " << r.runs << " runs\n"
      << "  misfit (RMS of peaks / first peak): " << r.initial_misfit << " before, " << r.final_misfit << " after\n"
      << r.yaml << "  wrote " << folder.FinalPath("damping.yaml") << "\n";
  if (r.linear <= 0 || (!a.linear_only && r.quadratic <= 0)) {
    out << "  note: a coefficient sits at its lower bound 0: the scenario's other damping alone already takes\n"
           "  the measured decay or more (free it with --linear-only off, or lower the fixed coefficient)\n";
  }
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, Command& selected) {
  const auto a = std::make_shared<CalibrateArgs>();  // owned by the callback, so it lives as long as app
  CLI::App* cmd = app.add_subcommand("calibrate", "fit a DOF's damping so the simulated decay matches a measured one");
  cmd->add_option("scenario", a->scenario, "scenario YAML file (its vessel)")->required();
  cmd->add_option("--signal", a->signal, "heave, roll or pitch")->check(CLI::IsMember({"heave", "roll", "pitch"}));
  cmd->add_option("--peaks", a->peaks, "CSV of measured same-sign peaks: time [s], value [m or deg]");
  cmd->add_option("--table-row", a->table_row, "n,first,last,elapsed: a row of the paper's Table 1");
  cmd->add_flag("--linear-only", a->linear_only, "fit the linear damping only");
  cmd->add_flag("--inertia", a->inertia, "fit the added inertia too (matches the period)");
  cmd->add_option("-o,--output", a->out_dir, "output folder (default runs/<scenario name>_calibration)");
  cmd->add_flag("-q,--quiet", a->quiet, "print nothing on success");
  AddJobsOption(*cmd, a->jobs);
  SelectWhenParsed(*cmd, selected, [a](std::ostream& out, std::ostream& err) { return DoCalibrate(*a, out, err); });
}

int DoCalibrate(const CalibrateArgs& a, std::ostream& out, std::ostream& err) {
  const scenario::Scenario scenario = scenario::LoadScenario(a.scenario);
  const experiments::MeasuredDecay measured = ReadMeasured(a);
  experiments::CalibrationOptions o;
  o.signal = a.signal;
  o.fit_quadratic = !a.linear_only;
  o.fit_inertia = a.inertia;
  o.threads = CheckedJobs(a.jobs);
  // Before the work (a folder that cannot be written costs nothing), published whole (staged_folder.hpp).
  StagedFolder folder(OutputFolder(a.out_dir, scenario.name + "_calibration"), {"calibration.json"});
  const experiments::CalibrationResult r = [&] {
    ProgressLine progress(err, "calibrate", "trial runs at most", !a.quiet);
    o.progress = [&](std::size_t done, std::size_t total) { progress.Update(static_cast<double>(done), static_cast<double>(total)); };
    return experiments::CalibrateDamping(scenario, measured, o);
  }();
  const nlohmann::json j = {{"signal", a.signal}, {"linear", r.linear}, {"quadratic", r.quadratic},
                            {"added_inertia", r.added_inertia}, {"initial_misfit", r.initial_misfit},
                            {"final_misfit", r.final_misfit}, {"runs", r.runs}};
  folder.Write("calibration.json", j.dump(2) + "\n");
  folder.Write("damping.yaml", r.yaml);
  folder.PublishWithSummary(CommandSummary("calibrate", a.scenario));
  if (!a.quiet) PrintCalibration(a, scenario.name, r, folder, out);
  return kOk;
}

}  // namespace vesselsim::app
