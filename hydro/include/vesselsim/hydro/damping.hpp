#pragma once
// Linear plus quadratic damping per degree of freedom, in body axes about the CG (Fossen 2021,
// eq. 6.68 with diagonal D): tau_D = -(D_l nu + D_q |nu| nu), nu = [u v w p q r] relative to the water.
#include <cmath>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::hydro {

struct Damping {
  Vec6 linear = Vec6::Zero();     // [N s/m] surge..heave, [N m s/rad] roll..yaw
  Vec6 quadratic = Vec6::Zero();  // [N s^2/m^2], [N m s^2/rad^2]

  Wrench Force(const Vec6& nu) const {
    const Vec6 tau = -(linear.cwiseProduct(nu) + quadratic.cwiseProduct(nu.cwiseAbs()).cwiseProduct(nu));
    return {tau.head<3>(), tau.tail<3>()};
  }
};

// Linear damping that gives damping ratio zeta to a mode of stiffness C and inertia M (mass plus
// added mass): D = 2 zeta sqrt(C M) (critical damping 2 sqrt(C M), REFERENCES.md Free decay).
inline double LinearDampingFromRatio(double zeta, double stiffness, double inertia) {
  return stiffness > 0 ? 2.0 * zeta * std::sqrt(stiffness * inertia) : 0.0;
}

}  // namespace vesselsim::hydro
