// The `top` camera's chart (issue #11): the scale bar's length in pixels is the length it names at the
// camera's own metres per pixel, the north arrow points where north projects, the track and the
// waypoints are drawn where their points project.
#include <gtest/gtest.h>

#include <cmath>

#include "vesselsim/render/camera.hpp"
#include "vesselsim/render/chart_overlay.hpp"
#include "vesselsim/render/image.hpp"

namespace vesselsim::render {
namespace {

constexpr int kW = 640, kH = 360;

Image Water() {
  Image img;
  img.width = kW, img.height = kH;
  img.rgb.assign(static_cast<std::size_t>(kW * kH * 3), 0);
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) img.rgb[i] = 10, img.rgb[i + 1] = 60, img.rgb[i + 2] = 90;
  return img;
}

bool IsColour(const Image& img, const Eigen::Vector2d& px, const std::array<int, 3>& rgb, int tolerance = 60) {
  const std::uint8_t* p = img.At(static_cast<int>(px.x()), static_cast<int>(px.y()));
  return std::abs(p[0] - rgb[0]) + std::abs(p[1] - rgb[1]) + std::abs(p[2] - rgb[2]) < tolerance;
}

Camera TopCamera(double length) {
  hydro::Pose pose{hydro::Mat3::Identity(), hydro::Vec3(12, -7, 0)};
  return *PresetCamera("top", pose, length);
}

TEST(ChartOverlay, RoundLengthsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(RoundLength(7.3), 5.0);
  EXPECT_DOUBLE_EQ(RoundLength(1.99), 1.0);
  EXPECT_DOUBLE_EQ(RoundLength(0.34), 0.2);
  EXPECT_DOUBLE_EQ(RoundLength(20.0), 20.0);
  EXPECT_DOUBLE_EQ(RoundLength(999.0), 500.0);
}

TEST(ChartOverlay, MetresPerPixelIsThePerspectivesAtTheWater) {
  // Looking straight down from a height d above the water with a vertical field of view fov, the
  // picture's height spans 2 d tan(fov / 2) metres.
  const Camera c = TopCamera(1.5);
  const double d = -c.eye_N.z();
  const double expected = 2 * d * std::tan(0.5 * c.fov_deg * 3.14159265358979 / 180) / kH;
  EXPECT_NEAR(MetresPerPixel(c, kW, kH), expected, 1e-3 * expected);
}

TEST(ChartOverlay, TheScaleBarIsAsLongAsItSaysAtTheCamerasScale) {
  const Camera c = TopCamera(1.5);
  Image img = Water();
  const ScaleBar bar = DrawChart(img, c, {});
  const double m_per_px = MetresPerPixel(c, kW, kH);
  EXPECT_NEAR((bar.to_px - bar.from_px).norm() * m_per_px, bar.length_m, 1e-9);
  EXPECT_DOUBLE_EQ(bar.length_m, RoundLength(bar.length_m));
  EXPECT_LE(bar.length_m / m_per_px, 0.2 * kW + 1e-9);  // at most a fifth of the width ...
  EXPECT_GT(bar.length_m / m_per_px, 0.2 * kW / 2.5);   // ... and more than 2/5 of that (1, 2, 5 steps)
  // Drawn white from end to end, and not past its ends.
  for (double u : {0.02, 0.5, 0.98}) EXPECT_TRUE(IsColour(img, bar.from_px + u * (bar.to_px - bar.from_px), {255, 255, 255})) << u;
  EXPECT_FALSE(IsColour(img, bar.to_px + Eigen::Vector2d(6, 0), {255, 255, 255}));
  EXPECT_FALSE(IsColour(img, bar.from_px - Eigen::Vector2d(6, 0), {255, 255, 255}));
}

TEST(ChartOverlay, TrackWaypointsAndNorthAreWhereTheyProject) {
  const Camera c = TopCamera(1.5);
  Image img = Water();
  ChartOverlay chart;
  chart.track_N = {{11, -8}, {12, -7}, {13, -6.5}};
  chart.waypoints_N = {{14, -5}};
  DrawChart(img, c, chart);
  const auto a = ProjectToPixel(c, kW, kH, {11, -8, 0}), b = ProjectToPixel(c, kW, kH, {12, -7, 0});
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(IsColour(img, 0.5 * (*a + *b), {255, 140, 20})) << "the track's first leg";
  // The waypoint's ring, red at its radius (0.6 of a text line of height / 40 = 12 px) and not at its centre.
  const auto w = ProjectToPixel(c, kW, kH, {14, -5, 0});
  ASSERT_TRUE(w);
  EXPECT_TRUE(IsColour(img, *w + Eigen::Vector2d(0, -0.6 * 12), {220, 30, 40}));
  EXPECT_FALSE(IsColour(img, *w, {220, 30, 40}));
  // North is the top of the top camera's picture: the arrow's shaft runs up from its base, top right.
  const Eigen::Vector2d base(kW - 2.0 * 12, 4.5 * 12);
  EXPECT_TRUE(IsColour(img, base + Eigen::Vector2d(0, -1.2 * 12), {255, 255, 255}));
  EXPECT_FALSE(IsColour(img, base + Eigen::Vector2d(0, 1.0 * 12), {255, 255, 255}));
}

TEST(ChartOverlay, AWaypointOutOfThePictureIsAnArrowAtTheEdgeClearOfNorth) {
  const Camera c = TopCamera(1.5);
  // Far to the north-east: its arrow would sit on the north arrow in the top right corner.
  Image alone = Water(), with_waypoint = Water();
  DrawChart(alone, c, {});
  ChartOverlay chart;
  chart.waypoints_N = {{12 + 300, -7 + 600}};
  DrawChart(with_waypoint, c, chart);
  int red = 0, changed_in_corner = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      red += IsColour(with_waypoint, Eigen::Vector2d(x, y), {220, 30, 40});
      // The north arrow's corner (4 text lines from the right, 7.5 from the top) is as it was.
      const std::uint8_t *a = alone.At(x, y), *b = with_waypoint.At(x, y);
      if (x >= kW - 4 * 12 && y < 7.5 * 12) changed_in_corner += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
    }
  }
  EXPECT_GT(red, 40);  // the arrow is drawn
  EXPECT_EQ(changed_in_corner, 0);
}

}  // namespace
}  // namespace vesselsim::render
