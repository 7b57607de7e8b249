// The panel method against known answers: Rankine panel integrals, the free-surface Green function,
// sphere and hemisphere added mass (analytic limits and Hulme 1982), and the identities every correct
// solver obeys (symmetry, B >= 0, Haskind, far-field energy). Meshes are coarse so the suite stays fast;
// each tolerance says what limits it.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "vesselsim/hydro/free_surface_green_function.hpp"
#include "vesselsim/hydro/hull_shapes.hpp"
#include "vesselsim/hydro/impulse_response.hpp"
#include "vesselsim/hydro/panel_method.hpp"
#include "vesselsim/hydro/rankine_panel_integrals.hpp"

namespace vesselsim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1000.0;
constexpr double kG = 9.81;

// A closed UV sphere: `rings` bands from pole to pole (even: the equator is a ring of vertices, so a
// sphere centred on z = 0 cuts into an exact polyhedral hemisphere), `segments` around; CCW from outside.
TriangleMesh MakeUvSphere(const Vec3& c, double a, int rings, int segments) {
  TriangleMesh m;
  m.vertices.push_back(c + Vec3(0, 0, -a));
  for (int i = 1; i < rings; ++i) {
    const double th = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * kPi * j / segments;
      m.vertices.push_back(c + a * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), -std::cos(th)));
    }
  }
  m.vertices.push_back(c + Vec3(0, 0, a));
  const int top = 0, bottom = static_cast<int>(m.vertices.size()) - 1;
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.triangles.push_back({top, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i < rings - 1; ++i) {
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j)});
      m.triangles.push_back({ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  }
  for (int j = 0; j < segments; ++j) m.triangles.push_back({ring(rings - 1, j), ring(rings - 1, j + 1), bottom});
  return m;
}

// The floating hemisphere of radius 1 (centre on the surface), n = quarter rings from pole to equator.
PanelMesh Hemisphere(int n) { return BuildWettedPanelMesh(MakeUvSphere(Vec3::Zero(), 1.0, 2 * n, 4 * n)); }

// ---------------------------------------------------------------------------------------------------
// Rankine panel integrals.

TEST(PanelRankine, ExactIntegralMatchesFineQuadrature) {
  // Reference: the panel split into 200^2 sub-triangles, each by its centroid (error O(h^2) ~ 1e-5 at
  // these distances).
  const Panel panel = MakePanel(Vec3(0, 0, 0), Vec3(1, 0.1, 0.2), Vec3(0.2, 0.9, -0.1));
  for (const Vec3& x : {Vec3(0.3, 0.3, 0.4), Vec3(0.4, 0.3, 0.05), Vec3(-0.5, 1.2, -0.3), Vec3(0.4, 0.35, 0.07)}) {
    const int m = 200;
    double pot = 0;
    Vec3 grad = Vec3::Zero();
    const auto& v = panel.vertices;
    const auto at = [&](int i, int j) { return Vec3(v[0] + (double(i) / m) * (v[1] - v[0]) + (double(j) / m) * (v[2] - v[0])); };
    for (int i = 0; i < m; ++i) {
      for (int j = 0; i + j < m; ++j) {
        for (int up = 0; up < 2; ++up) {
          if (up && i + j + 1 >= m) continue;
          const Panel sub = up ? MakePanel(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)) : MakePanel(at(i, j), at(i + 1, j), at(i, j + 1));
          const Vec3 d = x - sub.centroid;
          pot += sub.area / d.norm();
          grad -= sub.area * d / std::pow(d.norm(), 3);
        }
      }
    }
    const SourcePanelInfluence exact = RankineTriangleExact(panel, x);
    EXPECT_NEAR(exact.potential, pot, 1e-4 * std::abs(pot));
    EXPECT_NEAR((exact.gradient - grad).norm(), 0.0, 1e-3 * grad.norm());
  }
  // On the panel at its centroid: the potential is finite and the normal gradient's principal value 0.
  const SourcePanelInfluence self = RankineTriangleExact(panel, panel.centroid);
  EXPECT_TRUE(std::isfinite(self.potential));
  EXPECT_NEAR(self.gradient.dot(panel.normal), 0.0, 1e-12);
  // Just above the panel the normal derivative tends to -2 pi (the single-layer jump).
  const SourcePanelInfluence above = RankineTriangleExact(panel, panel.centroid + 1e-9 * panel.normal);
  EXPECT_NEAR(above.gradient.dot(panel.normal), -2 * kPi, 1e-6);
}

