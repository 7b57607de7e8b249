#include "vesselsim/experiments/damping_calibration.hpp"

#include <atomic>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "vesselsim/analysis/nelder_mead.hpp"
#include "vesselsim/sim/model.hpp"
#include "vesselsim/record/run.hpp"
#include "vesselsim/base/units.hpp"

namespace vesselsim::experiments {
namespace {

using base::kDegToRad;
using Parameters = std::array<double, 3>;  // B1, B2 (SI) and the added inertia's change from the model's

// What the measurement and the scenario's own model fix before the first trial: where the fit starts,
// the scale of its first steps, and the length and period every trial is judged by.
struct FitSetup {
  int dof = 0;                     // Fossen index: 2 heave, 3 roll, 4 pitch
  double base_added = 0;           // the model's added inertia of that DOF, SI
  double first = 0;                // the first measured peak, the release and the misfit's scale
  double period = 0, duration = 0; // [s] of the measured decay; of each trial run
  Parameters start{}, scale{};
  std::vector<std::size_t> active; // the parameters fitted: B1 always, then B2 and the inertia if asked
};

FitSetup Prepare(const scenario::Scenario& scenario, const MeasuredDecay& measured, const CalibrationOptions& o) {
  FitSetup fit;
  fit.dof = o.signal == "heave" ? 2 : o.signal == "roll" ? 3 : 4;
  const int dof = fit.dof;
  const auto base_model = sim::Compile(scenario);
  const double base_inertia = (base_model->rigid_body_mass + base_model->added_mass)(dof, dof);
  fit.base_added = base_model->added_mass(dof, dof);
  fit.first = measured.peaks.front().value;
  const double span = measured.peaks.back().t - measured.peaks.front().t;
  const int last_cycle = measured.cycle.back();
  fit.period = last_cycle > 0 ? span / last_cycle : base_model->natural.period_s[dof - 2];
  fit.duration = span + 1.5 * fit.period;
  // Steps scaled by the model's own values, or by critical damping where those are small.
  const double critical = 2 * std::sqrt(std::max(1e-9, base_model->natural.stiffness[dof - 2]) * base_inertia);
  fit.start = {base_model->damping.linear[dof], base_model->damping.quadratic[dof], 0.0};
  fit.scale = {std::max(0.02 * critical, 0.5 * fit.start[0]), std::max(0.05 * critical, 0.5 * fit.start[1]),
               0.2 * base_inertia};
  fit.active = {0};
  if (o.fit_quadratic) fit.active.push_back(1);
  if (o.fit_inertia) fit.active.push_back(2);
  return fit;
}

// The optimiser's point (the active parameters) and the full parameter set, the others at their start.
std::vector<double> Active(const FitSetup& fit, const Parameters& p) {
  std::vector<double> x;
  for (std::size_t k : fit.active) x.push_back(p[k]);
  return x;
}

Parameters Full(const FitSetup& fit, const std::vector<double>& x) {
  Parameters p = fit.start;
  for (std::size_t k = 0; k < fit.active.size(); ++k) p[fit.active[k]] = x[k];
  return p;
}

// The scenario of one trial: the decay of the fitted DOF alone, released from the first measured peak.
scenario::Scenario TrialScenario(const scenario::Scenario& base, const FitSetup& fit, const Parameters& p,
                                 bool fit_inertia) {
  const int dof = fit.dof;
  scenario::Scenario s = base;
  s.vessel.damping.linear[dof] = std::max(0.0, p[0]);
  s.vessel.damping.quadratic[dof] = std::max(0.0, p[1]);
  if (fit_inertia) s.vessel.added_mass[dof] = std::max(0.0, fit.base_added + p[2]);
  s.initial = {};
  if (dof == 2) s.initial.heave = fit.first;
  if (dof == 3) s.initial.roll = fit.first * kDegToRad;
  if (dof == 4) s.initial.pitch = fit.first * kDegToRad;
  s.simulation.duration = fit.duration;
  s.analysis.decay = dof == 2 ? "heave" : dof == 3 ? "roll" : "pitch";
  s.environment.waves.type = "none";
  return s;
}

// The RMS misfit of a trial's peaks to the measured ones matched by cycle (a missing peak counts as
// 0, and with the inertia fitted at twice the run's length); 1e9 when the trial cannot run or shows no decay.
double Misfit(const scenario::Scenario& trial_scenario, const MeasuredDecay& measured, const FitSetup& fit,
              bool fit_inertia) {
  std::vector<analysis::DecayPeak> peaks;
  try {
    const record::RunResult r = record::Run(sim::Compile(trial_scenario));
    if (!r.decay) return 1e9;
    peaks = r.decay->used_peaks;
  } catch (const scenario::InputError&) {
    return 1e9;
  }
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < measured.peaks.size(); ++i) {
    const auto c = static_cast<std::size_t>(measured.cycle[i]);
    const double value = c < peaks.size() ? peaks[c].value : 0.0;
    const double e = (value - measured.peaks[i].value) / fit.first;
    sum += e * e;
    if (fit_inertia) {
      const double t = c < peaks.size() ? peaks[c].t - peaks[0].t : 2 * fit.duration;
      const double et = (t - (measured.peaks[i].t - measured.peaks.front().t)) / fit.period;
      sum += et * et;
    }
    ++n;
  }
  return std::sqrt(sum / std::max(1, n));
}

// B1, B2 >= 0 by projection; the inertia's change is free (TrialScenario keeps the total >= 0).
std::vector<double> LowerBounds(const FitSetup& fit) {
  const Parameters lower{0.0, 0.0, -std::numeric_limits<double>::infinity()};
  return Active(fit, lower);
}

std::string ScenarioYaml(const CalibrationResult& result, const CalibrationOptions& o) {
  static const std::array<const char*, 6> linear_keys{"surge_Ns_m", "sway_Ns_m", "heave_Ns_m", "roll_Nms_rad",
                                                      "pitch_Nms_rad", "yaw_Nms_rad"};
  static const std::array<const char*, 6> quadratic_keys{"surge_Ns2_m2", "sway_Ns2_m2", "heave_Ns2_m2",
                                                         "roll_Nms2_rad2", "pitch_Nms2_rad2", "yaw_Nms2_rad2"};
  static const std::array<const char*, 6> added_keys{"surge_kg", "sway_kg", "heave_kg", "roll_kgm2", "pitch_kgm2",
                                                     "yaw_kgm2"};
  const auto dof = static_cast<std::size_t>(result.dof);
  std::ostringstream y;
  y.precision(6);
  y << "# fitted by vesselsim calibrate (" << o.signal << "): misfit " << result.initial_misfit << " -> "
    << result.final_misfit << "\n"
    << "damping:\n  linear: {" << linear_keys[dof] << ": " << result.linear << "}\n";
  if (o.fit_quadratic) y << "  quadratic: {" << quadratic_keys[dof] << ": " << result.quadratic << "}\n";
  if (o.fit_inertia) y << "added_mass: {" << added_keys[dof] << ": " << result.added_inertia << "}\n";
  return y.str();
}

}  // namespace

