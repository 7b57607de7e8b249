// The panel method against the truncated vertical cylinder heaving in water of finite depth, solved
// semi-analytically by matched eigenfunction expansions (Yeung 1981, "Added mass and damping of a
// vertical cylinder in finite-depth waters", Applied Ocean Research 3(3) 119-133). The expansion below
// is an independent solution of the same linear problem: it shares no code with the panel method (no
// Green function, no mesh), so agreement between the two is evidence for both.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "vesselsim/hydro/hull_shapes.hpp"
#include "vesselsim/hydro/panel_method.hpp"

namespace vesselsim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1000.0;
constexpr double kG = 9.81;
using Complex = std::complex<double>;

// k tanh(k h) = nu, the propagating wave number (Newton from the deep-water guess, which is below the
// root, so the iteration rises monotonically onto it).
double PropagatingWaveNumber(double nu, double h) {
  double k = std::max(nu, std::sqrt(nu / h));
  for (int i = 0; i < 100; ++i) {
    const double t = std::tanh(k * h);
    const double step = (k * t - nu) / (t + k * h * (1 - t * t));
    k -= step;
    if (std::abs(step) < 1e-15 * k) break;
  }
  return k;
}

// k tan(k h) = -nu, the m-th evanescent root, which lies in ((m - 1/2) pi / h, m pi / h) where
// f = k sin(k h) + nu cos(k h) changes sign (bisection: robust, and the suite needs only ~100 roots).
double EvanescentWaveNumber(double nu, double h, int m) {
  double lo = (m - 0.5) * kPi / h, hi = m * kPi / h;
  const auto f = [&](double k) { return k * std::sin(k * h) + nu * std::cos(k * h); };
  const double f_lo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0) == (f_lo > 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// sinh(k b) / cosh(k h) for b <= h, without overflow at large k h.
double SinhOverCosh(double k, double b, double h) {
  return (std::exp(k * (b - h)) - std::exp(-k * (b + h))) / (1 + std::exp(-2 * k * h));
}

// int_0^b cos(lambda s) Z(s) ds for Z = cosh(k s) / cosh(k h) (propagating) or cos(k s) (evanescent),
// with lambda b = n pi, so sin(lambda b) = 0.
double CouplingIntegral(double lambda, int n, double k, bool propagating, double b, double h) {
  const double sign = (n % 2 == 0) ? 1.0 : -1.0;
  if (propagating) return sign * k * SinhOverCosh(k, b, h) / (lambda * lambda + k * k);
  if (std::abs(k - lambda) < 1e-12 * k) return 0.5 * b;
  return sign * k * std::sin(k * b) / (k * k - lambda * lambda);
}

struct HeaveCoefficients {
  double added_mass, damping;  // A33 [kg], B33 [kg/s]
  Complex far_field;  // B_0 / H0(k0 a): the outgoing mode is far_field H0(k0 r) Z_0(s)
  double mode_norm;   // int_0^h Z_0^2 ds [m]
};

// Cylinder radius a, draft d, depth h, heaving at unit velocity with time factor e^{-i w t}; `terms`
// eigenfunctions in each region. Region 1 (r < a, under the body, s = z + h in [0, b], b = h - d):
//   phi1 = (s^2 - r^2 / 2) / (2 b) + sum_n C_n I0(lambda_n r) / I0(lambda_n a) cos(lambda_n s),
// lambda_n = n pi / b; the particular part meets dphi/dz = 1 on the bottom and 0 on the seabed.
// Region 2 (r > a): phi2 = sum_m B_m R_m(r) Z_m(s), R_0 = H0(k0 r) / H0(k0 a) (outgoing),
// R_m = K0(k_m r) / K0(k_m a). At r = a: phi1 = phi2 on s < b (projected on cos(lambda_n s)), and
// dphi2/dr = dphi1/dr on s < b and 0 on the wall (projected on Z_m over the whole depth). The force on
// the bottom, i w rho int phi1 dS = i w A - B, gives A + i B / w = rho int_bottom phi1 dS.
HeaveCoefficients TruncatedCylinderHeave(double a, double d, double h, double omega, int terms) {
  const double nu = omega * omega / kG, b = h - d;
  const int n_count = terms, m_count = terms;
  std::vector<double> lambda(n_count), k(m_count);
  for (int n = 0; n < n_count; ++n) lambda[n] = n * kPi / b;
  k[0] = PropagatingWaveNumber(nu, h);
  for (int m = 1; m < m_count; ++m) k[m] = EvanescentWaveNumber(nu, h, m);

  Eigen::MatrixXcd system = Eigen::MatrixXcd::Zero(n_count + m_count, n_count + m_count);
  Complex h0_at_wall;
  double norm0 = 0;
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n_count + m_count);
  // Unknowns: C_0..C_{N-1}, then B_0..B_{M-1}.
  for (int n = 0; n < n_count; ++n) {  // potential continuity, projected on cos(lambda_n s)
    system(n, n) = (n == 0 ? b : 0.5 * b);
    for (int m = 0; m < m_count; ++m) system(n, n_count + m) = -CouplingIntegral(lambda[n], n, k[m], m == 0, b, h);
    const double sign = (n % 2 == 0) ? 1.0 : -1.0;
    const double particular = (n == 0) ? b * b / 6 - a * a / 4 : sign / (lambda[n] * lambda[n]);
    rhs(n) = -particular;
  }
  for (int m = 0; m < m_count; ++m) {  // radial velocity, projected on Z_m over the whole depth
    const int row = n_count + m;
    const double km = k[m];
    double norm;  // int_0^h Z_m^2 ds
    Complex radial;  // R_m'(a)
    if (m == 0) {
      // (h / 2 + sinh(2 k h) / (4 k)) / cosh^2(k h), in decaying exponentials
      const double e = std::exp(-2 * km * h);
      norm = (2 * h * e + (1 - e * e) / (2 * km)) / ((1 + e) * (1 + e));
      const Complex h0(std::cyl_bessel_j(0, km * a), std::cyl_neumann(0, km * a));
      const Complex h1(std::cyl_bessel_j(1, km * a), std::cyl_neumann(1, km * a));
      radial = -km * h1 / h0;
      h0_at_wall = h0;
      norm0 = norm;
    } else {
      norm = 0.5 * h * (1 + std::sin(2 * km * h) / (2 * km * h));
      radial = -km * std::cyl_bessel_k(1, km * a) / std::cyl_bessel_k(0, km * a);
    }
    system(row, n_count + m) = radial * norm;
    for (int n = 1; n < n_count; ++n) {
      const double ratio = lambda[n] * std::cyl_bessel_i(1, lambda[n] * a) / std::cyl_bessel_i(0, lambda[n] * a);
      system(row, n) = -ratio * CouplingIntegral(lambda[n], n, km, m == 0, b, h);
    }
    rhs(row) = -a / (2 * b) * CouplingIntegral(0.0, 0, km, m == 0, b, h);
  }
  const Eigen::VectorXcd x = system.partialPivLu().solve(rhs);

  Complex integral = kPi * a * a * b / 2 - kPi * std::pow(a, 4) / (8 * b) + x(0) * kPi * a * a;
  for (int n = 1; n < n_count; ++n) {
    const double sign = (n % 2 == 0) ? 1.0 : -1.0;
    const double la = lambda[n] * a;
    integral += x(n) * (sign * 2 * kPi * a * std::cyl_bessel_i(1, la) / (lambda[n] * std::cyl_bessel_i(0, la)));
  }
  return {kRho * integral.real(), kRho * omega * integral.imag(), x(n_count) / h0_at_wall, norm0};
}

