#include "propulsion_compiler.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace vesselsim::sim {
namespace {

constexpr double kRudderFull = 35 * std::numbers::pi / 180;  // conventional hard-over rudder angle

SourceMark MarkOr(const SourceMark& mark, const std::string& file, const std::string& key) {
  if (!mark.file.empty()) return mark;
  return {file, 0, 0, key};
}

// The firmware's thrust -> PWM table for one thruster: its own steady curve sampled every 2 us
// outside the dead band (a perfect bench calibration).
controllers::PwmCalibration Calibrate(const hydro::Thruster& t, double rho) {
  const hydro::ThrusterSpec& s = t.spec();
  controllers::PwmCalibration c;
  c.neutral_pwm = s.pwm_neutral;
  auto add = [&](double pwm) {
    const double f = t.TargetThrust(pwm, rho);
    if (f == 0 || (!c.thrust.empty() && f <= c.thrust.back())) return;
    c.thrust.push_back(f);
    c.pwm.push_back(pwm);
  };
  for (double pwm = s.pwm_min; pwm < s.deadband_low; pwm += 2) add(pwm);
  for (double pwm = s.deadband_high + 2; pwm <= s.pwm_max; pwm += 2) add(pwm);
  add(s.pwm_max);
  return c;
}

}  // namespace

std::int64_t StepsPerPeriod(double rate_hz, double dt, const SourceMark& mark, const std::string& key,
                            std::vector<Diagnostic>& problems) {
  const double steps = 1.0 / (rate_hz * dt);
  if (steps < 1 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
    problems.push_back({mark.key_path.empty() ? SourceMark{mark.file, mark.line, mark.column, key} : mark,
                        "a rate whose period is a whole multiple of dt_s = " + FormatNumber(dt) + " s",
                        FormatNumber(rate_hz) + " Hz (" + FormatNumber(steps) + " steps per period)", {}});
  }
  return std::max<std::int64_t>(1, std::llround(steps));
}

