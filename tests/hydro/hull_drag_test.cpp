// Drag models and wind: dissipation, closed forms, the gust spectrum.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vesselsim/hydro/hull_drag.hpp"
#include "vesselsim/hydro/hull_shapes.hpp"
#include "vesselsim/hydro/wind.hpp"

namespace vesselsim::hydro {
namespace {

TEST(HullDrag, PanelDragOpposesTheRelativeVelocityAndDissipates) {
  // Facet rows at z = -0.2, 0, 0.2, 0.4: the waterline z = 0 falls on a row edge, so wetting the
  // panels by their centroids is exact here.
  const TriangleMesh box = MakeBox(Vec3(0, 0, 0.1), Vec3(2, 1, 0.6), 3);
  const PanelDrag drag(box, 1.0, 0.004);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 0.5);
  for (int i = 0; i < 50; ++i) {
    Vec6 nu;
    for (int k = 0; k < 6; ++k) nu[k] = n(rng);
    const Wrench w = drag.Force(Pose{}, nu, 1000, 0.0);
    EXPECT_LE(w.AsVector().dot(nu), 1e-12) << i;  // power into the body is never positive
  }
  // Pure surge of the box (wet below z = 0: 2 x 1 x 0.4 m): the bow face's pressure drag
  // 1/2 rho Cd A u^2 with A = 1 x 0.4, plus friction on the wet sides and bottom (2 x 0.4 x 2 + 2 x 1).
  Vec6 surge = Vec6::Zero();
  surge[0] = 1.0;
  const double fx = drag.Force(Pose{}, surge, 1000, 0.0).force_B.x();
  EXPECT_NEAR(fx, -0.5 * 1000 * (1.0 * 0.4 + 0.004 * (1.6 + 2.0)), 1e-6);
}

TEST(HullDrag, PaperModelFollowsItsEquations) {
  // eq. 12: X = -Cf rho A_h u|u|; eq. 13 for pure sway: Y = -1/2 Cd T rho L v|v|; pure yaw:
  // N = -1/2 Cd T rho r|r| int x^3 sign... = -1/2 Cd T rho r|r| L^4 / 32 for a hull from -L/2 to L/2.
  const PaperDrag d{0.005, 2.0, 1.0, 0.1, -0.5, 0.5};
  Vec6 nu = Vec6::Zero();
  nu[0] = -0.8;
  EXPECT_NEAR(d.Force(nu, 1000).force_B.x(), 0.005 * 1000 * 2.0 * 0.64, 1e-12);
  nu.setZero();
  nu[1] = 0.5;
  EXPECT_NEAR(d.Force(nu, 1000).force_B.y(), -0.5 * 1.0 * 0.1 * 1000 * 1.0 * 0.25, 1e-9);
  nu.setZero();
  nu[5] = 0.4;
  EXPECT_NEAR(d.Force(nu, 1000).torque_B.z(), -0.5 * 1.0 * 0.1 * 1000 * 0.16 / 32, 0.005 * 0.25);  // midpoint rule
  for (int k : {0, 1, 5}) {
    Vec6 v = Vec6::Zero();
    v[k] = 0.7;
    EXPECT_LT(d.Force(v, 1000).AsVector().dot(v), 0.0);
  }
}

TEST(Wind, DryAreaAndLoadOfABox) {
  // A 2 x 1 x 0.6 m box floating with 0.35 m out of the water: frontal 1 x 0.35, lateral 2 x 0.35,
  // centre of the lateral area 0.175 m above the waterline; beam wind of 10 m/s.
  const TriangleMesh box = MakeBox(Vec3(0, 0, -0.05), Vec3(2, 1, 0.6), 4);  // from z = -0.35 to 0.25
  const DryProfile dry = DryArea(box, Pose{});
  EXPECT_NEAR(dry.frontal_area, 1.0 * 0.35, 1e-12);
  EXPECT_NEAR(dry.lateral_area, 2.0 * 0.35, 1e-12);
  EXPECT_NEAR(dry.centre_B.z(), -0.175, 1e-12);
  const Wrench w = WindLoad(dry, Vec3(0, 10, 0), 1.225, 1.0);
  EXPECT_NEAR(w.force_B.y(), 0.5 * 1.225 * 0.7 * 100, 1e-9);
  // r x F with r = (0, 0, -0.175), F = (0, F_y, 0): a beam wind above the CG heels the boat to leeward.
  EXPECT_NEAR(w.torque_B.x(), 0.175 * w.force_B.y(), 1e-9);
}

TEST(Wind, GustsCarryTheHarrisSpectrumsVariance) {
  // The drawn components' variance sum a^2 / 2 against the integral of S(f) over 1e-3 to 1 Hz.
  const Wind wind(8.0, 0.0, true, 256, 7);
  double integral = 0;
  const double lo = std::log(1e-3), hi = std::log(1.0);
  for (int i = 0; i < 20000; ++i) {
    const double f0 = std::exp(lo + (hi - lo) * i / 20000), f1 = std::exp(lo + (hi - lo) * (i + 1) / 20000);
    integral += HarrisSpectrum(0.5 * (f0 + f1), 8.0) * (f1 - f0);
  }
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = wind.Velocity(i * 0.5).norm() * (wind.Velocity(i * 0.5).x() < 0 ? 1 : -1);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 8.0, 0.05 * 8.0);
  EXPECT_NEAR(var, integral, 0.15 * integral);  // a 14-hour record of gusts down to 1e-3 Hz
  // Blowing from the north, the air moves south: negative x.
  EXPECT_LT(Wind(8.0, 0.0, false, 0, 1).Velocity(0.0).x(), 0.0);
}

}  // namespace
}  // namespace vesselsim::hydro