MeasuredDecay FromTableRow(int cycles, double first, double last, double elapsed_s) {
  return {{{0.0, first}, {elapsed_s, last}}, {0, cycles}};
}

CalibrationResult CalibrateDamping(const scenario::Scenario& scenario, const MeasuredDecay& measured, const CalibrationOptions& o) {
  const FitSetup fit = Prepare(scenario, measured, o);
  std::atomic<std::size_t> runs{0};
  const auto misfit = [&](const std::vector<double>& x) {
    const double value = Misfit(TrialScenario(scenario, fit, Full(fit, x), o.fit_inertia), measured, fit, o.fit_inertia);
    if (o.progress) o.progress(++runs, static_cast<std::size_t>(o.max_runs));
    return value;
  };
  analysis::NelderMeadOptions nm;
  nm.function_tolerance = 1e-7;                                 // relative misfit; a trial costs a whole run
  nm.point_tolerance = std::numeric_limits<double>::infinity();  // the values alone decide
  nm.max_evaluations = o.max_runs;
  nm.lower = LowerBounds(fit);
  base::WorkPool pool(o.threads);
  nm.pool = &pool;
  const analysis::NelderMeadResult best = analysis::MinimiseNelderMead(misfit, Active(fit, fit.start), Active(fit, fit.scale), nm);

  CalibrationResult result;
  result.dof = fit.dof;
  result.runs = best.evaluations;
  const Parameters p = Full(fit, best.x);
  result.linear = p[0];
  result.quadratic = p[1];
  result.added_inertia = o.fit_inertia ? std::max(0.0, fit.base_added + p[2]) : fit.base_added;
  result.initial_misfit = best.start_value;
  result.final_misfit = best.value;
  result.yaml = ScenarioYaml(result, o);
  return result;
}

}  // namespace vesselsim::experiments
