#include "vesselsim/hydro/cluster_clip.hpp"

#include "cluster_clip_kernel.inl"
#include "vesselsim/hydro/wave_sums.hpp"

namespace vesselsim::hydro::detail {

void ClipLinearPortable(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  Clip<4>(lanes, depth, head, sums);
}

void ClipQuadraticPortable(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  Clip<10>(lanes, depth, head, sums);
}

#ifndef VESSELSIM_HAVE_AVX2_WAVE_SUMS
void ClipLinearAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  ClipLinearPortable(lanes, depth, head, sums);
}
void ClipQuadraticAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  ClipQuadraticPortable(lanes, depth, head, sums);
}
#endif

void ClipLinear(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  if (HaveSimdWaveSums()) {
    ClipLinearAvx2(lanes, depth, head, sums);
  } else {
    ClipLinearPortable(lanes, depth, head, sums);
  }
}

void ClipQuadratic(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  if (HaveSimdWaveSums()) {
    ClipQuadraticAvx2(lanes, depth, head, sums);
  } else {
    ClipQuadraticPortable(lanes, depth, head, sums);
  }
}

}  // namespace vesselsim::hydro::detail
