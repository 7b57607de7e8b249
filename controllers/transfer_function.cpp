#include "vesselsim/controllers/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include "vesselsim/base/units.hpp"

namespace vesselsim::controllers {
namespace {

Polynomial Trim(const Polynomial& p) {
  std::size_t first = 0;
  while (first + 1 < p.size() && p[first] == 0.0) ++first;
  return Polynomial(p.begin() + static_cast<std::ptrdiff_t>(first), p.end());
}

}  // namespace

Polynomial Multiply(const Polynomial& a, const Polynomial& b) {
  Polynomial out(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) out[i + j] += a[i] * b[j];
  }
  return out;
}

Polynomial Add(const Polynomial& a, const Polynomial& b) {
  const std::size_t n = std::max(a.size(), b.size());
  Polynomial out(n, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) out[n - a.size() + i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) out[n - b.size() + i] += b[i];
  return out;
}

Complex Evaluate(const Polynomial& p, Complex s) {
  Complex v = 0;
  for (double c : p) v = v * s + c;  // Horner
  return v;
}

std::vector<Complex> Roots(const Polynomial& poly) {
  Polynomial p = Trim(poly);
  // Trailing zero coefficients are exact roots at 0 (a pure integrator in a loop): taken out before the
  // eigen solve, which would place them at round-off from 0 instead.
  std::size_t zeros = 0;
  while (p.size() > 1 && p.back() == 0.0) {
    p.pop_back();
    ++zeros;
  }
  const int n = static_cast<int>(p.size()) - 1;
  if (n < 1) return std::vector<Complex>(zeros, Complex(0, 0));
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) companion(0, j) = -p[static_cast<std::size_t>(j + 1)] / p[0];
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  if (!companion.allFinite()) throw std::domain_error("polynomial coefficients out of double range");
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
  if (solver.info() != Eigen::Success) throw std::domain_error("the companion matrix's eigenvalues did not converge");
  std::vector<Complex> roots;
  for (int i = 0; i < n; ++i) roots.push_back(solver.eigenvalues()[i]);
  roots.insert(roots.end(), zeros, Complex(0, 0));
  std::sort(roots.begin(), roots.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return roots;
}

double RootBackwardError(const Polynomial& poly, const std::vector<Complex>& roots) {
  const Polynomial p = Trim(poly);
  double worst = 0;
  for (const Complex& r : roots) {
    double scale = 0;
    for (double c : p) scale = scale * std::abs(r) + std::abs(c);  // Horner on |p_i|, |r|
    const double residual = std::abs(Evaluate(p, r));
    if (residual == 0) continue;  // exact, as a root at 0 of a polynomial without a constant term
    const double error = residual / scale;
    worst = std::max(worst, std::isfinite(error) ? error : 1.0);
  }
  return worst;
}

bool TransferFunction::Stable() const {
  const auto poles = Poles();
  return std::all_of(poles.begin(), poles.end(), [](Complex p) { return p.real() < 0; });
}

TransferFunction Series(const TransferFunction& a, const TransferFunction& b) {
  return {Multiply(a.num, b.num), Multiply(a.den, b.den)};
}

TransferFunction UnityFeedback(const TransferFunction& l) { return {l.num, Add(l.den, l.num)}; }

