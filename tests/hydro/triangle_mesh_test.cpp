// Closed meshes of the primitive shapes and their integrals against closed forms.
#include <gtest/gtest.h>

#include <numbers>

#include "vesselsim/hydro/hull_shapes.hpp"
#include "vesselsim/hydro/mass_properties.hpp"

namespace vesselsim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(TriangleMesh, BoxIsClosedWithExactVolumeAndCentroid) {
  const TriangleMesh box = MakeBox(Vec3(0.1, -0.2, 0.3), Vec3(2.0, 1.0, 0.5), 3);
  EXPECT_TRUE(CheckClosure(box).closed());
  const VolumeIntegrals v = IntegrateVolume(box);
  EXPECT_NEAR(v.volume, 1.0, 1e-12);
  EXPECT_NEAR((v.first / v.volume - Vec3(0.1, -0.2, 0.3)).norm(), 0.0, 1e-12);
}

TEST(TriangleMesh, CylinderIsClosedWithTheTrueCylindersVolume) {
  // Equal-area facets: the faceted volume equals pi r^2 L to round-off, whatever the facet count.
  for (int around : {8, 24, 32}) {
    const TriangleMesh c = MakeCylinder(Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0), 0.05, around, 10);
    EXPECT_TRUE(CheckClosure(c).closed()) << around;
    EXPECT_NEAR(IntegrateVolume(c).volume, kPi * 0.05 * 0.05 * 1.0, 1e-14) << around;
  }
}

TEST(TriangleMesh, SubdividingKeepsTheSurfaceAndQuartersEveryFacet) {
  // Each facet split in its own plane: closed still, and the same surface, so its area and volume
  // integrals are the same to round-off.
  const TriangleMesh c = MakeCylinder(Vec3(-0.5, 0.1, 0.2), Vec3(0.5, 0.1, 0.2), 0.05, 16, 4);
  const TriangleMesh twice = Subdivided(c, 2);
  EXPECT_TRUE(CheckClosure(twice).closed());
  EXPECT_EQ(twice.TriangleCount(), 16 * c.TriangleCount());
  // Every edge shared by two facets gains one midpoint: V + E vertices after one pass (E = 3 T / 2).
  EXPECT_EQ(Subdivided(c, 1).vertices.size(), c.vertices.size() + 3 * c.TriangleCount() / 2);
  const VolumeIntegrals v = IntegrateVolume(c), v2 = IntegrateVolume(twice);
  EXPECT_NEAR(v2.volume, v.volume, 1e-15);
  EXPECT_LT((v2.first - v.first).norm(), 1e-15);
  EXPECT_LT((v2.second - v.second).norm(), 1e-15);
  const SurfaceIntegrals s = IntegrateSurface(c), s2 = IntegrateSurface(twice);
  EXPECT_NEAR(s2.area, s.area, 1e-14);
  EXPECT_LT((s2.second - s.second).norm(), 1e-15);
  EXPECT_EQ(Subdivided(c, 0).TriangleCount(), c.TriangleCount());
}

TEST(TriangleMesh, OutwardWindingGivesPositiveVolumeAndReversedWindingIsNotClosed) {
  TriangleMesh box = MakeBox(Vec3::Zero(), Vec3::Ones(), 1);
  EXPECT_GT(IntegrateVolume(box).volume, 0);
  std::swap(box.triangles[0][1], box.triangles[0][2]);  // one face flipped
  EXPECT_FALSE(CheckClosure(box).closed());
  box.triangles.pop_back();
  EXPECT_GT(CheckClosure(box).boundary_edges, 0u);
}

TEST(TriangleMesh, SolidBoxInertiaFromTheMeshMatchesTheFormula) {
  // I_xx = m (b^2 + c^2) / 12 for a uniform box (any dynamics text).
  const Vec3 size(2.0, 1.0, 0.5);
  const MassProperties p = SolidMesh(MakeBox(Vec3(1, 2, 3), size, 2), 100.0);
  const MassProperties q = SolidBox(100.0, Vec3(1, 2, 3), size);
  EXPECT_NEAR(p.mass, 100.0, 1e-10);
  EXPECT_NEAR((p.cg - q.cg).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.inertia_cg - q.inertia_cg).norm(), 0.0, 1e-10);
  EXPECT_NEAR(q.inertia_cg(0, 0), 100.0 * (1.0 + 0.25) / 12.0, 1e-12);
}

TEST(TriangleMesh, EulerAnglesRoundTrip) {
  const Vec3 e(0.3, -0.4, 2.5);
  const Vec3 back = EulerFromRotation(RotationFromEuler(e.x(), e.y(), e.z()));
  EXPECT_NEAR((back - e).norm(), 0.0, 1e-12);
  // Positive pitch lifts the bow: body x gets a negative (upward) NED z component.
  EXPECT_LT((RotationFromEuler(0, 0.1, 0) * Vec3::UnitX()).z(), 0.0);
}

}  // namespace
}  // namespace vesselsim::hydro

namespace vesselsim::hydro {
namespace {

TEST(TriangleMesh, WigleyHullIsClosedWithItsClosedFormVolume) {
  // Below the waterline V = int int 2 (B/2)(1 - u^2)(1 - s^2) = (4/9) L B T; above it a wall-sided
  // prism of waterplane (2/3) L B up to the deck.
  const double L = 1.2, B = 0.3, T = 0.15, D = 0.35;
  const TriangleMesh hull = MakeWigleyHull(L, B, T, D, 0.25, 60, 40);
  EXPECT_TRUE(CheckClosure(hull).closed());
  const double expected = 4.0 / 9.0 * L * B * T + 2.0 / 3.0 * L * B * (D - T);
  EXPECT_NEAR(IntegrateVolume(hull).volume, expected, 0.01 * expected);  // facets: second order in 1/n
  EXPECT_NEAR(IntegrateVolume(hull).first.y() / IntegrateVolume(hull).volume, 0.25, 1e-9);
}

}  // namespace
}  // namespace vesselsim::hydro
