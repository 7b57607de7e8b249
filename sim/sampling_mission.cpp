#include "vesselsim/sim/sampling_mission.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "vesselsim/controllers/angles.hpp"
#include "vesselsim/sim/nmea.hpp"

namespace vesselsim::sim {
namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
}  // namespace

SamplingMission::SamplingMission(const Model& m) : model_(&m), probes_(InitialProbeState(m.probes, m.scenario.simulation.seed)) {
  if (m.scenario.radio.enabled) radio_.emplace(m.scenario.radio, m.scenario.simulation.seed);
  utc0_ = std::max(0.0, ParseUtc(m.scenario.nmea.start_utc));
}

void SamplingMission::Step(const State& s) {
  const Model& m = *model_;
  if (!m.probes.probes.empty()) {
    SampleProbes(m.probes, *m.waves, s, m.dt, probes_);
    bool fresh = false;
    for (const ProbeReading& r : probes_.readings) fresh = fresh || (r.valid && r.t == s.t);
    if (fresh) {
      Reading r{s.t, {}, {}, {}, {}};
      for (const ProbeReading& p : probes_.readings) {
        r.value.push_back(p.value);
        r.ec25_linear.push_back(p.ec25_linear);
        r.ec25_iso.push_back(p.ec25_iso);
        r.wet.push_back(p.wet);
      }
      window_.push_back(std::move(r));
      // The sounder's reading where the GPS says the boat is.
      for (std::size_t i = 0; i < m.probes.probes.size(); ++i) {
        const ProbeReading& p = probes_.readings[i];
        if (m.probes.probes[i].kind != "depth" || !p.wet || p.t != s.t || !s.autopilot) continue;
        const Eigen::Vector2d ne = s.autopilot_output.position;
        const std::pair<long, long> key{std::lround(ne.x() / kDepthCell), std::lround(ne.y() / kDepthCell)};
        depth_map_[key].sum += p.value;
        ++depth_map_[key].count;
      }
      const double keep = m.scenario.autopilot.sample_average;
      std::size_t drop = 0;
      while (drop < window_.size() && window_[drop].t < s.t - keep) ++drop;
      window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(drop));
    }
  }
  if (s.autopilot) {
    const auto& events = s.autopilot->mission().events();
    for (; events_seen_ < events.size(); ++events_seen_) {
      if (events[events_seen_].what == "sampled") TakeSample(s, events[events_seen_].waypoint);
    }
  }
  if (radio_) radio_->Step(s.t, s.p_NB_N);
  if (m.scenario.nmea.enabled && s.sensors.latest.gps && s.sensors.latest.gps->sequence != last_fix_) {
    const controllers::GpsFix& fix = *s.sensors.latest.gps;
    last_fix_ = fix.sequence;
    const double utc = utc0_ + fix.t;
    const double lat = fix.latitude * kRadToDeg, lon = fix.longitude * kRadToDeg;
    const hydro::Vec3 v = s.v_NB_N;
    const double course = controllers::CompassAngle(std::atan2(v.y(), v.x())) * kRadToDeg;
    nmea_ += Gga(utc, lat, lon, 8, 1.2, m.scenario.environment.origin.height);
    nmea_ += Rmc(utc, lat, lon, v.head<2>().norm(), course);
    if (s.sensors.latest.compass_heading) nmea_ += Hdt(*s.sensors.latest.compass_heading * kRadToDeg);
  }
}

