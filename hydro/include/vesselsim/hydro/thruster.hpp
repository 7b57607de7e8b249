#pragma once
// A thruster as the motor driver sees it: PWM pulse width in, thrust out (the paper's eqs. 14-15;
// REFERENCES.md, Propulsion).
//   Propeller law: T = K_T rho n|n| D^4, Q = K_Q rho n|n| D^5 (n in rev/s; K_T differs forward and
//   reverse), with n = n_max u for the normalised command u in [-1, 1].
//   Or a measured table PWM [us] -> thrust [N], linearly interpolated (the Blue Robotics T200 table).
//   Command path: the pulse width is clamped to [pwm_min, pwm_max]; inside the dead band around neutral
//   the thruster is off; thrust follows its target with a first-order lag of time constant tau
//   (exactly discretised: T += (1 - e^{-dt/tau}) (T_target - T)).
#include <string>
#include <vector>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::hydro {

struct ThrusterSpec {
  std::string name;
  Vec3 position_B = Vec3::Zero();         // [m] body frame, relative to the CG
  Vec3 direction_B = Vec3::UnitX();       // unit vector of positive thrust
  double diameter = 0.076;                // D [m]
  double kt_forward = 0.1, kt_reverse = 0.08, kq = 0.015;
  double max_rps = 60;                    // n_max [rev/s]
  double time_constant = 0.1;             // tau [s] (Fossen's Otter)
  double pwm_min = 1100, pwm_max = 1900, pwm_neutral = 1500;   // [us]
  double deadband_low = 1472, deadband_high = 1528;            // [us]
  std::vector<double> table_pwm, table_thrust;                 // optional measured table [us], [N]
};

// Presets (REFERENCES.md, propulsion).
// Seabotix BTD150, the paper's thruster: about 2.2 kgf (21.6 N) forward at its 80 W rating (a
// secondary source; Seabotix's sheet is not in our references). Assumed where nothing is published:
// a 63.5 mm propeller with K_T 0.30 forward and 0.225 reverse (reverse 75 % of forward, like the
// T200's 4.07 / 5.25 kgf), n_max = sqrt(21.6 / (K_T rho D^4)) = 66.5 rev/s at rho 1000, K_Q 0.045,
// the T200's PWM range and dead band, Fossen's 0.1 s lag.
ThrusterSpec Btd150Spec();
// Blue Robotics T200 at 16 V with its measured PWM-thrust table (1100-1900 us, dead band 1472-1528).
ThrusterSpec T200Spec();

// Copyable value: the spec and nothing else; the thrust state lives with the caller.
class Thruster {
 public:
  explicit Thruster(ThrusterSpec spec);

  // Normalised command in [-1, 1] for a pulse width, 0 in the dead band.
  double Command(double pwm_us) const;
  // Steady thrust [N] for a pulse width.
  double TargetThrust(double pwm_us, double rho) const;
  // Thrust from the propeller law at n rev/s.
  double ThrustAt(double n_rps, double rho) const;
  double TorqueAt(double n_rps, double rho) const;
  // Advances the thrust state one step of dt towards the target.
  double Respond(double thrust, double pwm_us, double rho, double dt) const;
  // The thrust's force and moment about the CG, body axes.
  Wrench Load(double thrust) const;
  // The propeller's reaction torque for a thrust, from Q / T = K_Q D / K_T (eqs. 14-15 at the same n):
  // -spin Q about the thrust direction (spin +1 for a right-handed propeller).
  Wrench Reaction(double thrust, int spin) const;

  const ThrusterSpec& spec() const { return spec_; }

 private:
  ThrusterSpec spec_;
};

}  // namespace vesselsim::hydro