// A cylinder of radius 1 m and draft 0.5 m over a 2 m deep bottom: the bottom gap (1.5 m) is the same
// order as the body, so the depth matters (a deep-water solve would miss it), and the first irregular
// frequency (nu a = j01 coth(j01 d / a) = 2.9) lies above the frequencies compared.
constexpr double kRadius = 1.0, kDraft = 0.5, kDepth = 2.0;
constexpr int kReferenceTerms = 160;

TEST(TruncatedCylinderEigenfunctions, ConvergeWithTheNumberOfTerms) {
  // The reference must itself be converged. The edge singularity at the bottom corner makes the series
  // converge algebraically (about 1 / terms: 20, 40, 80, 160 terms change B33 at nu a = 2 by 1.6, 0.8,
  // 0.4 per mil), so 80 and 160 terms must agree to 1e-3, and 160 terms are the reference, good to about
  // 5e-4: far inside the panel method's tolerance. B > 0 as radiation must make it.
  for (double nu_a : {0.3, 1.0, 2.0}) {
    const double w = std::sqrt(nu_a * kG / kRadius);
    const HeaveCoefficients c80 = TruncatedCylinderHeave(kRadius, kDraft, kDepth, w, 80);
    const HeaveCoefficients c160 = TruncatedCylinderHeave(kRadius, kDraft, kDepth, w, kReferenceTerms);
    EXPECT_NEAR(c80.added_mass / c160.added_mass, 1.0, 1e-3) << nu_a;
    EXPECT_NEAR(c80.damping / c160.damping, 1.0, 1e-3) << nu_a;
    EXPECT_GT(c160.damping, 0.0);
  }
}