void SamplingMission::TakeSample(const State& s, int waypoint) {
  const Model& m = *model_;
  SampleRecord r;
  r.sequence = static_cast<long>(samples_.size());
  r.waypoint = waypoint >= 0 ? m.scenario.autopilot.waypoints[static_cast<std::size_t>(waypoint)].name : "home";
  r.t = s.t;
  if (s.sensors.latest.gps) {
    r.latitude = s.sensors.latest.gps->latitude * kRadToDeg;
    r.longitude = s.sensors.latest.gps->longitude * kRadToDeg;
  }
  r.north = s.p_NB_N.x();
  r.east = s.p_NB_N.y();
  const std::size_t n = m.probes.probes.size();
  r.probe_mean.assign(n, 0.0);
  r.probe_wet_fraction.assign(n, 0.0);
  double ec_lin = 0, ec_iso = 0;
  for (const Reading& w : window_) {
    for (std::size_t i = 0; i < n; ++i) {
      r.probe_mean[i] += w.value[i];
      r.probe_wet_fraction[i] += w.wet[i] ? 1.0 : 0.0;
    }
  }
  std::optional<std::size_t> ec;
  for (std::size_t i = 0; i < n; ++i) {
    if (m.probes.probes[i].kind == "ec" && !ec) ec = i;
  }
  for (const Reading& w : window_) {
    if (ec) ec_lin += w.ec25_linear[*ec], ec_iso += w.ec25_iso[*ec];
  }
  const double count = std::max<double>(1.0, static_cast<double>(window_.size()));
  for (std::size_t i = 0; i < n; ++i) {
    r.probe_mean[i] /= count;
    r.probe_wet_fraction[i] /= count;
    r.dry = r.dry || r.probe_wet_fraction[i] < 1.0;
  }
  r.ec25_linear = ec_lin / count;
  r.ec25_iso = ec_iso / count;
  double slowest = 0;
  for (const ProbeSpec& p : m.probes.probes) slowest = std::max(slowest, p.time_constant);
  const double hold = waypoint >= 0 ? m.scenario.autopilot.waypoints[static_cast<std::size_t>(waypoint)].hold : 0.0;
  r.unsettled = hold < 5 * slowest;
  r.moving = s.v_NB_N.head<2>().norm() > 0.3;
  r.bottle = TrueWater(m.probes, s.p_NB_N, s.t);
  // The WQI from what the field team has: probe pH and DO (with the probe's temperature), lab BOD,
  // COD, NH3-N and TSS from the bottle; the bottle's own value where the boat has no such probe.
  double ph = r.bottle.ph, do_mg_l = r.bottle.do_mg_l, temperature = r.bottle.temperature_c;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& kind = m.probes.probes[i].kind;
    if (kind == "ph") ph = r.probe_mean[i];
    if (kind == "do") do_mg_l = r.probe_mean[i];
    if (kind == "temperature") temperature = r.probe_mean[i];
  }
  r.do_pct_sat = 100 * do_mg_l / hydro::OxygenSaturation(temperature);
  r.wqi = hydro::WaterQualityIndex({r.do_pct_sat, r.bottle.bod_mg_l, r.bottle.cod_mg_l, r.bottle.an_mg_l, r.bottle.tss_mg_l, ph});
  r.inwqs = hydro::InwqsClassify(r.bottle.an_mg_l, r.bottle.bod_mg_l, r.bottle.cod_mg_l, r.bottle.tss_mg_l, do_mg_l, ph);
  samples_.push_back(r);
  if (radio_) radio_->Enqueue(r.sequence, s.t);
}

const SampleRecord* SamplingMission::BySequence(long sequence) const {
  for (const auto& r : samples_) {
    if (r.sequence == sequence) return &r;
  }
  return nullptr;
}

nlohmann::json SamplingMission::Json() const {
  const Model& m = *model_;
  nlohmann::json list = nlohmann::json::array();
  double wqi_sum = 0;
  for (const SampleRecord& r : samples_) {
    nlohmann::json probes = nlohmann::json::object();
    for (std::size_t i = 0; i < r.probe_mean.size(); ++i) {
      const ProbeSpec& p = m.probes.probes[i];
      probes[p.name] = {{"kind", p.kind}, {"value", r.probe_mean[i]}, {"unit", ProbeUnit(p.kind)},
                        {"wet_fraction", r.probe_wet_fraction[i]}};
    }
    nlohmann::json j = {{"sequence", r.sequence}, {"waypoint", r.waypoint}, {"t_s", r.t},
                        {"latitude_deg", r.latitude}, {"longitude_deg", r.longitude},
                        {"probes", probes},
                        {"ec25_linear_uS_cm", r.ec25_linear}, {"ec25_iso7888_uS_cm", r.ec25_iso},
                        {"lab", {{"temperature_c", m.scenario.environment.water_quality.lab_temperature},
                                 {"ec_at_lab_temperature_uS_cm",
                                  hydro::EcAtTemperature(r.bottle.ec25_uS_cm, m.scenario.environment.water_quality.lab_temperature)},
                                 {"ph", r.bottle.ph}, {"bod_mg_l", r.bottle.bod_mg_l}, {"cod_mg_l", r.bottle.cod_mg_l},
                                 {"an_mg_l", r.bottle.an_mg_l}, {"tss_mg_l", r.bottle.tss_mg_l}}},
                        {"do_pct_sat", r.do_pct_sat},
                        {"wqi", r.wqi.wqi}, {"class", r.wqi.wqi_class}, {"status", r.wqi.status},
                        {"inwqs", {{"overall", r.inwqs.overall}, {"an", r.inwqs.an}, {"bod", r.inwqs.bod}, {"cod", r.inwqs.cod},
                                   {"tss", r.inwqs.tss}, {"do", r.inwqs.do_mg_l}, {"ph", r.inwqs.ph}}},
                        {"flags", {{"dry", r.dry}, {"unsettled", r.unsettled}, {"moving", r.moving}}}};
    if (radio_) {
      const auto at = radio_->DeliveredAt(r.sequence);
      j["delivered_s"] = at ? nlohmann::json(*at) : nlohmann::json(nullptr);
    }
    wqi_sum += r.wqi.wqi;
    list.push_back(j);
  }
  nlohmann::json out = {{"count", samples_.size()}, {"samples", list}};
  if (!depth_map_.empty()) {
    double lo = 1e300, hi = -1e300;
    for (const auto& [key, cell] : depth_map_) lo = std::min(lo, cell.sum / cell.count), hi = std::max(hi, cell.sum / cell.count);
    out["depth_map"] = {{"cells", depth_map_.size()}, {"cell_m", kDepthCell}, {"min_depth_m", lo}, {"max_depth_m", hi}};
  }
  if (!samples_.empty()) {
    const double mean = wqi_sum / static_cast<double>(samples_.size());
    out["mission_wqi"] = mean;
    out["mission_class"] = hydro::WqiClass(mean);
    out["mission_status"] = hydro::WqiStatus(mean);
  }
  if (radio_) {
    int delivered = 0;
    for (const auto& r : samples_) delivered += radio_->DeliveredAt(r.sequence) ? 1 : 0;
    out["radio"] = {{"delivered", delivered}, {"pending", radio_->pending()}, {"resends", radio_->resends()},
                    {"duplicates_discarded", radio_->duplicates()}, {"shore_entries", radio_->shore_log().size()}};
  }
  return out;
}

