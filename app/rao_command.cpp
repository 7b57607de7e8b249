#include "rao_command.hpp"

#include <iomanip>
#include <memory>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_errors.hpp"
#include "jobs_option.hpp"
#include "progress_line.hpp"
#include "run_folder.hpp"
#include "staged_folder.hpp"
#include "vesselsim/experiments/rao_sweep.hpp"
#include "vesselsim/scenario/scenario.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::app {
namespace {

// "A:B:N": N periods from A to B inclusive.
std::vector<double> ParsePeriods(const std::string& text) {
  double a = 0, b = 0;
  int n = 0;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  in >> a >> c1 >> b >> c2 >> n;
  const bool whole = in && (in >> std::ws).peek() == std::char_traits<char>::eof();  // no trailing junk
  // The periods a scenario's regular wave may have (waves.period_s): 0.2 to 60 s.
  if (!whole || c1 != ':' || c2 != ':' || !(a >= 0.2) || !(b >= a) || !(b <= 60) || n < 1 || n > 1000 || (n == 1 && b != a)) {
    throw CommandLineError("--periods", "A:B:N with 0.2 <= A <= B <= 60 s (a regular wave's range) and 1 <= N <= 1000", "'" + text + "'");
  }
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
  return out;
}

void PrintRao(const RaoArgs& a, const std::string& name, const std::vector<experiments::RaoRow>& rows, const StagedFolder& folder,
              std::ostream& out) {
  out << "vesselsim rao: " << name << ", regular waves of " << a.height << " m\n"
      << "  period_s  heave_rao  roll_deg/m  pitch_deg/m\n";
  for (const auto& r : rows) {
    out << "  " << std::setw(8) << r.period_s << std::setw(11) << r.heave_rao << std::setw(12)
        << r.roll_rao_deg_per_m << std::setw(13) << r.pitch_rao_deg_per_m << (r.status == "ok" ? "" : "  " + r.status)
        << "\n";
  }
  out << "  wrote " << folder.FinalPath("rao.csv") << "\n  wrote " << folder.FinalPath("rao.json") << "\n";
}

}  // namespace

void AddRaoCommand(CLI::App& app, Command& selected) {
  const auto a = std::make_shared<RaoArgs>();  // owned by the callback, so it lives as long as app
  CLI::App* cmd = app.add_subcommand("rao", "response amplitude operators by a regular-wave sweep");
  cmd->add_option("scenario", a->scenario, "scenario YAML file (its vessel, depth and wave direction)")->required();
  cmd->add_option("--periods", a->periods, "A:B:N: N wave periods from A to B seconds")->required();
  cmd->add_option("--height", a->height, "regular wave height [m] (default 0.05)");
  cmd->add_option("-o,--output", a->out_dir, "output folder (default runs/<scenario name>_rao)");
  cmd->add_flag("-q,--quiet", a->quiet, "print nothing on success");
  AddJobsOption(*cmd, a->jobs);
  SelectWhenParsed(*cmd, selected, [a](std::ostream& out, std::ostream& err) { return DoRao(*a, out, err); });
}

int DoRao(const RaoArgs& a, std::ostream& out, std::ostream& err) {
  const scenario::Scenario scenario = scenario::LoadScenario(a.scenario);
  const std::vector<double> periods = ParsePeriods(a.periods);
  if (!(a.height > 0 && a.height <= 5)) throw CommandLineError("--height", "a wave height in (0, 5] m", std::to_string(a.height));
  sim::Compile(scenario);  // bad input is reported before any run
  // Before the work, so that a folder that cannot be written costs nothing; filled in its staging
  // folder and published whole with its summary.json (a folder of an earlier version, rao.json and
  // no summary, is replaced too).
  StagedFolder folder(OutputFolder(a.out_dir, scenario.name + "_rao"), {"rao.json"});
  experiments::RaoOptions options;
  options.wave_height = a.height;
  options.threads = CheckedJobs(a.jobs);
  const auto rows = [&] {
    ProgressLine progress(err, "rao", "periods", !a.quiet);
    options.progress = [&](std::size_t done, std::size_t total) { progress.Update(static_cast<double>(done), static_cast<double>(total)); };
    return experiments::RaoSweep(scenario, periods, options);
  }();
  folder.Write("rao.csv", experiments::RaoTable(rows).ToText());
  folder.Write("rao.json", experiments::RaoJson(rows).dump(2) + "\n");
  folder.PublishWithSummary(CommandSummary("rao", a.scenario));
  if (!a.quiet) PrintRao(a, scenario.name, rows, folder, out);
  return kOk;
}

}  // namespace vesselsim::app
