#pragma once
// A cut cluster's triangles one a lane, and what the AVX2 build of their clipping (cluster_clip.hpp)
// needs: no Eigen, so that the -mavx2 file instantiates no inline function a baseline file could
// share with it.
#include <cstddef>

namespace vesselsim::hydro::detail {

// Up to kLanes triangles of one cluster, structure of arrays: corner k of lane i at (x[k][i], y[k][i],
// z[k][i]) [m], vector area (sx[i], sy[i], sz[i]) [m^2]. Lanes past the cluster's triangles are all zero
// (no area: they add nothing).
struct alignas(32) ClusterLanes {
  static constexpr std::size_t kLanes = 4;
  double x[3][kLanes], y[3][kLanes], z[3][kLanes];
  double sx[kLanes], sy[kLanes], sz[kLanes];
};

// Per lane, the running 3 F and 12 M of the clipped triangles (hull_pressure.cpp applies the factors),
// only ever summed over the lanes, once a call of the integrator (HullPressureIntegrator::AddClipped):
// the portable build keeps its sums in lane 0.
struct alignas(32) ClipSums {
  double fx[ClusterLanes::kLanes]{}, fy[ClusterLanes::kLanes]{}, fz[ClusterLanes::kLanes]{};
  double tx[ClusterLanes::kLanes]{}, ty[ClusterLanes::kLanes]{}, tz[ClusterLanes::kLanes]{};
};

// The fields: linear, f = c0 + c1 x + c2 y + c3 z (4 coefficients), or quadratic, HullPressureIntegrator::
// QuadraticField's c0 ... c9, evaluated in the same factored order. T is double, or the AVX2 build's
// vector of lanes (its own instantiation: no inline function is shared between the two builds).
template <int kCoefficients, class T>
[[gnu::always_inline]] inline T FieldAt(const double* c, T x, T y, T z) {
  if constexpr (kCoefficients == 4) {
    return c[1] * x + c[2] * y + c[3] * z + c[0];
  } else {
    const T ax = c[1] + c[4] * x + (c[7] * y + c[8] * z), ay = c[2] + c[5] * y + c[9] * z, az = c[3] + c[6] * z;
    return (c[0] + x * ax) + (y * ay + z * az);
  }
}

// The AVX2 + FMA build (cluster_clip_avx2.cpp), to be called only where the CPU has both (wave_sums.hpp's
// HaveSimdWaveSums): see cluster_clip.hpp.
void ClipLinearAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums);
void ClipQuadraticAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums);

}  // namespace vesselsim::hydro::detail
