#pragma once
// Small shared geometry types for the hydrodynamics room. Frames follow DESIGN.md:
// world N is NED, body B is x forward, y starboard, z down, origin at the centre of gravity.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vesselsim::hydro {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Pose of body B in world N: p_N = R_NB * p_B + p_NB_N.
struct Pose {
  Mat3 R_NB = Mat3::Identity();
  Vec3 p_NB_N = Vec3::Zero();  // [m] body origin (the CG) in NED
};

// Force and moment about the body origin, both in body axes.
struct Wrench {
  Vec3 force_B = Vec3::Zero();   // [N]
  Vec3 torque_B = Vec3::Zero();  // [N m]
  Wrench& operator+=(const Wrench& o) {
    force_B += o.force_B;
    torque_B += o.torque_B;
    return *this;
  }
  Vec6 AsVector() const {
    Vec6 v;
    v << force_B, torque_B;
    return v;
  }
};

// Skew-symmetric matrix S(a) with S(a) b = a x b (Fossen's S).
inline Mat3 Skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// How far a series of wrenches is from the exact series, force and moment apart: the RMS of the
// difference over the RMS fluctuation (about its mean) of `scale`, the exact series itself or the part
// of it being judged (fractions; 0 where `scale` does not fluctuate).
struct WrenchError {
  double force = 0, moment = 0;
};
WrenchError RelativeRmsError(const std::vector<Wrench>& model, const std::vector<Wrench>& exact,
                             const std::vector<Wrench>& scale);

// ZYX Euler angles (roll phi, pitch theta, yaw psi) <-> rotation R_NB (Fossen eq. 2.18).
Mat3 RotationFromEuler(double roll, double pitch, double yaw);
Vec3 EulerFromRotation(const Mat3& R_NB);  // returns (roll, pitch, yaw), yaw in (-pi, pi]

}  // namespace vesselsim::hydro
