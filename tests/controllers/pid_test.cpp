// The firmware PID: its terms by hand, and anti-windup under saturation.
#include <gtest/gtest.h>

#include <cmath>

#include "vesselsim/controllers/pid.hpp"

namespace vesselsim::controllers {
namespace {

TEST(Pid, TermsByHand) {
  Pid pid({2.0, 0.5, 0.3, 0.0, 1e9});
  // u = Kp e + Ki (e dt) - Kd rate = 2 * 0.1 + 0.5 * 0.01 - 0.3 * 0.2
  EXPECT_NEAR(pid.Update(0.1, 0.2, 0.1), 0.2 + 0.005 - 0.06, 1e-12);
  EXPECT_NEAR(pid.integral(), 0.01, 1e-12);
}

TEST(Pid, DerivativeFilterIsAFirstOrderLag) {
  // A rate step through the filter reaches 1 - e^-1 of its value after one time constant.
  Pid pid({0.0, 0.0, 1.0, 0.5, 1e9});
  pid.Update(0.0, 0.0, 0.01);  // primes the filter at zero
  double u = 0;
  for (int k = 0; k < 50; ++k) u = pid.Update(0.0, 1.0, 0.01);
  EXPECT_NEAR(-u, 1 - std::exp(-1.0), 1e-9);
}

TEST(Pid, AntiWindupBoundsTheIntegratorUnderSaturation) {
  // A large error held for a long time against a saturated output: without anti-windup the
  // integral would reach e * t = 100; it must stay where Ki I alone is within the limit, and the
  // output must leave saturation as soon as the error changes sign (no windup overshoot).
  const PidConfig config{1.0, 0.5, 0.0, 0.0, 2.0};
  Pid pid(config);
  for (int k = 0; k < 1000; ++k) EXPECT_LE(std::abs(pid.Update(10.0, 0.0, 0.1)), 2.0);
  EXPECT_TRUE(pid.saturated());
  EXPECT_LE(std::abs(pid.integral()) * config.ki, config.output_limit + 1e-12);
  // Conditional integration: while saturated with the error pushing further, I did not grow at all
  // beyond the first step that hit the limit.
  EXPECT_LT(pid.integral(), 1.0 + 1e-12);
  EXPECT_LT(pid.Update(-1.0, 0.0, 0.1), 0.0);
}

}  // namespace
}  // namespace vesselsim::controllers
