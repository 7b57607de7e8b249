#include "vesselsim/record/autopilot_report.hpp"

#include <cmath>

#include "vesselsim/controllers/angles.hpp"
#include "vesselsim/controllers/heading_loop.hpp"
#include "vesselsim/controllers/heading_pid.hpp"
#include "vesselsim/controllers/transfer_function.hpp"
#include "vesselsim/base/units.hpp"
#include "vesselsim/sim/firmware_board.hpp"

namespace vesselsim::record {
namespace {
using base::kRadToDeg;
constexpr double kSettlingBandDeg = 2.0;
}  // namespace

std::vector<std::string> ControlColumns(const sim::Model& m) {
  std::vector<std::string> c;
  for (const hydro::Thruster& t : m.thrusters) {
    c.push_back("pwm_" + t.spec().name + "_us");
    c.push_back("thrust_" + t.spec().name + "_N");
  }
  if (m.autopilot) {
    for (const char* name : {"heading_ref_deg", "heading_meas_deg", "yaw_cmd_Nm", "surge_cmd_N", "gps_north_m",
                             "gps_east_m", "cross_track_m", "mission_phase", "waypoint"}) {
      c.push_back(name);
    }
  }
  return c;
}

void AppendControlRow(const sim::Model& m, const sim::State& s, std::vector<double>& row) {
  for (std::size_t i = 0; i < m.thrusters.size(); ++i) {
    row.push_back(s.pwm[i]);
    row.push_back(s.thrust[i]);
  }
  if (m.autopilot) {
    const controllers::AutopilotOutput& o = s.autopilot_output;
    row.insert(row.end(), {o.heading_ref * kRadToDeg, o.heading * kRadToDeg, o.allocation.achieved[2],
                           o.allocation.achieved[0], o.position_N.x(), o.position_N.y(), o.cross_track,
                           static_cast<double>(static_cast<int>(o.phase)), static_cast<double>(o.waypoint)});
  }
}

MissionTracker::MissionTracker(const sim::Model& m) : model_(&m) {
  closest_.assign(m.mission.size(), 1e300);
  arrival_t_.assign(m.mission.size(), -1);
  within_s_.assign(m.mission.size(), 0);
}

void MissionTracker::Add(const sim::State& s) {
  const double radius = model_->run.acceptance_radius_m;
  const Eigen::Vector2d p = s.p_NB_N.head<2>();
  const double dt = s.t - last_t_;
  last_t_ = s.t;
  for (std::size_t i = 0; i < model_->mission.size(); ++i) {
    const double d = (p - model_->mission[i].p_N).norm();
    closest_[i] = std::min(closest_[i], d);
    if (d <= radius) {
      if (arrival_t_[i] < 0) arrival_t_[i] = s.t;
      within_s_[i] += dt;
    }
  }
  home_closest_ = std::min(home_closest_, p.norm());
}

nlohmann::json MissionTracker::Json(const sim::State& final_state) const {
  const std::vector<sim::MissionPoint>& mission = model_->mission;
  nlohmann::json wps = nlohmann::json::array();
  bool all = true;
  const auto& events = sim::MissionEvents(final_state);
  for (std::size_t i = 0; i < mission.size(); ++i) {
    const bool reached = arrival_t_[i] >= 0;
    all = all && reached;
    nlohmann::json w = {{"name", mission[i].name},
                        {"latitude_deg", mission[i].latitude_deg},
                        {"longitude_deg", mission[i].longitude_deg},
                        {"north_m", mission[i].p_N.x()},
                        {"east_m", mission[i].p_N.y()},
                        {"reached", reached},
                        {"time_s", reached ? nlohmann::json(arrival_t_[i]) : nlohmann::json(nullptr)},
                        {"closest_approach_m", closest_[i]},
                        {"time_within_radius_s", within_s_[i]},
                        {"hold_s", mission[i].hold_s}};
    for (const auto& e : events) {
      if (e.waypoint == static_cast<int>(i)) w["autopilot_" + e.what + "_s"] = e.t;
    }
    wps.push_back(w);
  }
  nlohmann::json log = nlohmann::json::array();
  for (const auto& e : events) {
    log.push_back({{"t_s", e.t}, {"waypoint", e.waypoint < 0 ? std::string("home") : mission[static_cast<std::size_t>(e.waypoint)].name},
                   {"event", e.what}});
  }
  const controllers::MissionPhase phase = sim::MissionPhaseOf(final_state);
  return {{"waypoints", wps},
          {"all_reached", all},
          {"acceptance_radius_m", model_->run.acceptance_radius_m},
          {"final_phase", controllers::ToString(phase)},
          {"aborted", sim::MissionAborted(final_state)},
          {"home_closest_approach_m", home_closest_},
          {"events", log}};
}

nlohmann::json AutopilotJson(const sim::Model& m, const CsvTable& log) {
  const controllers::AutopilotConfig& c = *m.autopilot;
  const controllers::ThrustAllocator allocator(c.thrusters);
  nlohmann::json j = {{"mode", m.run.autopilot_mode},
                      {"rate_hz", 1.0 / c.period},
                      {"gains", {{"kp", m.heading_gains.kp}, {"ki", m.heading_gains.ki}, {"kd", m.heading_gains.kd}}},
                      {"max_yaw_moment_Nm", allocator.MaxYawMoment()},
                      {"max_surge_force_N", allocator.MaxSurgeForce()},
                      {"cruise_surge_N", c.cruise_surge}};
  if (c.mode != controllers::AutopilotMode::kHeading || c.heading_schedule.empty()) return j;

  // The linear prediction: first-order Nomoto plant r / N = K / (1 + T s) with the PID.
  std::optional<controllers::StepMetrics> predicted;
  if (const auto& n = m.run.nomoto_first_order) {
    // With the derivative on the measured rate, as the autopilot (pid.hpp) and the firmware run it.
    const controllers::TransferFunction closed = controllers::HeadingClosedLoop(
        {{(*n)[0]}, {(*n)[1], 1.0}}, m.heading_gains, controllers::DerivativeOn::kMeasurement);
    if (closed.Stable()) {
      std::vector<double> t, y;
      controllers::StepResponse(closed, 120, 0.005, t, y);
      predicted = controllers::Metrics(t, y);
    }
  }
  const auto time = log.Column(log.Find("t_s"));
  const auto yaw = log.Column(log.Find("yaw_deg"));
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t k = 0; k < c.heading_schedule.size(); ++k) {
    const double t0 = c.heading_schedule[k].t;
    const double t1 = k + 1 < c.heading_schedule.size() ? c.heading_schedule[k + 1].t : 1e300;
    std::vector<double> ts, ys;
    double from = 0;
    bool have_from = false;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] < t0 - 1e-9 || time[i] >= t1) continue;
      if (!have_from) from = yaw[i] / kRadToDeg, have_from = true;
    }
    if (!have_from) continue;
    const double change = controllers::WrapAngle(c.heading_schedule[k].heading - from);
    if (std::abs(change) < 1e-6) continue;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] < t0 - 1e-9 || time[i] >= t1) continue;
      ts.push_back(time[i] - t0);
      ys.push_back(controllers::WrapAngle(yaw[i] / kRadToDeg - from) / change);
    }
    if (ts.size() < 10) continue;
    // A measured heading carries the compass and wave noise, so it settles into an absolute band of
    // kSettlingBandDeg rather than 2 % of the step.
    const double band = kSettlingBandDeg / (std::abs(change) * kRadToDeg);
    controllers::StepMetrics measured = controllers::Metrics(ts, ys, band, 1.0);
    nlohmann::json s = {{"t_s", t0},
                        {"from_deg", controllers::CompassAngle(from) * kRadToDeg},
                        {"to_deg", controllers::CompassAngle(c.heading_schedule[k].heading) * kRadToDeg},
                        {"measured", {{"rise_time_s", measured.rise_time_s}, {"overshoot_pct", measured.overshoot_pct},
                                      {"settling_time_s", measured.settling_time_s}, {"settled", measured.settled},
                                      {"settling_band_deg", kSettlingBandDeg},
                                      {"final_error_deg", (1 - ys.back()) * change * kRadToDeg}}}};
    if (predicted) {
      s["predicted"] = {{"rise_time_s", predicted->rise_time_s}, {"overshoot_pct", predicted->overshoot_pct},
                        {"settling_time_s", predicted->settling_time_s}, {"settling_band", "2 % of the step"},
                        {"model", "first-order Nomoto of vessel.nomoto with the PID, derivative on the measured rate, "
                                  "no saturation, no noise"}};
    }
    steps.push_back(s);
  }
  j["heading_steps"] = steps;
  return j;
}

}  // namespace vesselsim::record
