#include "vesselsim/pictures/run_plots.hpp"

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <limits>

#include "vesselsim/controllers/angles.hpp"
#include "vesselsim/controllers/transfer_function.hpp"
#include "vesselsim/record/csv_table.hpp"
#include "vesselsim/sim/onboard_logger.hpp"
#include "vesselsim/render/plot.hpp"
#include "vesselsim/base/units.hpp"

namespace vesselsim::pictures {
namespace {

namespace fs = std::filesystem;
using render::Panel;
using render::PlotColor;
using render::Series;

Series Column(const record::CsvTable& log, const std::string& name, const std::string& label, int color,
              Series::Style style = Series::Style::kLine) {
  Series s;
  s.label = label;
  s.x = log.Column(log.Find("t_s"));
  s.y = log.Column(log.Find(name));
  s.color = PlotColor(color);
  s.style = style;
  return s;
}

// A heading column as a compass shows it, [0, 360), broken (NaN) where it wraps so that no line
// crosses the plot from 359 to 0 deg.
Series Heading(const record::CsvTable& log, const std::string& name, const std::string& label, int color,
               Series::Style style = Series::Style::kLine) {
  Series s = Column(log, name, label, color, style);
  Series out(label, {}, {}, style, s.color);
  for (std::size_t i = 0; i < s.y.size(); ++i) {
    const double h = controllers::CompassDegrees(s.y[i]);
    if (i > 0 && std::abs(h - out.y.back()) > 180) {
      out.x.push_back(s.x[i]);
      out.y.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    out.x.push_back(s.x[i]);
    out.y.push_back(h);
  }
  return out;
}

std::string Write(const std::string& dir, const std::string& name, const std::vector<Panel>& panels, int height = 700) {
  const std::string path = (fs::path(dir) / name).string();
  render::WritePlot(path, panels, 1200, height);
  return path;
}

Panel DecayPanel(const sim::Model& m, const analysis::DecayResult& d, const record::CsvTable& log) {
  const std::string signal = m.run.decay ? base::Name(*m.run.decay) : "";
  const bool heave = signal == "heave";
  const std::string column = heave ? "heave_m" : signal + "_deg";
  Panel p(signal + " free decay: period " + std::to_string(d.period_s).substr(0, 5) + " s, damping ratio " +
              std::to_string(d.damping_ratio).substr(0, 6),
          "t [s]", heave ? "heave [m]" : signal + " [deg]");
  p.series.push_back(Column(log, column, signal, 0));
  Series peaks{"peaks used", {}, {}, Series::Style::kPoints, PlotColor(1)};
  // Peaks are relative to the baseline; the signal is drawn as logged (roll and pitch about their
  // equilibrium heel and trim).
  for (const auto& k : d.used_peaks) peaks.x.push_back(k.t), peaks.y.push_back(d.baseline + k.value);
  p.series.push_back(peaks);
  // The envelope the fit implies: baseline +- A0 exp(-zeta wn (t - t0)), both sides.
  Series upper("envelope A0 exp(-zeta wn t)", {}, {}, Series::Style::kDashed, PlotColor(2));
  Series lower = upper;
  const double a0 = d.used_peaks.front().value, t0 = d.used_peaks.front().t;
  const double rate = d.damping_ratio * d.natural_frequency_rad_s;
  const auto t = log.Column(log.Find("t_s"));
  for (double ti : t) {
    if (ti < t0) continue;
    const double e = std::abs(a0) * std::exp(-rate * (ti - t0));
    upper.x.push_back(ti), upper.y.push_back(d.baseline + e);
    lower.x.push_back(ti), lower.y.push_back(d.baseline - e);
  }
  lower.label = "";
  p.series.push_back(upper);
  p.series.push_back(lower);
  return p;
}

}  // namespace

std::vector<std::string> WriteRunPlots(const sim::Model& m, const record::RunResult& r, const std::string& dir) {
  fs::create_directories(dir);
  std::vector<std::string> files;
  const record::CsvTable& log = r.log;
  files.push_back(Write(dir, "motions.png",
                        {{"heave", "t [s]", "heave [m]", {Column(log, "heave_m", "heave", 0)}},
                         {"roll and pitch", "t [s]", "angle [deg]", {Column(log, "roll_deg", "roll", 0), Column(log, "pitch_deg", "pitch", 1)}},
                         {"heading", "t [s]", "heading [deg]", {Heading(log, "yaw_deg", "true heading", 0)}}},
                        900));
  if (r.decay) files.push_back(Write(dir, "decay.png", {DecayPanel(m, *r.decay, log)}));
  if (r.summary.contains("spectra")) {
    const auto& sp = r.summary["spectra"];
    const auto f = sp["frequency_hz"].get<std::vector<double>>();
    const auto series = [&](const char* key, const char* label, int c) {
      return Series{label, f, sp[key].get<std::vector<double>>(), Series::Style::kLine, PlotColor(c)};
    };
    Panel heave("wave elevation and heave spectra (Welch)", "f [Hz]", "S [m^2/Hz]",
                {series("elevation_m2_hz", "elevation", 0), series("heave_m2_hz", "heave", 1)});
    Panel angles("roll and pitch spectra", "f [Hz]", "S [deg^2/Hz]",
                 {series("roll_deg2_hz", "roll", 0), series("pitch_deg2_hz", "pitch", 1)});
    heave.log_y = angles.log_y = true;
    files.push_back(Write(dir, "spectra.png", {heave, angles}));
  }
  if (m.autopilot) {
    files.push_back(Write(dir, "heading.png",
                          {{"heading and its set point", "t [s]", "heading [deg]",
                            {Heading(log, "heading_meas_deg", "compass (autopilot)", 2),
                             Heading(log, "yaw_deg", "true heading", 0),
                             Heading(log, "heading_ref_deg", "set point", 1, Series::Style::kDashed)}},
                           {"commands", "t [s]", "force [N], moment [N m]",
                            {Column(log, "yaw_cmd_Nm", "yaw moment", 0), Column(log, "surge_cmd_N", "surge force", 1)}}}));
    Panel thrust("thrusters", "t [s]", "thrust [N]"), pwm("motor-driver commands", "t [s]", "PWM [us]");
    for (std::size_t i = 0; i < m.thrusters.size(); ++i) {
      const std::string name = m.thrusters[i].spec().name;
      thrust.series.push_back(Column(log, "thrust_" + name + "_N", name, static_cast<int>(i)));
      pwm.series.push_back(Column(log, "pwm_" + name + "_us", name, static_cast<int>(i)));
    }
    files.push_back(Write(dir, "thrusters.png", {thrust, pwm}));
  }
  if (r.summary.contains("mission")) {
    Panel track("track (true) and sampling points", "east [m]", "north [m]");
    track.equal_axes = true;
    Series path{"track", log.Column(log.Find("y_m")), log.Column(log.Find("x_m")), Series::Style::kLine, PlotColor(0)};
    Series gps{"GPS fixes (autopilot)", log.Column(log.Find("gps_east_m")), log.Column(log.Find("gps_north_m")),
               Series::Style::kPoints, PlotColor(5)};
    Series points{"waypoints", {}, {}, Series::Style::kPoints, PlotColor(1)};
    for (const auto& w : r.summary["mission"]["waypoints"]) {
      points.x.push_back(w["east_m"].get<double>());
      points.y.push_back(w["north_m"].get<double>());
    }
    Series home{"home", {0.0}, {0.0}, Series::Style::kPoints, PlotColor(2)};
    // GPS rows before the first fix sit at 0, 0: drop them.
    Series fixes = gps;
    fixes.x.clear(), fixes.y.clear();
    for (std::size_t i = 0; i < gps.x.size(); i += 5) {
      if (gps.x[i] != 0 || gps.y[i] != 0) fixes.x.push_back(gps.x[i]), fixes.y.push_back(gps.y[i]);
    }
    track.series = {fixes, path, points, home};
    files.push_back(Write(dir, "track.png", {track}, 900));
  }
  if (!r.depth_map_csv.empty()) {
    // The sounder's depth map: cells coloured by depth, blue shallow to red deep.
    const record::CsvTable map = record::ParseCsv(r.depth_map_csv, "depth_map.csv");
    Series cells("", map.Column(map.Find("east_m")), map.Column(map.Find("north_m")), Series::Style::kPoints);
    cells.values = map.Column(map.Find("depth_m"));
    const auto [lo, hi] = std::minmax_element(cells.values.begin(), cells.values.end());
    std::ostringstream label;
    label.precision(3);
    label << "depth " << *lo << " m (blue) to " << *hi << " m (red), " << sim::kDepthCell << " m cells";
    cells.label = label.str();
    Panel depth("depth map from the sounder along the track", "east [m]", "north [m]", {cells});
    depth.equal_axes = true;
    files.push_back(Write(dir, "depth_map.png", {depth}, 900));
  }
  return files;
}

std::vector<std::string> WriteAutopilotPlots(const controllers::TransferFunction& plant, const controllers::PidGains& g,
                                             const std::string& dir, controllers::DerivativeOn derivative_on) {
  fs::create_directories(dir);
  std::vector<std::string> files;
  // Root locus of the PID loop: closed-loop poles as all three gains are scaled by k in (0, 3].
  Series locus{"closed-loop poles, gains x k, k in (0, 3]", {}, {}, Series::Style::kPoints, PlotColor(0)};
  Series design{"design (k = 1)", {}, {}, Series::Style::kPoints, PlotColor(1)};
  Series open{"open-loop poles", {}, {}, Series::Style::kPoints, PlotColor(2)};
  for (int i = 1; i <= 300; ++i) {
    const double k = 0.01 * i;
    const auto closed = controllers::UnityFeedback(controllers::HeadingOpenLoop(plant, {k * g.kp, k * g.ki, k * g.kd}));
    for (const auto& p : closed.Poles()) {
      (i == 100 ? design : locus).x.push_back(p.real());
      (i == 100 ? design : locus).y.push_back(p.imag());
    }
  }
  for (const auto& p : controllers::HeadingOpenLoop(plant, g).Poles()) open.x.push_back(p.real()), open.y.push_back(p.imag());
  files.push_back(Write(dir, "root_locus.png", {{"root locus of the heading loop", "Re [1/s]", "Im [rad/s]", {locus, open, design}}}, 800));
  const auto closed = controllers::HeadingClosedLoop(plant, g, derivative_on);
  if (closed.Stable()) {
    Series step{"heading / set point", {}, {}, Series::Style::kLine, PlotColor(0)};
    controllers::StepResponse(closed, 20, 0.002, step.x, step.y);
    Series one{"set point", {0, 20}, {1, 1}, Series::Style::kDashed, PlotColor(1)};
    files.push_back(Write(dir, "step.png", {{"closed-loop step response", "t [s]", "psi / psi_ref [-]", {step, one}}}));
  }
  Series mag{"|L(jw)|", {}, {}, Series::Style::kLine, PlotColor(0)}, phase{"arg L(jw)", {}, {}, Series::Style::kLine, PlotColor(0)};
  const auto L = controllers::HeadingOpenLoop(plant, g);
  double unwrap = 0, last = 0;
  for (int i = 0; i <= 600; ++i) {
    const double w = std::pow(10.0, -2 + 5.0 * i / 600);
    const auto v = L.At({0, w});
    double a = std::arg(v) * 180 / base::kPi;
    if (i > 0) unwrap += std::remainder(a - last, 360.0);
    else unwrap = a;
    last = a;
    mag.x.push_back(w), mag.y.push_back(20 * std::log10(std::abs(v)));
    phase.x.push_back(w), phase.y.push_back(unwrap);
  }
  Panel pm("Bode magnitude of the open loop L = C G / s", "w [rad/s]", "|L| [dB]", {mag});
  Panel pp("Bode phase", "w [rad/s]", "phase [deg]", {phase});
  pm.log_x = pp.log_x = true;
  files.push_back(Write(dir, "bode.png", {pm, pp}, 900));
  return files;
}

}  // namespace vesselsim::pictures
