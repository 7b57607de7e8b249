#include "vesselsim/controllers/heading_loop.hpp"

namespace vesselsim::controllers {

const char* ToString(DerivativeOn d) { return d == DerivativeOn::kMeasurement ? "measurement" : "error"; }

TransferFunction HeadingClosedLoop(const TransferFunction& plant, const PidGains& g, DerivativeOn derivative) {
  const TransferFunction on_error = UnityFeedback(HeadingOpenLoop(plant, g));
  if (derivative == DerivativeOn::kError) return on_error;
  // The same denominator, s^2 den(P) + (Kd s^2 + Kp s + Ki) num(P); the set point enters through Kp, Ki only.
  return {Multiply({g.kp, g.ki}, plant.num), on_error.den};
}

}  // namespace vesselsim::controllers
