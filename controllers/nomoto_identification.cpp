#include "vesselsim/controllers/nomoto_identification.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace vesselsim::controllers {
namespace {

// x through three first-order lags z1' = (x - z1) / lambda, z2' = (z1 - z2) / lambda,
// z3' = (z2 - z3) / lambda, integrated with RK4 on the linearly interpolated input (error of order
// (h / lambda)^4, far below what the least squares resolves). Returns z3 and its derivatives
// z3' = (z2 - z3) / lambda, z3'' = (z1 - 2 z2 + z3) / lambda^2.
struct Filtered {
  std::vector<double> y, dy, ddy;
};
Filtered StateVariableFilter(const std::vector<double>& x, double h, double lambda) {
  using State = Eigen::Vector3d;
  const auto derivative = [lambda](const State& z, double input) {
    return State((input - z[0]) / lambda, (z[0] - z[1]) / lambda, (z[1] - z[2]) / lambda);
  };
  Filtered f;
  State z = State::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    f.y.push_back(z[2]);
    f.dy.push_back((z[1] - z[2]) / lambda);
    f.ddy.push_back((z[0] - 2 * z[1] + z[2]) / (lambda * lambda));
    if (i + 1 == x.size()) break;
    const double x0 = x[i], x1 = x[i + 1], xm = 0.5 * (x0 + x1);
    const State k1 = derivative(z, x0), k2 = derivative(z + 0.5 * h * k1, xm), k3 = derivative(z + 0.5 * h * k2, xm),
                k4 = derivative(z + h * k3, x1);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return f;
}

}  // namespace

NomotoFit IdentifyNomoto(const std::vector<double>& t, const std::vector<double>& r, const std::vector<double>& delta,
                         double lambda) {
  const std::size_t n = t.size();
  if (n < 20 || r.size() != n || delta.size() != n) throw std::invalid_argument("IdentifyNomoto: need >= 20 aligned samples");
  const double h = (t.back() - t.front()) / static_cast<double>(n - 1);
  if (lambda <= 0) lambda = std::min(1.0, 0.1 * (t.back() - t.front()));
  const Filtered R = StateVariableFilter(r, h, lambda), D = StateVariableFilter(delta, h, lambda),
                 One = StateVariableFilter(std::vector<double>(n, 1.0), h, lambda);
  // Skip the filters' start-up (about 5 lambda) where the filtered equation does not yet hold.
  const std::size_t skip = std::min(n / 4, static_cast<std::size_t>(5 * lambda / h));
  const auto m = static_cast<Eigen::Index>(n - skip);

  NomotoFit fit;
  {  // r_f = K delta_f - T r_f' + b 1_f
    Eigen::MatrixXd A(m, 3);
    Eigen::VectorXd y(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      const std::size_t i = skip + static_cast<std::size_t>(k);
      A.row(k) << D.y[i], -R.dy[i], One.y[i];
      y[k] = R.y[i];
    }
    const Eigen::Vector3d p = A.colPivHouseholderQr().solve(y);
    fit.K = p[0];
    fit.T = p[1];
    fit.bias = p[2];
    fit.rms_residual = std::sqrt((A * p - y).squaredNorm() / static_cast<double>(m));
  }
  {  // r_f = -a1 r_f' - a2 r_f'' + K delta_f + c delta_f' + b 1_f, with a1 = T1 + T2, a2 = T1 T2, c = K T3
    Eigen::MatrixXd A(m, 5);
    Eigen::VectorXd y(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      const std::size_t i = skip + static_cast<std::size_t>(k);
      A.row(k) << -R.dy[i], -R.ddy[i], D.y[i], D.dy[i], One.y[i];
      y[k] = R.y[i];
    }
    const Eigen::VectorXd p = A.colPivHouseholderQr().solve(y);
    const double a1 = p[0], a2 = p[1];
    fit.K2 = p[2];
    fit.T3 = p[2] != 0 ? p[3] / p[2] : 0.0;
    const double disc = a1 * a1 - 4 * a2;
    if (disc >= 0) {
      fit.T1 = (a1 + std::sqrt(disc)) / 2;
      fit.T2 = (a1 - std::sqrt(disc)) / 2;
    } else {
      fit.second_order_real = false;
      fit.T1 = fit.T2 = a1 / 2;
    }
  }
  return fit;
}

}  // namespace vesselsim::controllers
