// Cutting triangles at the waterline: areas and the waterline segment.
#include <gtest/gtest.h>

#include "vesselsim/hydro/free_surface_clip.hpp"

namespace vesselsim::hydro {
namespace {

double Area(const WetTriangle& t) { return 0.5 * (t.r[1] - t.r[0]).cross(t.r[2] - t.r[0]).norm(); }

// A right triangle in the x-z plane, depth = z (z down): legs of 1 along x and z.
const std::array<Vec3, 3> kTri{Vec3(0, 0, -0.5), Vec3(1, 0, -0.5), Vec3(0, 0, 0.5)};

TEST(FreeSurfaceClip, DryAndWetTrianglesPassWhole) {
  std::array<WetTriangle, 2> out;
  EXPECT_EQ(ClipBelowSurface(kTri, {-1, -1, -1}, out), 0);
  EXPECT_EQ(ClipBelowSurface(kTri, {1, 2, 3}, out), 1);
  EXPECT_NEAR(Area(out[0]), 0.5, 1e-15);
}

TEST(FreeSurfaceClip, OneWetVertexLeavesTheCorner) {
  // Only the bottom vertex is wet; the wet corner is similar to the whole with ratio 1/2.
  std::array<WetTriangle, 2> out;
  WaterlineSegment seg;
  ASSERT_EQ(ClipBelowSurface(kTri, {-0.5, -0.5, 0.5}, out, &seg), 1);
  EXPECT_NEAR(Area(out[0]), 0.125, 1e-15);
  EXPECT_NEAR(seg.exit.z(), 0.0, 1e-15);
  EXPECT_NEAR(seg.enter.z(), 0.0, 1e-15);
  EXPECT_NEAR((seg.exit - seg.enter).norm(), 0.5, 1e-15);
}

TEST(FreeSurfaceClip, TwoWetVerticesLeaveAQuadrilateral) {
  std::array<WetTriangle, 2> out;
  ASSERT_EQ(ClipBelowSurface(kTri, {0.5, 0.5, -0.5}, out), 2);  // flipped depths: the top two are wet
  EXPECT_NEAR(Area(out[0]) + Area(out[1]), 0.5 - 0.125, 1e-15);
  for (const auto& t : out) {
    for (double d : t.depth) EXPECT_GE(d, 0.0);
    // Same winding as the input: the normal keeps its direction.
    const Vec3 n = (t.r[1] - t.r[0]).cross(t.r[2] - t.r[0]);
    EXPECT_GT(n.dot((kTri[1] - kTri[0]).cross(kTri[2] - kTri[0])), 0.0);
  }
}

}  // namespace
}  // namespace vesselsim::hydro
