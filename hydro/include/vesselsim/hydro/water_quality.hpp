#pragma once
// The river's chemistry and bed, as the boat's probes meet them.
//
// Field: a background value of each parameter, plus a linear gradient in north and east, plus a
// linear drift in time, plus outfalls. An outfall discharges Q [m^3/s] of effluent of its own
// composition into a river of depth h flowing at U; downstream (x along the current, y across) the
// depth-averaged effluent fraction of a continuous point source with transverse turbulent diffusion
// D_y is (Fischer et al. 1979, Mixing in Inland and Coastal Waters, eq. 5.7, image sources ignored)
//   f(x, y) = Q / (h sqrt(4 pi D_y U x)) exp(-U y^2 / (4 D_y x)),   x > 0, capped at 1,
// and the water is (1 - f) river + f effluent: linear in temperature, EC at 25 C, DO, TSS, BOD, COD
// and NH3-N; pH mixes as hydrogen-ion activity, pH = -log10((1 - f) 10^-pH_r + f 10^-pH_e)
// (no buffering: an upper bound on the pH change).
//
// Conductivity to 25 C (REFERENCES.md): linear kappa_25 = kappa_T / (1 + alpha (T - 25)), and the
// ISO 7888 natural-water correction kappa_25 = f_25(T) kappa_T with
//   f_25 = [(1 - a) + a eta^n] 1.116,  eta = A + exp(B + C / (T + D)) (viscosity ratio fit).
// pH electrode (Nernst): slope 2.303 R T / F = 0.19842 (T + 273.15) mV per pH unit.
//
// Bathymetry: a river channel whose centre line runs through `centre` along `direction`; depth
// d(c) = d_max (1 - (c / half_width)^2) + d_bank at cross-channel distance c, at least `minimum`.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vesselsim::hydro {

// One set of the water-quality parameters, SI-adjacent units as field teams report them.
struct WaterSample {
  double temperature_c = 28;     // [deg C]
  double ph = 7;                 // [-]
  double ec25_uS_cm = 100;       // [uS/cm] conductivity referred to 25 C
  double do_mg_l = 7;            // [mg/L] dissolved oxygen
  double tss_mg_l = 20;          // [mg/L] total suspended solids
  double turbidity_ntu = 10;     // [NTU]
  double bod_mg_l = 2;           // [mg/L]
  double cod_mg_l = 10;          // [mg/L]
  double an_mg_l = 0.1;          // [mg/L] ammoniacal nitrogen
};

// Names of the parameters, in the order of WaterSample, and access by index (for gradients).
const std::vector<std::string>& WaterParameterNames();
double& Parameter(WaterSample& s, std::size_t i);
double Parameter(const WaterSample& s, std::size_t i);

struct Outfall {
  std::string name;
  Eigen::Vector2d position_N = Eigen::Vector2d::Zero();  // [m] north, east
  double discharge = 0.01;                               // Q [m^3/s]
  WaterSample effluent;
};

struct WaterQualitySpec {
  WaterSample background;
  std::vector<double> gradient_north, gradient_east, rate;  // per parameter: [unit/m], [unit/m], [unit/s]
  std::vector<Outfall> outfalls;
  double mixing_depth = 1.0;        // h [m]
  double transverse_diffusion = 0.05;  // D_y [m^2/s] (0.6 h u*, Fischer: 0.03-0.1 for a small river)
};

// Copyable value; Sample is pure.
class WaterQualityField {
 public:
  WaterQualityField(WaterQualitySpec spec, Eigen::Vector2d current_N);
  WaterSample Sample(const Eigen::Vector2d& p_N, double t) const;
  // The effluent fraction of one outfall at a point.
  double EffluentFraction(const Outfall& o, const Eigen::Vector2d& p_N) const;
  const WaterQualitySpec& spec() const { return spec_; }

 private:
  WaterQualitySpec spec_;
  Eigen::Vector2d current_N_;
};

struct Bathymetry {
  Eigen::Vector2d centre_N = Eigen::Vector2d::Zero();  // [m] a point on the channel centre line
  double direction = 0;      // [rad] of the centre line, clockwise from north
  double half_width = 15;    // [m]
  double max_depth = 2.0;    // [m] at the centre, above the bank depth
  double bank_depth = 0.2;   // [m] at the edges
  double minimum = 0.0;      // [m] (0: dry land beyond the banks)
  double DepthAt(const Eigen::Vector2d& p_N) const;
};

double LinearEc25(double ec_uS_cm, double temperature_c, double alpha = 0.02);
double Iso7888Factor(double temperature_c);  // f_25
double Iso7888Ec25(double ec_uS_cm, double temperature_c);
// The conductivity a probe sees at temperature T for water of ec25 (the inverse of ISO 7888).
double EcAtTemperature(double ec25_uS_cm, double temperature_c);
double NernstSlope_mV(double temperature_c);

}  // namespace vesselsim::hydro
