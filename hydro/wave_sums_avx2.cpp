// The AVX2 + FMA build of the wave-component sums (wave_sums.hpp): compiled with -mavx2 -mfma and
// called only when the CPU has both (HaveSimdWaveSums).
#include <immintrin.h>
#include <sleef.h>

#include "vesselsim/hydro/wave_sums.hpp"

namespace vesselsim::hydro::detail {
namespace {

struct Avx2Math {
  static constexpr std::size_t kWidth = ComponentArrays::kLanes;
  static __m256d Broadcast(double x) { return _mm256_set1_pd(x); }
  static __m256d Load(const double* p) { return _mm256_loadu_pd(p); }
  static void Store(double* p, __m256d x) { _mm256_storeu_pd(p, x); }
  // SLEEF's 3.5-ULP sin/cos and 1-ULP exp (the scalar build's libm is within 1 ULP; the test of the
  // two builds allows for the difference).
  static __m256d Exp(__m256d x) { return Sleef_expd4_u10avx2(x); }
  static __m256d Cos(__m256d x) { return Sleef_cosd4_u35avx2(ReduceAngle(x)); }
  static void SinCos(__m256d x, __m256d* s, __m256d* c) {
    const Sleef___m256d_2 sc = Sleef_sincosd4_u35avx2(ReduceAngle(x));
    *s = sc.x;
    *c = sc.y;
  }
  // x - 2 pi n into [-pi, pi]. SLEEF's u35 sin/cos take a shorter reduction when every lane is below
  // 7.5 in magnitude: 5.9 ns a call there against 9.1 ns for the phases of a run (omega t - k x, tens
  // to thousands of radians), measured alone; inside the kernel, whose arithmetic overlaps the call,
  // it is 3 % of a Tp 1.5 s chop step (bench/chop_bench.cpp). With 2 pi in two parts and FMA the result
  // is within 1e-15 rad of the exact reduction, far below the rounding of the phase (1e-13 at 1000).
  static __m256d ReduceAngle(__m256d x) {
    const __m256d n = _mm256_round_pd(_mm256_mul_pd(x, _mm256_set1_pd(0.15915494309189535)),
                                      _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    const __m256d hi = _mm256_fnmadd_pd(n, _mm256_set1_pd(6.283185307179586), x);
    return _mm256_fnmadd_pd(n, _mm256_set1_pd(2.4492935982947064e-16), hi);
  }
  static double Sum(__m256d v) {
    const __m128d pair = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
    return _mm_cvtsd_f64(_mm_add_sd(pair, _mm_unpackhi_pd(pair, pair)));
  }
};

#include "wave_sums_kernel.inl"

}  // namespace

WaveSums SumComponentsAvx2(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumComponentsWith<__m256d, Avx2Math>(c, x, y, z, t);
}

WaveGradients SumGradientsAvx2(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumGradientsWith<__m256d, Avx2Math>(c, x, y, z, t);
}

WaveSumsInTime SumComponentsInTimeAvx2(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumComponentsInTimeWith<__m256d, Avx2Math>(c, x, y, z, t);
}

WaveGradientsInTime SumGradientsInTimeAvx2(const ComponentArrays& c, double x, double y, double z, double t) {
  return SumGradientsInTimeWith<__m256d, Avx2Math>(c, x, y, z, t);
}

WaveSumsInTime SumComponentsInTimeOnLatticeAvx2(const ComponentArrays& c, const LatticePhasors& p) {
  return SumComponentsInTimeOnLatticeWith<__m256d, Avx2Math>(c, p);
}

WaveGradientsInTime SumGradientsInTimeOnLatticeAvx2(const ComponentArrays& c, const LatticePhasors& p) {
  return SumGradientsInTimeOnLatticeWith<__m256d, Avx2Math>(c, p);
}

void LatticeRowAvx2(const ComponentArrays& c, int axis, double s, double* re, double* im) {
  LatticeRowWith<__m256d, Avx2Math>(c, axis, s, re, im);
}

void SumHeadsAvx2(const ComponentArrays& c, const double* x, const double* y, const double* z, std::size_t n,
                  double t, double* zeta, double* q) {
  SumHeadsWith<__m256d, Avx2Math>(c, x, y, z, n, t, zeta, q);
}

double ElevationBoundAvx2(const ComponentArrays& c, double x, double y, double t, double radius,
                         double half_interval) {
  return ElevationBoundWith<__m256d, Avx2Math>(c, x, y, t, radius, half_interval);
}

}  // namespace vesselsim::hydro::detail