TEST(TruncatedCylinderEigenfunctions, DampingMatchesTheRadiatedWaveEnergy) {
  // An identity the expansion must obey: the power carried to infinity by its outgoing mode
  // C H0(k0 r) Z_0(s) equals the power B33 |W|^2 / 2 the heaving body puts in (Newman 1977, 6.17). With
  // |H0(k0 R)|^2 -> 2 / (pi k0 R) and the mean flux (1/2) rho w k0 |phi|^2 per unit area, the flux through
  // a far cylinder is 2 rho w |C|^2 N_0, so B33 = 4 rho w |C|^2 N_0. The damping is read off the bottom
  // pressure, the far field off the matching: two different parts of the solution. Tolerance 1e-3
  // (the truncation, as above).
  for (double nu_a : {0.3, 1.0, 2.0}) {
    const double w = std::sqrt(nu_a * kG / kRadius);
    const HeaveCoefficients c = TruncatedCylinderHeave(kRadius, kDraft, kDepth, w, kReferenceTerms);
    const double from_far_field = 4 * kRho * w * std::norm(c.far_field) * c.mode_norm;
    EXPECT_NEAR(from_far_field / c.damping, 1.0, 1e-3) << nu_a;
  }
}

TEST(PanelMethodFiniteDepth, TruncatedCylinderHeaveMatchesTheEigenfunctionSolution) {
  // The panel method (finite-depth Green function) against the expansion over nu a = 0.3-2.0, on two
  // meshes. Measured (panels / series): 840 panels A 0.995-1.011, B 0.912-0.968; 1980 panels A
  // 1.000-1.008, B 0.954-0.987 (4233 panels, too slow to run here: A 1.005-1.009, B 0.978-0.998). The damping error is first
  // order in the panel size and largest at nu a = 2, where B33 is small (the Froude-Krylov and the
  // diffraction heave forces nearly cancel, so the radiated wave is a small difference). Tolerances on
  // the finer mesh: A 2 %, B 6 %; and B must improve with refinement at every frequency.
  FrequencyDomainOptions o;
  o.depth = kDepth;
  o.compute_infinite = false;
  const double nu_a[] = {0.3, 0.7, 1.2, 2.0};
  double coarse_error[4] = {};
  for (double panel_size : {0.3, 0.2}) {
    PanelMeshOptions options;
    options.max_panel_size_m = panel_size;
    const int around = static_cast<int>(7.2 / panel_size);
    // Body axes point down (z positive into the water): the cylinder spans z = -0.2 (above) to kDraft.
    const PanelMesh mesh = BuildWettedPanelMesh(
        MakeCylinder(Vec3(0, 0, kDraft), Vec3(0, 0, -0.2), kRadius, around, 3), options);
    std::printf("  %zu panels\n   nu a   A33 panels / series   B33 panels / series\n", mesh.size());
    for (int i = 0; i < 4; ++i) {
      const double w = std::sqrt(nu_a[i] * kG / kRadius);
      const HeaveCoefficients ref = TruncatedCylinderHeave(kRadius, kDraft, kDepth, w, kReferenceTerms);
      const FrequencySolution s = SolveFrequency(mesh, w, o);
      const double ra = s.added_mass(2, 2) / ref.added_mass, rb = s.radiation_damping(2, 2) / ref.damping;
      std::printf("   %.1f    %.4f                 %.4f\n", nu_a[i], ra, rb);
      EXPECT_NEAR(ra, 1.0, 0.02) << "nu a " << nu_a[i];
      if (panel_size == 0.3) {
        coarse_error[i] = std::abs(rb - 1);
      } else {
        EXPECT_NEAR(rb, 1.0, 0.06) << "nu a " << nu_a[i];
        EXPECT_LT(std::abs(rb - 1), coarse_error[i]) << "nu a " << nu_a[i];
      }
    }
  }
}

}  // namespace
}  // namespace vesselsim::hydro
