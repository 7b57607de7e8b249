// The AVX2 + FMA build of the cluster clipping (cluster_clip.hpp): compiled with -mavx2 -mfma and
// called only when the CPU has both. It includes no Eigen (cluster_lanes.hpp).
//
// Per triangle, the rule of AddClippedTriangle: the whole triangle 3F = -S sum(h),
// 12M = -(sum h_i r_i + sum(h) sum(r)) x S; the waterline d = 0 cuts off the corner at the odd vertex
// a, (a, p, q) with p - a = s1 (b - a), q - a = s2 (c - a), vector area s1 s2 S; its wrench is the wet
// part when a is the lone wet corner, and the whole less it when a is the lone dry one (h is linear over
// the triangle). Here every lane takes both, weighted: whole x [wet >= 2] + corner x (+1 one wet, -1
// two wet, 0 else), so the lanes never branch. The corner's fractions divide by 1 where no corner is
// cut, so for finite fields every weighted term is finite (a zero weight multiplies; it masks nothing).
#include "vesselsim/hydro/cluster_lanes.hpp"

#include <cstring>

namespace vesselsim::hydro::detail {
namespace {

using V = double __attribute__((vector_size(32)));
using M = long long __attribute__((vector_size(32)));
static_assert(sizeof(V) == sizeof(double) * ClusterLanes::kLanes);

[[gnu::always_inline]] inline V Load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline void Subtract(double* p, V v) {
  const V sum = Load(p) - v;
  std::memcpy(p, &sum, sizeof sum);
}

// Per lane, v[i] for the corner i that `first` marks, else for the one `second` marks, else v[2].
[[gnu::always_inline]] inline V Pick(M first, M second, V v0, V v1, V v2) {
  return first ? v0 : (second ? v1 : v2);  // blends
}

template <int kCoefficients>
[[gnu::always_inline]] inline void Clip(const ClusterLanes& L, const double* depth,
                                        const double* head, ClipSums& sums) {
  V x[3], y[3], z[3], d[3], h[3];
  M wet[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = Load(L.x[k]);
    y[k] = Load(L.y[k]);
    z[k] = Load(L.z[k]);
    d[k] = FieldAt<kCoefficients>(depth, x[k], y[k], z[k]);
    h[k] = FieldAt<kCoefficients>(head, x[k], y[k], z[k]);
    wet[k] = d[k] > 0;  // -1 true, 0 false
  }
  const M count = -(wet[0] + wet[1] + wet[2]);
  const M one_wet = count == 1, two_wet = count == 2;
  // The odd corner is the one whose wetness is the lone one's: a = first of them, b after it, c before.
  const M odd0 = wet[0] == one_wet, odd1 = (wet[1] == one_wet) & ~odd0;
  const V ax = Pick(odd0, odd1, x[0], x[1], x[2]), bx = Pick(odd0, odd1, x[1], x[2], x[0]),
          cx = Pick(odd0, odd1, x[2], x[0], x[1]);
  const V ay = Pick(odd0, odd1, y[0], y[1], y[2]), by = Pick(odd0, odd1, y[1], y[2], y[0]),
          cy = Pick(odd0, odd1, y[2], y[0], y[1]);
  const V az = Pick(odd0, odd1, z[0], z[1], z[2]), bz = Pick(odd0, odd1, z[1], z[2], z[0]),
          cz = Pick(odd0, odd1, z[2], z[0], z[1]);
  const V da = Pick(odd0, odd1, d[0], d[1], d[2]), db = Pick(odd0, odd1, d[1], d[2], d[0]),
          dc = Pick(odd0, odd1, d[2], d[0], d[1]);
  const V ha = Pick(odd0, odd1, h[0], h[1], h[2]), hb = Pick(odd0, odd1, h[1], h[2], h[0]),
          hc = Pick(odd0, odd1, h[2], h[0], h[1]);
  const M cut = one_wet | two_wet;
  const V unit = {1.0, 1.0, 1.0, 1.0}, zero = {0.0, 0.0, 0.0, 0.0};
  const V s1 = da / (cut ? da - db : unit), s2 = da / (cut ? da - dc : unit);
  const V abx = s1 * (bx - ax), aby = s1 * (by - ay), abz = s1 * (bz - az);
  const V acx = s2 * (cx - ax), acy = s2 * (cy - ay), acz = s2 * (cz - az);
  const V hp = ha + s1 * (hb - ha), hq = ha + s2 * (hc - ha);
  const V corner_sum = ha + hp + hq;
  // The corner's arm h_a a + h_p p + h_q q + sum(h) (a + p + q), with p = a + ab and q = a + ac.
  const V corner_4 = 4.0 * corner_sum, p_weight = hp + corner_sum, q_weight = hq + corner_sum;
  const V arm_cx = corner_4 * ax + p_weight * abx + q_weight * acx;
  const V arm_cy = corner_4 * ay + p_weight * aby + q_weight * acy;
  const V arm_cz = corner_4 * az + p_weight * abz + q_weight * acz;
  // The whole triangle's arm sum (h_i + sum(h)) r_i.
  const V hsum = h[0] + h[1] + h[2];
  const V w0 = h[0] + hsum, w1 = h[1] + hsum, w2 = h[2] + hsum;
  const V arm_fx = w0 * x[0] + w1 * x[1] + w2 * x[2];
  const V arm_fy = w0 * y[0] + w1 * y[1] + w2 * y[2];
  const V arm_fz = w0 * z[0] + w1 * z[1] + w2 * z[2];
  // The corner's vector area is s1 s2 S: both parts share S, so one product with it and one cross.
  const V whole = count >= 2 ? unit : zero;
  const V corner = (one_wet ? unit : (two_wet ? -unit : zero)) * (s1 * s2);
  const V heads = whole * hsum + corner * corner_sum;
  const V arm_x = whole * arm_fx + corner * arm_cx, arm_y = whole * arm_fy + corner * arm_cy,
          arm_z = whole * arm_fz + corner * arm_cz;
  const V sx = Load(L.sx), sy = Load(L.sy), sz = Load(L.sz);
  Subtract(sums.fx, heads * sx);
  Subtract(sums.fy, heads * sy);
  Subtract(sums.fz, heads * sz);
  Subtract(sums.tx, arm_y * sz - arm_z * sy);
  Subtract(sums.ty, arm_z * sx - arm_x * sz);
  Subtract(sums.tz, arm_x * sy - arm_y * sx);
}

}  // namespace

void ClipLinearAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  Clip<4>(lanes, depth, head, sums);
}

void ClipQuadraticAvx2(const ClusterLanes& lanes, const double* depth, const double* head, ClipSums& sums) {
  Clip<10>(lanes, depth, head, sums);
}

}  // namespace vesselsim::hydro::detail
