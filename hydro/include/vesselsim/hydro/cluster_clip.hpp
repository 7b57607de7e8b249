#pragma once
// The waterline clipping of one cut cluster (hull_pressure.hpp), its triangles one a lane: the
// Froude-Krylov force and moment of the wet part of each triangle under a depth d and a head h
// given as fields over body coordinates, without a branch on which corners are wet. A cut cluster's
// triangles are wet, cut or dry in no pattern a branch predictor can learn (Tp 3 s chop: 68 cut
// clusters a step, 3.5 triangles each, bench/chop_bench.cpp).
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

// Per lane, the running 3 F and 12 M of the clipped triangles (hull_pressure.cpp applies the factors);
// summed over the lanes once a call of the integrator (Add).
struct alignas(32) ClipSums {
  double fx[ClusterLanes::kLanes]{}, fy[ClusterLanes::kLanes]{}, fz[ClusterLanes::kLanes]{};
  double tx[ClusterLanes::kLanes]{}, ty[ClusterLanes::kLanes]{}, tz[ClusterLanes::kLanes]{};
};

// The fields: linear, f = c0 + c1 x + c2 y + c3 z (4 coefficients), or quadratic, HullPressureIntegrator::
// QuadraticField's c0 ... c9, evaluated in the same factored order.
void ClipLinear(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums);
void ClipQuadratic(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums);

// The two builds (the portable one in GCC vector types, which the baseline ISA lowers to its own), for
// the test that holds them against each other; the above take the AVX2 one where
// the CPU has it (wave_sums.hpp's HaveSimdWaveSums).
void ClipLinearPortable(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums);
void ClipLinearAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums);
void ClipQuadraticPortable(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums);
void ClipQuadraticAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums);

}  // namespace vesselsim::hydro::detail
