#pragma once
// Response amplitude operators by a regular-wave sweep: the scenario's vessel is run in a regular wave
// of each period, and after the start-up the heave, roll and pitch records are fitted by least squares
// with x(t) = c + a cos(w t) + b sin(w t), as is the wave elevation at the boat; the RAO is the ratio
// of amplitudes and the phase the difference of phases (response minus wave, degrees).
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vesselsim/record/csv_table.hpp"
#include "vesselsim/scenario/scenario.hpp"

namespace vesselsim::experiments {

struct RaoRow {
  double period_s = 0;
  double wave_amplitude_m = 0;  // fitted at the boat
  double heave_rao = 0, heave_phase_deg = 0;            // [m/m]
  double roll_rao_deg_per_m = 0, roll_phase_deg = 0;    // [deg/m]
  double pitch_rao_deg_per_m = 0, pitch_phase_deg = 0;  // [deg/m]
  std::string status = "ok";
};

struct RaoOptions {
  double wave_height = 0.05;  // [m] crest to trough
  int settle_cycles = 15;     // after the ramp, before measuring
  int measure_cycles = 10;
  int threads = 2;
  // Called as each period ends, with how many have and how many there are (a progress line); may be
  // empty. Called from the pool's threads.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

// Throws InputError when a period cannot be run (it goes through Compile).
std::vector<RaoRow> RaoSweep(const scenario::Scenario& base, const std::vector<double>& periods, const RaoOptions& options);
record::CsvTable RaoTable(const std::vector<RaoRow>& rows);
nlohmann::json RaoJson(const std::vector<RaoRow>& rows);

// The amplitude and phase [rad] of the frequency-w part of x(t): least squares on (1, cos, sin).
struct Harmonic {
  double amplitude = 0, phase = 0;  // x ~ amplitude cos(w t + phase)
};
Harmonic FitHarmonic(const std::vector<double>& t, const std::vector<double>& x, double omega);

}  // namespace vesselsim::experiments
