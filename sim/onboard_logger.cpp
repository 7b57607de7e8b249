#include "vesselsim/sim/onboard_logger.hpp"

#include <algorithm>
#include <cmath>

#include "vesselsim/base/units.hpp"
#include "vesselsim/sim/firmware_board.hpp"

namespace vesselsim::sim {
namespace {

// The probes' fresh readings into the averaging window and the sounder's into the depth map.
void RecordReadings(const Model& m, State& s) {
  LoggerState& log = s.logger;
  SampleProbes(m.probes, *m.waves, s, m.dt, log.probes);
  bool fresh = false;
  for (const ProbeReading& r : log.probes.readings) fresh = fresh || (r.valid && r.t == s.t);
  if (!fresh) return;
  WindowReading reading;
  reading.t = s.t;
  for (const ProbeReading& p : log.probes.readings) {
    reading.value.push_back(p.value);
    reading.ec25_linear.push_back(p.ec25_linear);
    reading.ec25_iso.push_back(p.ec25_iso);
    reading.wet.push_back(p.wet);
  }
  std::deque<WindowReading>& window = log.window.Mutable();
  window.push_back(std::move(reading));
  // The sounder's reading where the GPS says the boat is.
  for (std::size_t i = 0; i < m.probes.probes.size(); ++i) {
    const ProbeReading& p = log.probes.readings[i];
    if (m.probes.probes[i].kind != ProbeKind::kDepth || !p.wet || p.t != s.t || !(s.autopilot || s.firmware)) continue;
    const Eigen::Vector2d ne = s.autopilot_output.position_N;
    const std::pair<long, long> key{std::lround(ne.x() / kDepthCell), std::lround(ne.y() / kDepthCell)};
    DepthCell& cell = log.depth_map.Mutable()[key];
    cell.sum += p.value;
    ++cell.count;
  }
  while (!window.empty() && window.front().t < s.t - m.sample_average_s) window.pop_front();
}

// The probes' means over the window, with the first EC probe's compensated values and the wet fractions.
void AverageWindow(const Model& m, const std::deque<WindowReading>& window, SampleRecord& r) {
  const std::size_t n = m.probes.probes.size();
  r.probe_mean.assign(n, 0.0);
  r.probe_wet_fraction.assign(n, 0.0);
  for (const WindowReading& w : window) {
    for (std::size_t i = 0; i < n; ++i) {
      r.probe_mean[i] += w.value[i];
      r.probe_wet_fraction[i] += w.wet[i] ? 1.0 : 0.0;
    }
  }
  std::optional<std::size_t> ec;
  for (std::size_t i = 0; i < n; ++i) {
    if (m.probes.probes[i].kind == ProbeKind::kEc && !ec) ec = i;
  }
  double ec_lin = 0, ec_iso = 0;
  for (const WindowReading& w : window) {
    if (ec) ec_lin += w.ec25_linear[*ec], ec_iso += w.ec25_iso[*ec];
  }
  const double count = std::max<double>(1.0, static_cast<double>(window.size()));
  for (std::size_t i = 0; i < n; ++i) {
    r.probe_mean[i] /= count;
    r.probe_wet_fraction[i] /= count;
    r.dry = r.dry || r.probe_wet_fraction[i] < 1.0;
  }
  r.ec25_linear = ec_lin / count;
  r.ec25_iso = ec_iso / count;
}

// The WQI from what the field team has: probe pH and DO (with the probe's temperature), lab BOD,
// COD, NH3-N and TSS from the bottle; the bottle's own value where the boat has no such probe.
void ClassifyWater(const Model& m, SampleRecord& r) {
  double ph = r.bottle.ph, do_mg_l = r.bottle.do_mg_l, temperature = r.bottle.temperature_c;
  for (std::size_t i = 0; i < m.probes.probes.size(); ++i) {
    const ProbeKind kind = m.probes.probes[i].kind;
    if (kind == ProbeKind::kPh) ph = r.probe_mean[i];
    if (kind == ProbeKind::kDo) do_mg_l = r.probe_mean[i];
    if (kind == ProbeKind::kTemperature) temperature = r.probe_mean[i];
  }
  r.do_pct_sat = 100 * do_mg_l / hydro::OxygenSaturation(temperature);
  r.wqi = hydro::WaterQualityIndex({r.do_pct_sat, r.bottle.bod_mg_l, r.bottle.cod_mg_l, r.bottle.an_mg_l, r.bottle.tss_mg_l, ph});
  r.inwqs = hydro::InwqsClassify(r.bottle.an_mg_l, r.bottle.bod_mg_l, r.bottle.cod_mg_l, r.bottle.tss_mg_l, do_mg_l, ph);
}

void TakeSample(const Model& m, State& s, int waypoint) {
  LoggerState& log = s.logger;
  SampleRecord r;
  r.sequence = static_cast<long>(log.samples->size());
  const MissionPoint* point = waypoint >= 0 ? &m.mission[static_cast<std::size_t>(waypoint)] : nullptr;
  r.waypoint = point ? point->name : "home";
  r.t = s.t;
  if (s.sensors.latest.gps) {
    r.latitude_deg = s.sensors.latest.gps->latitude_rad * base::kRadToDeg;
    r.longitude_deg = s.sensors.latest.gps->longitude_rad * base::kRadToDeg;
  }
  r.north_m = s.p_NB_N.x();
  r.east_m = s.p_NB_N.y();
  AverageWindow(m, *log.window, r);
  double slowest = 0;
  for (const Probe& p : m.probes.probes) slowest = std::max(slowest, p.time_constant);
  r.unsettled = (point ? point->hold_s : 0.0) < 5 * slowest;
  r.moving = s.v_NB_N.head<2>().norm() > 0.3;
  r.bottle = TrueWater(m.probes, s.p_NB_N, s.t);
  ClassifyWater(m, r);
  log.samples.Mutable().push_back(r);
  if (log.radio) log.radio->Enqueue(r.sequence, s.t);
}

}  // namespace

LoggerState InitialLoggerState(const Model& m) {
  LoggerState log;
  log.probes = InitialProbeState(m.probes, m.seed);
  if (m.radio) log.radio.emplace(m.radio, m.seed);
  return log;
}

void StepLogger(const Model& m, State& s) {
  if (!m.probes.probes.empty()) RecordReadings(m, s);
  LoggerState& log = s.logger;
  const auto& events = MissionEvents(s);
  for (; log.events_seen < events.size(); ++log.events_seen) {
    if (events[log.events_seen].what == "sampled") TakeSample(m, s, events[log.events_seen].waypoint);
  }
  if (log.radio) log.radio->Step(s.t, s.p_NB_N);
}

}  // namespace vesselsim::sim
