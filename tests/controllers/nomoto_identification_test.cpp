// Nomoto identification recovers a known plant (the issue asks for K and T within 2 %).
#include <gtest/gtest.h>

#include <cmath>

#include "vesselsim/controllers/nomoto_identification.hpp"

namespace vesselsim::controllers {
namespace {

// A 10/10-style zig-zag on T r_dot + r = K delta, integrated exactly between samples (delta is held).
void ZigZagRecord(double K, double T, double h, std::vector<double>& t, std::vector<double>& r,
                  std::vector<double>& delta) {
  double psi = 0, rate = 0, d = 1.0;
  for (int k = 0; k < 6000; ++k) {
    t.push_back(k * h);
    r.push_back(rate);
    delta.push_back(d);
    const double e = std::exp(-h / T);
    const double rate_next = K * d + (rate - K * d) * e;
    psi += K * d * h + (rate - K * d) * T * (1 - e);
    rate = rate_next;
    if (d > 0 && psi > 0.2) d = -1.0;
    if (d < 0 && psi < -0.2) d = 1.0;
  }
}

TEST(NomotoIdentification, RecoversAFirstOrderPlantWithinTwoPercent) {
  std::vector<double> t, r, delta;
  ZigZagRecord(0.08, 2.5, 0.01, t, r, delta);
  const NomotoFit fit = IdentifyNomoto(t, r, delta, 0.5);
  EXPECT_NEAR(fit.K, 0.08, 0.02 * 0.08);
  EXPECT_NEAR(fit.T, 2.5, 0.02 * 2.5);
  EXPECT_NEAR(fit.bias, 0.0, 1e-3);
  // The second-order fit of a first-order plant: T1 + T2 - T3 is the same time constant.
  EXPECT_NEAR(fit.K2, 0.08, 0.02 * 0.08);
  EXPECT_NEAR(fit.T1 + fit.T2 - fit.T3, 2.5, 0.05 * 2.5);
}

TEST(NomotoIdentification, RecoversASecondOrderPlant) {
  // K (1 + T3 s) / ((1 + T1 s)(1 + T2 s)) with K 0.1, T1 3, T2 0.5, T3 0.8, integrated finely.
  const double K = 0.1, T1 = 3.0, T2 = 0.5, T3 = 0.8, h = 0.01;
  std::vector<double> t, r, delta;
  double x1 = 0, x2 = 0, psi = 0, d = 1.0;  // x1 = r + ..., controllable canonical form below
  // r = K (x1 + T3 x1') with T1 T2 x1'' + (T1 + T2) x1' + x1 = delta.
  double v = 0;  // x1'
  for (int k = 0; k < 8000; ++k) {
    const double rate = K * (x1 + T3 * v);
    t.push_back(k * h);
    r.push_back(rate);
    delta.push_back(d);
    for (int sub = 0; sub < 10; ++sub) {  // semi-implicit Euler at h / 10 is plenty for this check
      const double acc = (d - x1 - (T1 + T2) * v) / (T1 * T2);
      v += acc * h / 10;
      x1 += v * h / 10;
    }
    psi += rate * h;
    if (d > 0 && psi > 0.3) d = -1.0;
    if (d < 0 && psi < -0.3) d = 1.0;
    x2 = psi;
  }
  (void)x2;
  const NomotoFit fit = IdentifyNomoto(t, r, delta, 0.5);
  EXPECT_TRUE(fit.second_order_real);
  EXPECT_NEAR(fit.K2, K, 0.03 * K);
  EXPECT_NEAR(fit.T1, T1, 0.05 * T1);
  EXPECT_NEAR(fit.T2, T2, 0.1 * T2);
  EXPECT_NEAR(fit.T3, T3, 0.1 * T3);
}

}  // namespace
}  // namespace vesselsim::controllers
