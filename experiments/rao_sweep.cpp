#include "vesselsim/experiments/rao_sweep.hpp"

#include <atomic>
#include <cmath>

#include <Eigen/Dense>

#include "vesselsim/sim/model.hpp"
#include "vesselsim/record/run.hpp"
#include "vesselsim/base/units.hpp"
#include "vesselsim/base/work_pool.hpp"

namespace vesselsim::experiments {
namespace {

using base::kPi;

double WrapDegrees(double d) {
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

RaoRow RunOnePeriod(const scenario::Scenario& base, double period, const RaoOptions& o) {
  scenario::Scenario s = base;
  scenario::WavesSpec& w = s.environment.waves;
  w.type = "regular";
  w.height = o.wave_height;
  w.period = period;
  w.ramp = 3 * period;
  s.simulation.duration = w.ramp + (o.settle_cycles + o.measure_cycles) * period;
  s.analysis.decay = "none";
  s.analysis.transient = s.simulation.duration - o.measure_cycles * period;
  const auto model = sim::Compile(s);
  const record::RunResult r = record::Run(model);
  RaoRow row;
  row.period_s = period;
  if (r.final_state.status != sim::RunStatus::kOk) {
    row.status = ToString(r.final_state.status);
    return row;
  }
  const record::CsvTable& log = r.log;
  const int it = log.Find("t_s");
  std::vector<double> t;
  std::vector<std::vector<double>> x(4);
  const std::array<int, 4> columns{log.Find("wave_elevation_m"), log.Find("heave_m"), log.Find("roll_deg"),
                                   log.Find("pitch_deg")};
  for (const auto& rowv : log.rows) {
    if (rowv[it] < s.analysis.transient) continue;
    t.push_back(rowv[it]);
    for (int k = 0; k < 4; ++k) x[k].push_back(rowv[columns[k]]);
  }
  const double omega = 2 * kPi / period;
  const Harmonic wave = FitHarmonic(t, x[0], omega);
  const Harmonic heave = FitHarmonic(t, x[1], omega), roll = FitHarmonic(t, x[2], omega),
                 pitch = FitHarmonic(t, x[3], omega);
  row.wave_amplitude_m = wave.amplitude;
  // Heave is logged positive down: the RAO phase is taken for heave up, as usual.
  row.heave_rao = heave.amplitude / wave.amplitude;
  row.heave_phase_deg = WrapDegrees((heave.phase + kPi - wave.phase) * 180 / kPi);
  row.roll_rao_deg_per_m = roll.amplitude / wave.amplitude;
  row.roll_phase_deg = WrapDegrees((roll.phase - wave.phase) * 180 / kPi);
  row.pitch_rao_deg_per_m = pitch.amplitude / wave.amplitude;
  row.pitch_phase_deg = WrapDegrees((pitch.phase - wave.phase) * 180 / kPi);
  return row;
}

}  // namespace

Harmonic FitHarmonic(const std::vector<double>& t, const std::vector<double>& x, double omega) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    A(r, 0) = 1;
    A(r, 1) = std::cos(omega * t[i]);
    A(r, 2) = std::sin(omega * t[i]);
    b(r) = x[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  // a cos + b sin = A cos(w t + phase) with A = hypot(a, b), phase = atan2(-b, a).
  return {std::hypot(c[1], c[2]), std::atan2(-c[2], c[1])};
}

std::vector<RaoRow> RaoSweep(const scenario::Scenario& base, const std::vector<double>& periods, const RaoOptions& o) {
  std::vector<RaoRow> rows(periods.size());
  base::WorkPool pool(o.threads);
  std::atomic<std::size_t> done{0};
  pool.ParallelFor(periods.size(), [&](std::size_t i) {
    rows[i] = RunOnePeriod(base, periods[i], o);
    if (o.progress) o.progress(++done, periods.size());
  });
  return rows;
}

record::CsvTable RaoTable(const std::vector<RaoRow>& rows) {
  record::CsvTable t;
  t.columns = {"period_s", "wave_amplitude_m", "heave_rao", "heave_phase_deg", "roll_rao_deg_per_m",
               "roll_phase_deg", "pitch_rao_deg_per_m", "pitch_phase_deg"};
  for (const auto& r : rows) {
    t.rows.push_back({r.period_s, r.wave_amplitude_m, r.heave_rao, r.heave_phase_deg, r.roll_rao_deg_per_m,
                      r.roll_phase_deg, r.pitch_rao_deg_per_m, r.pitch_phase_deg});
  }
  return t;
}

nlohmann::json RaoJson(const std::vector<RaoRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    out.push_back({{"period_s", r.period_s}, {"wave_amplitude_m", r.wave_amplitude_m}, {"heave_rao", r.heave_rao},
                   {"heave_phase_deg", r.heave_phase_deg}, {"roll_rao_deg_per_m", r.roll_rao_deg_per_m},
                   {"roll_phase_deg", r.roll_phase_deg}, {"pitch_rao_deg_per_m", r.pitch_rao_deg_per_m},
                   {"pitch_phase_deg", r.pitch_phase_deg}, {"status", r.status}});
  }
  return {{"rao", out}};
}

}  // namespace vesselsim::experiments
