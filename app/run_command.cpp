#include "run_command.hpp"

#include <algorithm>
#include <iomanip>
#include <memory>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "command_errors.hpp"
#include "hydrostatics_command.hpp"
#include "run_folder.hpp"
#include "progress_line.hpp"
#include "staged_folder.hpp"
#include "stop_on_signals.hpp"
#include "vesselsim/base/dof.hpp"
#include "vesselsim/pictures/run_plots.hpp"
#include "vesselsim/record/run.hpp"
#include "vesselsim/record/stop_request.hpp"
#include "vesselsim/render/image.hpp"
#include "vesselsim/scenario/scenario.hpp"
#include "vesselsim/sim/model.hpp"
#include "vesselsim/sim/state.hpp"

namespace vesselsim::app {
namespace {

// --set KEY=VALUE as an override whose diagnostics name the flag.
std::vector<scenario::Override> SetOverrides(const RunArgs& a) {
  std::vector<scenario::Override> out;
  for (const std::string& kv : a.sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw CommandLineError("--set", "KEY=VALUE (e.g. vessel.payload.mass_kg=4)", kv);
    out.push_back({kv.substr(0, eq), kv.substr(eq + 1), {"--set " + kv, 0, 0, ""}});
  }
  out.insert(out.end(), a.overrides.begin(), a.overrides.end());
  return out;
}

scenario::Scenario LoadWithOverrides(const RunArgs& a) {
  scenario::Scenario s = scenario::LoadScenario(a.scenario, SetOverrides(a));
  const auto bad = [&](const std::string& flag, const std::string& expected, double found) {
    std::ostringstream f;
    f << found;
    throw CommandLineError(flag, expected, f.str());
  };
  if (a.duration) {
    if (!(*a.duration > 0 && *a.duration <= 1e7)) bad("--duration", "a number in (0, 1e7] s", *a.duration);
    s.simulation.duration = *a.duration;
  }
  if (a.dt) {
    if (!(*a.dt > 0 && *a.dt <= 0.1)) bad("--dt", "a number in (0, 0.1] s", *a.dt);
    s.simulation.dt = *a.dt;
    s.dt_mark = {"command line", 0, 0, "--dt"};
  }
  if (a.seed) {
    // The range a scenario file's simulation.seed holds (integers exact in a double).
    if (*a.seed < 0 || *a.seed > 9007199254740992LL) bad("--seed", "a whole number in 0..2^53", static_cast<double>(*a.seed));
    s.simulation.seed = static_cast<std::uint64_t>(*a.seed);
  }
  return s;
}

// Every file of the run but log.csv, streamed as the run went, and summary.json, written last
// (StagedFolder::PublishWithSummary).
void WriteResults(const record::RunResult& r, const StagedFolder& folder) {
  for (const auto& [name, text] : record::RunFiles(r)) {
    if (name != "summary.json" && name != "log.csv") folder.Write(name, text);
  }
}

// The run, its log streamed into the staging folder and not kept in memory, a progress line on a
// terminal, Ctrl-C and SIGTERM ending it at the next step.
record::RunResult RunStreamed(const std::shared_ptr<const sim::Model>& model, const StagedFolder& folder, bool quiet,
                              std::ostream& err) {
  ProgressLine progress(err, "run", "s", !quiet);
  record::RunOptions options;
  options.log_path = folder.Path("log.csv");
  options.keep_log_rows = false;
  const double duration = static_cast<double>(model->steps) * model->dt;
  if (progress.shown()) options.progress = [&](const sim::State& s) { progress.Update(s.t, duration); };
  const StopOnSignals stop_on_signals;  // Ctrl-C, SIGTERM: the run ends at its next step, what it measured is written
  return record::Run(model, options);
}

// The log read back for the plots and frames, thinned to what they can show (kLogRowsForPictures
// rows, or four a frame), so that pictures of a run of any length fit in memory.
void ReadLogForPictures(record::RunResult& r, const StagedFolder& folder, bool frames, double fps) {
  constexpr std::size_t kLogRowsForPictures = 20000;
  const std::size_t for_frames = frames ? static_cast<std::size_t>(4 * fps * r.final_state.t) + 2 : 0;
  r.log = record::ReadCsvThinned(folder.Path("log.csv"), std::max(kLogRowsForPictures, for_frames));
}

// The autopilot's heading steps, the mission's waypoints and the water samples have no typed result
// in RunResult (the reports build summary.json directly): their lines are read back from it.
void PrintHeadingSteps(const nlohmann::json& j, std::ostream& out) {
  if (!j.contains("autopilot") || !j["autopilot"].contains("heading_steps")) return;
  for (const auto& st : j["autopilot"]["heading_steps"]) {
    const auto& m = st["measured"];
    out << "  heading step to " << st["to_deg"].get<double>() << " deg at " << st["t_s"].get<double>() << " s: overshoot "
        << m["overshoot_pct"].get<double>() << " %, settled into +-2 deg after " << m["settling_time_s"].get<double>() << " s";
    if (st.contains("predicted")) {
      out << " (linear prediction " << st["predicted"]["overshoot_pct"].get<double>() << " %, "
          << st["predicted"]["settling_time_s"].get<double>() << " s)";
    }
    out << "\n";
  }
}

void PrintMissionAndSamples(const nlohmann::json& j, std::ostream& out) {
  if (j.contains("mission")) {
    for (const auto& w : j["mission"]["waypoints"]) {
      out << "  " << w["name"].get<std::string>() << ": " << (w["reached"].get<bool>() ? "reached" : "NOT reached");
      if (w["reached"].get<bool>()) out << " at " << w["time_s"].get<double>() << " s";
      out << ", closest " << w["closest_approach_m"].get<double>() << " m\n";
    }
  }
  if (j.contains("water_quality")) {
    for (const auto& sm : j["water_quality"]["samples"]) {
      out << "  sample " << sm["sequence"].get<long>() << " at " << sm["waypoint"].get<std::string>() << ": WQI "
          << sm["wqi"].get<double>() << " (class " << sm["class"].get<std::string>() << ", " << sm["status"].get<std::string>()
          << "), INWQS " << sm["inwqs"]["overall"].get<std::string>();
      if (sm.contains("delivered_s")) {
        out << (sm["delivered_s"].is_null() ? ", not delivered" : ", ashore at " + std::to_string(sm["delivered_s"].get<double>()).substr(0, 6) + " s");
      }
      out << "\n";
    }
  }
}

void PrintDecay(const sim::Model& model, const record::RunResult& r, std::ostream& out) {
  if (r.decay) {
    const base::Dof dof = *model.run.decay;
    out << "  " << base::Name(dof) << " decay: period " << r.decay->period_s << " s (analytic "
        << model.natural.period_s[static_cast<std::size_t>(base::RestoredIndex(dof))] << " s), log decrement " << r.decay->log_decrement
        << ", damping ratio " << r.decay->damping_ratio << " over " << r.decay->cycles << " cycles\n";
  } else if (!r.decay_error.empty()) {
    out << "  " << base::Name(*model.run.decay) << " decay: not measured: " << r.decay_error << "\n";
  }
}

// The run's report: the vessel, its hydrostatics, the time taken, what it measured, the files.
void PrintRun(const scenario::Scenario& scenario, const sim::Model& model, const record::RunResult& r, const StagedFolder& folder,
              std::ostream& out) {
  out << "vesselsim run: " << scenario.name << " (" << scenario.vessel.name << ", "
      << model.hull_B.TriangleCount() << " hull triangles, dt " << model.dt << " s)\n";
  PrintHydrostatics(model, out);
  // summary.json's real_time_factor, computed as record/run.cpp computes it.
  const double real_time_factor = r.wall_time_s > 0 ? r.final_state.t / r.wall_time_s : 0.0;
  out << std::setprecision(4) << "  simulated " << r.final_state.t << " s in " << r.wall_time_s << " s: "
      << real_time_factor << "x real time, status " << sim::ToString(r.final_state.status) << "\n";
  PrintDecay(model, r, out);
  PrintHeadingSteps(r.summary, out);
  PrintMissionAndSamples(r.summary, out);
  for (const auto& w : r.summary.value("warnings", nlohmann::json::array())) out << "  warning: " << w.get<std::string>() << "\n";
  out << "  wrote " << folder.FinalPath("log.csv") << "\n  wrote " << folder.FinalPath("summary.json") << "\n";
}

// DIR/plots; false (with the reason on err) where PLplot failed.
bool WritePlots(const sim::Model& model, const record::RunResult& r, const StagedFolder& folder, bool quiet, std::ostream& out,
                std::ostream& err) {
  try {
    const auto files = pictures::WriteRunPlots(model, r, folder.Path("plots"));
    if (!quiet) out << "  wrote " << files.size() << " plots to " << folder.FinalPath("plots") << "\n";
    return true;
  } catch (const render::RenderError& e) {
    err << "vesselsim: no plots: " << e.what() << "\n";
    return false;
  }
}

}  // namespace

void AddRunCommand(CLI::App& app, Command& selected) {
  const auto a = std::make_shared<RunArgs>();  // owned by the callback, so it lives as long as app
  CLI::App* cmd = app.add_subcommand("run", "run a scenario: writes DIR/log.csv and DIR/summary.json");
  cmd->add_option("scenario", a->scenario, "scenario YAML file")->required();
  cmd->add_option("-o,--output", a->out_dir, "run folder (default runs/<scenario name>)");
  cmd->add_option("--duration", a->duration, "override simulation.duration_s [s]");
  cmd->add_option("--dt", a->dt, "override simulation.dt_s [s]");
  cmd->add_option("--seed", a->seed, "override simulation.seed");
  cmd->add_option("--set", a->sets, "override any scenario key: --set vessel.payload.mass_kg=4 (repeatable)");
  cmd->add_flag("-q,--quiet", a->quiet, "print nothing on success");
  cmd->add_flag("--frames", a->frames, "render PNG frames into DIR/frames (and DIR/run.mp4 with ffmpeg)");
  AddFrameFlags(*cmd, a->frame);
  cmd->add_flag("--no-plots", a->no_plots, "skip DIR/plots");
  SelectWhenParsed(*cmd, selected, [a](std::ostream& out, std::ostream& err) { return DoRun(*a, out, err); });
}

int DoRun(const RunArgs& a, std::ostream& out, std::ostream& err) {
  const scenario::Scenario scenario = LoadWithOverrides(a);
  const bool frames = a.frames || scenario.render.frames;
  const pictures::FrameOptions frame_options = CheckedFrameOptions(scenario.render, a.frame);
  const auto model = sim::Compile(scenario);
  StagedFolder folder(OutputFolder(a.out_dir, scenario.name));  // probed and locked before the simulation
  record::RunResult r = RunStreamed(model, folder, a.quiet, err);
  WriteResults(r, folder);
  if (!a.no_plots || frames) ReadLogForPictures(r, folder, frames, frame_options.fps);
  if (!a.quiet) PrintRun(scenario, *model, r, folder, out);
  bool pictures = a.no_plots || WritePlots(*model, r, folder, a.quiet, out, err);
  if (frames) {
    const FrameTargets to{folder.Path("frames"), folder.Path("run"), folder.FinalPath("frames"), folder.FinalPath("run")};
    pictures = WriteFrames(*model, r.log, to, frame_options, scenario.render.video, a.quiet, out, err) && pictures;
  }
  folder.PublishWithSummary(r.summary);  // last: it names the run and lists every other file
  if (r.final_state.status == sim::RunStatus::kInterrupted) {
    err << "vesselsim: run " << r.final_state.reason << ": what it measured is in " << folder.destination() << "\n";
    return InterruptedExitCode(record::StopSignal());
  }
  if (r.final_state.status != sim::RunStatus::kOk) {
    err << "vesselsim: run ended early: " << r.final_state.reason << "\n";
    return kAbnormal;
  }
  return pictures ? kOk : kPicturesFailed;
}

}  // namespace vesselsim::app
