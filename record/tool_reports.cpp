#include "vesselsim/record/tool_reports.hpp"

#include <algorithm>
#include <numbers>

#include "vesselsim/hydro/water_quality_index.hpp"
#include "vesselsim/record/run.hpp"

namespace vesselsim::record {
namespace {

namespace ctl = controllers;

nlohmann::json PolesJson(const std::vector<ctl::Complex>& poles) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : poles) out.push_back({p.real(), p.imag()});
  return out;
}

nlohmann::json OptionalJson(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json HydrostaticsWithPeriodsJson(const sim::Model& model) {
  nlohmann::json j = HydrostaticsJson(model);
  j["analytic"] = {{"heave_period_s", model.natural.period_s[0]},
                   {"roll_period_s", model.natural.period_s[1]},
                   {"pitch_period_s", model.natural.period_s[2]}};
  return j;
}

double DecayColumnToSi(const std::string& column) {
  return column.size() > 4 && column.ends_with("_deg") ? std::numbers::pi / 180 : 1.0;
}

ctl::TransferFunction PaperYawRatePlant() { return {{1.9103, 5.799}, {0.3037, 0.7488, -1}}; }

HeadingLoopAnalysis AnalyseHeadingLoop(const ctl::TransferFunction& plant, const ctl::PidGains& gains,
                                       ctl::DerivativeOn derivative_on) {
  HeadingLoopAnalysis l;
  l.gains = gains;
  l.plant_poles = plant.Poles();
  l.plant_stable = plant.Stable();
  l.derivative_on = derivative_on;
  const ctl::TransferFunction open = ctl::HeadingOpenLoop(plant, gains);
  const ctl::TransferFunction closed = ctl::HeadingClosedLoop(plant, gains, derivative_on);
  l.closed_poles = closed.Poles();
  l.pole_backward_error = ctl::RootBackwardError(closed.den, l.closed_poles);
  l.stable = closed.Stable();
  if (l.stable) {
    // Twelve time constants of the slowest closed-loop pole (at most 10 minutes) hold the settling; RK4
    // needs |p| dt below 2.78 for the fastest pole |p|. A loop too stiff for both within kMaxSteps (gains
    // of 1e6 put a pole at 6e5 rad/s beside one at 0.1) gets no step metrics rather than wrong ones.
    constexpr double kMaxSteps = 2e6;
    double slowest = 1e300, fastest = 0;
    for (const auto& p : l.closed_poles) {
      slowest = std::min(slowest, -p.real());
      fastest = std::max(fastest, std::abs(p));
    }
    const double horizon = std::min(600.0, 12.0 / slowest);
    const double dt = std::min(horizon / 60000, 1.0 / fastest);
    l.step_too_stiff = horizon / dt > kMaxSteps;
    if (!l.step_too_stiff) {
      std::vector<double> t, y;
      ctl::StepResponse(closed, horizon, dt, t, y);
      l.step = ctl::Metrics(t, y);
    }
  }
  l.margins = ctl::StabilityMargins(open);
  return l;
}

nlohmann::json HeadingLoopJson(const HeadingLoopAnalysis& l) {
  nlohmann::json j = {{"open_loop_poles", PolesJson(l.plant_poles)}, {"plant_stable", l.plant_stable},
                      {"closed_loop_poles", PolesJson(l.closed_poles)}, {"stable", l.stable},
                      {"gains", {{"kp", l.gains.kp}, {"ki", l.gains.ki}, {"kd", l.gains.kd}}}};
  j["step"] = l.step ? nlohmann::json{{"rise_time_s", l.step->rise_time_s}, {"overshoot_pct", l.step->overshoot_pct},
                                      {"settling_time_s", l.step->settling_time_s}}
                     : nlohmann::json(nullptr);
  j["derivative_on"] = ctl::ToString(l.derivative_on);
  j["gain_margin_db"] = OptionalJson(l.margins.gain_margin_db);
  j["phase_margin_deg"] = OptionalJson(l.margins.phase_margin_deg);
  return j;
}

nlohmann::json WqiJson(double do_pct, double bod, double cod, double an, double ss, double ph, double do_mg_l) {
  const hydro::WqiResult r = hydro::WaterQualityIndex({do_pct, bod, cod, an, ss, ph});
  const hydro::InwqsClasses c = hydro::InwqsClassify(an, bod, cod, ss, do_mg_l, ph);
  return {{"wqi", r.wqi},
          {"class", r.wqi_class},
          {"status", r.status},
          {"subindices", {{"do", r.si_do}, {"bod", r.si_bod}, {"cod", r.si_cod}, {"an", r.si_an}, {"ss", r.si_ss}, {"ph", r.si_ph}}},
          {"inwqs", {{"overall", c.overall}, {"an", c.an}, {"bod", c.bod}, {"cod", c.cod}, {"tss", c.tss}, {"do", c.do_mg_l}, {"ph", c.ph}}}};
}

}  // namespace vesselsim::record
