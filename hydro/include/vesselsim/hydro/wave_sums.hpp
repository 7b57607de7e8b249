#pragma once
// The sums over wave components behind LinearWaveField::Expand: the elevation, the dynamic head and
// the orbital velocity at one point with their derivatives (linear_waves.cpp turns them into a
// WaveExpansion). This loop is what irregular seas cost (bench/wave_run_bench.cpp, bench/chop_bench.cpp),
// so it runs over a table of components laid out for SIMD: one kernel body (wave_sums_kernel.inl)
// compiled for plain doubles and, where the CPU has AVX2 and FMA, for lanes of four components with
// SLEEF's vector sin/cos and exp (chosen once, at the first call). On a lattice the sin/cos and exp
// come from rows its points share instead (LatticePhasors), and only the sums' arithmetic is left.
//
// Plain pointers and doubles only: the AVX2 translation unit must not instantiate any inline function
// (Eigen's, the standard library's) that the linker could then pick for code run on any CPU.
#include <cstddef>
#include <vector>

namespace vesselsim::hydro::detail {

// Per component (padded with zero-amplitude entries to a multiple of kLanes): a, w, phase, k, cos b,
// sin b, the weights a k, a k^2, a w, a w^2 of the sums' terms, e^{-2kh} (0 in deep water) and the
// normalisations 1 / (1 + e^{-2kh}), 1 / (1 - e^{-2kh}) of the depth profiles. The kernel is bound by
// its arithmetic, so what is the same at every point is tabulated; but each station streams the whole
// band, so the table stays within the 32 KiB level-1 cache up to 256 components (bench/chop_bench.cpp:
// with cos^2 b, cos b sin b, sin^2 b, kx and ky tabulated too, 256 components ran 30 % slower).
// From `deep_begin` on (a lane boundary; the components ascend in k) every e^{-2kh} is 0, and the
// kernel leaves the bottom out of the depth profiles there: the same sums, without a division.
struct ComponentArrays {
  static constexpr std::size_t kLanes = 4;
  const double *a, *omega, *phase, *k, *cb, *sb, *ak, *akk, *aw, *aww, *bottom, *inv_c1, *inv_c2;
  std::size_t size;        // a multiple of kLanes
  std::size_t deep_begin;  // at most size

  // Components [begin, end) alone: both multiples of kLanes (end may be the padded size).
  ComponentArrays Slice(std::size_t begin, std::size_t end) const;
};

// Owns the columns a ComponentArrays points into; built once per wave field, copyable.
class ComponentTable {
 public:
  struct Entry {
    double a, omega, phase, k, cb, sb, bottom;
  };
  ComponentTable() = default;
  explicit ComponentTable(const std::vector<Entry>& entries);
  ComponentArrays View() const;

