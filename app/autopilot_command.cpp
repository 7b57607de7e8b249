#include "autopilot_command.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_errors.hpp"
#include "number_list.hpp"
#include "vesselsim/controllers/heading_pid.hpp"
#include "vesselsim/controllers/transfer_function.hpp"
#include "vesselsim/pictures/run_plots.hpp"
#include "vesselsim/record/tool_reports.hpp"

namespace vesselsim::app {
namespace {

namespace ctl = controllers;

ctl::TransferFunction ReadPlant(const AutopilotArgs& a) {
  const ctl::TransferFunction plant{ParseNumberList(a.num, "--num"), ParseNumberList(a.den, "--den")};
  if (plant.den.size() < plant.num.size() || plant.den.front() == 0) {
    throw CommandLineError("--den", "a denominator of at least the numerator's degree, leading coefficient not 0", "'" + a.den + "'");
  }
  return plant;
}

// The gains designed from --design wn,zeta, else the three given ones.
ctl::PidGains ReadGains(const AutopilotArgs& a, const ctl::TransferFunction& plant) {
  if (!a.design.empty()) {
    const auto wz = ParseNumberList(a.design, "--design");
    if (wz.size() != 2 || !(wz[0] > 0) || !(wz[1] > 0)) {
      throw CommandLineError("--design", "wn,zeta with wn > 0 rad/s and zeta > 0", "'" + a.design + "'");
    }
    const ctl::PidGains g = ctl::DesignHeadingPid(plant, wz[0], wz[1]);
    if (!std::isfinite(g.kp) || !std::isfinite(g.ki) || !std::isfinite(g.kd)) {
      throw CommandLineError("--design", "wn,zeta that give finite gains", "'" + a.design + "'");
    }
    return g;
  }
  if (!a.kp || !a.ki || !a.kd) throw CommandLineError("--kp/--ki/--kd", "all three gains, or --design wn,zeta", "fewer");
  for (double g : {*a.kp, *a.ki, *a.kd}) {
    if (!std::isfinite(g)) throw CommandLineError("--kp/--ki/--kd", "finite gains", "a non-finite one");
  }
  return {*a.kp, *a.ki, *a.kd};
}

void PrintPoles(const std::vector<ctl::Complex>& poles, std::ostream& out) {
  for (const auto& p : poles) out << " " << p.real() << (p.imag() >= 0 ? "+" : "") << p.imag() << "i";
}

void PrintAnalysis(const AutopilotArgs& a, const record::HeadingLoopAnalysis& l, std::ostream& out) {
  out << "heading loop: plant r/delta = [" << a.num << "] / [" << a.den << "], psi = r / s, PID on the heading error, derivative on the "
      << (l.derivative_on == ctl::DerivativeOn::kMeasurement ? "measured rate" : "error") << "\n"
      << "  gains" << (a.design.empty() ? "" : " (designed)") << ": Kp " << l.gains.kp << ", Ki " << l.gains.ki << ", Kd "
      << l.gains.kd << "\n"
      << "  plant poles:";
  PrintPoles(l.plant_poles, out);
  out << (l.plant_stable ? "  (stable)" : "  (unstable)") << "\n  closed-loop poles:";
  PrintPoles(l.closed_poles, out);
  out << (l.stable ? "  (stable)" : "  (UNSTABLE)") << "\n";
  if (l.step) {
    out << "  step: rise " << l.step->rise_time_s << " s, overshoot " << l.step->overshoot_pct << " %, settling (2 %) "
        << l.step->settling_time_s << " s\n";
  } else if (l.step_too_stiff) {
    out << "  step: not simulated (the closed-loop poles span too many decades for a step response)\n";
  }
  const ctl::Margins& mg = l.margins;
  out << "  gain margin " << (mg.gain_margin_db ? std::to_string(*mg.gain_margin_db) + " dB" : "none") << ", phase margin "
      << (mg.phase_margin_deg ? std::to_string(*mg.phase_margin_deg) + " deg" : "none")
      << (l.plant_stable ? "" : " (open-loop unstable plant: judge stability by the closed-loop poles)") << "\n";
}

}  // namespace

void AddAutopilotCommand(CLI::App& app, Command& selected) {
  const auto a = std::make_shared<AutopilotArgs>();  // owned by the callback, so it lives as long as app
  CLI::App* autopilot = app.add_subcommand("autopilot", "heading autopilot design and analysis");
  autopilot->require_subcommand(1);
  CLI::App* cmd = autopilot->add_subcommand("analyze", "poles, step response and margins of the PID heading loop");
  cmd->add_option("--num", a->num, "yaw-rate plant numerator, highest power first (default the paper's)");
  cmd->add_option("--den", a->den, "yaw-rate plant denominator (default the paper's)");
  cmd->add_option("--kp", a->kp, "proportional gain");
  cmd->add_option("--ki", a->ki, "integral gain");
  cmd->add_option("--kd", a->kd, "derivative gain");
  cmd->add_option("--design", a->design, "wn,zeta: design the gains by pole placement instead");
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->add_option("--derivative-on", a->derivative_on,
                  "measurement (default: the firmware's, on the measured yaw rate) or error (textbook)")
      ->check(CLI::IsMember({"measurement", "error"}));
  cmd->add_option("--plots", a->plots_dir, "write root_locus.png, step.png and bode.png into this folder");
  SelectWhenParsed(*cmd, selected, [a](std::ostream& out, std::ostream&) { return DoAutopilotAnalyze(*a, out); });
}

// The analysis, refused where double precision cannot carry it (a result of zeros or NaN printed as
// if it were one is worse than none): poles whose backward error shows the loop polynomial's
// coefficients span too many decades, or coefficients out of range altogether.
record::HeadingLoopAnalysis AnalyseOrRefuse(const AutopilotArgs& a, const ctl::TransferFunction& plant,
                                            ctl::DerivativeOn derivative) {
  const ctl::PidGains gains = ReadGains(a, plant);
  const std::string flags = a.design.empty() ? "--kp/--ki/--kd" : "--design";
  const std::string expected = "gains and a plant whose closed-loop poles double precision can place";
  try {
    record::HeadingLoopAnalysis l = record::AnalyseHeadingLoop(plant, gains, derivative);
    constexpr double kMaxBackwardError = 1e-8;
    if (!(l.pole_backward_error <= kMaxBackwardError)) {
      std::string found = "closed-loop poles with a relative residual of ";
      found.append(std::to_string(l.pole_backward_error)).append(" (the loop's coefficients span too many decades)");
      throw CommandLineError(flags, expected, found);
    }
    return l;
  } catch (const std::domain_error& e) {
    throw CommandLineError(flags, expected, e.what());
  }
}

int DoAutopilotAnalyze(const AutopilotArgs& a, std::ostream& out) {
  const ctl::TransferFunction plant = ReadPlant(a);
  const ctl::DerivativeOn derivative = a.derivative_on == "error" ? ctl::DerivativeOn::kError : ctl::DerivativeOn::kMeasurement;
  const record::HeadingLoopAnalysis l = AnalyseOrRefuse(a, plant, derivative);
  std::vector<std::string> plot_files;
  if (!a.plots_dir.empty()) plot_files = pictures::WriteAutopilotPlots(plant, l.gains, a.plots_dir, derivative);
  if (a.json) {
    out << record::HeadingLoopJson(l).dump(2) << "\n";
    return kOk;
  }
  for (const auto& f : plot_files) out << "wrote " << f << "\n";
  PrintAnalysis(a, l, out);
  return kOk;
}

}  // namespace vesselsim::app
