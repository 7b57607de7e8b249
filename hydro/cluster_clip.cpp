#include "vesselsim/hydro/cluster_clip.hpp"

#include "vesselsim/base/check.hpp"

namespace vesselsim::hydro::detail {
namespace {

// The lanes' sums are only ever added together (HullPressureIntegrator::AddClipped): this build keeps
// them in lane 0.
template <int kCoefficients>
void ClipTriangleByTriangle(const ClusterCorners& cluster, const double* depth, const double* head, ClipSums& sums) {
  std::array<double, 3 * ClusterLanes::kLanes> d_at, h_at;
  for (std::size_t j = 0; j < cluster.corner_count; ++j) {
    const Vec3& r = cluster.corners[j];
    d_at[j] = FieldAt<kCoefficients>(depth, r.x(), r.y(), r.z());
    h_at[j] = FieldAt<kCoefficients>(head, r.x(), r.y(), r.z());
  }
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  for (std::size_t i = 0; i < cluster.count; ++i) {
    const ClipTriangle& tri = cluster.triangles[i];
    const auto& c = cluster.corner_of[i];
    AddClippedTriangle<false>(tri.r, tri.sum, tri.S, {d_at[c[0]], d_at[c[1]], d_at[c[2]]},
                              {h_at[c[0]], h_at[c[1]], h_at[c[2]]}, force, torque);
  }
  sums.fx[0] += force.x();
  sums.fy[0] += force.y();
  sums.fz[0] += force.z();
  sums.tx[0] += torque.x();
  sums.ty[0] += torque.y();
  sums.tz[0] += torque.z();
}

}  // namespace

void ClipLinearPortable(const ClusterCorners& cluster, const double* depth, const double* head, ClipSums& sums) {
  ClipTriangleByTriangle<4>(cluster, depth, head, sums);
}

void ClipQuadraticPortable(const ClusterCorners& cluster, const double* depth, const double* head, ClipSums& sums) {
  ClipTriangleByTriangle<10>(cluster, depth, head, sums);
}

#ifndef VESSELSIM_HAVE_AVX2_WAVE_SUMS
void ClipLinearAvx2(const ClusterLanes&, const double*, const double*, ClipSums&) {
  VESSELSIM_CHECK(false, "no AVX2 build of the cluster clipping here (HaveSimdWaveSums is false)");
}
void ClipQuadraticAvx2(const ClusterLanes&, const double*, const double*, ClipSums&) {
  VESSELSIM_CHECK(false, "no AVX2 build of the cluster clipping here (HaveSimdWaveSums is false)");
}
#endif

}  // namespace vesselsim::hydro::detail
