#include "vesselsim/hydro/wave_sums.hpp"

#include <algorithm>
#include <cmath>

namespace vesselsim::hydro::detail {
namespace {

struct ScalarMath {
  static constexpr std::size_t kWidth = 1;
  static double Broadcast(double x) { return x; }
  static double Load(const double* p) { return *p; }
  static void Store(double* p, double x) { *p = x; }
  static double Exp(double x) { return std::exp(x); }
  static double Cos(double x) { return std::cos(x); }
  static void SinCos(double x, double* s, double* c) {
    *s = std::sin(x);
    *c = std::cos(x);
  }
  static double Sum(double x) { return x; }
};

#include "wave_sums_kernel.inl"

}  // namespace

ComponentTable::ComponentTable(const std::vector<Entry>& entries) {
  const std::size_t lanes = ComponentArrays::kLanes;
  padded_ = (entries.size() + lanes - 1) / lanes * lanes;
  columns_.assign(kColumns * padded_, 0.0);
  for (std::size_t i = 0; i < padded_; ++i) {
    double* column = columns_.data() + i;
    if (i >= entries.size()) {  // padding: a = 0 and profiles of 1, so every term is zero
      column[11 * padded_] = column[12 * padded_] = 1.0;
      continue;
    }
    const Entry& e = entries[i];
    const double ak = e.a * e.k, aw = e.a * e.omega;
    const double values[kColumns] = {e.a,          e.omega, e.phase,  e.k,
                                     e.cb,         e.sb,    ak,       ak * e.k,
                                     aw,           aw * e.omega,      e.bottom,
                                     1 / (1 + e.bottom), 1 / (1 - e.bottom)};
    for (std::size_t j = 0; j < kColumns; ++j) column[j * padded_] = values[j];
    if (e.bottom != 0) deep_begin_ = (i / lanes + 1) * lanes;
  }
}

ComponentArrays ComponentTable::View() const {
  const double* c = columns_.data();
  const std::size_t n = padded_;
  return {c,          c + n,      c + 2 * n,  c + 3 * n, c + 4 * n, c + 5 * n, c + 6 * n, c + 7 * n, c + 8 * n,
          c + 9 * n,  c + 10 * n, c + 11 * n, c + 12 * n, n,         deep_begin_};
}

LatticePhasors LatticePhasors::From(std::size_t begin) const {
  return {x_re + begin, x_im + begin, y_re + begin, y_im + begin, t_re + begin, t_im + begin, decay + begin};
}

ComponentArrays ComponentArrays::Slice(std::size_t begin, std::size_t end) const {
  ComponentArrays s = *this;
  for (const double** column : {&s.a, &s.omega, &s.phase, &s.k, &s.cb, &s.sb, &s.ak, &s.akk, &s.aw, &s.aww,
                                &s.bottom, &s.inv_c1, &s.inv_c2}) {
    *column += begin;
  }
  s.size = end - begin;
  s.deep_begin = std::min(s.size, deep_begin > begin ? deep_begin - begin : 0);
  return s;
}

WaveSums SumComponentsScalar(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumComponentsWith<double, ScalarMath>(c, x, y, z, t);
}

WaveGradients SumGradientsScalar(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumGradientsWith<double, ScalarMath>(c, x, y, z, t);
}

WaveSumsInTime SumComponentsInTimeScalar(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumComponentsInTimeWith<double, ScalarMath>(c, x, y, z, t);
}

WaveGradientsInTime SumGradientsInTimeScalar(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumGradientsInTimeWith<double, ScalarMath>(c, x, y, z, t);
}

WaveSumsInTime SumComponentsInTimeOnLatticeScalar(const ComponentArrays& c, const LatticePhasors& p) {
  return SumComponentsInTimeOnLatticeWith<double, ScalarMath>(c, p);
}

WaveGradientsInTime SumGradientsInTimeOnLatticeScalar(const ComponentArrays& c, const LatticePhasors& p) {
  return SumGradientsInTimeOnLatticeWith<double, ScalarMath>(c, p);
}

void LatticeRowScalar(const ComponentArrays& c, int axis, double s, double* re, double* im) {
  LatticeRowWith<double, ScalarMath>(c, axis, s, re, im);
}

void SumHeadsScalar(const ComponentArrays& c, const double* x, const double* y, const double* z, std::size_t n,
                    double t, double* zeta, double* q) {
  SumHeadsWith<double, ScalarMath>(c, x, y, z, n, t, zeta, q);
}

double ElevationBoundScalar(const ComponentArrays& c, double x, double y, double t, double radius,
                           double half_interval) {
  return ElevationBoundWith<double, ScalarMath>(c, x, y, t, radius, half_interval);
}

#ifndef VESSELSIM_HAVE_AVX2_WAVE_SUMS
bool HaveSimdWaveSums() { return false; }
WaveSums SumComponentsAvx2(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumComponentsScalar(c, x, y, z, t);
}
WaveGradients SumGradientsAvx2(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumGradientsScalar(c, x, y, z, t);
}
WaveSumsInTime SumComponentsInTimeAvx2(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumComponentsInTimeScalar(c, x, y, z, t);
}
WaveGradientsInTime SumGradientsInTimeAvx2(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumGradientsInTimeScalar(c, x, y, z, t);
}
WaveSumsInTime SumComponentsInTimeOnLatticeAvx2(const ComponentArrays& c, const LatticePhasors& p) {
  return SumComponentsInTimeOnLatticeScalar(c, p);
}
WaveGradientsInTime SumGradientsInTimeOnLatticeAvx2(const ComponentArrays& c, const LatticePhasors& p) {
  return SumGradientsInTimeOnLatticeScalar(c, p);
}
void LatticeRowAvx2(const ComponentArrays& c, int axis, double s, double* re, double* im) {
  LatticeRowScalar(c, axis, s, re, im);
}
void SumHeadsAvx2(const ComponentArrays& c, const double* x, const double* y, const double* z, std::size_t n,
                  double t, double* zeta, double* q) {
  SumHeadsScalar(c, x, y, z, n, t, zeta, q);
}
double ElevationBoundAvx2(const ComponentArrays& c, double x, double y, double t, double radius,
                         double half_interval) {
  return ElevationBoundScalar(c, x, y, t, radius, half_interval);
}
#else
bool HaveSimdWaveSums() {
  static const bool have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return have;
}
#endif

WaveSums SumComponents(const ComponentArrays& c, double x, double y, double z, double t) {
  return HaveSimdWaveSums() ? SumComponentsAvx2(c, x, y, z, t) : SumComponentsScalar(c, x, y, z, t);
}

WaveGradients SumGradients(const ComponentArrays& c, double x, double y, double z, double t) {
  return HaveSimdWaveSums() ? SumGradientsAvx2(c, x, y, z, t) : SumGradientsScalar(c, x, y, z, t);
}

WaveSumsInTime SumComponentsInTime(const ComponentArrays& c, double x, double y, double z, double t) {
  return HaveSimdWaveSums() ? SumComponentsInTimeAvx2(c, x, y, z, t) : SumComponentsInTimeScalar(c, x, y, z, t);
}

WaveGradientsInTime SumGradientsInTime(const ComponentArrays& c, double x, double y, double z, double t) {
  return HaveSimdWaveSums() ? SumGradientsInTimeAvx2(c, x, y, z, t) : SumGradientsInTimeScalar(c, x, y, z, t);
}

WaveSumsInTime SumComponentsInTimeOnLattice(const ComponentArrays& c, const LatticePhasors& p) {
  return HaveSimdWaveSums() ? SumComponentsInTimeOnLatticeAvx2(c, p) : SumComponentsInTimeOnLatticeScalar(c, p);
}

WaveGradientsInTime SumGradientsInTimeOnLattice(const ComponentArrays& c, const LatticePhasors& p) {
  return HaveSimdWaveSums() ? SumGradientsInTimeOnLatticeAvx2(c, p) : SumGradientsInTimeOnLatticeScalar(c, p);
}

void LatticeRow(const ComponentArrays& c, int axis, double s, double* re, double* im) {
  if (HaveSimdWaveSums()) {
    LatticeRowAvx2(c, axis, s, re, im);
  } else {
    LatticeRowScalar(c, axis, s, re, im);
  }
}

void SumHeads(const ComponentArrays& c, const double* x, const double* y, const double* z, std::size_t n, double t,
              double* zeta, double* q) {
  if (HaveSimdWaveSums()) {
    SumHeadsAvx2(c, x, y, z, n, t, zeta, q);
  } else {
    SumHeadsScalar(c, x, y, z, n, t, zeta, q);
  }
}

double ElevationBound(const ComponentArrays& c, double x, double y, double t, double radius, double half_interval) {
  return HaveSimdWaveSums() ? ElevationBoundAvx2(c, x, y, t, radius, half_interval)
                            : ElevationBoundScalar(c, x, y, t, radius, half_interval);
}

}  // namespace vesselsim::hydro::detail
