// Parallel-axis sums and thin shells against closed forms.
#include <gtest/gtest.h>

#include <numbers>

#include "vesselsim/hydro/hull_shapes.hpp"
#include "vesselsim/hydro/mass_properties.hpp"

namespace vesselsim::hydro {
namespace {

TEST(MassProperties, TwoPointMassesGiveTheParallelAxisInertia) {
  const MassProperties p = Combine({PointMass(2.0, Vec3(0, 1, 0)), PointMass(2.0, Vec3(0, -1, 0))});
  EXPECT_DOUBLE_EQ(p.mass, 4.0);
  EXPECT_NEAR(p.cg.norm(), 0.0, 1e-15);
  EXPECT_NEAR(p.inertia_cg(0, 0), 4.0, 1e-12);  // sum m y^2
  EXPECT_NEAR(p.inertia_cg(2, 2), 4.0, 1e-12);
  EXPECT_NEAR(p.inertia_cg(1, 1), 0.0, 1e-12);
}

TEST(MassProperties, ThinCylindricalShellMatchesItsClosedForm) {
  // Open thin tube of radius r, length L, areal density s: m = 2 pi r L s, I_axis = m r^2,
  // I_transverse = m (r^2 / 2 + L^2 / 12). The end caps add 2 pi r^2 s; compare with them removed
  // by subtracting two thin discs (I_axis = m r^2 / 2, I_transverse = m r^2 / 4 + m d^2).
  const double r = 0.05, L = 1.0, rho = 1400, t = 0.003, s = rho * t;
  const TriangleMesh pipe = MakeCylinder(Vec3(-L / 2, 0, 0), Vec3(L / 2, 0, 0), r, 256, 4);
  const MassProperties shell = ThinShell(pipe, rho, t);
  const double m_tube = 2 * std::numbers::pi * r * L * s, m_disc = std::numbers::pi * r * r * s;
  // The equal-area facets (hull_shapes.hpp) make the perimeter 2.5e-5 longer than the circle's at 256.
  EXPECT_NEAR(shell.mass, m_tube + 2 * m_disc, 1e-4 * shell.mass);
  const double i_axis = m_tube * r * r + 2 * m_disc * r * r / 2;
  const double i_trans = m_tube * (r * r / 2 + L * L / 12) + 2 * (m_disc * r * r / 4 + m_disc * L * L / 4);
  EXPECT_NEAR(shell.inertia_cg(0, 0), i_axis, 1e-3 * i_axis);
  EXPECT_NEAR(shell.inertia_cg(1, 1), i_trans, 1e-3 * i_trans);
}

}  // namespace
}  // namespace vesselsim::hydro
