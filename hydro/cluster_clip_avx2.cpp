// The AVX2 + FMA build of the cluster clipping (cluster_clip.hpp): compiled with -mavx2 -mfma and
// called only when the CPU has both.
#include "vesselsim/hydro/cluster_clip.hpp"

#include "cluster_clip_kernel.inl"

namespace vesselsim::hydro::detail {

void ClipLinearAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  Clip<4>(lanes, depth, head, sums);
}

void ClipQuadraticAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  Clip<10>(lanes, depth, head, sums);
}

}  // namespace vesselsim::hydro::detail
