#include <algorithm>
#include <cmath>
#include <filesystem>

#include <GeographicLib/LocalCartesian.hpp>

#include "compile_stages.hpp"
#include "vesselsim/base/units.hpp"
#include "vesselsim/board/firmware_elf.hpp"
#include "vesselsim/sim/nmea_sentences.hpp"
#include "vesselsim/sim/panel_coefficients.hpp"

namespace vesselsim::sim {
namespace {

constexpr double kRudderFull = 35 * base::kPi / 180;  // conventional hard-over rudder angle

// The mission's waypoints where they truly are (GeographicLib), for judging the track.
void CompileMission(const scenario::Scenario& s, Model& m) {
  for (const scenario::WaypointSpec& w : s.autopilot.waypoints) {
    double east = 0, north = 0, up = 0;
    m.sensors.origin->Forward(w.latitude_rad * base::kRadToDeg, w.longitude_rad * base::kRadToDeg, s.environment.origin.height_m, east,
                              north, up);
    m.mission.push_back({w.name, w.latitude_rad * base::kRadToDeg, w.longitude_rad * base::kRadToDeg, {north, east}, w.hold});
  }
}

// autopilot.firmware: the ELF checked (or the sketch folder built into the cache) before anything runs,
// so that bad firmware is an input error (exit 2) with nothing written.
void CompileFirmware(const scenario::Scenario& s, Model& m, std::vector<scenario::Diagnostic>& problems) {
  const scenario::AutopilotSpec& a = s.autopilot;
  const scenario::SourceMark at = MarkOr(a.firmware_mark, s.path, "autopilot.firmware");
  auto f = std::make_shared<FirmwareConfig>();
  f->source = a.firmware;
  try {
    f->elf = std::filesystem::is_directory(a.firmware) ? board::CachedSketchElf(a.firmware, std::filesystem::path(CacheDirectory()) / "firmware").string() : a.firmware;
    const board::FirmwareInfo info = board::CheckFirmwareElf(f->elf);
    f->sha256 = info.sha256;
    f->mcu = info.mcu;
  } catch (const board::FirmwareError& e) {
    problems.push_back({at, "an ELF built for the ATmega2560, or an Arduino sketch folder that builds", e.what(), {}});
    return;
  }
  if (m.autopilot_thrusters.size() != 4) {
    problems.push_back({at, "four thrusters for the sketch's four ESC outputs (vessel.thrusters, autopilot.thrusters)",
                        std::to_string(m.autopilot_thrusters.size()), {}});
  }
  f->mission_mode = a.mode == "mission";
  f->utc0 = std::max(0.0, ParseUtc(s.nmea.start_utc));
  f->origin_height_m = s.environment.origin.height_m;
  f->escs = m.autopilot_thrusters;
  m.firmware = f;
}

}  // namespace

void CompileAutopilot(const scenario::Scenario& s, Model& m, std::vector<scenario::Diagnostic>& problems) {
  CompileMission(s, m);
  const scenario::AutopilotSpec& a = s.autopilot;
  if (!a.enabled) return;
  const scenario::VesselSpec& v = s.vessel;
  const scenario::SensorsSpec& ss = v.sensors;
  const scenario::OriginSpec& o = s.environment.origin;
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
    c->thrusters.push_back(m.thruster_geometry[i]);
    c->calibration.push_back(m.thruster_calibration[i]);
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
  c->home_latitude_rad = o.latitude_rad;
  c->home_longitude_rad = o.longitude_rad;
  c->compass_mounting = ss.compass.mounting;
  const controllers::LocalTangentPlane plane(o.latitude_rad, o.longitude_rad);
  c->mission.acceptance_radius = a.acceptance_radius;
  c->mission.leg_timeout = a.leg_timeout;
  c->mission.return_home = a.return_home;
  for (const scenario::WaypointSpec& w : a.waypoints) {
    c->mission.waypoints.push_back({w.name, plane.NorthEast(w.latitude_rad, w.longitude_rad), w.hold});
  }
  c->manoeuvre.kind = a.manoeuvre == "zigzag" ? controllers::ManoeuvreConfig::Kind::kZigzag
                                              : controllers::ManoeuvreConfig::Kind::kStep;
  c->manoeuvre.start = a.manoeuvre_start;
  c->manoeuvre.yaw_moment = a.delta / kRudderFull * allocator.MaxYawMoment();
  c->manoeuvre.switch_heading = a.switch_heading;
  m.autopilot = c;
  if (!a.firmware.empty()) CompileFirmware(s, m, problems);
}

}  // namespace vesselsim::sim