void StepResponse(const TransferFunction& g, double horizon, double dt, std::vector<double>& t, std::vector<double>& y) {
  // Controllable canonical form of (b0 s^n + ... + bn) / (s^n + a1 s^(n-1) + ... + an):
  // x_i' = x_{i+1}, x_n' = -sum a_{n-i+1} x_i + u, y = sum (b_{n-i+1} - a_{n-i+1} b0) x_i + b0 u.
  const Polynomial den = Trim(g.den);
  const int n = static_cast<int>(den.size()) - 1;
  Polynomial num = Trim(g.num);
  while (static_cast<int>(num.size()) < n + 1) num.insert(num.begin(), 0.0);
  std::vector<double> a(n + 1), b(n + 1);
  for (int i = 0; i <= n; ++i) {
    a[i] = den[i] / den[0];
    b[i] = num[i] / den[0];
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd B = Eigen::VectorXd::Zero(n), C(n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int i = 0; i < n; ++i) {
    A(n - 1, i) = -a[n - i];
    C(i) = b[n - i] - a[n - i] * b[0];
  }
  if (n > 0) B(n - 1) = 1.0;
  const double D = b[0];
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  t.clear();
  y.clear();
  const auto f = [&](const Eigen::VectorXd& s) -> Eigen::VectorXd { return A * s + B; };  // u = 1
  for (double time = 0; time <= horizon + 1e-12; time += dt) {
    t.push_back(time);
    y.push_back(C.dot(x) + D);
    const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2), k4 = f(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
}

StepMetrics Metrics(const std::vector<double>& t, const std::vector<double>& y, double band, std::optional<double> final) {
  StepMetrics m;
  if (y.size() < 2) return m;
  m.final_value = final.value_or(y.back());
  const double f = m.final_value;
  const auto crossing = [&](double level) {
    for (std::size_t i = 1; i < y.size(); ++i) {
      if ((y[i - 1] - level) * (y[i] - level) <= 0 && y[i] != y[i - 1]) {
        return t[i - 1] + (t[i] - t[i - 1]) * (level - y[i - 1]) / (y[i] - y[i - 1]);
      }
    }
    return t.back();
  };
  m.rise_time_s = crossing(0.9 * f) - crossing(0.1 * f);
  const double peak = f >= 0 ? *std::max_element(y.begin(), y.end()) : *std::min_element(y.begin(), y.end());
  m.overshoot_pct = f != 0 ? std::max(0.0, 100 * (peak - f) / f) : 0.0;
  std::size_t last_out = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::abs(y[i] - f) > band * std::abs(f)) last_out = i;
  }
  m.settling_time_s = last_out + 1 < t.size() ? t[last_out + 1] : t.back();
  // Settled if the last tenth of the horizon stays in the band around the value the response tends to.
  m.settled = last_out + 1 < t.size() && t[last_out + 1] < 0.9 * t.back();
  return m;
}

Margins StabilityMargins(const TransferFunction& l) {
  constexpr int kPoints = 4000;
  std::vector<double> w(kPoints), mag(kPoints), phase(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    w[i] = std::pow(10.0, -3.0 + 6.0 * i / (kPoints - 1));
    const Complex v = l.At(Complex(0, w[i]));
    mag[i] = std::abs(v);
    phase[i] = std::arg(v);
    if (i > 0) {  // unwrap
      while (phase[i] - phase[i - 1] > base::kPi) phase[i] -= 2 * base::kPi;
      while (phase[i] - phase[i - 1] < -base::kPi) phase[i] += 2 * base::kPi;
    }
  }
  Margins m;
  const auto refine = [&](int i, const auto& g) {  // bisection in log w between samples i and i + 1
    double lo = std::log(w[i]), hi = std::log(w[i + 1]);
    const double glo = g(lo);
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      ((g(mid) > 0) == (glo > 0) ? lo : hi) = mid;
    }
    return std::exp(0.5 * (lo + hi));
  };
  for (int i = 0; i + 1 < kPoints && !m.gain_crossover_rad_s; ++i) {
    if ((mag[i] - 1) * (mag[i + 1] - 1) <= 0) {
      const double wc = refine(i, [&](double lw) { return std::abs(l.At(Complex(0, std::exp(lw)))) - 1; });
      m.gain_crossover_rad_s = wc;
      // Phase at the crossover, on the unwrapped branch of sample i.
      double ph = std::arg(l.At(Complex(0, wc)));
      while (ph - phase[i] > base::kPi) ph -= 2 * base::kPi;
      while (ph - phase[i] < -base::kPi) ph += 2 * base::kPi;
      // 180 deg plus the phase, reduced to (-180, 180]: the branch of an unwrapped phase is arbitrary.
      double pm = 180.0 + ph * 180 / base::kPi;
      pm = std::fmod(pm, 360.0);
      if (pm > 180) pm -= 360;
      if (pm <= -180) pm += 360;
      m.phase_margin_deg = pm;
    }
  }
  const auto branch = [](double ph) { return std::floor((ph + base::kPi) / (2 * base::kPi)); };
  for (int i = 0; i + 1 < kPoints && !m.phase_crossover_rad_s; ++i) {
    // The unwrapped phase passes -180 deg (mod 360) where its branch number changes.
    const double k0 = branch(phase[i]), k1 = branch(phase[i + 1]);
    if (k0 == k1) continue;
    const double level = -base::kPi + 2 * base::kPi * std::max(k0, k1);
    const double s = (level - phase[i]) / (phase[i + 1] - phase[i]);
    const double wp = std::exp(std::log(w[i]) + s * (std::log(w[i + 1]) - std::log(w[i])));
    m.phase_crossover_rad_s = wp;
    m.gain_margin_db = -20 * std::log10(std::abs(l.At(Complex(0, wp))));
  }
  return m;
}

}  // namespace vesselsim::controllers
