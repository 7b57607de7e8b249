#include "manoeuvre_command.hpp"

#include <iomanip>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_errors.hpp"
#include "number_list.hpp"
#include "progress_line.hpp"
#include "run_folder.hpp"
#include "staged_folder.hpp"
#include "vesselsim/experiments/manoeuvre.hpp"
#include "vesselsim/scenario/scenario.hpp"

namespace vesselsim::app {
namespace {

void PrintManoeuvre(const std::string& type, const std::string& name, const std::vector<experiments::ManoeuvreTest>& tests,
                    const StagedFolder& folder, std::ostream& out) {
  out << "vesselsim manoeuvre " << type << ": " << name << "\n";
  for (const auto& t : tests) {
    out << "  " << t.name << ":";
    for (const auto& [key, value] : t.figures.items()) {
      if (value.is_number_float()) out << " " << key << " " << std::setprecision(4) << value.get<double>() << ",";
    }
    out << "\n    Nomoto: K " << t.nomoto.K << " rad/s per N m, T " << t.nomoto.T << " s; second order K " << t.nomoto.K2
        << ", T1 " << t.nomoto.T1 << ", T2 " << t.nomoto.T2 << ", T3 " << t.nomoto.T3 << " s\n";
  }
  out << "  wrote " << folder.FinalPath("manoeuvre.json") << " and the logs\n";
}

}  // namespace

void AddManoeuvreCommand(CLI::App& app, Command& selected) {
  const auto a = std::make_shared<ManoeuvreArgs>();  // owned by the callback, so it lives as long as app
  CLI::App* cmd = app.add_subcommand("manoeuvre", "zig-zag, turning circle or yaw step on the 6-DOF boat, with Nomoto identification");
  cmd->add_option("type", a->type, "zigzag, turn or step")->required()->check(CLI::IsMember({"zigzag", "turn", "step"}));
  cmd->add_option("scenario", a->scenario, "scenario YAML file (its vessel and autopilot gains)")->required();
  cmd->add_option("--angles", a->angles, "rudder degrees, comma-separated (zigzag default 10,20; step 10; turn 35)");
  cmd->add_option("--approach", a->approach, "straight approach before the manoeuvre [s]")->check(CLI::Range(1.0, 3600.0));
  cmd->add_option("--duration", a->duration, "duration after the approach [s]")->check(CLI::Range(5.0, 36000.0));
  cmd->add_option("-o,--output", a->out_dir, "output folder (default runs/<scenario name>_<type>)");
  cmd->add_flag("--json", a->json, "print JSON");
  SelectWhenParsed(*cmd, selected, [a](std::ostream& out, std::ostream& err) { return DoManoeuvre(*a, out, err); });
}

int DoManoeuvre(const ManoeuvreArgs& a, std::ostream& out, std::ostream& err) {
  const scenario::Scenario scenario = scenario::LoadScenario(a.scenario);
  experiments::ManoeuvreOptions o;
  if (!a.angles.empty()) {
    o.angles_deg = ParseNumberList(a.angles, "--angles");
    for (double z : o.angles_deg) {
      if (!(z > 0 && z <= 35)) throw CommandLineError("--angles", "rudder degrees in (0, 35]", a.angles);
    }
  }
  o.approach_s = a.approach;
  o.duration_s = a.duration;
  // Before the work (a folder that cannot be written costs nothing), published whole (staged_folder.hpp).
  StagedFolder folder(OutputFolder(a.out_dir, scenario.name + "_" + a.type), {"manoeuvre.json"});
  const auto tests = [&] {
    ProgressLine progress(err, "manoeuvre", "tests", true);
    o.progress = [&](std::size_t done, std::size_t total) { progress.Update(static_cast<double>(done), static_cast<double>(total)); };
    return experiments::RunManoeuvre(scenario, a.type, o);
  }();
  const nlohmann::json j = experiments::ManoeuvreJson(tests);
  for (std::size_t i = 0; i < tests.size(); ++i) folder.Write("log_" + std::to_string(i + 1) + ".csv", tests[i].run.log.ToText());
  folder.Write("manoeuvre.json", j.dump(2) + "\n");
  folder.PublishWithSummary(CommandSummary("manoeuvre " + a.type, a.scenario));
  if (a.json) {
    out << j.dump(2) << "\n";
  } else {
    PrintManoeuvre(a.type, scenario.name, tests, folder, out);
  }
  return kOk;
}

}  // namespace vesselsim::app