// ---------------------------------------------------------------------------------------------------
// The free-surface Green function's wave term.

TEST(PanelGreenFunction, StruveSeriesMatchesTables) {
  // Abramowitz & Stegun table 12.1: H0(1) = 0.5686566270, H1(1) = 0.1984573362.
  EXPECT_NEAR(StruveH0(1.0), 0.5686566270, 1e-9);
  EXPECT_NEAR(StruveH1(1.0), 0.1984573362, 1e-9);
}

TEST(PanelGreenFunction, IntegralFormMatchesTheDefiningPrincipalValue) {
  // F = PV int_0^inf e^{tY} J0(tX) / (t - 1) dt by brute force: the pole subtracted on [0, 2] (midpoint
  // rule, 1e5 points) plus the tail to where e^{tY} < e^{-60}; agreement to 1e-6 checks the ODE
  // derivation and Newman's F(X, 0) = -(pi/2)(H0 + Y0) together.
  for (double X : {0.5, 6.0}) {
    for (double Y : {-0.3, -1.0}) {
      const auto f = [&](double t) { return std::exp(t * Y) * std::cyl_bessel_j(0.0, t * X); };
      double pv = 0;
      const int n = 100000;
      const double h = 2.0 / n;
      for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) * h;
        pv += (f(t) - f(1.0)) / (t - 1) * h;
      }
      const double end = 2 + 60 / -Y;
      const int m = 200000;
      const double h2 = (end - 2) / m;
      for (int i = 0; i < m; ++i) {
        const double t = 2 + (i + 0.5) * h2;
        pv += f(t) / (t - 1) * h2;
      }
      EXPECT_NEAR(DirectWaveIntegral(X, Y).F, pv, 1e-6) << "X " << X << " Y " << Y;
    }
  }
}

TEST(PanelGreenFunction, TableAndFarFieldMatchTheDirectIntegrals) {
  // The interpolated table (rho' <= 20) and the far-field series (rho' > 20) against the integral forms,
  // off the grid nodes, to 2e-4 (1 + |value|): the bicubic error near the origin where F - S is only C^1.
  // (X <= 24: the reference's Struve series loses digits beyond.)
  for (double X : {0.013, 0.31, 1.07, 2.71, 7.33, 15.1, 19.3, 24.0}) {
    for (double Y : {0.0, -0.0011, -0.047, -0.41, -1.33, -5.1, -12.2, -25.0}) {
      const WaveIntegralF d = DirectWaveIntegral(X, Y);
      const WaveGreenTerm t = DeepWaterWaveTerm(X, Y);
      EXPECT_NEAR(t.g.real() / 2, d.F, 2e-4 * (1 + std::abs(d.F))) << "X " << X << " Y " << Y;
      EXPECT_NEAR(t.g_X.real() / 2, d.F_X, 2e-4 * (1 + std::abs(d.F_X))) << "X " << X << " Y " << Y;
      // The residue part: 2 pi e^Y J0(X).
      EXPECT_NEAR(t.g.imag(), 2 * kPi * std::exp(Y) * std::cyl_bessel_j(0.0, X), 1e-7);
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// Added mass: analytic limits.

TEST(PanelMethod, DeeplySubmergedSphereHasHalfItsDisplacedMass) {
  // Lamb 1932, section 92: a sphere in unbounded fluid has A = 0.5 rho V in every translation; 10 radii
  // down the free surface changes it by O((a / 2d)^3) ~ 1e-4. Tolerance 5 %: 528 flat panels of a UV
  // sphere overestimate by 2-4 % (first-order discretisation error; see the convergence test).
  const PanelMesh mesh = BuildWettedPanelMesh(MakeUvSphere(Vec3(0, 0, 10), 1.0, 12, 24));
  const Mat6 A = InfiniteFrequencyAddedMass(mesh, kRho);
  const Mat6 A_unbounded = UnboundedAddedMass(mesh, kRho);
  const double half = 0.5 * kRho * 4.0 / 3.0 * kPi;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(A(i, i) / half, 1.0, 0.05) << i;
    EXPECT_NEAR(A(i, i) / A_unbounded(i, i), 1.0, 1e-3) << i;  // the surface is far
  }
  EXPECT_NEAR(A(0, 1) / half, 0.0, 1e-3);
}

TEST(PanelMethod, FloatingHemisphereInfiniteAndZeroFrequencyLimits) {
  // Heave at infinite frequency: phi = 0 on z = 0 continues the hemisphere oddly into a whole sphere
  // moving vertically, so A33 = 0.5 rho V (V the hemisphere's volume). Surge at zero frequency:
  // dphi/dz = 0 continues it evenly into a sphere moving sideways, A11(0) = 0.5 rho V. Surge at infinite
  // frequency: 0.2732 rho V (Hulme 1982, table 2, K a -> inf; Storti & D'Elia 2004). 1107 panels;
  // tolerances 3 %, 3 %, 5 % (measured 1.9 %, 2.6 %, 3.6 % high).
  const PanelMesh mesh = Hemisphere(12);
  const double V = 2.0 / 3.0 * kPi;
  const Mat6 A_inf = InfiniteFrequencyAddedMass(mesh, kRho);
  const Mat6 A_zero = ZeroFrequencyAddedMass(mesh, kRho);
  EXPECT_NEAR(A_inf(2, 2) / (kRho * V), 0.5, 0.5 * 0.03);
  EXPECT_NEAR(A_zero(0, 0) / (kRho * V), 0.5, 0.5 * 0.03);
  EXPECT_NEAR(A_inf(0, 0) / (kRho * V), 0.2732, 0.2732 * 0.05);
  EXPECT_NEAR(A_inf(1, 1), A_inf(0, 0), 0.01 * A_inf(0, 0));  // axisymmetric body
}

TEST(PanelMethod, HemisphereHeaveAddedMassConvergesWithPanelCount) {
  // The error of A33(inf) against 0.5 rho V falls as the panels are refined. Measured (UV hemisphere):
  // 115 panels 1.3 % (a lucky cancellation), 267: 2.4 %, 483: 2.3 %, 1107: 1.9 %, 1987: 1.6 % -- slower
  // than first order in the panel size; the test asserts the trend from 267 to 1107 panels.
  const double V = 2.0 / 3.0 * kPi;
  std::vector<double> errors;
  std::printf("  panels  A33_inf/(rho V)  error\n");
  for (int n : {6, 8, 12}) {
    const PanelMesh mesh = Hemisphere(n);
    const double a33 = InfiniteFrequencyAddedMass(mesh, kRho)(2, 2) / (kRho * V);
    errors.push_back(std::abs(a33 / 0.5 - 1));
    std::printf("  %6zu  %.4f           %.2f %%\n", mesh.size(), a33, 100 * errors.back());
  }
  EXPECT_LT(errors[2], errors[1]);
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], 0.025);
}

