#pragma once
// Thrust allocation: the surge force X, sway force Y and yaw moment N the autopilot asks for, shared
// among fixed thrusters in the horizontal plane (the paper's eq. for the thrust vector, generalised
// to any number of thrusters; Fossen 2021, sec. 11.2):
//   tau = B f,  column i of B = [cos a_i, sin a_i, x_i sin a_i - y_i cos a_i]^T,
// a_i the thruster's azimuth from the bow towards starboard and (x_i, y_i) its position from the CG.
// The unconstrained answer is the least-norm f = B^+ tau (Moore-Penrose pseudo-inverse). Each thruster
// has asymmetric limits -max_reverse <= f_i <= max_forward. Beyond them the allocation degrades in a
// fixed order of priority: yaw moment first (holding heading keeps the boat controllable), then surge,
// then sway. Each part is scaled down by the largest factor in [0, 1] that still fits beside the parts
// of higher priority, so that the achieved tau is always parallel, part by part, to the request.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vesselsim::controllers {

struct ThrusterGeometry {
  std::string name;
  double x = 0, y = 0;        // [m] from the CG, body axes (x forward, y starboard)
  double azimuth = 0;         // [rad] direction of positive thrust, from the bow towards starboard
  double max_forward = 0;     // [N] > 0
  double max_reverse = 0;     // [N] > 0, magnitude of the largest reverse thrust
};

struct Allocation {
  std::vector<double> thrust;  // [N] per thruster
  Eigen::Vector3d achieved = Eigen::Vector3d::Zero();  // [N, N, N m] X, Y, N delivered
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();      // share of each request delivered: N, X, Y order
  bool saturated = false;
};

// Copyable value.
class ThrustAllocator {
 public:
  explicit ThrustAllocator(std::vector<ThrusterGeometry> thrusters);

  Allocation Allocate(double X, double Y, double N) const;
  // The largest yaw moment [N m] and forward surge force [N] the thrusters give on their own.
  double MaxYawMoment() const { return max_yaw_; }
  double MaxSurgeForce() const { return max_surge_; }
  const std::vector<ThrusterGeometry>& thrusters() const { return thrusters_; }
  const Eigen::MatrixXd& configuration() const { return B_; }

 private:
  // The largest s in [0, 1] with base + s dir within every thruster's limits (base must fit).
  double LargestFit(const Eigen::VectorXd& base, const Eigen::VectorXd& dir) const;

  std::vector<ThrusterGeometry> thrusters_;
  Eigen::MatrixXd B_;       // 3 x n
  Eigen::MatrixXd B_plus_;  // n x 3
  double max_yaw_ = 0, max_surge_ = 0;
};

}  // namespace vesselsim::controllers
