#pragma once
// Lookahead-based line-of-sight guidance (Fossen 2021, sec. 12.4.1, eq. 12.89): steer along the
// straight leg from the previous waypoint p0 to the next p1 by aiming at a point a lookahead distance
// Delta down the leg from the boat's projection on it,
//   pi_p = atan2(y1 - y0, x1 - x0)             the leg's course,
//   e    = -(x - x0) sin pi_p + (y - y0) cos pi_p   cross-track error (> 0: starboard of the leg),
//   chi_d = pi_p - atan(e / Delta)              the desired course.
// Positions are north/east in metres, courses in radians from north, clockwise.
#include <Eigen/Core>

namespace vesselsim::controllers {

struct LosCommand {
  double course = 0;        // chi_d [rad]
  double cross_track = 0;   // e [m]
  double along_track = 0;   // [m] progress along the leg from p0
  double to_go = 0;         // [m] straight distance to p1
};

LosCommand LineOfSight(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& position,
                       double lookahead);

}  // namespace vesselsim::controllers