TEST(PanelMethod, ThinDiscAtTheSurfaceHeavesWithFourThirdsRhoACubed) {
  // A disc of radius a on the surface at infinite frequency is half the unbounded disc (8/3 rho a^3,
  // Lamb 1932 section 108): (4/3) rho a^3. The disc as a body: a vertical cylinder of draft T = 0.02 a
  // (phi = 0 on z = 0 mirrors it into a disc of thickness 2T, whose added mass exceeds the infinitely thin
  // disc's by O(T / a)); flat panels cannot resolve the edge singularity either. Tolerance 6 %.
  const double a = 1.0;
  PanelMeshOptions options;
  options.max_panel_size_m = 0.2;
  const PanelMesh mesh = BuildWettedPanelMesh(MakeCylinder(Vec3(0, 0, 0.02 * a), Vec3(0, 0, -0.5), a, 40, 1), options);
  const Mat6 A = InfiniteFrequencyAddedMass(mesh, kRho);
  std::printf("  disc: %zu panels, A33 / (4/3 rho a^3) = %.4f\n", mesh.size(), A(2, 2) / (4.0 / 3.0 * kRho));
  EXPECT_NEAR(A(2, 2) / (4.0 / 3.0 * kRho * a * a * a), 1.0, 0.06);
}

// ---------------------------------------------------------------------------------------------------
// Finite frequency: the floating hemisphere, solved once for the suite.

