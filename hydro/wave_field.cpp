#include "vesselsim/hydro/wave_field.hpp"

#include <atomic>

namespace vesselsim::hydro {

WaveField::WaveField() {
  static std::atomic<std::uint64_t> next{1};
  id_ = next++;
}

WaveExpansion WaveExpansionInTime::At(double t, double r) const {
  const double dt = t - t0, dt2 = 0.5 * dt * dt;
  const WaveValues v = FirstOrderAt(t, r, at.origin);  // at the origin: the values and gradients
  WaveExpansion e;
  e.origin = at.origin;
  e.elevation = v.elevation;
  e.elevation_gradient = v.elevation_gradient;
  e.elevation_hessian = r * (at.elevation_hessian + elevation_hessian_rate * dt);
  e.head = v.head;
  e.head_gradient = v.head_gradient;
  e.head_hessian = r * (at.head_hessian + head_hessian_rate * dt);
  e.velocity = r * (at.velocity + at.acceleration * dt + acceleration_rate * dt2);
  e.acceleration = r * (at.acceleration + acceleration_rate * dt);
  return e;
}

WaveValues WaveExpansionInTime::FirstOrderAt(double t, double r, const Vec3& p_N) const {
  const double dt = t - t0, dt2 = 0.5 * dt * dt;
  const Vec3 d = p_N - at.origin;
  WaveValues v;
  v.elevation_gradient = r * (at.elevation_gradient + elevation_gradient_rate * dt);
  v.elevation =
      r * (at.elevation + elevation_rate * dt + elevation_rate2 * dt2) + v.elevation_gradient.dot(d.head<2>());
  v.head_gradient = r * (at.head_gradient + head_gradient_rate * dt);
  v.head = r * (at.head + head_rate * dt + head_rate2 * dt2) + v.head_gradient.dot(d);
  return v;
}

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
