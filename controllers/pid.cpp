#include "vesselsim/controllers/pid.hpp"

#include <algorithm>
#include <cmath>

namespace vesselsim::controllers {

double Pid::Update(double error, double measured_rate, double dt) {
  const PidConfig& c = config_;
  if (!primed_ || c.derivative_filter_s <= 0) {
    rate_filtered_ = measured_rate;
    primed_ = true;
  } else {
    rate_filtered_ += (1 - std::exp(-dt / c.derivative_filter_s)) * (measured_rate - rate_filtered_);
  }
  const double without_integral = c.kp * error - c.kd * rate_filtered_;
  const double unclamped = without_integral + c.ki * (integral_ + error * dt);
  const bool pushing_out = (unclamped > c.output_limit && error > 0) || (unclamped < -c.output_limit && error < 0);
  if (!pushing_out) integral_ += error * dt;
  if (c.ki > 0) {
    const double bound = c.output_limit / c.ki;
    integral_ = std::clamp(integral_, -bound, bound);
  }
  const double u = without_integral + c.ki * integral_;
  saturated_ = std::abs(u) > c.output_limit;
  return std::clamp(u, -c.output_limit, c.output_limit);
}

}  // namespace vesselsim::controllers