class PanelHemisphereWaves : public ::testing::Test {
 protected:
  static constexpr int kDirections = 16;
  // Hulme 1982, table 2 (surge) and table 1 (heave) at the same K a: A / (rho V), B / (rho V w).
  struct Case {
    double ka, A11, B11, A33, B33;
  };
  static inline const Case kHulme[] = {{0.2, 0.5515, 0.0082, 0.7938, 0.2793},
                                       {0.5, 0.6439, 0.0987, 0.5861, 0.3391},
                                       {1.0, 0.5740, 0.3535, 0.4284, 0.2484},
                                       {1.2, 0.4860, 0.3978, 0.4047, 0.2096}};
  static void SetUpTestSuite() {
    mesh_ = new PanelMesh(Hemisphere(8));
    FrequencyDomainOptions o;
    for (int d = 0; d < kDirections; ++d) o.wave_direction.push_back(2 * kPi * d / kDirections);
    solutions_ = new std::vector<FrequencySolution>;
    for (const Case& c : kHulme) solutions_->push_back(SolveFrequency(*mesh_, std::sqrt(c.ka * kG), o));
  }
  static void TearDownTestSuite() {
    delete mesh_;
    delete solutions_;
  }
  static inline PanelMesh* mesh_ = nullptr;
  static inline std::vector<FrequencySolution>* solutions_ = nullptr;
  static constexpr double kVolume = 2.0 / 3.0 * kPi;
};

TEST_F(PanelHemisphereWaves, SurgeAddedMassAndDampingMatchHulme1982) {
  // Hulme 1982, "The wave forces acting on a floating hemisphere undergoing forced periodic
  // oscillations", J. Fluid Mech. 121, table 2. 483 panels: within 5 % (measured 2-3.5 % high, the same
  // discretisation excess as A_inf above).
  for (std::size_t i = 0; i < solutions_->size(); ++i) {
    const auto& s = (*solutions_)[i];
    const auto& c = kHulme[i];
    EXPECT_NEAR(s.added_mass(0, 0) / (kRho * kVolume), c.A11, 0.05 * c.A11) << "ka " << c.ka;
    EXPECT_NEAR(s.radiation_damping(0, 0) / (kRho * kVolume * s.omega), c.B11, 0.05 * c.B11) << "ka " << c.ka;
  }
}

TEST_F(PanelHemisphereWaves, HeaveAddedMassAndDampingMatchHulme1982) {
  // Hulme 1982, J. Fluid Mech. 121, table 1 (heave), over K a = 0.2-1.2: the rise of the added mass from
  // its infinite-frequency 0.5 and the damping peak near K a = 0.5. 483 panels: added mass within 4 %
  // (measured 1.6-2.4 % high, the flat panels' excess volume seen in A_inf above), damping within 3 %
  // (measured 0.0-1.0 %).
  std::printf("    K a   A33/(rho V)  Hulme    B33/(rho V w)  Hulme\n");
  for (std::size_t i = 0; i < solutions_->size(); ++i) {
    const auto& s = (*solutions_)[i];
    const auto& c = kHulme[i];
    const double a33 = s.added_mass(2, 2) / (kRho * kVolume);
    const double b33 = s.radiation_damping(2, 2) / (kRho * kVolume * s.omega);
    std::printf("    %.1f   %.4f       %.4f   %.4f         %.4f\n", c.ka, a33, c.A33, b33, c.B33);
    EXPECT_NEAR(a33, c.A33, 0.04 * c.A33) << "ka " << c.ka;
    EXPECT_NEAR(b33, c.B33, 0.03 * c.B33) << "ka " << c.ka;
  }
}

TEST_F(PanelHemisphereWaves, HeaveTendsToItsLimitsAndCoefficientsAreSymmetricAndDissipative) {
  for (const auto& s : *solutions_) {
    const Mat6& A = s.added_mass;
    const Mat6& B = s.radiation_damping;
    // Reciprocity (Newman 1977, 6.13): A and B symmetric. The collocation matrices are not, so the
    // discrete coupling terms agree to the discretisation error: 3 % of sqrt(A_ii A_jj). Translations
    // only: on a hemisphere about its centre r x n = 0, so the rotational modes are pure mesh noise
    // (the box test below checks them).
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < i; ++j) {
        const double scale_a = std::sqrt(std::abs(A(i, i) * A(j, j))) + 1e-9;
        const double scale_b = std::sqrt(std::abs(B(i, i) * B(j, j))) + 1e-9 * kRho * s.omega;
        EXPECT_NEAR(A(i, j), A(j, i), 0.03 * scale_a) << i << j;
        EXPECT_NEAR(B(i, j), B(j, i), 0.03 * scale_b) << i << j;
      }
    }
    // Energy: the symmetric part of B is positive semi-definite.
    const Eigen::Matrix3d sym = 0.5 * (B.topLeftCorner<3, 3>() + B.topLeftCorner<3, 3>().transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sym);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-3 * eig.eigenvalues().maxCoeff());
    EXPECT_GT(B(2, 2), 0.0);
    // Heave lies between its limits' neighbourhood: A33(w) < A33(0) side and above 0.3 rho V here.
    EXPECT_GT(A(2, 2) / (kRho * kVolume), 0.3);
  }
}

