#include "vesselsim/controllers/heading_loop.hpp"

#include <gtest/gtest.h>

namespace vesselsim::controllers {
namespace {

StepMetrics StepOf(const TransferFunction& closed) {
  std::vector<double> t, y;
  StepResponse(closed, 60, 0.001, t, y);
  return Metrics(t, y);
}

// The paper's yaw-rate model r/delta = (1.9103 s + 5.799) / (0.3037 s^2 + 0.7488 s - 1) with gains
// Kp 2, Ki 0.2, Kd 0.8: the textbook loop (derivative on the error) overshoots 34.9 %, the firmware's
// (derivative on the measured rate) 16.3 % (issue #14; both checked by an independent RK4 integration
// of the closed loops' state-space forms, to 0.1 %).
TEST(HeadingLoop, DerivativeOnTheMeasurementOvershootsLessOnThePapersModel) {
  const PidGains g{2.0, 0.2, 0.8};
  const TransferFunction on_error = HeadingClosedLoop(PaperNomotoModel(), g, DerivativeOn::kError);
  const TransferFunction on_measurement = HeadingClosedLoop(PaperNomotoModel(), g, DerivativeOn::kMeasurement);
  EXPECT_NEAR(StepOf(on_error).overshoot_pct, 34.9, 0.1);
  EXPECT_NEAR(StepOf(on_measurement).overshoot_pct, 16.3, 0.1);
  // Same poles: the loop, its stability and margins do not depend on where the derivative is taken.
  const auto pe = on_error.Poles(), pm = on_measurement.Poles();
  ASSERT_EQ(pe.size(), pm.size());
  for (std::size_t i = 0; i < pe.size(); ++i) EXPECT_LT(std::abs(pe[i] - pm[i]), 1e-9);
  // The error form is the unity feedback of the open loop.
  const TransferFunction unity = UnityFeedback(HeadingOpenLoop(PaperNomotoModel(), g));
  EXPECT_EQ(on_error.num, unity.num);
  EXPECT_STREQ(ToString(DerivativeOn::kMeasurement), "measurement");
}

}  // namespace
}  // namespace vesselsim::controllers
