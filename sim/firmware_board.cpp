#include "vesselsim/sim/firmware_board.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>

#include "vesselsim/board/avr_board.hpp"
#include "vesselsim/controllers/angles.hpp"
#include "vesselsim/sim/model.hpp"
#include "vesselsim/sim/nmea_sentences.hpp"
#include "vesselsim/sim/state.hpp"

namespace vesselsim::sim {
namespace {

constexpr double kHorizontalGauss = 0.40, kDownGauss = -0.035;  // firmware_board.hpp
constexpr double kPhPerVolt = 2.8, kEcPerVolt = 5000;           // autopilot_config.h's probe boards

// The sensors' new readings onto the board's pins.
void FeedSensors(const Model& m, const State& s, FirmwareBoard& fb) {
  const FirmwareConfig& c = *m.firmware;
  board::AvrBoard& mcu = *fb.mcu;
  if (const auto& fix = s.sensors.latest.gps; fix && fix->sequence != fb.gps_sequence) {
    fb.gps_sequence = fix->sequence;
    mcu.SendGps(FixSentences(c.utc0 + fix->t, *fix, s.v_NB_N, c.origin_height_m));
  }
  if (m.sensors.spec.compass.enabled && s.step % m.sensors.compass_every == 0 && s.sensors.latest.compass_heading) {
    const double h = *s.sensors.latest.compass_heading;
    mcu.SetCompassField(kHorizontalGauss * std::cos(h), kHorizontalGauss * std::sin(h), -kDownGauss);
  }
  for (std::size_t i = 0; i < m.probes.probes.size() && i < s.logger.probes.readings.size(); ++i) {
    const ProbeReading& r = s.logger.probes.readings[i];
    if (!r.valid) continue;
    if (m.probes.probes[i].kind == ProbeKind::kPh) mcu.SetAdcVolts(0, r.value / kPhPerVolt);
    if (m.probes.probes[i].kind == ProbeKind::kEc) mcu.SetAdcVolts(1, r.value / kEcPerVolt);
  }
}

// "$BODY*HH" with a good checksum -> BODY's comma-separated fields.
std::vector<std::string> Fields(const std::string& line) {
  const auto star = line.rfind('*');
  if (line.empty() || line[0] != '$' || star == std::string::npos || star + 3 > line.size()) return {};
  const std::string body = line.substr(1, star - 1);
  if (NmeaChecksum(body) != std::strtoul(line.substr(star + 1, 2).c_str(), nullptr, 16)) return {};
  std::vector<std::string> f(1);
  for (char ch : body) {
    if (ch == ',') f.emplace_back();
    else f.back().push_back(ch);
  }
  return f;
}

int WaypointIndex(const Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.mission.size(); ++i) {
    if (m.mission[i].name == name) return static_cast<int>(i);
  }
  return -1;  // home (or a point the scenario does not know)
}

// What the sketch tells the shore, read for the log's autopilot columns and the mission's events.
void ReadXbeeLine(const Model& m, State& s, FirmwareBoard& fb, const std::string& line) {
  const std::vector<std::string> f = Fields(line);
  if (f.empty()) return;
  if (f[0] == "TLM" && f.size() >= 8) {
    controllers::AutopilotOutput& o = s.autopilot_output;
    const double lat = std::atof(f[2].c_str()) * 1e-7 * controllers::kDegToRad;
    const double lon = std::atof(f[3].c_str()) * 1e-7 * controllers::kDegToRad;
    if (m.autopilot && (lat != 0 || lon != 0)) {
      o.position_N = controllers::LocalTangentPlane(m.autopilot->home_latitude_rad, m.autopilot->home_longitude_rad).NorthEast(lat, lon);
    }
    o.heading = std::atof(f[4].c_str()) / 10 * controllers::kDegToRad;
    o.heading_ref = std::atof(f[5].c_str()) / 10 * controllers::kDegToRad;
    fb.phase = static_cast<controllers::MissionPhase>(std::clamp(std::atoi(f[6].c_str()), 0, 4));
    o.phase = fb.phase;
    o.waypoint = std::atoi(f[7].c_str());
  } else if (f[0] == "EVT" && f.size() >= 4) {
    fb.events.push_back({std::atof(f[1].c_str()) / 1000, f[2] == "home" ? -1 : WaypointIndex(m, f[2]), f[3]});
    if (f[3] == "timeout") fb.aborted = true;
  }
}

void ReadOutputs(const Model& m, State& s, FirmwareBoard& fb) {
  const FirmwareConfig& c = *m.firmware;
  board::AvrBoard& mcu = *fb.mcu;
  s.autopilot_output.pwm.resize(c.escs.size());
  for (std::size_t i = 0; i < c.escs.size() && i < board::AvrBoard::kEscs; ++i) {
    if (const auto w = mcu.esc(static_cast<int>(i)).width_us()) s.pwm[c.escs[i]] = s.autopilot_output.pwm[i] = *w;
  }
  fb.log += mcu.TakeSerial();
  for (char ch : mcu.TakeXbee()) {
    if (ch == '\r') continue;
    if (ch != '\n') {
      fb.xbee_partial.push_back(ch);
      continue;
    }
    ReadXbeeLine(m, s, fb, fb.xbee_partial);
    fb.xbee_lines.push_back(std::to_string(s.t + m.dt) + " " + fb.xbee_partial);
    fb.xbee_partial.clear();
  }
}

void Fail(State& s, const std::string& why, double t) {
  s.status = RunStatus::kFirmware;
  s.reason = why + " (t = " + std::to_string(t) + " s)";
}

void CheckHealth(const Model& m, State& s, const FirmwareBoard& fb, bool ran, std::uint64_t cycle) {
  const FirmwareConfig& c = *m.firmware;
  const double t = static_cast<double>(cycle) / c.f_cpu_hz;
  if (!ran) return Fail(s, fb.mcu->reason(), t);
  if (fb.mcu->counters().resets > 0) return Fail(s, "firmware reset (watchdog, or a jump to address 0)", t);
  std::uint64_t last = 0;
  for (int i = 0; i < board::AvrBoard::kEscs; ++i) {
    if (const auto p = fb.mcu->esc(i).last_pulse_cycle()) last = std::max(last, *p);
  }
  const double silent = static_cast<double>(cycle - std::min(cycle, last)) / c.f_cpu_hz;
  if (silent > c.no_pulse_timeout_s) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "no servo pulse for %g s", c.no_pulse_timeout_s);
    Fail(s, buf, t);
  }
}

}  // namespace

