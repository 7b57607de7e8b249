#pragma once
// The heading loop's response to a step of the set point, with the PID's derivative where the
// controller takes it. With the yaw-rate plant P(s) = r/delta and the heading psi = P(s) / s:
//   derivative on the error (textbook):  u = (Kp + Ki/s + Kd s) e,
//     psi/psi_ref = (Kd s^2 + Kp s + Ki) P / (s^2 + (Kd s^2 + Kp s + Ki) P)  (in s^2 den(P) form);
//   derivative on the measurement (the firmware, pid.hpp: u = Kp e + Ki int e - Kd r):
//     psi/psi_ref = (Kp s + Ki) P / (s^2 + (Kd s^2 + Kp s + Ki) P).
// The poles, and so stability and the loop's margins, are the same; the second has no Kd zero, so no
// derivative kick on a set-point step and a different overshoot (the paper's model with gains
// 2 / 0.2 / 0.8: 34.9 % on the error, 16.3 % on the measurement).
#include "vesselsim/controllers/heading_pid.hpp"
#include "vesselsim/controllers/transfer_function.hpp"

namespace vesselsim::controllers {

enum class DerivativeOn { kMeasurement, kError };
const char* ToString(DerivativeOn d);  // measurement, error

// psi / psi_ref of the closed loop.
TransferFunction HeadingClosedLoop(const TransferFunction& yaw_rate_plant, const PidGains& g, DerivativeOn derivative);

}  // namespace vesselsim::controllers