TEST(PanelMethod, BoxCoefficientsAreSymmetricAndDissipativeInAllSixModes) {
  // A box barge 1.2 x 0.6 m, draft 0.25 m, about a point 0.1 m above the waterline (so every rotation
  // radiates): A, B symmetric to 10 % of sqrt(A_ii A_jj) and B positive semi-definite, at k L = 1.5
  // and 4. The collocation matrices are not symmetric; the asymmetry lives in the small surge-pitch
  // coupling next to the sharp bilge edges and falls with refinement (k L = 1.5, B40 vs B04: 28 % of
  // B40 at 1096 panels, 16 % at 2188, 14 % at 3780; of sqrt(B00 B44) 7 %, 3.7 %, 3.5 %).
  PanelMeshOptions options;
  options.max_panel_size_m = 0.2;
  TriangleMesh box = MakeBox(Vec3(0.1, 0.05, 0.0), Vec3(1.2, 0.6, 0.5), 2);
  box.Transform(Mat3::Identity(), Vec3(0, 0, 0.1));  // centre at z = 0.1: draft 0.35 - 0.1 = 0.25 m
  const PanelMesh mesh = BuildWettedPanelMesh(box, options);
  FrequencyDomainOptions o;
  for (double kL : {1.5, 4.0}) {
    const FrequencySolution s = SolveFrequency(mesh, std::sqrt(kL / 1.2 * kG), o);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < i; ++j) {
        const double scale_a = std::sqrt(std::abs(s.added_mass(i, i) * s.added_mass(j, j)));
        const double scale_b = std::sqrt(std::abs(s.radiation_damping(i, i) * s.radiation_damping(j, j)));
        EXPECT_NEAR(s.added_mass(i, j), s.added_mass(j, i), 0.10 * scale_a + 1e-9) << i << j;
        EXPECT_NEAR(s.radiation_damping(i, j), s.radiation_damping(j, i), 0.10 * scale_b + 1e-9) << i << j;
      }
    }
    const Mat6 sym = 0.5 * (s.radiation_damping + s.radiation_damping.transpose());
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(sym);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-3 * eig.eigenvalues().maxCoeff()) << "kL " << kL;
  }
}

TEST_F(PanelHemisphereWaves, HaskindExcitationMatchesTheDiffractionSolution) {
  // Haskind relation (Newman 1962): the excitation from the radiation potentials equals the direct
  // Froude-Krylov + diffraction force. Discretely the two differ by the discretisation error: 1 % of |X|.
  for (const auto& s : *solutions_) {
    for (int d = 0; d < kDirections; d += 3) {
      const ComplexVec6 direct = s.froude_krylov[d] + s.diffraction[d];
      for (int j : {0, 1, 2}) {
        const double scale = std::abs(direct(2)) + std::abs(direct(0)) + std::abs(direct(1));
        EXPECT_NEAR(std::abs(direct(j) - s.haskind[d](j)), 0.0, 0.01 * scale) << "w " << s.omega << " dir " << d << " j " << j;
      }
    }
  }
}

