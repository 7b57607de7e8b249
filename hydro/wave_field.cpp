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

void WaveField::Heads(const double* x, const double* y, const double* z, std::size_t n, double t, double* zeta,
                      double* q) const {
  for (std::size_t j = 0; j < n; ++j) {
    zeta[j] = Elevation(x[j], y[j], t);
    q[j] = DynamicHead(Vec3(x[j], y[j], z[j]), t);
  }
}

}  // namespace vesselsim::hydro
