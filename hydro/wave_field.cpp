#include "vesselsim/hydro/wave_field.hpp"

namespace vesselsim::hydro {

double WaveExpansion::ElevationAt(const Vec3& p_N, Eigen::Vector2d* gradient) const {
  const Eigen::Vector2d d = (p_N - origin).head<2>();
  const Eigen::Vector2d hd = elevation_hessian * d;
  if (gradient) *gradient = elevation_gradient + hd;
  return elevation + elevation_gradient.dot(d) + 0.5 * d.dot(hd);
}

double WaveExpansion::HeadAt(const Vec3& p_N, Vec3* gradient) const {
  const Vec3 d = p_N - origin;
  const Vec3 hd = head_hessian * d;
  if (gradient) *gradient = head_gradient + hd;
  return head + head_gradient.dot(d) + 0.5 * d.dot(hd);
}

}  // namespace vesselsim::hydro