std::string SamplingMission::SamplesCsv() const {
  const Model& m = *model_;
  std::ostringstream o;
  o << std::setprecision(10);
  o << "sequence,waypoint,t_s,latitude_deg,longitude_deg";
  for (const ProbeSpec& p : m.probes.probes) o << "," << p.name << "_" << ProbeUnit(p.kind);
  o << ",ec25_linear_uS_cm,ec25_iso7888_uS_cm,do_pct_sat,bod_mg_l,cod_mg_l,an_mg_l,tss_mg_l,ph,wqi,class,status,inwqs_class,"
       "flags,delivered_s\n";
  for (const SampleRecord& r : samples_) {
    double ph = r.bottle.ph;
    for (std::size_t i = 0; i < r.probe_mean.size(); ++i) {
      if (m.probes.probes[i].kind == "ph") ph = r.probe_mean[i];
    }
    o << r.sequence << "," << r.waypoint << "," << r.t << "," << r.latitude << "," << r.longitude;
    for (double v : r.probe_mean) o << "," << v;
    std::string flags;
    if (r.dry) flags += "dry;";
    if (r.unsettled) flags += "unsettled;";
    if (r.moving) flags += "moving;";
    if (!flags.empty()) flags.pop_back();
    o << "," << r.ec25_linear << "," << r.ec25_iso << "," << r.do_pct_sat << "," << r.bottle.bod_mg_l << "," << r.bottle.cod_mg_l
      << "," << r.bottle.an_mg_l << "," << r.bottle.tss_mg_l << "," << ph << "," << r.wqi.wqi << "," << r.wqi.wqi_class << ","
      << r.wqi.status << "," << r.inwqs.overall << "," << flags << ",";
    if (radio_) {
      if (const auto at = radio_->DeliveredAt(r.sequence)) o << *at;
    }
    o << "\n";
  }
  return o.str();
}

std::string SamplingMission::DepthMapCsv() const {
  std::ostringstream o;
  o << std::setprecision(8) << "north_m,east_m,depth_m,readings\n";
  for (const auto& [key, cell] : depth_map_) {
    o << static_cast<double>(key.first) * kDepthCell << "," << static_cast<double>(key.second) * kDepthCell << ","
      << cell.sum / cell.count << "," << cell.count << "\n";
  }
  return o.str();
}

std::string SamplingMission::ShoreCsv() const {
  std::ostringstream o;
  o << std::setprecision(10) << "received_s,kind,sequence,sent_s,waypoint,latitude_deg,longitude_deg,wqi\n";
  if (!radio_) return o.str();
  for (const ShoreEntry& e : radio_->shore_log()) {
    o << e.received_s << "," << e.kind << "," << e.sequence << "," << e.sent_s << ",";
    if (e.kind == "sample") {
      const SampleRecord* r = BySequence(e.sequence);
      if (r) o << r->waypoint << "," << r->latitude << "," << r->longitude << "," << r->wqi.wqi;
    } else {
      o << ",,,";
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace vesselsim::sim
