#pragma once
// Nomoto models identified from a manoeuvre's record of yaw rate r(t) and the yaw command delta(t)
// (for this boat delta is the yaw moment [N m] the thrusters are asked for, so K is in rad/s per N m).
//   first order:  T r_dot + r = K delta + b
//   second order: T1 T2 r_ddot + (T1 + T2) r_dot + r = K (delta + T3 delta_dot) + b
// (Fossen 2021, eqs. 7.27-7.29; b absorbs a constant yaw bias, e.g. from thruster asymmetry.)
// Method: state-variable filters (Young 1981, "Parameter estimation for continuous-time models - a
// survey", Automatica 17): both signals pass through F(s) = 1 / (lambda s + 1)^3, whose states give
// the filtered signals' first and second derivatives without differentiating noise; the model, linear
// in its parameters, then holds for the filtered signals and is solved by least squares.
#include <vector>

namespace vesselsim::controllers {

struct NomotoFit {
  double K = 0, T = 0;              // first order [rad/s per unit delta], [s]
  double bias = 0;                  // b, first-order fit
  double rms_residual = 0;          // [rad/s] of the first-order equation on the filtered data
  double K2 = 0, T1 = 0, T2 = 0, T3 = 0;  // second order
  bool second_order_real = true;    // false when T1, T2 came out complex (then both = (T1 + T2) / 2)
};

// Samples at times t (uniformly spaced), yaw rate r [rad/s], command delta. lambda [s]: filter time
// constant, a fraction of the expected T (0: a tenth of the record's duration, at most 1 s).
NomotoFit IdentifyNomoto(const std::vector<double>& t, const std::vector<double>& r, const std::vector<double>& delta,
                         double lambda = 0);

}  // namespace vesselsim::controllers
