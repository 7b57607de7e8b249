#pragma once
// A whole run: step the model for its duration, record the log, measure, summarise.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "vesselsim/record/csv_table.hpp"
#include "vesselsim/analysis/decay_analysis.hpp"
#include "vesselsim/sim/model.hpp"
#include "vesselsim/sim/state.hpp"

namespace vesselsim::record {

struct RunResult {
  CsvTable log;                // one row per log period: see LogColumns(model); no rows unless RunOptions::keep_log_rows
  sim::State final_state;
  double wall_time_s = 0;
  std::optional<analysis::DecayResult> decay;
  std::string decay_error;     // why the decay analysis found nothing, if it was asked for
  nlohmann::json summary;      // everything above, as summary.json
  // Sampling missions (a vessel with probes, or a radio): DIR/samples.csv, DIR/shore.csv, DIR/nmea.txt,
  // DIR/depth_map.csv.
  std::string samples_csv, shore_csv, nmea, depth_map_csv;
  std::string firmware_log;    // a firmware run: what the sketch printed on Serial (DIR/firmware.log)
};

// Log columns, each with its unit: time, NED position of the CG, heave from equilibrium, ZYX Euler
// angles, body velocities, the hydrodynamic force and moment (pressure + damping) in body axes, the
// wave elevation at the CG, then the thrusters' and the autopilot's columns (autopilot_report.hpp).
std::vector<std::string> LogColumns(const sim::Model& model);

// The files a run folder gets, name and text: log.csv, summary.json, and the sampling mission's files
// where the run made them. log.csv is the kept rows' text: a run that streamed its log without keeping
// the rows (RunOptions) has its log.csv on disk already, and this one is only the header.
std::vector<std::pair<std::string, std::string>> RunFiles(const RunResult& result);

// How a run records its log (issue #11: a 10-hour run once held 2.8 GB of log in memory).
struct RunOptions {
  // Streams the log into this file as the run goes (buffered, byte for byte CsvTable::ToText's form);
  // empty: no file.
  std::string log_path;
  // Keeps every log row in RunResult::log too (Python, the experiments, tests). False keeps the
  // columns only, and of the rows just the columns the analyses read (time, yaw, the decay signal),
  // so that memory stays flat for any duration.
  bool keep_log_rows = true;
  // Called about five times a second of wall time with the state reached (a progress line); may be empty.
  std::function<void(const sim::State&)> progress;
};

// Runs to the end, until the state goes bad or until a stop is requested (stop_request.hpp: status
// `interrupted`); the status is in the result. Throws WriteError (atomic_file.hpp) when the streamed
// log cannot be written.
RunResult Run(const std::shared_ptr<const sim::Model>& model, const RunOptions& options = {});

// The decay analysis of a logged signal (heave, roll or pitch) with the model's inertia and its
// equilibrium as the baseline.
analysis::DecayResult AnalyseLoggedDecay(const sim::Model& model, const CsvTable& log, base::Dof signal, int skip_cycles);

// JSON forms shared by summary.json and the CLI's --json.
nlohmann::json DecayJson(const analysis::DecayResult& d, const std::string& signal);
nlohmann::json HydrostaticsJson(const sim::Model& model);

}  // namespace vesselsim::record