void CompilePropulsion(Model& m, std::vector<Diagnostic>& problems) {
  const Scenario& s = m.scenario;
  const VesselSpec& v = s.vessel;
  for (const ThrusterMountSpec& mount : v.thrusters) {
    hydro::ThrusterSpec spec = mount.spec;
    spec.position_B = mount.position - m.cg_V;
    spec.direction_B = Vec3(std::cos(mount.azimuth), std::sin(mount.azimuth), 0);
    m.thrusters.emplace_back(spec);
    m.thruster_spin.push_back(mount.spin);
  }

  const SensorsSpec& ss = v.sensors;
  m.sensors.spec = ss;
  m.sensors.antenna_B = ss.gps.antenna - m.cg_V;
  m.sensors.gps_every = StepsPerPeriod(ss.gps.rate, m.dt, MarkOr(ss.gps.rate_mark, s.path, "vessel.sensors.gps.rate_hz"),
                                       "vessel.sensors.gps.rate_hz", problems);
  m.sensors.compass_every = StepsPerPeriod(ss.compass.rate, m.dt,
                                           MarkOr(ss.compass.rate_mark, s.path, "vessel.sensors.compass.rate_hz"),
                                           "vessel.sensors.compass.rate_hz", problems);
  m.sensors.imu_every = StepsPerPeriod(ss.imu.rate, m.dt, MarkOr(ss.imu.rate_mark, s.path, "vessel.sensors.imu.rate_hz"),
                                       "vessel.sensors.imu.rate_hz", problems);
  const OriginSpec& o = s.environment.origin;
  m.sensors.origin = GeographicLib::LocalCartesian(o.latitude * 180 / std::numbers::pi,
                                                   o.longitude * 180 / std::numbers::pi, o.height);

  const AutopilotSpec& a = s.autopilot;
  if (!a.enabled) return;
  m.autopilot_every = StepsPerPeriod(a.rate, m.dt, MarkOr(a.rate_mark, s.path, "autopilot.rate_hz"), "autopilot.rate_hz",
                                     problems);
  auto c = std::make_shared<controllers::AutopilotConfig>();
  c->period = static_cast<double>(m.autopilot_every) * m.dt;
  c->mode = a.mode == "mission" ? controllers::AutopilotMode::kMission
            : a.mode == "manoeuvre" ? controllers::AutopilotMode::kManoeuvre
                                    : controllers::AutopilotMode::kHeading;
  c->heading_source = a.heading_sensor == "gps" ? controllers::HeadingSource::kGpsCourse : controllers::HeadingSource::kCompass;
  c->rate_source = a.rate_sensor == "imu" ? controllers::RateSource::kGyro : controllers::RateSource::kHeadingDifference;
  const auto needs = [&](bool enabled, const std::string& sensor, const std::string& key) {
    if (!enabled) problems.push_back({MarkOr(a.mark, s.path, key), "an enabled " + sensor + " (vessel.sensors." + sensor + ")",
                                      "it is disabled", {}});
  };
  if (a.heading_sensor == "compass") needs(ss.compass.enabled, "compass", "autopilot.heading_sensor");
  if (a.heading_sensor == "gps" || a.mode == "mission") needs(ss.gps.enabled, "gps", "autopilot.mode");
  if (a.rate_sensor == "imu") needs(ss.imu.enabled, "imu", "autopilot.rate_sensor");

  for (std::size_t i = 0; i < m.thrusters.size(); ++i) {
    const std::string& name = v.thrusters[i].name;
    if (!a.thrusters.empty() && std::find(a.thrusters.begin(), a.thrusters.end(), name) == a.thrusters.end()) continue;
    const hydro::Thruster& t = m.thrusters[i];
    const hydro::ThrusterSpec& ts = t.spec();
    controllers::ThrusterGeometry g;
    g.name = name;
    g.x = ts.position_B.x();
    g.y = ts.position_B.y();
    g.azimuth = v.thrusters[i].azimuth;
    g.max_forward = t.TargetThrust(ts.pwm_max, m.rho);
    g.max_reverse = -t.TargetThrust(ts.pwm_min, m.rho);
    c->thrusters.push_back(g);
    c->calibration.push_back(Calibrate(t, m.rho));
    m.autopilot_thrusters.push_back(i);
  }
  const controllers::ThrustAllocator allocator(c->thrusters);

  if (a.kp) {
    m.heading_gains = {*a.kp, *a.ki, *a.kd};
  } else if (v.nomoto.K && v.nomoto.T) {
    m.heading_gains = controllers::DesignHeadingPid({{*v.nomoto.K}, {*v.nomoto.T, 1.0}}, a.wn, a.zeta);
  }
  for (double g : {m.heading_gains.kp, m.heading_gains.ki, m.heading_gains.kd}) {
    if (!std::isfinite(g)) {
      problems.push_back({MarkOr(a.mark, s.path, "autopilot.heading"), "finite heading gains", "a non-finite gain", {}});
      break;
    }
  }
  c->heading.kp = m.heading_gains.kp;
  c->heading.ki = m.heading_gains.ki;
  c->heading.kd = m.heading_gains.kd;
  c->heading.derivative_filter_s = a.derivative_filter;
  for (const auto& step : a.heading_steps) c->heading_schedule.push_back({step.t, step.heading});
  c->cruise_surge = a.cruise_surge;
  c->slow_radius = a.slow_radius;
  c->lookahead = a.lookahead;
  c->hold_gain = a.hold_gain;
  c->hold_damping = a.hold_damping;
  c->home_latitude = o.latitude;
  c->home_longitude = o.longitude;
  c->compass_mounting = ss.compass.mounting;
  const controllers::LocalTangentPlane plane(o.latitude, o.longitude);
  c->mission.acceptance_radius = a.acceptance_radius;
  c->mission.leg_timeout = a.leg_timeout;
  c->mission.return_home = a.return_home;
  for (const WaypointSpec& w : a.waypoints) {
    c->mission.waypoints.push_back({w.name, plane.NorthEast(w.latitude, w.longitude), w.hold});
  }
  c->manoeuvre.kind = a.manoeuvre == "zigzag" ? controllers::ManoeuvreConfig::Kind::kZigzag
                                              : controllers::ManoeuvreConfig::Kind::kStep;
  c->manoeuvre.start = a.manoeuvre_start;
  c->manoeuvre.yaw_moment = a.delta / kRudderFull * allocator.MaxYawMoment();
  c->manoeuvre.switch_heading = a.switch_heading;
  m.autopilot = c;
}

}  // namespace vesselsim::sim
