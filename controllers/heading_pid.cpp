#include "vesselsim/controllers/heading_pid.hpp"

namespace vesselsim::controllers {

TransferFunction PaperNomotoModel() { return {{1.9103, 5.799}, {0.3037, 0.7488, -1.0}}; }

TransferFunction PidController(const PidGains& g) { return {{g.kd, g.kp, g.ki}, {1.0, 0.0}}; }

TransferFunction HeadingOpenLoop(const TransferFunction& plant, const PidGains& g) {
  return Series(Series(PidController(g), plant), {{1.0}, {1.0, 0.0}});
}

FirstOrderNomoto EquivalentFirstOrder(const TransferFunction& plant) {
  // den = a s^2 + b s + c = c (1 + T1 s)(1 + T2 s): T1 + T2 = b / c; num = n1 s + n0: T3 = n1 / n0.
  const auto& den = plant.den;
  const auto& num = plant.num;
  const double c = den.back(), b = den.size() >= 2 ? den[den.size() - 2] : 0.0;
  const double n0 = num.back(), n1 = num.size() >= 2 ? num[num.size() - 2] : 0.0;
  return {n0 / c, b / c - n1 / n0};
}

PidGains DesignHeadingPid(const TransferFunction& plant, double wn, double zeta) {
  const FirstOrderNomoto n = EquivalentFirstOrder(plant);
  const double m = n.T / n.K, d = 1.0 / n.K;
  PidGains g;
  g.kp = m * wn * wn;
  g.kd = 2 * zeta * wn * m - d;
  g.ki = wn / 10 * g.kp;
  return g;
}

}  // namespace vesselsim::controllers
