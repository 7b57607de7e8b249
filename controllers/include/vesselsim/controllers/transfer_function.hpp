#pragma once
// Single-input single-output transfer functions num(s) / den(s), coefficients highest power first
// (MATLAB's convention, as the paper writes its Nomoto model), and what a control engineer asks of
// them: poles, zeros, the step response and its metrics, frequency response and stability margins.
#include <complex>
#include <optional>
#include <vector>

namespace vesselsim::controllers {

using Polynomial = std::vector<double>;  // highest power first
using Complex = std::complex<double>;

Polynomial Multiply(const Polynomial& a, const Polynomial& b);
Polynomial Add(const Polynomial& a, const Polynomial& b);
Complex Evaluate(const Polynomial& p, Complex s);
// Roots from the eigenvalues of the companion matrix (leading zeros are dropped). Throws
// std::domain_error when a coefficient, or a ratio of one to the leading one, is not finite, or the
// eigenvalue iteration does not converge: no root list is better than a made-up one.
std::vector<Complex> Roots(const Polynomial& p);
// The largest backward error of `roots` as roots of p: max over r of |p(r)| / sum |p_i| |r|^(n-i),
// about 1e-15 for roots placed as well as double precision can; near 1 when the coefficients span so
// many decades that the small roots are lost (a PID gain of 1e300 on the paper's plant).
double RootBackwardError(const Polynomial& p, const std::vector<Complex>& roots);

// Copyable value.
struct TransferFunction {
  Polynomial num, den;
  Complex At(Complex s) const { return Evaluate(num, s) / Evaluate(den, s); }
  std::vector<Complex> Poles() const { return Roots(den); }
  bool Stable() const;  // every pole in the open left half plane
};

TransferFunction Series(const TransferFunction& a, const TransferFunction& b);
// Unity negative feedback around the open loop L: L / (1 + L).
TransferFunction UnityFeedback(const TransferFunction& open_loop);

struct StepMetrics {
  double rise_time_s = 0;      // 10 % to 90 % of the final value
  double overshoot_pct = 0;    // above the final value
  double settling_time_s = 0;  // last entry into the settling band (2 % unless asked otherwise)
  double final_value = 0;
  bool settled = false;        // within 2 % at the end of the simulated horizon
};
// The unit step response of a proper, stable transfer function, simulated in controllable canonical
// form with RK4 at step dt up to `horizon` seconds: t and y.
void StepResponse(const TransferFunction& g, double horizon, double dt, std::vector<double>& t, std::vector<double>& y);
// band: the settling band as a fraction of the final value; final: the value the response should
// reach (a measured, noisy response: its set point) instead of its last sample.
StepMetrics Metrics(const std::vector<double>& t, const std::vector<double>& y, double band = 0.02,
                    std::optional<double> final = std::nullopt);

struct Margins {
  std::optional<double> gain_margin_db, phase_crossover_rad_s;  // where the phase is -180 deg
  std::optional<double> phase_margin_deg, gain_crossover_rad_s; // where |L| = 1
};
// Margins of the open loop L from its frequency response on 1e-3 to 1e3 rad/s, crossings refined by
// bisection. For an open-loop-unstable L (the paper's model) they are read the same way, but stability
// must come from the closed-loop poles (Nyquist), not from positive margins.
Margins StabilityMargins(const TransferFunction& open_loop);

}  // namespace vesselsim::controllers
