// Thrusters against hand values: the propeller law, the T200 table, the dead band, the lag.
#include <gtest/gtest.h>

#include <cmath>

#include "vesselsim/hydro/thruster.hpp"

namespace vesselsim::hydro {
namespace {

constexpr double kRho = 1000.0, kKgf = 9.80665;

TEST(Thruster, PropellerLawByHand) {
  // T = K_T rho n^2 D^4: 0.1 * 1000 * 30^2 * 0.076^4 = 3.0025 N; reverse with K_T 0.08; Q with D^5.
  ThrusterSpec s;
  const Thruster t(s);
  EXPECT_NEAR(t.ThrustAt(30, kRho), 0.1 * 1000 * 900 * std::pow(0.076, 4), 1e-12);
  EXPECT_NEAR(t.ThrustAt(-30, kRho), -0.08 * 1000 * 900 * std::pow(0.076, 4), 1e-12);
  EXPECT_NEAR(t.TorqueAt(30, kRho), 0.015 * 1000 * 900 * std::pow(0.076, 5), 1e-12);
}

TEST(Thruster, CommandPathHasADeadBandAndSaturates) {
  const Thruster t(ThrusterSpec{});
  EXPECT_EQ(t.Command(1500), 0.0);
  EXPECT_EQ(t.Command(1527), 0.0);
  EXPECT_NEAR(t.Command(1900), 1.0, 1e-15);
  EXPECT_NEAR(t.Command(2500), 1.0, 1e-15);   // clamped to pwm_max
  EXPECT_NEAR(t.Command(1100), -1.0, 1e-15);
  EXPECT_NEAR(t.Command(1714), 0.5, 1e-12);   // half way from 1528 to 1900
  EXPECT_EQ(t.TargetThrust(1500, kRho), 0.0);
}

TEST(Thruster, MeasuredTableInterpolatesTheT200Data) {
  // REFERENCES.md: Blue Robotics T200 at 16 V, PWM us -> kgf.
  const Thruster t(T200Spec());
  EXPECT_NEAR(t.TargetThrust(1700, kRho), 1.82 * kKgf, 1e-12);
  EXPECT_NEAR(t.TargetThrust(1750, kRho), 0.5 * (1.82 + 3.42) * kKgf, 1e-12);
  EXPECT_NEAR(t.TargetThrust(1100, kRho), -4.07 * kKgf, 1e-12);
  EXPECT_EQ(t.TargetThrust(1510, kRho), 0.0);
  // Reverse is weaker than forward at the same distance from neutral.
  EXPECT_LT(std::abs(t.TargetThrust(1300, kRho)), std::abs(t.TargetThrust(1700, kRho)));
}

TEST(Thruster, Btd150PresetGivesItsRatedThrust) {
  // 2.2 kgf forward at full command (REFERENCES.md), reverse 75 % of it (assumed, see thruster.hpp).
  const Thruster t(Btd150Spec());
  EXPECT_NEAR(t.TargetThrust(1900, kRho), 2.2 * kKgf, 0.01);
  EXPECT_NEAR(t.TargetThrust(1100, kRho), -0.75 * 2.2 * kKgf, 0.01);
}

TEST(Thruster, FirstOrderResponseReaches63PercentAtItsTimeConstant) {
  ThrusterSpec s;
  s.time_constant = 0.1;
  const Thruster t(s);
  const double target = t.TargetThrust(1900, kRho);
  double thrust = 0;
  const double dt = 0.002;
  for (int i = 0; i < 50; ++i) thrust = t.Respond(thrust, 1900, kRho, dt);  // 0.1 s
  EXPECT_NEAR(thrust / target, 1 - std::exp(-1.0), 1e-12);
}

TEST(Thruster, LoadActsAtTheMountAndTurnsTheBoat) {
  ThrusterSpec s;
  s.position_B = Vec3(-0.45, 0.4, 0.2);  // starboard aft, below the CG
  const Wrench w = Thruster(s).Load(10.0);
  EXPECT_NEAR(w.force_B.x(), 10.0, 1e-12);
  EXPECT_NEAR(w.torque_B.z(), -0.4 * 10.0, 1e-12);  // starboard thrust forward yaws to port
  EXPECT_NEAR(w.torque_B.y(), 0.2 * 10.0, 1e-12);   // thrust below the CG pitches the bow up
}

}  // namespace
}  // namespace vesselsim::hydro
