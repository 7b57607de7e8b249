#include "vesselsim/controllers/los_guidance.hpp"

#include <cmath>

namespace vesselsim::controllers {

LosCommand LineOfSight(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p,
                       double lookahead) {
  LosCommand c;
  const Eigen::Vector2d leg = p1 - p0;
  c.to_go = (p1 - p).norm();
  if (leg.norm() < 1e-9) {  // no leg (holding on a point): aim straight at it
    c.course = std::atan2(p1.y() - p.y(), p1.x() - p.x());
    return c;
  }
  const double pi_p = std::atan2(leg.y(), leg.x());
  const Eigen::Vector2d d = p - p0;
  c.cross_track = -d.x() * std::sin(pi_p) + d.y() * std::cos(pi_p);
  c.along_track = d.x() * std::cos(pi_p) + d.y() * std::sin(pi_p);
  c.course = pi_p - std::atan(c.cross_track / lookahead);
  return c;
}

}  // namespace vesselsim::controllers
