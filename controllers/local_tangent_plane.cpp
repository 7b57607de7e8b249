#include "vesselsim/controllers/local_tangent_plane.hpp"

#include <cmath>

namespace vesselsim::controllers {
namespace {
constexpr double kWgs84A = 6378137.0;                    // [m] semi-major axis
constexpr double kWgs84F = 1.0 / 298.257223563;          // flattening
constexpr double kWgs84E2 = kWgs84F * (2 - kWgs84F);     // first eccentricity squared
}  // namespace

LocalTangentPlane::LocalTangentPlane(double latitude0, double longitude0) : lat0_(latitude0), lon0_(longitude0) {
  const double s = std::sin(latitude0);
  const double w = 1 - kWgs84E2 * s * s;
  meridional_ = kWgs84A * (1 - kWgs84E2) / std::pow(w, 1.5);
  transverse_ = kWgs84A / std::sqrt(w) * std::cos(latitude0);
}

Eigen::Vector2d LocalTangentPlane::NorthEast(double latitude, double longitude) const {
  return {meridional_ * (latitude - lat0_), transverse_ * std::remainder(longitude - lon0_, 2 * 3.141592653589793)};
}

Eigen::Vector2d LocalTangentPlane::LatitudeLongitude(const Eigen::Vector2d& ne) const {
  return {lat0_ + ne.x() / meridional_, lon0_ + ne.y() / transverse_};
}

}  // namespace vesselsim::controllers
