#include "vesselsim/experiments/manoeuvre.hpp"

#include <cmath>

#include "vesselsim/controllers/angles.hpp"
#include "vesselsim/base/units.hpp"

namespace vesselsim::experiments {
namespace {

using base::kDegToRad;

struct Track {
  std::vector<double> t, x, y, psi, r, u, v, yaw_cmd;  // from the log, SI (psi unwrapped from the start)
};

Track ReadTrack(const record::CsvTable& log, double from_t) {
  Track k;
  const auto t = log.Column(log.Find("t_s")), x = log.Column(log.Find("x_m")), y = log.Column(log.Find("y_m")),
             yaw = log.Column(log.Find("yaw_deg")), r = log.Column(log.Find("r_deg_s")), u = log.Column(log.Find("u_m_s")),
             v = log.Column(log.Find("v_m_s")), cmd = log.Column(log.Find("yaw_cmd_Nm"));
  double unwrapped = 0, last = 0;
  bool first = true;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from_t - 1e-9) continue;
    const double a = yaw[i] * kDegToRad;
    unwrapped = first ? a : unwrapped + controllers::WrapAngle(a - last);
    last = a;
    first = false;
    k.t.push_back(t[i]);
    k.x.push_back(x[i]);
    k.y.push_back(y[i]);
    k.psi.push_back(unwrapped);
    k.r.push_back(r[i] * kDegToRad);
    k.u.push_back(u[i]);
    k.v.push_back(v[i]);
    k.yaw_cmd.push_back(cmd[i]);
  }
  return k;
}

scenario::Scenario ManoeuvreScenario(const scenario::Scenario& base, const std::string& kind, double delta_deg, double switch_deg,
                           const ManoeuvreOptions& o) {
  scenario::Scenario s = base;
  scenario::AutopilotSpec& a = s.autopilot;
  if (!a.enabled) {
    throw scenario::InputError({{{base.path, 0, 0, "autopilot"},
                       "an autopilot section with heading gains (or a vessel Nomoto model) for the approach",
                       "no autopilot", {}}});
  }
  a.mode = "manoeuvre";
  a.manoeuvre = kind;
  a.manoeuvre_start = o.approach_s;
  a.delta = delta_deg * kDegToRad;
  a.switch_heading = switch_deg * kDegToRad;
  a.heading_steps.clear();
  s.simulation.duration = o.approach_s + o.duration_s;
  return s;
}

nlohmann::json NomotoJson(const controllers::NomotoFit& f) {
  return {{"K", f.K}, {"T", f.T}, {"bias", f.bias}, {"rms_residual_rad_s", f.rms_residual},
          {"K2", f.K2}, {"T1", f.T1}, {"T2", f.T2}, {"T3", f.T3}, {"second_order_real", f.second_order_real},
          {"unit", "K in rad/s per N m of yaw moment; T, T1, T2, T3 in s"}};
}

nlohmann::json ZigzagFigures(const Track& k, double z) {
  // Switch times: where the command changes sign; overshoot: the extreme heading change after each
  // switch beyond z.
  // Only the manoeuvre's own commands count (the approach's last PID output may have either sign).
  double magnitude = 0;
  for (double c : k.yaw_cmd) magnitude = std::max(magnitude, std::abs(c));
  std::vector<std::size_t> switches;
  double last_sign = 0;
  for (std::size_t i = 0; i < k.t.size(); ++i) {
    if (std::abs(k.yaw_cmd[i]) < 0.9 * magnitude) continue;
    const double sign = k.yaw_cmd[i] > 0 ? 1 : -1;
    if (last_sign != 0 && sign != last_sign) switches.push_back(i);
    last_sign = sign;
  }
  nlohmann::json j = {{"switch_heading_deg", z / kDegToRad}};
  const double psi0 = k.psi.front();
  std::vector<double> overshoots;
  for (std::size_t s = 0; s < switches.size() && s < 4; ++s) {
    const std::size_t end = s + 1 < switches.size() ? switches[s + 1] : k.t.size();
    double extreme = 0;
    for (std::size_t i = switches[s]; i < end; ++i) extreme = std::max(extreme, std::abs(k.psi[i] - psi0));
    overshoots.push_back((extreme - z) / kDegToRad);
  }
  if (!switches.empty()) j["time_to_first_switch_s"] = k.t[switches[0]] - k.t.front();
  if (overshoots.size() >= 1) j["first_overshoot_deg"] = overshoots[0];
  if (overshoots.size() >= 2) j["second_overshoot_deg"] = overshoots[1];
  if (switches.size() >= 3) j["period_s"] = k.t[switches[2]] - k.t[switches[0]];
  j["switches"] = switches.size();
  return j;
}

