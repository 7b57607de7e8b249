#pragma once
// Wind over the water and its load on the dry part of the hull.
//
// Mean wind U10 plus gusts along its direction from the Harris spectrum (Harris 1971; Fossen 2021,
// section 10.1.2): f S(f) / (kappa U10^2) = 4 x / (2 + x^2)^(5/6), x = L f / U10, L = 1800 m,
// kappa = 0.0026, drawn as components a_i = sqrt(2 S(f_i) df_i) with phases from the seed, like waves.
// Load: with the air's velocity relative to the boat v_a in body axes,
//   F_x = 1/2 rho_a C_D A_front |v_ax| v_ax,  F_y = 1/2 rho_a C_D A_lat |v_ay| v_ay,
// applied at the centre of the dry lateral area (the simple form of Fossen's wind coefficients).
#include <cstdint>
#include <vector>

#include "vesselsim/hydro/triangle_mesh.hpp"

namespace vesselsim::hydro {

double HarrisSpectrum(double f, double mean_speed);  // [m^2/s^2 per Hz]

class Wind {
 public:
  // speed: mean at 10 m [m/s]; from: the direction it blows from, clockwise from north [rad].
  Wind(double speed, double from, bool gusts, int components, std::uint64_t seed);
  Vec3 Velocity(double t) const;  // [m/s] NED, horizontal
  double MeanSpeed() const { return speed_; }

 private:
  double speed_;
  Vec3 toward_;  // unit vector the air moves toward
  std::vector<double> amplitude_, omega_, phase_;
};

struct DryProfile {
  double frontal_area = 0, lateral_area = 0;  // [m^2] projected on the body's y-z and x-z planes
  Vec3 centre_B = Vec3::Zero();                // [m] centre of the dry lateral area
};
DryProfile DryArea(const TriangleMesh& mesh_B, const Pose& pose);

Wrench WindLoad(const DryProfile& dry, const Vec3& air_velocity_B, double rho_air, double cd);

}  // namespace vesselsim::hydro