 private:
  static constexpr std::size_t kColumns = 13;
  std::vector<double> columns_;  // kColumns columns of padded_ entries
  std::size_t padded_ = 0, deep_begin_ = 0;
};

struct WaveSums {
  double z, zx, zy, zxx, zxy, zyy;                           // elevation, gradient, Hessian
  double q, qx, qy, qz, qxx, qxy, qyy, qxz, qyz, qzz;         // dynamic head, gradient, Hessian
  double u, v, w, ut, vt, wt;                                // orbital velocity (NED) and its rate
};

// The sums and their time rates at one time: what a space-time expansion reused over several steps
// needs (hull_pressure.hpp). `rate` holds d/dt of every sum of `at` (its u, v, w repeat at's ut, vt,
// wt, and its ut, vt, wt are the second rates of the velocity); ztt and qtt are the second rates of
// the elevation and the head.
struct WaveSumsInTime {
  WaveSums at, rate;
  double ztt, qtt;
};

// The elevation and the dynamic head with their gradients alone: 7 of WaveSums' 22 sums.
struct WaveGradients {
  double z, zx, zy, q, qx, qy, qz;
};

// The same with their time rates, as WaveSumsInTime.
struct WaveGradientsInTime {
  WaveGradients at, rate;
  double ztt, qtt;
};

// Per component, the factors of its terms at a point (x, y, z) of a lattice and a time t0 (each a
// `size`-long row): the phasors e^{-i k cos(b) x} (x_re, x_im), e^{-i k sin(b) y} (y_re, y_im) and
// e^{i (w t0 + phase)} (t_re, t_im), whose product is e^{i theta}, and the decay e^{-k z}. A lattice's
// points share their rows along each axis (LatticeRow), which is what makes them cheap.
struct LatticePhasors {
  const double *x_re, *x_im, *y_re, *y_im, *t_re, *t_im, *decay;
  // From component `begin` on (a band's, ComponentArrays::Slice).
  LatticePhasors From(std::size_t begin) const;
};

// At NED point (x, y, z) and time t, without the ramp.
WaveSums SumComponents(const ComponentArrays& c, double x, double y, double z, double t);
WaveGradients SumGradients(const ComponentArrays& c, double x, double y, double z, double t);
WaveSumsInTime SumComponentsInTime(const ComponentArrays& c, double x, double y, double z, double t);
WaveGradientsInTime SumGradientsInTime(const ComponentArrays& c, double x, double y, double z, double t);
// SumComponentsInTime and SumGradientsInTime from the factors at a lattice point (the same sums to
// round-off).
WaveSumsInTime SumComponentsInTimeOnLattice(const ComponentArrays& c, const LatticePhasors& p);
WaveGradientsInTime SumGradientsInTimeOnLattice(const ComponentArrays& c, const LatticePhasors& p);
// Row `axis` of LatticePhasors at coordinate s: 0 x_re and x_im at x = s, 1 y_re and y_im at y = s, 2
// t_re and t_im at t0 = s, 3 decay (into re; im unused) at z = s.
void LatticeRow(const ComponentArrays& c, int axis, double s, double* re, double* im);
// The elevation zeta at (x_j, y_j) and the dynamic head q at (x_j, y_j, z_j) of n points, without the
// ramp: what the hull pressure needs at every vertex in seas too short for expansions.
void SumHeads(const ComponentArrays& c, const double* x, const double* y, const double* z, std::size_t n, double t,
              double* zeta, double* q);
// An upper bound of the elevation (without the ramp) anywhere within horizontal distance `radius` of
// (x, y) at any time within `half_interval` of t: per component the most a cos(theta) reaches over the
// range of phase there.
double ElevationBound(const ComponentArrays& c, double x, double y, double t, double radius, double half_interval);
// The two builds of the kernels, for tests that hold them against each other.
bool HaveSimdWaveSums();  // the CPU and the build have the AVX2 kernels
WaveSums SumComponentsScalar(const ComponentArrays& c, double x, double y, double z, double t);
WaveSums SumComponentsAvx2(const ComponentArrays& c, double x, double y, double z, double t);
WaveGradients SumGradientsScalar(const ComponentArrays& c, double x, double y, double z, double t);
WaveGradients SumGradientsAvx2(const ComponentArrays& c, double x, double y, double z, double t);
WaveSumsInTime SumComponentsInTimeScalar(const ComponentArrays& c, double x, double y, double z, double t);
WaveSumsInTime SumComponentsInTimeAvx2(const ComponentArrays& c, double x, double y, double z, double t);
WaveGradientsInTime SumGradientsInTimeScalar(const ComponentArrays& c, double x, double y, double z, double t);
WaveGradientsInTime SumGradientsInTimeAvx2(const ComponentArrays& c, double x, double y, double z, double t);
WaveSumsInTime SumComponentsInTimeOnLatticeScalar(const ComponentArrays& c, const LatticePhasors& p);
WaveSumsInTime SumComponentsInTimeOnLatticeAvx2(const ComponentArrays& c, const LatticePhasors& p);
WaveGradientsInTime SumGradientsInTimeOnLatticeScalar(const ComponentArrays& c, const LatticePhasors& p);
WaveGradientsInTime SumGradientsInTimeOnLatticeAvx2(const ComponentArrays& c, const LatticePhasors& p);
void LatticeRowScalar(const ComponentArrays& c, int axis, double s, double* re, double* im);
void LatticeRowAvx2(const ComponentArrays& c, int axis, double s, double* re, double* im);
void SumHeadsScalar(const ComponentArrays& c, const double* x, const double* y, const double* z, std::size_t n,
                    double t, double* zeta, double* q);
void SumHeadsAvx2(const ComponentArrays& c, const double* x, const double* y, const double* z, std::size_t n,
                  double t, double* zeta, double* q);

double ElevationBoundScalar(const ComponentArrays& c, double x, double y, double t, double radius,
                           double half_interval);
double ElevationBoundAvx2(const ComponentArrays& c, double x, double y, double t, double radius,
                         double half_interval);

}  // namespace vesselsim::hydro::detail