TEST_F(PanelHemisphereWaves, FarFieldEnergyRelatesDampingToExcitation) {
  // Newman 1977 (Marine Hydrodynamics, 6.18) in deep water: B_jj = k / (8 pi rho g C_g) int_0^2pi
  // |X_j(b)|^2 db with X per metre of wave amplitude and C_g = g / (2 w). The 16-direction trapezoid rule
  // is spectrally accurate for this smooth periodic integrand; the rest is discretisation: 5 % (measured
  // 3-3.5 % low in surge, B from the radiation solve and X from the diffraction solve).
  for (const auto& s : *solutions_) {
    const double cg = kG / (2 * s.omega);
    for (int j : {0, 2}) {
      double integral = 0;
      for (int d = 0; d < kDirections; ++d) integral += std::norm((s.froude_krylov[d] + s.diffraction[d])(j));
      integral *= 2 * kPi / kDirections;
      const double predicted = s.k / (8 * kPi * kRho * kG * cg) * integral;
      EXPECT_NEAR(predicted / s.radiation_damping(j, j), 1.0, 0.05) << "w " << s.omega << " j " << j;
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// Reference point and axes.

TEST(PanelMethod, ShiftAndRotationMatchTheMovedMesh) {
  // Moving the body in E (horizontally: the free surface is unchanged) and re-solving must equal
  // moving the reference point (ShiftReferencePoint); yawing it 90 degrees must equal RotateToBodyAxes.
  // Same panels, so equal to round-off and LU error: 1e-8 relative.
  const TriangleMesh box = MakeBox(Vec3(0, 0, 0.1), Vec3(1.2, 0.6, 0.5), 2);
  HydrodynamicCoefficients here;
  here.added_mass_infinite = InfiniteFrequencyAddedMass(BuildWettedPanelMesh(box), kRho);
  here.has_infinite = true;

  TriangleMesh moved = box;
  const Vec3 d(0.7, -0.4, 0.0);
  moved.Transform(Mat3::Identity(), d);
  const Mat6 A_moved = InfiniteFrequencyAddedMass(BuildWettedPanelMesh(moved), kRho);  // about E's origin = body - d
  const HydrodynamicCoefficients shifted = ShiftReferencePoint(here, -d);
  const double scale = here.added_mass_infinite.norm();
  EXPECT_NEAR((shifted.added_mass_infinite - A_moved).norm(), 0.0, 1e-8 * scale);
  EXPECT_NEAR((ShiftReferencePoint(shifted, Vec3::Zero()).added_mass_infinite - here.added_mass_infinite).norm(), 0.0,
              1e-12 * scale);

  TriangleMesh yawed = box;
  const Mat3 R_EB = Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()).toRotationMatrix();
  yawed.Transform(R_EB, Vec3::Zero());
  HydrodynamicCoefficients yawed_E;
  yawed_E.added_mass_infinite = InfiniteFrequencyAddedMass(BuildWettedPanelMesh(yawed), kRho);
  const HydrodynamicCoefficients back = RotateToBodyAxes(yawed_E, R_EB);
  EXPECT_NEAR((back.added_mass_infinite - here.added_mass_infinite).norm(), 0.0, 1e-8 * scale);
}

TEST(PanelMethod, SweepFillsTheSharedCoefficientsAndRejectsADepthAtTheKeel) {
  const PanelMesh mesh = Hemisphere(4);
  FrequencyDomainOptions o;
  o.omega = {1.0, 2.0, 3.0};
  o.wave_direction = {0.0, kPi / 2};
  const HydrodynamicCoefficients c = ComputeHydrodynamicCoefficients(mesh, o);
  ASSERT_EQ(c.added_mass.size(), 3u);
  ASSERT_EQ(c.excitation.size(), 3u);
  ASSERT_EQ(c.excitation[0].size(), 2u);
  ASSERT_EQ(c.irregular.size(), 3u);
  EXPECT_TRUE(c.has_infinite && c.has_zero);
  EXPECT_EQ(c.panels, static_cast<int>(mesh.size()));
  // Below the first irregular frequency of the hemisphere (K a about 2.5-3): nothing flagged.
  for (bool flag : c.irregular) EXPECT_FALSE(flag);
  // Excitation = Froude-Krylov + diffraction.
  EXPECT_NEAR(std::abs(c.excitation[1][0](0) - c.froude_krylov[1][0](0) - c.diffraction[1][0](0)), 0.0, 1e-9);
  // Finite depth: any depth below the keel (here 1 m deep) is solved, without A(0) (undefined there);
  // a depth at or above the keel is rejected.
  o.depth = 1.5;
  const HydrodynamicCoefficients shallow = ComputeHydrodynamicCoefficients(mesh, o);
  EXPECT_TRUE(shallow.has_infinite);
  EXPECT_FALSE(shallow.has_zero);
  EXPECT_EQ(shallow.depth, 1.5);
  o.depth = 1.0;
  EXPECT_THROW(ComputeHydrodynamicCoefficients(mesh, o), std::invalid_argument);
  o.depth = 0.5;
  EXPECT_THROW(ComputeHydrodynamicCoefficients(mesh, o), std::invalid_argument);
  EXPECT_THROW(SolveFrequency(mesh, 1.0, o), std::invalid_argument);
  EXPECT_THROW(InfiniteFrequencyAddedMass(mesh, kRho, 2, 0.5), std::invalid_argument);
  o.depth = std::numeric_limits<double>::infinity();
  o.omega = {2.0, 1.0};
  EXPECT_THROW(ComputeHydrodynamicCoefficients(mesh, o), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------
// Finite depth: the floating hemisphere (radius a = 1 m) over a bottom at h = 2 a, solved once.

class PanelHemisphereFiniteDepth : public ::testing::Test {
 protected:
  static constexpr int kDirections = 16;
  static constexpr double kDepth = 2.0;
  static constexpr double kKh[] = {0.5, 1.0, 2.0};  // k h: shallow to intermediate water
  static void SetUpTestSuite() {
    mesh_ = new PanelMesh(Hemisphere(8));
    FrequencyDomainOptions o;
    o.depth = kDepth;
    for (int d = 0; d < kDirections; ++d) o.wave_direction.push_back(2 * kPi * d / kDirections);
    solutions_ = new std::vector<FrequencySolution>;
    for (double kh : kKh) {
      const double k = kh / kDepth;
      solutions_->push_back(SolveFrequency(*mesh_, std::sqrt(kG * k * std::tanh(kh)), o));
    }
  }
  static void TearDownTestSuite() {
    delete mesh_;
    delete solutions_;
  }
  static inline PanelMesh* mesh_ = nullptr;
  static inline std::vector<FrequencySolution>* solutions_ = nullptr;
};

TEST_F(PanelHemisphereFiniteDepth, WaveNumberIsTheFiniteDepthOne) {
  for (std::size_t i = 0; i < solutions_->size(); ++i) {
    EXPECT_NEAR((*solutions_)[i].k * kDepth, kKh[i], 1e-9);
    EXPECT_EQ((*solutions_)[i].depth, kDepth);
  }
}

TEST_F(PanelHemisphereFiniteDepth, HaskindExcitationMatchesTheDiffractionSolution) {
  // Haskind (Newman 1962) holds at any depth once phi_0 is the finite-depth incident wave (cosh): the
  // excitation from the radiation potentials equals the direct FK + diffraction force to the
  // discretisation error, 1 % of |X| as in deep water.
  for (const auto& s : *solutions_) {
    for (int d = 0; d < kDirections; d += 3) {
      const ComplexVec6 direct = s.froude_krylov[d] + s.diffraction[d];
      const double scale = std::abs(direct(0)) + std::abs(direct(1)) + std::abs(direct(2));
      for (int j : {0, 1, 2}) {
        EXPECT_NEAR(std::abs(direct(j) - s.haskind[d](j)), 0.0, 0.01 * scale) << "kh " << s.k * kDepth << " j " << j;
      }
    }
  }
}

TEST_F(PanelHemisphereFiniteDepth, FarFieldEnergyUsesTheFiniteDepthGroupVelocity) {
  // The energy radiated equals the power of the far-field waves (Newman 1976, "The interaction of
  // stationary vessels with regular waves", 11th Symp. Naval Hydrodynamics; Mei, Stiassnie & Yue 2005,
  // 8.6): with the outgoing wave ~ cosh k(z + h) / cosh(k h) and the flux of a wave of amplitude a,
  // (1/2) rho g a^2 C_g per unit crest, the Haskind form of the radiated amplitude gives
  //   B_jj = k / (8 pi rho g C_g) int_0^2pi |X_j(b)|^2 db,   C_g = (w / 2k) (1 + 2 k h / sinh 2 k h),
  // the deep-water relation with k and C_g of the finite depth. 5 % as in deep water (B from the
  // radiation solve, X from the diffraction solve; 16 directions are spectrally accurate; measured 2.5-3.2 %
  // low, as in deep water). The deep-water C_g = g / (2 w) and k = w^2 / g would be off by more than 10 %
  // at k h = 0.5 and 1 (measured 12 % at k h = 1): the test tells them apart.
  for (const auto& s : *solutions_) {
    const double kh = s.k * kDepth;
    const double cg = s.omega / (2 * s.k) * (1 + 2 * kh / std::sinh(2 * kh));
    for (int j : {0, 2}) {
      double integral = 0;
      for (int d = 0; d < kDirections; ++d) integral += std::norm((s.froude_krylov[d] + s.diffraction[d])(j));
      integral *= 2 * kPi / kDirections;
      const double predicted = s.k / (8 * kPi * kRho * kG * cg) * integral;
      std::printf("  k h %.2f j %d: B = %.6g, far field %.6g (ratio %.4f)\n", kh, j, s.radiation_damping(j, j), predicted,
                  predicted / s.radiation_damping(j, j));
      EXPECT_NEAR(predicted / s.radiation_damping(j, j), 1.0, 0.05) << "kh " << kh << " j " << j;
      const double deep_k = s.omega * s.omega / kG, deep_cg = kG / (2 * s.omega);
      const double deep_predicted = deep_k / (8 * kPi * kRho * kG * deep_cg) * integral;
      if (kh < 1.5) {
        EXPECT_GT(std::abs(deep_predicted / s.radiation_damping(j, j) - 1.0), 0.10) << "kh " << kh;
      }
    }
  }
}

TEST(PanelMethodFiniteDepth, TendsToDeepWaterAsTheBottomRecedes) {
  // The hemisphere (a = 1 m) at K a = 0.5 and 1.0 over h = 5, 10, 40 m against deep water: the bottom's
  // effect on A and B must fall with h and be within 1 % of the deep values at h = 40 a (measured: 3 %
  // at h = 5 m, 2e-3 at 10 m, 1e-5 at 40 m in heave at K a = 0.5).
  const PanelMesh mesh = Hemisphere(5);
  FrequencyDomainOptions deep;
  for (double Ka : {0.5, 1.0}) {
    const double w = std::sqrt(Ka * kG);
    const FrequencySolution d = SolveFrequency(mesh, w, deep);
    double last = 1e300;
    for (double h : {5.0, 10.0, 40.0}) {
      FrequencyDomainOptions o;
      o.depth = h;
      const FrequencySolution f = SolveFrequency(mesh, w, o);
      const double diff = std::max(std::abs(f.added_mass(2, 2) / d.added_mass(2, 2) - 1),
                                   std::abs(f.radiation_damping(2, 2) / d.radiation_damping(2, 2) - 1));
      const double diff_surge = std::max(std::abs(f.added_mass(0, 0) / d.added_mass(0, 0) - 1),
                                         std::abs(f.radiation_damping(0, 0) / d.radiation_damping(0, 0) - 1));
      std::printf("  K a %.1f h %4.0f: heave %.2e surge %.2e relative to deep water\n", Ka, h, diff, diff_surge);
      EXPECT_LT(std::max(diff, diff_surge), last * 1.0001) << "h " << h;
      last = std::max(diff, diff_surge);
    }
    EXPECT_LT(last, 0.01);
  }
}

TEST(PanelMethodFiniteDepth, InfiniteFrequencyAddedMassAgreesWithOgilviesEstimate) {
  // Kramers-Kronig in finite depth, read as Ogilvie 1964's relation (impulse_response.hpp, (4)): from
  // A(w) and B(w) alone the kernel estimates A_inf, which must equal the A_inf of the phi = 0 surface
  // over the same bottom (finite_depth_green_function.hpp, infinite frequency) and differ from the
  // deep-water A_inf. The hemisphere (a = 1 m) over h = 1.5 m, 36 frequencies up to K a = 6; tolerance
  // 3 % of A33_inf (measured 1.4 %; the bottom raises A33_inf by 21 % here): the table's truncation (B
  // beyond the last omega by its w^-2 tail) and the coarse mesh's irregular-frequency neighbourhood
  // (flagged frequencies are left out).
  const PanelMesh mesh = Hemisphere(5);
  FrequencyDomainOptions o;
  o.depth = 1.5;
  for (int i = 0; i < 36; ++i) o.omega.push_back(0.15 + i * (std::sqrt(6 * kG) - 0.15) / 35);
  o.wave_direction = {0.0};
  o.compute_infinite = false;
  const HydrodynamicCoefficients table = ComputeHydrodynamicCoefficients(mesh, o);
  const RadiationKernel kernel = ComputeRadiationKernel(table);
  ASSERT_TRUE(kernel.infinite_estimated);
  const Mat6 a_inf = InfiniteFrequencyAddedMass(mesh, kRho, 2, o.depth);
  const Mat6 a_inf_deep = InfiniteFrequencyAddedMass(mesh, kRho, 2);
  std::printf("  A33_inf: Ogilvie %.2f (spread %.2f), finite depth %.2f, deep %.2f kg\n", kernel.added_mass_infinite(2, 2),
              kernel.infinite_spread(2, 2), a_inf(2, 2), a_inf_deep(2, 2));
  EXPECT_NEAR(kernel.added_mass_infinite(2, 2), a_inf(2, 2), 0.03 * a_inf(2, 2));
  EXPECT_GT(std::abs(a_inf(2, 2) - a_inf_deep(2, 2)), 0.03 * a_inf(2, 2));
}

}  // namespace
}  // namespace vesselsim::hydro