nlohmann::json TurnFigures(const Track& k) {
  const double psi0 = k.psi.front(), x0 = k.x.front(), y0 = k.y.front();
  const Eigen::Vector2d ahead(std::cos(psi0), std::sin(psi0)), side(-std::sin(psi0), std::cos(psi0));
  nlohmann::json j;
  const double sign = k.psi.back() >= psi0 ? 1.0 : -1.0;
  bool at90 = false, at180 = false;
  for (std::size_t i = 0; i < k.t.size(); ++i) {
    const Eigen::Vector2d d(k.x[i] - x0, k.y[i] - y0);
    const double change = sign * (k.psi[i] - psi0);
    if (!at90 && change >= base::kPi / 2) {
      at90 = true;
      j["advance_m"] = d.dot(ahead);
      j["transfer_m"] = std::abs(d.dot(side));
      j["time_to_90_deg_s"] = k.t[i] - k.t.front();
    }
    if (!at180 && change >= base::kPi) {
      at180 = true;
      j["tactical_diameter_m"] = std::abs(d.dot(side));
      j["time_to_180_deg_s"] = k.t[i] - k.t.front();
    }
  }
  // Steady turn: the last third of the record.
  double speed = 0, rate = 0;
  std::size_t n = 0;
  for (std::size_t i = 2 * k.t.size() / 3; i < k.t.size(); ++i, ++n) {
    speed += std::hypot(k.u[i], k.v[i]);
    rate += std::abs(k.r[i]);
  }
  speed /= static_cast<double>(n);
  rate /= static_cast<double>(n);
  j["steady_speed_m_s"] = speed;
  j["approach_speed_m_s"] = std::hypot(k.u.front(), k.v.front());
  j["steady_rate_deg_s"] = rate / kDegToRad;
  j["steady_turning_diameter_m"] = rate > 0 ? 2 * speed / rate : 0.0;
  return j;
}

}  // namespace

std::vector<ManoeuvreTest> RunManoeuvre(const scenario::Scenario& scenario, const std::string& type, const ManoeuvreOptions& o) {
  std::vector<double> angles = o.angles_deg;
  if (angles.empty()) angles = type == "zigzag" ? std::vector<double>{10, 20} : type == "turn" ? std::vector<double>{35} : std::vector<double>{10};
  std::vector<ManoeuvreTest> tests;
  for (double z : angles) {
    ManoeuvreTest test;
    const std::string kind = type == "zigzag" ? "zigzag" : "step";
    const scenario::Scenario s = ManoeuvreScenario(scenario, kind, z, z, o);
    test.run = record::Run(sim::Compile(s));
    if (o.progress) o.progress(tests.size() + 1, angles.size());
    const Track k = ReadTrack(test.run.log, o.approach_s);
    std::ostringstream name;
    name << z;
    if (type == "zigzag") {
      test.name = name.str() + "/" + name.str() + " zig-zag";
      test.figures = ZigzagFigures(k, z * kDegToRad);
    } else if (type == "turn") {
      test.name = "turning circle " + name.str();
      test.figures = TurnFigures(k);
    } else {
      test.name = "step " + name.str();
      test.figures = TurnFigures(k);
    }
    test.figures["approach_s"] = o.approach_s;
    test.figures["delta_rudder_deg"] = z;
    test.figures["yaw_moment_Nm"] = std::abs(k.yaw_cmd.back());
    test.figures["status"] = test.run.summary["status"];
    test.nomoto = controllers::IdentifyNomoto(k.t, k.r, k.yaw_cmd);
    tests.push_back(std::move(test));
  }
  return tests;
}

nlohmann::json ManoeuvreJson(const std::vector<ManoeuvreTest>& tests) {
  nlohmann::json j = {{"tests", nlohmann::json::array()}};
  for (const ManoeuvreTest& t : tests) {
    j["tests"].push_back({{"name", t.name}, {"figures", t.figures}, {"nomoto", NomotoJson(t.nomoto)}});
  }
  if (!tests.empty()) j["nomoto"] = NomotoJson(tests.front().nomoto);
  return j;
}

}  // namespace vesselsim::experiments
