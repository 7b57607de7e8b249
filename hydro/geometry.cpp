#include <algorithm>
#include <cmath>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::hydro {

Mat3 RotationFromEuler(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 EulerFromRotation(const Mat3& R) {
  // Fossen (2021) eq. 2.44; pitch from asin, clamped against round-off.
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(s), std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace vesselsim::hydro
