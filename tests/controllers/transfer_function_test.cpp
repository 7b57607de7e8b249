// LTI analysis against textbook answers, and the paper's Nomoto heading loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vesselsim/controllers/heading_pid.hpp"
#include "vesselsim/controllers/transfer_function.hpp"

namespace vesselsim::controllers {
namespace {

TEST(TransferFunction, RootsOfKnownPolynomials) {
  const auto r = Roots({1, 3, 2});  // (s + 1)(s + 2)
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].real(), -1, 1e-12);
  EXPECT_NEAR(r[1].real(), -2, 1e-12);
  const auto c = Roots({1, 2, 5});  // -1 +- 2i
  EXPECT_NEAR(std::abs(c[0] - Complex(-1, 2)), 0, 1e-12);
}

TEST(TransferFunction, RootsRefuseWhatDoublesCannotHoldAndTheBackwardErrorShowsLostRoots) {
  // Well-scaled roots are placed to round-off: backward error near machine epsilon.
  EXPECT_LT(RootBackwardError({1, 3, 2}, Roots({1, 3, 2})), 1e-14);
  EXPECT_LT(RootBackwardError({2, 1.25, 1.5, 0}, Roots({2, 1.25, 1.5, 0})), 1e-14);  // a root at exactly 0
  // (s + 1)(s + 1e-200 ...) written with a leading 1e-300: the ratios overflow, so no roots at all
  // (once the eigen solver read NaN here and returned uninitialised values).
  EXPECT_THROW(Roots({1e-300, 1e10, 1}), std::domain_error);
  EXPECT_THROW(Roots({1, std::nan(""), 1}), std::domain_error);
  // s^2 + 1e200 s + 1 has a root near -1e-200 that the companion matrix rounds to 0: |p(0)| = 1 against
  // a scale of 1, a backward error of 1, which AnalyseHeadingLoop's callers refuse.
  EXPECT_GT(RootBackwardError({1, 1e200, 1}, Roots({1, 1e200, 1})), 0.5);
}

TEST(TransferFunction, PapersNomotoModelIsOpenLoopUnstable) {
  // REFERENCES.md: poles at +0.961 and -3.427 rad/s.
  const TransferFunction g = PaperNomotoModel();
  const auto p = g.Poles();
  EXPECT_NEAR(p[0].real(), 0.961, 1e-3);
  EXPECT_NEAR(p[1].real(), -3.427, 1e-3);
  EXPECT_FALSE(g.Stable());
}

TEST(TransferFunction, SecondOrderStepMetricsMatchTheClosedForms) {
  // wn^2 / (s^2 + 2 zeta wn s + wn^2): overshoot exp(-zeta pi / sqrt(1 - zeta^2)) = 16.30 % at 0.5;
  // 10-90 % rise time 1.64 / wn at zeta 0.5 (Ogata, Modern Control Engineering, fig. 5-8 tabulation).
  const double wn = 2.0, zeta = 0.5;
  std::vector<double> t, y;
  StepResponse({{wn * wn}, {1, 2 * zeta * wn, wn * wn}}, 20, 1e-3, t, y);
  const StepMetrics m = Metrics(t, y);
  EXPECT_NEAR(m.overshoot_pct, 100 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta)), 0.01);
  EXPECT_NEAR(m.rise_time_s, 1.64 / wn, 0.01);
  EXPECT_NEAR(m.final_value, 1.0, 1e-6);
  EXPECT_TRUE(m.settled);
  // The 2 % settling time is close to the envelope estimate 4 / (zeta wn) (exactly 4.04 s here).
  EXPECT_NEAR(m.settling_time_s, 4 / (zeta * wn), 0.05 * 4 / (zeta * wn));
}

TEST(TransferFunction, MarginsOfTextbookLoops) {
  // 1 / (s (s + 1)): |L| = 1 at w = 0.786, phase margin 51.83 deg, no phase crossover.
  const Margins a = StabilityMargins({{1}, {1, 1, 0}});
  ASSERT_TRUE(a.phase_margin_deg.has_value());
  EXPECT_NEAR(*a.gain_crossover_rad_s, std::sqrt((std::sqrt(5.0) - 1) / 2), 1e-6);
  EXPECT_NEAR(*a.phase_margin_deg, 51.827, 1e-3);
  EXPECT_FALSE(a.gain_margin_db.has_value());
  // 1 / (s (s + 1)(s + 2)): phase -180 deg at w = sqrt(2), gain margin 20 log10(6) = 15.56 dB.
  const Margins b = StabilityMargins({{1}, {1, 3, 2, 0}});
  ASSERT_TRUE(b.gain_margin_db.has_value());
  EXPECT_NEAR(*b.phase_crossover_rad_s, std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(*b.gain_margin_db, 20 * std::log10(6.0), 1e-2);
}

TEST(HeadingPid, ClosedLoopPolesAreTheRootsOfTheCharacteristicPolynomial) {
  // Independently: s^2 den(s) + (Kd s^2 + Kp s + Ki) num(s) = 0.
  const TransferFunction g = PaperNomotoModel();
  const PidGains k{1.2, 0.15, 0.6};
  const auto poles = UnityFeedback(HeadingOpenLoop(g, k)).Poles();
  const Polynomial characteristic = Add(Multiply({1, 0, 0}, g.den), Multiply({k.kd, k.kp, k.ki}, g.num));
  const auto roots = Roots(characteristic);
  ASSERT_EQ(poles.size(), roots.size());
  for (std::size_t i = 0; i < poles.size(); ++i) EXPECT_NEAR(std::abs(poles[i] - roots[i]), 0.0, 1e-9);
}

TEST(HeadingPid, DesignedGainsStabiliseThePapersModel) {
  const TransferFunction g = PaperNomotoModel();
  const FirstOrderNomoto n = EquivalentFirstOrder(g);
  EXPECT_NEAR(n.K, -5.799, 1e-12);
  EXPECT_NEAR(n.T, -0.7488 - 1.9103 / 5.799, 1e-12);
  const PidGains k = DesignHeadingPid(g, 2.0, 0.8);
  const TransferFunction closed = UnityFeedback(HeadingOpenLoop(g, k));
  EXPECT_TRUE(closed.Stable()) << k.kp << " " << k.ki << " " << k.kd;
}

}  // namespace
}  // namespace vesselsim::controllers
