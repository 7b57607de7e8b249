#include "vesselsim/hydro/thruster.hpp"

#include <algorithm>
#include <cmath>

namespace vesselsim::hydro {

ThrusterSpec Btd150Spec() {
  ThrusterSpec s;
  s.diameter = 0.0635;
  s.kt_forward = 0.30;
  s.kt_reverse = 0.225;
  s.kq = 0.045;
  const double rated = 2.2 * 9.80665;  // [N]
  s.max_rps = std::sqrt(rated / (s.kt_forward * 1000 * std::pow(s.diameter, 4)));
  s.time_constant = 0.1;
  return s;
}

ThrusterSpec T200Spec() {
  ThrusterSpec s;
  constexpr double kgf = 9.80665;
  s.diameter = 0.076;
  s.table_pwm = {1100, 1200, 1300, 1400, 1472, 1528, 1600, 1700, 1800, 1900};
  s.table_thrust = {-4.07 * kgf, -2.71 * kgf, -1.44 * kgf, -0.48 * kgf, 0, 0, 0.60 * kgf, 1.82 * kgf, 3.42 * kgf, 5.25 * kgf};
  return s;
}

Thruster::Thruster(ThrusterSpec spec) : spec_(std::move(spec)) { spec_.direction_B.normalize(); }

double Thruster::Command(double pwm_us) const {
  const ThrusterSpec& s = spec_;
  const double pwm = std::clamp(pwm_us, s.pwm_min, s.pwm_max);
  if (pwm >= s.deadband_low && pwm <= s.deadband_high) return 0.0;
  // Linear from the edge of the dead band to full command at the end of the range.
  if (pwm > s.deadband_high) return (pwm - s.deadband_high) / (s.pwm_max - s.deadband_high);
  return -(s.deadband_low - pwm) / (s.deadband_low - s.pwm_min);
}

double Thruster::ThrustAt(double n, double rho) const {
  const double kt = n >= 0 ? spec_.kt_forward : spec_.kt_reverse;
  const double d2 = spec_.diameter * spec_.diameter;  // products, not pow: every thruster, every step
  return kt * rho * n * std::abs(n) * d2 * d2;
}

double Thruster::TorqueAt(double n, double rho) const {
  const double d2 = spec_.diameter * spec_.diameter;
  return spec_.kq * rho * n * std::abs(n) * d2 * d2 * spec_.diameter;
}

double Thruster::TargetThrust(double pwm_us, double rho) const {
  const ThrusterSpec& s = spec_;
  if (!s.table_pwm.empty()) {
    const double pwm = std::clamp(pwm_us, s.pwm_min, s.pwm_max);
    if (pwm >= s.deadband_low && pwm <= s.deadband_high) return 0.0;
    const auto& x = s.table_pwm;
    if (pwm <= x.front()) return s.table_thrust.front();
    if (pwm >= x.back()) return s.table_thrust.back();
    const auto it = std::upper_bound(x.begin(), x.end(), pwm);
    const std::size_t i = static_cast<std::size_t>(it - x.begin());
    const double u = (pwm - x[i - 1]) / (x[i] - x[i - 1]);
    return (1 - u) * s.table_thrust[i - 1] + u * s.table_thrust[i];
  }
  return ThrustAt(Command(pwm_us) * s.max_rps, rho);
}

double Thruster::Respond(double thrust, double pwm_us, double rho, double dt) const {
  const double target = TargetThrust(pwm_us, rho);
  if (spec_.time_constant <= 0) return target;
  return thrust + (1 - std::exp(-dt / spec_.time_constant)) * (target - thrust);
}

Wrench Thruster::Load(double thrust) const {
  Wrench w;
  w.force_B = thrust * spec_.direction_B;
  w.torque_B = spec_.position_B.cross(w.force_B);
  return w;
}

Wrench Thruster::Reaction(double thrust, int spin) const {
  const double kt = thrust >= 0 ? spec_.kt_forward : spec_.kt_reverse;
  const double q = spec_.kq * spec_.diameter / kt * thrust;
  Wrench w;
  w.torque_B = -spin * q * spec_.direction_B;
  return w;
}

}  // namespace vesselsim::hydro
