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
  // SLEEF's 3.5-ULP sin/cos and 1-ULP exp (the scalar build's libm is within 1 ULP; the test of the
  // two builds allows for the difference).
  static __m256d Exp(__m256d x) { return Sleef_expd4_u10avx2(x); }
  static __m256d Cos(__m256d x) { return Sleef_cosd4_u35avx2(x); }
  static void SinCos(__m256d x, __m256d* s, __m256d* c) {
    const Sleef___m256d_2 sc = Sleef_sincosd4_u35avx2(x);
    *s = sc.x;
    *c = sc.y;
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

void SumHeadsAvx2(const ComponentArrays& c, const double* x, const double* y, const double* z, std::size_t n,
                  double t, double* zeta, double* q) {
  SumHeadsWith<__m256d, Avx2Math>(c, x, y, z, n, t, zeta, q);
}

}  // namespace vesselsim::hydro::detail
