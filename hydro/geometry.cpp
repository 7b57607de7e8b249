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

WrenchError RelativeRmsError(const std::vector<Wrench>& model, const std::vector<Wrench>& exact,
                             const std::vector<Wrench>& scale) {
  Vec3 mean_f = Vec3::Zero(), mean_m = Vec3::Zero();
  for (const Wrench& w : scale) {
    mean_f += w.force_B / static_cast<double>(scale.size());
    mean_m += w.torque_B / static_cast<double>(scale.size());
  }
  double df = 0, dm = 0, vf = 0, vm = 0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    df += (model[i].force_B - exact[i].force_B).squaredNorm();
    dm += (model[i].torque_B - exact[i].torque_B).squaredNorm();
  }
  for (const Wrench& w : scale) {
    vf += (w.force_B - mean_f).squaredNorm();
    vm += (w.torque_B - mean_m).squaredNorm();
  }
  return {vf > 0 ? std::sqrt(df / vf) : 0.0, vm > 0 ? std::sqrt(dm / vm) : 0.0};
}

}  // namespace vesselsim::hydro
