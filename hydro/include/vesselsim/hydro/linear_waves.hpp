#pragma once
// Linear (Airy) waves: regular waves and irregular seas as sums of components (REFERENCES.md, Waves).
//
// Component i: zeta_i = a_i cos(theta_i), theta_i = w_i t - k_i (x cos b_i + y sin b_i) + phi_i, with
// b_i the direction the component travels toward (clockwise from north) and w_i^2 = g k_i tanh(k_i h).
// Below the mean level, at depth z (NED, z > 0), the dynamic pressure head and the orbital velocity are
//   q_i = a_i cos(theta_i) cosh(k (h - z)) / cosh(k h),
//   u_i = a_i w_i cosh(k (h - z)) / sinh(k h) cos(theta_i) along b_i,
//   w_up_i = a_i w_i sinh(k (h - z)) / sinh(k h) sin(theta_i)
// (Airy theory, e.g. Faltinsen 1990, Sea Loads on Ships and Offshore Structures, table 2.1). Between the
// mean level and a crest (z < 0) the same expressions are continued analytically: that keeps the field
// smooth and the total head z + q = zeta + O(k zeta^2) zero at the surface to first order, which is what
// linear theory can claim there.
#include <cstdint>
#include <string>
#include <vector>

#include "vesselsim/hydro/wave_field.hpp"
#include "vesselsim/hydro/wave_sums.hpp"

namespace vesselsim::hydro {

struct WaveComponent {
  double amplitude = 0;  // a [m]
  double omega = 0;      // w [rad/s]
  double k = 0;          // wave number [rad/m]
  double direction = 0;  // b [rad], toward which the component travels, clockwise from north
  double phase = 0;      // phi [rad]
};

// Wave number from the finite-depth dispersion relation w^2 = g k tanh(k h), by Newton's method
// (depth <= 0 or infinite: deep water, k = w^2 / g).
double WaveNumber(double omega, double depth, double g);

// One-sided spectra S(w) [m^2 s / rad] (REFERENCES.md; Fossen MSS waveSpectrum.m, DNV-RP-C205 3.5.5).
double PiersonMoskowitz(double omega, double hs, double tp);
double Jonswap(double omega, double hs, double tp, double gamma);

// How a sea is drawn from its spectrum.
struct SeaSpec {
  std::string spectrum = "jonswap";  // pierson_moskowitz, jonswap or table
  double hs = 0;                     // [m] significant wave height (unused for a table)
  double tp = 0;                     // [s] peak period (unused for a table)
  double gamma = 3.3;                // JONSWAP peak enhancement
  std::vector<double> table_omega, table_density;  // a user spectrum: w [rad/s], S(w) [m^2 s/rad]
  double direction = 0;              // [rad] mean direction of travel, clockwise from north
  double spreading = 0;              // s of cos^2s((b - b0) / 2); 0 means long-crested
  int components = 64;
  double omega_min_factor = 0.5;     // frequency band [f_min, f_max] w_p
  double omega_max_factor = 3.0;
  std::uint64_t seed = 1;
};

// Components with frequencies in equal bins, jittered within each bin (so the record does not repeat),
// amplitudes a = sqrt(2 S(w) dw), phases uniform, directions drawn from the spreading function; all
// random numbers from `seed`.
std::vector<WaveComponent> DrawSea(const SeaSpec& sea, double depth, double g);

// The sum of components over water of depth `depth`, ramped in over `ramp_time` with
// (1 - cos(pi t / T)) / 2 so a run does not start with a shock. Not copyable (WaveField): each field
// has its own Id.
class LinearWaveField final : public WaveField {
 public:
  LinearWaveField(std::vector<WaveComponent> components, double depth, double ramp_time);

  double Elevation(double x, double y, double t) const override;
  double DynamicHead(const Vec3& p_N, double t) const override;
  Vec3 Velocity(const Vec3& p_N, double t) const override;
  WaveExpansion Expand(const Vec3& p_N, double t) const override;
  WaveExpansion ExpandBand(const Vec3& p_N, double t, const ComponentBand& band) const override;
  bool ExpandBandInTime(const Vec3& p_N, double t0, const ComponentBand& band, WaveExpansionInTime* e) const override;
  WaveExpansion ExpandToFirstOrder(const Vec3& p_N, double t) const override;
  bool ExpandToFirstOrderInTime(const Vec3& p_N, double t0, WaveExpansionInTime* e) const override;
  bool ExpandBandInTimeOnLattice(const LatticePoint& point, const ComponentBand& band, LatticeRows& rows,
                                 WaveExpansionInTime* e) const override;
  bool ExpandToFirstOrderInTimeOnLattice(const LatticePoint& point, LatticeRows& rows,
                                         WaveExpansionInTime* e) const override;
  void Heads(const double* x, const double* y, const double* z, std::size_t n, double t, double* zeta,
             double* q) const override;
  double MaxElevation() const override { return max_elevation_; }
  double MaxElevationNear(double x, double y, double t, double radius, double half_interval) const override;

  // In order of increasing wave number (the constructor sorts them): the order of ComponentBand.
  const std::vector<WaveComponent>& components() const { return components_; }
  // The components as the SIMD sums take them (wave_sums.hpp).
  const detail::ComponentTable& table() const { return table_; }
  double Ramp(double t) const override;
  // Spectral moment m0 = sum a^2 / 2 and Hs = 4 sqrt(m0) of the components (REFERENCES.md).
  double SignificantHeight() const;
  // The amplitude-weighted cubic mean frequency (sum a w^3 / sum a)^(1/3) [rad/s], at which the
  // components' (w dt)^3 terms add up as they would at one frequency (the stations' reuse interval,
  // sim/model_compiler.cpp); 0 without components.
  double MeanCubicFrequency() const;
  double depth() const { return depth_; }  // [m] of water (infinite: deep)

 private:
  // Per component, what does not change with time or place: direction cosines, wave-number components,
  // and e^{-2 k h} of the depth profiles (0 in deep water).
  struct Constants {
    double cb, sb, kx, ky, bottom;
  };
  // Depth profiles at NED depth z (see linear_waves.cpp).
  struct Profile {
    double ch, sh, cs, ss;
  };
  Profile DepthProfile(const WaveComponent& c, const Constants& k, double z) const;
  // The table's columns of a band, less its decayed components, and the band's first component in the
  // table; false when none is left.
  bool BandTable(const ComponentBand& band, detail::ComponentArrays* arrays, std::size_t* band_begin = nullptr) const;
  // The rows of every component at a lattice point (LatticeRows).
  detail::LatticePhasors PhasorsAt(const LatticePoint& point, LatticeRows& rows) const;
  std::vector<WaveComponent> components_;
  std::vector<Constants> constants_;
  // The same components laid out for the SIMD sums of Expand (hydro/wave_sums.hpp).
  detail::ComponentTable table_;
  double depth_, ramp_time_, max_elevation_;
};

}  // namespace vesselsim::hydro
