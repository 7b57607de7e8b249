// Strip-theory added mass and cross-flow drag against closed forms.
#include <gtest/gtest.h>

#include <numbers>

#include "vesselsim/hydro/added_mass.hpp"
#include "vesselsim/hydro/damping.hpp"

namespace vesselsim::hydro {
namespace {

constexpr double kRho = 1000.0, kPi = std::numbers::pi;

TEST(AddedMass, LambsSpheroidCoefficientMatchesHisTable) {
  // Lamb (1932), section 373, table: a/b = 1 -> 0.500, 2 -> 0.210, 5 -> 0.059, 10 -> 0.021.
  EXPECT_NEAR(ProlateSpheroidAxialCoefficient(1.0001, 1.0), 0.500, 1e-3);
  EXPECT_NEAR(ProlateSpheroidAxialCoefficient(2.0, 1.0), 0.210, 1e-3);
  EXPECT_NEAR(ProlateSpheroidAxialCoefficient(5.0, 1.0), 0.059, 1e-3);
  EXPECT_NEAR(ProlateSpheroidAxialCoefficient(10.0, 1.0), 0.021, 1e-3);
}

TEST(AddedMass, OffsetHorizontalCylinderByStripTheory) {
  // A cylinder along x at (y0, z0): a = rho pi r^2 per metre in sway and heave (Ca = 1, DNV-RP-H103),
  // A22 = A33 = a L, A44 = a L (y0^2 + z0^2), A55 = A66 = a L^3 / 12, A24 = -a L z0, A34 = a L y0.
  const double r = 0.05, L = 1.0, y0 = 0.4, z0 = 0.2;
  const Mat6 A = StripTheoryAddedMass({{Vec3(-L / 2, y0, z0), Vec3(L / 2, y0, z0), r, false}}, kRho);
  const double a = kRho * kPi * r * r;
  EXPECT_NEAR(A(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(A(1, 1), a * L, 1e-12);
  EXPECT_NEAR(A(2, 2), a * L, 1e-12);
  EXPECT_NEAR(A(3, 3), a * L * (y0 * y0 + z0 * z0), 1e-12);
  EXPECT_NEAR(A(4, 4), a * L * L * L / 12, 1e-12);
  EXPECT_NEAR(A(5, 5), a * L * L * L / 12, 1e-12);
  EXPECT_NEAR(A(1, 3), -a * L * z0, 1e-12);
  EXPECT_NEAR(A(2, 3), a * L * y0, 1e-12);
  EXPECT_NEAR((A - A.transpose()).norm(), 0.0, 1e-12);
  // With the axial term: surge added mass k1 times the displaced spheroid.
  const Mat6 B = StripTheoryAddedMass({{Vec3(-L / 2, y0, z0), Vec3(L / 2, y0, z0), r, true}}, kRho);
  EXPECT_NEAR(B(0, 0), ProlateSpheroidAxialCoefficient(L, 2 * r) * kRho * 4.0 / 3.0 * kPi * (L / 2) * r * r, 1e-12);
}

TEST(AddedMass, CrossFlowDragOfACylinderInSwayAndYaw) {
  // Sway: 1/2 rho Cd D L; yaw: 1/2 rho Cd D int |x|^3 dx = 1/2 rho Cd D L^4 / 32.
  const double r = 0.05, L = 1.0;
  DragCoefficients cd;
  cd.axial_end = 0;
  cd.skin_friction = 0;
  const Vec6 D = CrossFlowQuadraticDamping({{Vec3(-L / 2, 0, 0), Vec3(L / 2, 0, 0), r, true}}, kRho, cd);
  EXPECT_NEAR(D[1], 0.5 * kRho * 1.0 * 2 * r * L, 1e-9);
  EXPECT_NEAR(D[5], 0.5 * kRho * 2 * r * L * L * L * L / 32, 1e-3 * D[5]);  // midpoint rule, 64 strips
  EXPECT_NEAR(D[0], 0.0, 1e-12);
}

TEST(Damping, OpposesMotionAndTakesEnergyOut) {
  Damping d;
  d.linear << 1, 2, 3, 4, 5, 6;
  d.quadratic << 6, 5, 4, 3, 2, 1;
  Vec6 nu;
  nu << 0.3, -0.2, 0.1, -0.5, 0.4, 0.05;
  const Wrench w = d.Force(nu);
  EXPECT_LT(w.AsVector().dot(nu), 0.0);
  for (int i = 0; i < 6; ++i) EXPECT_LT(w.AsVector()[i] * nu[i], 0.0) << i;
  EXPECT_NEAR(LinearDampingFromRatio(0.1, 100.0, 4.0), 2 * 0.1 * 20.0, 1e-12);
}

}  // namespace
}  // namespace vesselsim::hydro