FirmwareBoard::FirmwareBoard(const FirmwareConfig& c)
    : mcu(std::make_unique<board::AvrBoard>(board::BoardConfig{c.elf, c.f_cpu_hz, c.gps_baud})) {
  mcu->SetPin('A', 0, c.mission_mode);
}

FirmwareBoard::~FirmwareBoard() = default;

FirmwareStats Stats(const FirmwareBoard& fb) {
  const board::BoardCounters& c = fb.mcu->counters();
  return {fb.mcu->cycle(), c.serial_overruns, c.i2c_naks, c.resets, fb.xbee_lines.size()};
}

std::shared_ptr<FirmwareBoard> StartFirmware(const Model& m) { return std::make_shared<FirmwareBoard>(*m.firmware); }

void StepFirmware(const Model& m, State& s) {
  FirmwareBoard& fb = *s.firmware;
  const auto start = std::chrono::steady_clock::now();
  FeedSensors(m, s, fb);
  const auto target = static_cast<std::uint64_t>(std::llround((s.t + m.dt) * m.firmware->f_cpu_hz));
  const bool ran = fb.mcu->RunTo(target);
  ReadOutputs(m, s, fb);
  CheckHealth(m, s, fb, ran, target);
  fb.wall_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const std::vector<controllers::MissionEvent>& MissionEvents(const State& s) {
  static const std::vector<controllers::MissionEvent> kNone;
  if (s.firmware) return s.firmware->events;
  return s.autopilot ? s.autopilot->mission().events() : kNone;
}

controllers::MissionPhase MissionPhaseOf(const State& s) {
  if (s.firmware) return s.firmware->phase;
  return s.autopilot ? s.autopilot->mission().phase() : controllers::MissionPhase::kTransit;
}

bool MissionAborted(const State& s) {
  if (s.firmware) return s.firmware->aborted;
  return s.autopilot && s.autopilot->mission().aborted();
}

}  // namespace vesselsim::sim
