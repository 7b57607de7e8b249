// The branch-free clipping of a cut cluster's triangles (hydro/cluster_clip.hpp) against the known
// answer: each triangle cut at d = 0 into its wet triangles by the free-surface clipping
// (free_surface_clip.hpp, Kerner 2015), the head interpolated linearly over the original triangle
// at their corners, and each wet triangle's Froude-Krylov wrench in closed form, 3 F = -S sum(h) and
// 12 M = -(sum h_i r_i + sum(h) sum(r)) x S (the integrals of the corners' barycentric weights over a
// triangle, A/12 (1 + delta_ij)). Both builds, linear and quadratic fields, every way a triangle can
// lie (wet, dry, one or two corners wet, a corner on the waterline), and clusters of one to four
// triangles (the empty lanes must add nothing).
#include "vesselsim/hydro/cluster_clip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "vesselsim/hydro/free_surface_clip.hpp"
#include "vesselsim/hydro/geometry.hpp"
#include "vesselsim/hydro/wave_sums.hpp"

namespace vesselsim::hydro {
namespace {

using detail::ClipSums;
using detail::ClusterLanes;

using detail::ClipTriangle;
using detail::ClusterCorners;

// Either build on one cluster, given both of its views.
using Clip = void (*)(const ClusterLanes&, const ClusterCorners&, const double*, const double*, ClipSums&);

double FieldAt(const std::vector<double>& c, const Vec3& r) {
  const double x = r.x(), y = r.y(), z = r.z();
  double f = c[0] + c[1] * x + c[2] * y + c[3] * z;
  if (c.size() == 10) f += c[4] * x * x + c[5] * y * y + c[6] * z * z + c[7] * x * y + c[8] * x * z + c[9] * y * z;
  return f;
}

// 3 F and 12 M of one triangle's wet part, from its clipped wet triangles.
void AddReference(const std::array<Vec3, 3>& r, const std::vector<double>& depth, const std::vector<double>& head,
                  Vec3& force, Vec3& torque) {
  const std::array<double, 3> d{FieldAt(depth, r[0]), FieldAt(depth, r[1]), FieldAt(depth, r[2])};
  const std::array<double, 3> h{FieldAt(head, r[0]), FieldAt(head, r[1]), FieldAt(head, r[2])};
  const Vec3 S = 0.5 * (r[1] - r[0]).cross(r[2] - r[0]);
  std::array<WetTriangle, 2> wet;
  const int n = ClipBelowSurface(r, d, wet);
  for (int i = 0; i < n; ++i) {
    const WetTriangle& w = wet[static_cast<std::size_t>(i)];
    double hsum = 0;
    Vec3 arm = Vec3::Zero(), rsum = Vec3::Zero();
    for (const Vec3& p : w.r) {
      // Barycentric weights of p in the original triangle: the head is linear over it.
      const double l1 = (p - r[0]).cross(r[2] - r[0]).dot(S) / (2 * S.squaredNorm());
      const double l2 = (r[1] - r[0]).cross(p - r[0]).dot(S) / (2 * S.squaredNorm());
      const double hp = (1 - l1 - l2) * h[0] + l1 * h[1] + l2 * h[2];
      hsum += hp;
      arm += hp * p;
      rsum += p;
    }
    const Vec3 Sw = 0.5 * (w.r[1] - w.r[0]).cross(w.r[2] - w.r[0]);
    force -= Sw * hsum;
    torque -= (arm + hsum * rsum).cross(Sw);
  }
}

struct Case {
  std::vector<std::array<Vec3, 3>> triangles;  // one to four
  std::vector<double> depth, head;
};

// The portable build's view: the triangles whole, their distinct corners (found by position) and each
// triangle's corners among them.
struct CornersView {
  std::vector<ClipTriangle> triangles;
  std::vector<Vec3> corners;
  std::vector<std::array<std::uint8_t, 3>> corner_of;
  ClusterCorners View() const {
    return {triangles.data(), triangles.size(), corners.data(), corners.size(), corner_of.data()};
  }
};

CornersView CornersOf(const Case& c) {
  CornersView v;
  for (const auto& r : c.triangles) {
    ClipTriangle tri;
    tri.r = r;
    tri.S = 0.5 * (r[1] - r[0]).cross(r[2] - r[0]);
    tri.sum = r[0] + r[1] + r[2];
    v.triangles.push_back(tri);
    std::array<std::uint8_t, 3> of;
    for (std::size_t k = 0; k < 3; ++k) {
      std::size_t j = 0;
      while (j < v.corners.size() && v.corners[j] != r[k]) ++j;
      if (j == v.corners.size()) v.corners.push_back(r[k]);
      of[k] = static_cast<std::uint8_t>(j);
    }
    v.corner_of.push_back(of);
  }
  return v;
}

ClusterLanes LanesOf(const Case& c) {
  ClusterLanes lanes{};
  for (std::size_t i = 0; i < c.triangles.size(); ++i) {
    const auto& r = c.triangles[i];
    for (std::size_t k = 0; k < 3; ++k) {
      lanes.x[k][i] = r[k].x();
      lanes.y[k][i] = r[k].y();
      lanes.z[k][i] = r[k].z();
    }
    const Vec3 S = 0.5 * (r[1] - r[0]).cross(r[2] - r[0]);
    lanes.sx[i] = S.x();
    lanes.sy[i] = S.y();
    lanes.sz[i] = S.z();
  }
  return lanes;
}

// Clusters of 1 to 4 triangles of about 0.1 m near the origin, under a depth of slope about 1 whose zero
// passes through them (so most are cut), and a head of about 0.1 m with gradients of about 1.
std::vector<Case> Cases(int coefficients, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Case> cases;
  for (int n = 0; n < 400; ++n) {
    Case c;
    const Vec3 centre(0.3 * u(rng), 0.3 * u(rng), 0.05 * u(rng));
    const int count = 1 + n % 4;
    for (int i = 0; i < count; ++i) {
      std::array<Vec3, 3> r;
      for (Vec3& p : r) p = centre + 0.1 * Vec3(u(rng), u(rng), u(rng));
      if (i > 0) r[0] = c.triangles[0][1];  // sharing a corner, as a mesh's neighbours do
      c.triangles.push_back(r);
    }
    for (int k = 0; k < coefficients; ++k) {
      c.depth.push_back(k == 0 ? 0.05 * u(rng) : k == 3 ? 1.0 + 0.2 * u(rng) : 0.3 * u(rng));
      c.head.push_back(k == 0 ? 0.1 * u(rng) : u(rng));
    }
    // A corner exactly on the waterline (d = 0 is dry for all): d = z - z_corner, which every order of
    // evaluation (factored, with FMA or not) gives as exactly 0 there.
    if (n % 7 == 0) {
      std::fill(c.depth.begin(), c.depth.end(), 0.0);
      c.depth[0] = -c.triangles[0][1].z();
      c.depth[3] = 1.0;
    }
    cases.push_back(c);
  }
  return cases;
}

void ExpectMatchesReference(Clip clip, int coefficients) {
  std::mt19937 rng(20261225);
  int cut = 0, whole = 0, dry = 0;
  for (const Case& c : Cases(coefficients, rng)) {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    for (const auto& r : c.triangles) {
      AddReference(r, c.depth, c.head, force, torque);
      int wet = 0;
      for (const Vec3& p : r) wet += FieldAt(c.depth, p) > 0;
      (wet == 0 ? dry : wet == 3 ? whole : cut) += 1;
    }
    ClipSums sums;
    const CornersView corners = CornersOf(c);
    clip(LanesOf(c), corners.View(), c.depth.data(), c.head.data(), sums);
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::size_t i = 0; i < ClusterLanes::kLanes; ++i) {
      f += Vec3(sums.fx[i], sums.fy[i], sums.fz[i]);
      t += Vec3(sums.tx[i], sums.ty[i], sums.tz[i]);
    }
    // Round-off of sums of about 1e-3 and 1e-4 (areas 1e-2 m^2, heads 0.1 m, arms 0.3 m).
    EXPECT_NEAR((f - force).norm(), 0.0, 1e-14);
    EXPECT_NEAR((t - torque).norm(), 0.0, 1e-14);
  }
  // Every kind of triangle is there, cut ones most.
  EXPECT_GT(cut, 500);
  EXPECT_GT(whole, 50);
  EXPECT_GT(dry, 50);
}

TEST(ClusterClip, PortableBuildGivesTheClippedTrianglesWrench) {
  ExpectMatchesReference([](const ClusterLanes&, const ClusterCorners& corners, const double* d, const double* h,
                            ClipSums& sums) { detail::ClipLinearPortable(corners, d, h, sums); },
                         4);
  ExpectMatchesReference([](const ClusterLanes&, const ClusterCorners& corners, const double* d, const double* h,
                            ClipSums& sums) { detail::ClipQuadraticPortable(corners, d, h, sums); },
                         10);
}

TEST(ClusterClip, Avx2BuildGivesTheClippedTrianglesWrench) {
  if (!detail::HaveSimdWaveSums()) GTEST_SKIP() << "this CPU or build has no AVX2+FMA kernels";
  ExpectMatchesReference([](const ClusterLanes& lanes, const ClusterCorners&, const double* d, const double* h,
                            ClipSums& sums) { detail::ClipLinearAvx2(lanes, d, h, sums); },
                         4);
  ExpectMatchesReference([](const ClusterLanes& lanes, const ClusterCorners&, const double* d, const double* h,
                            ClipSums& sums) { detail::ClipQuadraticAvx2(lanes, d, h, sums); },
                         10);
}

// The integrator keeps one ClipSums over a whole evaluation: a second cluster adds to the first's,
// lane by lane.
void ExpectSumsAccumulate(Clip clip) {
  std::mt19937 rng(7);
  const std::vector<Case> cases = Cases(10, rng);
  ClipSums both, first, second;
  const auto run = [&](const Case& c, ClipSums& sums) {
    clip(LanesOf(c), CornersOf(c).View(), c.depth.data(), c.head.data(), sums);
  };
  run(cases[1], both);
  run(cases[2], both);
  run(cases[1], first);
  run(cases[2], second);
  for (std::size_t i = 0; i < ClusterLanes::kLanes; ++i) {
    EXPECT_DOUBLE_EQ(both.fz[i], first.fz[i] + second.fz[i]);
    EXPECT_DOUBLE_EQ(both.tx[i], first.tx[i] + second.tx[i]);
  }
}

TEST(ClusterClip, SumsAccumulateOverCalls) {
  ExpectSumsAccumulate([](const ClusterLanes&, const ClusterCorners& corners, const double* d, const double* h,
                          ClipSums& sums) { detail::ClipQuadraticPortable(corners, d, h, sums); });
  if (!detail::HaveSimdWaveSums()) GTEST_SKIP() << "this CPU or build has no AVX2+FMA kernels";
  ExpectSumsAccumulate([](const ClusterLanes& lanes, const ClusterCorners&, const double* d, const double* h,
                          ClipSums& sums) { detail::ClipQuadraticAvx2(lanes, d, h, sums); });
}

}  // namespace
}  // namespace vesselsim::hydro
