#pragma once
// The waterline clipping of hull triangles (hull_pressure.hpp): the Froude-Krylov force and moment of
// the wet part of a triangle under corner depths d and heads h, one triangle at a time, and a cut
// cluster's triangles one a lane under a depth and a head given as fields over body coordinates. The
// lanes' AVX2 build takes no branch on which corners are wet: a cut cluster's triangles are wet, cut or
// dry in no pattern a branch predictor can learn (Tp 3 s chop: 68 cut clusters a step, 3.5 triangles
// each, bench/chop_bench.cpp).
#include <array>
#include <cstddef>
#include <cstdint>

#include "vesselsim/hydro/cluster_lanes.hpp"
#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::hydro::detail {

// Adds 3 F and 12 M (per unit rho g) of the wet part of one triangle (corners r, their sum r_sum,
// vector area S) with corner depths d and heads h to force and torque; kHeadIsDepth when h = d (calm
// water). Inlined into the integrator's loops so the running sums stay in registers
// (bench/decay_run_bench.cpp).
template <bool kHeadIsDepth>
[[gnu::always_inline]] inline void AddClippedTriangle(const std::array<Vec3, 3>& r, const Vec3& r_sum, const Vec3& S,
                                                      const std::array<double, 3>& d,
                                                      const std::array<double, 3>& h, Vec3& force, Vec3& torque) {
  const int wet = (d[0] > 0) + (d[1] > 0) + (d[2] > 0);
  if (wet == 0) return;
  // The whole triangle: 3F = -S sum(h), 12M = -(sum h_i r_i + sum(h) sum(r)) x S.
  const double hsum = h[0] + h[1] + h[2];
  const Vec3 arm_full = h[0] * r[0] + h[1] * r[1] + h[2] * r[2] + hsum * r_sum;
  if (wet == 3) {
    force -= S * hsum;
    torque -= arm_full.cross(S);
    return;
  }
  // The waterline (d = 0) cuts off the corner at the odd vertex a: p on edge a-b, q on edge a-c, with
  // p - a = s1 (b - a), q - a = s2 (c - a), so the corner triangle (a, p, q) has vector area s1 s2 S
  // and heads (h_a, h_a + s1 (h_b - h_a), h_a + s2 (h_c - h_a)). When a is wet the corner is the wet
  // part; when a is dry the wet part is the whole triangle less the corner, exactly, because h is
  // linear over the whole triangle.
  const bool lone_wet = wet == 1;
  const int ia = ((d[0] > 0) == lone_wet) ? 0 : ((d[1] > 0) == lone_wet) ? 1 : 2;
  const int ib = ia == 2 ? 0 : ia + 1, ic = ia == 0 ? 2 : ia - 1;
  const double s1 = d[ia] / (d[ia] - d[ib]), s2 = d[ia] / (d[ia] - d[ic]);
  const Vec3& a = r[ia];
  const Vec3 ab = s1 * (r[ib] - a), ac = s2 * (r[ic] - a);  // p = a + ab, q = a + ac
  const double ha = h[ia];
  const Vec3 S_corner = (s1 * s2) * S;
  double corner_sum;
  Vec3 arm_corner;
  if constexpr (kHeadIsDepth) {
    // In calm water h = d, which is zero at p and q: arm = h_a a + h_a (a + p + q).
    corner_sum = ha;
    arm_corner = ha * (4.0 * a + ab + ac);
  } else {
    const double hp = ha + s1 * (h[ib] - ha), hq = ha + s2 * (h[ic] - ha);
    corner_sum = ha + hp + hq;
    arm_corner = ha * a + hp * (a + ab) + hq * (a + ac) + corner_sum * (3.0 * a + ab + ac);
  }
  const Vec3 force_corner = S_corner * corner_sum;
  const Vec3 torque_corner = arm_corner.cross(S_corner);
  if (lone_wet) {
    force -= force_corner;
    torque -= torque_corner;
  } else {
    force -= S * hsum - force_corner;
    torque -= arm_full.cross(S) - torque_corner;
  }
}

// A hull triangle in body coordinates.
struct ClipTriangle {
  std::array<Vec3, 3> r;   // [m]
  Vec3 S = Vec3::Zero();   // [m^2] vector area
  Vec3 sum = Vec3::Zero(); // [m] r0 + r1 + r2
};

// A cluster as the portable build reads it (the AVX2 one reads its ClusterLanes): the fields once a
// distinct corner (6.7 for the 12 lane corners of a SWATH's cut cluster), each triangle whole. Its
// `count` triangles, its `corner_count` distinct corners, and per triangle its corners' indices among
// them.
struct ClusterCorners {
  const ClipTriangle* triangles = nullptr;
  std::size_t count = 0;
  const Vec3* corners = nullptr;
  std::size_t corner_count = 0;
  const std::array<std::uint8_t, 3>* corner_of = nullptr;
};

// The two builds, into `sums`: the portable one triangle by triangle with AddClippedTriangle, and the
// branch-free one on AVX2 + FMA lanes, to be called only where the CPU has them (wave_sums.hpp's
// HaveSimdWaveSums). In Tp 3 s / 64 chop (bench/chop_bench.cpp) the AVX2 build runs at 310x real
// time and the portable one at 235x (246x before the lanes, inlined in the integrator's loop). Tried
// for the portable build: the lanes in the baseline x86-64 ISA, 102x (SSE2 has no blend and no 64-bit
// compare, and half the registers); the scalar rule lane by lane, 208x (the lanes' corners, gathered
// into Vec3s, wait on store forwarding).
void ClipLinearPortable(const ClusterCorners& cluster, const double* depth, const double* head, ClipSums& sums);
void ClipQuadraticPortable(const ClusterCorners& cluster, const double* depth, const double* head, ClipSums& sums);

}  // namespace vesselsim::hydro::detail
