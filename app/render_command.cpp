#include "render_command.hpp"

#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "vesselsim/record/csv_table.hpp"
#include "vesselsim/scenario/scenario.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::app {
namespace {

namespace fs = std::filesystem;

// The scenario a run folder's summary.json names, with the run's seed and time step, so that the
// vessel and the wave field are the run's own.
scenario::Scenario RunScenario(const RenderArgs& a) {
  const fs::path dir(a.dir);
  const fs::path summary_path = dir / "summary.json", log_path = dir / "log.csv";
  if (!fs::is_regular_file(summary_path) || !fs::is_regular_file(log_path)) {
    throw scenario::InputError({{{a.dir, 0, 0, "DIR"}, "a run folder with summary.json and log.csv", "'" + a.dir + "' without them", {}}});
  }
  std::ifstream in(summary_path);
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.contains("scenario_path")) {
    throw scenario::InputError({{{summary_path.string(), 0, 0, "scenario_path"}, "a summary.json written by vesselsim run", "another file", {}}});
  }
  scenario::Scenario scenario = scenario::LoadScenario(summary["scenario_path"].get<std::string>());
  scenario.simulation.seed = summary.value("seed", scenario.simulation.seed);
  if (summary.contains("dt_s")) scenario.simulation.dt = summary["dt_s"].get<double>();
  return scenario;
}

}  // namespace

void AddRenderCommand(CLI::App& app, Command& selected) {
  const auto a = std::make_shared<RenderArgs>();  // owned by the callback, so it lives as long as app
  CLI::App* cmd = app.add_subcommand("render", "render a finished run again from its log, without rerunning the physics");
  cmd->add_option("dir", a->dir, "run folder (with summary.json and log.csv)")->required();
  AddFrameFlags(*cmd, a->frame);
  cmd->add_option("-o,--output", a->out_dir, "frames folder (default DIR/frames_<camera>)");
  cmd->add_flag("-q,--quiet", a->quiet, "print nothing on success (no progress line)");
  SelectWhenParsed(*cmd, selected, [a](std::ostream& out, std::ostream& err) { return DoRender(*a, out, err); });
}

int DoRender(const RenderArgs& a, std::ostream& out, std::ostream& err) {
  const scenario::Scenario scenario = RunScenario(a);
  const pictures::FrameOptions o = CheckedFrameOptions(scenario.render, a.frame);
  const auto model = sim::Compile(scenario);
  const fs::path dir(a.dir);
  const record::CsvTable log = record::ReadCsv((dir / "log.csv").string());
  FrameTargets to;
  to.frames_dir = a.out_dir.empty() ? (dir / ("frames_" + o.camera)).string() : a.out_dir;
  // run_<camera>.mp4: never the run's own run.mp4 (issue #11), nor another camera's.
  to.video_stem = (dir / ("run_" + o.camera)).string();
  to.shown_frames_dir = to.frames_dir;
  to.shown_video_stem = to.video_stem;
  return WriteFrames(*model, log, to, o, scenario.render.video, a.quiet, out, err) ? kOk : kPicturesFailed;
}

}  // namespace vesselsim::app
