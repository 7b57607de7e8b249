#include "vesselsim/controllers/thrust_allocation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace vesselsim::controllers {

ThrustAllocator::ThrustAllocator(std::vector<ThrusterGeometry> thrusters) : thrusters_(std::move(thrusters)) {
  const auto n = static_cast<Eigen::Index>(thrusters_.size());
  B_.resize(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const ThrusterGeometry& t = thrusters_[static_cast<std::size_t>(i)];
    B_.col(i) << std::cos(t.azimuth), std::sin(t.azimuth), t.x * std::sin(t.azimuth) - t.y * std::cos(t.azimuth);
  }
  // The complete orthogonal decomposition also gives the pseudo-inverse when B is rank deficient
  // (four thrusters all pointing forward give no sway force).
  B_plus_ = n > 0 ? Eigen::MatrixXd(B_.completeOrthogonalDecomposition().pseudoInverse()) : Eigen::MatrixXd(0, 3);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const double big = 1e6;
  max_yaw_ = big * LargestFit(zero, B_plus_.col(2) * big);
  max_surge_ = big * LargestFit(zero, B_plus_.col(0) * big);
}

double ThrustAllocator::LargestFit(const Eigen::VectorXd& base, const Eigen::VectorXd& dir) const {
  double s = 1.0;
  for (Eigen::Index i = 0; i < dir.size(); ++i) {
    const ThrusterGeometry& t = thrusters_[static_cast<std::size_t>(i)];
    const double d = dir[i];
    if (d > 1e-15) s = std::min(s, (t.max_forward - base[i]) / d);
    if (d < -1e-15) s = std::min(s, (-t.max_reverse - base[i]) / d);
  }
  return std::max(0.0, s);
}

Allocation ThrustAllocator::Allocate(double X, double Y, double N) const {
  Allocation a;
  const auto n = B_.cols();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  // Priority order: yaw moment, surge, sway (see the header).
  const Eigen::Vector3d request(X, Y, N);
  const int order[3] = {2, 0, 1};
  for (int k = 0; k < 3; ++k) {
    const int dof = order[k];
    const Eigen::VectorXd part = B_plus_.col(dof) * request[dof];
    const double s = LargestFit(f, part);
    f += s * part;
    a.scale[k] = part.norm() > 0 ? s : 1.0;
    if (s < 1 - 1e-12 && part.norm() > 0) a.saturated = true;
  }
  a.thrust.assign(f.data(), f.data() + n);
  a.achieved = B_ * f;
  return a;
}

}  // namespace vesselsim::controllers
