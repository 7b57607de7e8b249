#pragma once
// Fitting one DOF's damping (and optionally its added inertia) so that the simulated free decay
// matches a measured one. Each trial runs the full 6-DOF decay of the scenario's vessel, released from
// the measured first peak; the misfit is the RMS difference of the same-sign peaks matched by cycle,
// relative to the first peak, plus (when the inertia is fitted) of their times relative to the
// period. Minimised by Nelder-Mead (analysis/nelder_mead.hpp) over B1, B2 >= 0 (and A >= 0).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vesselsim/analysis/decay_analysis.hpp"
#include "vesselsim/scenario/scenario.hpp"

namespace vesselsim::experiments {

// What was measured: same-sign peaks (t, value), value in the signal's units (m for heave, degrees for
// roll and pitch). A Table 1 row of the paper (n cycles from `first` to `last` in `elapsed` seconds)
// is the two peaks (0, first) and (elapsed, last) with n cycles between them.
struct MeasuredDecay {
  std::vector<analysis::DecayPeak> peaks;
  std::vector<int> cycle;  // cycle index of each peak (0, 1, 2, ... or 0, n)
};
MeasuredDecay FromTableRow(int cycles, double first, double last, double elapsed_s);

struct CalibrationOptions {
  std::string signal = "roll";  // heave, roll, pitch
  bool fit_quadratic = true;
  bool fit_inertia = false;
  int max_runs = 150;
  int threads = 1;               // trial runs at once (the initial simplex and shrinks)
  // Called as each trial run (of at most max_runs) ends, with how many have and how many there are (a progress line); may be
  // empty. Called from the pool's threads.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct CalibrationResult {
  int dof = 0;                  // Fossen index: 2 heave, 3 roll, 4 pitch
  double linear = 0, quadratic = 0, added_inertia = 0;  // fitted, SI
  double initial_misfit = 0, final_misfit = 0;          // relative RMS
  int runs = 0;
  std::string yaml;             // the fitted coefficients in scenario form
};

// Throws InputError for a scenario that cannot run, DecayError when a trial yields no peaks.
CalibrationResult CalibrateDamping(const scenario::Scenario& scenario, const MeasuredDecay& measured, const CalibrationOptions& options);

}  // namespace vesselsim::experiments
