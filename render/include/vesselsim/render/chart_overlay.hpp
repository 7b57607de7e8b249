#pragma once
// What the `top` camera adds to a frame so that it reads as a chart (issue #11): the boat's track so
// far, the mission's waypoints, a scale bar of a round length (1, 2 or 5 x 10^n m) and a north arrow.
// Every mark is placed by projecting its point on the mean water surface (z_N = 0) through the
// frame's own camera, so the chart and the picture cannot disagree.
#include <vector>

#include <Eigen/Core>

#include "vesselsim/render/camera.hpp"
#include "vesselsim/render/image.hpp"

namespace vesselsim::render {

// Copyable value.
struct ChartOverlay {
  std::vector<Eigen::Vector2d> track_N;      // [m] north, east: the path so far, oldest first
  std::vector<Eigen::Vector2d> waypoints_N;  // [m] north, east, in mission order
};

// Metres on the water surface per pixel eastward at the point below the camera's target.
double MetresPerPixel(const Camera& camera, int width, int height);

// The largest 1, 2 or 5 x 10^n m not above `at_most_m` (> 0).
double RoundLength(double at_most_m);

// Where the scale bar went: its left and right ends [px] and the length it stands for [m].
struct ScaleBar {
  Eigen::Vector2d from_px = Eigen::Vector2d::Zero(), to_px = Eigen::Vector2d::Zero();
  double length_m = 0;
};

// Draws the chart onto `image` as `camera` sees the water: track, waypoints (numbered from 1; one out
// of the picture as an arrowhead at its edge with its number and distance from the camera's target),
// the scale bar (bottom left, at most a fifth of the width) and the north arrow (top right).
ScaleBar DrawChart(Image& image, const Camera& camera, const ChartOverlay& chart);

}  // namespace vesselsim::render
