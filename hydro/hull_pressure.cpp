#include "vesselsim/hydro/hull_pressure.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "vesselsim/hydro/free_surface_clip.hpp"

namespace vesselsim::hydro {
namespace {

// Morton code of a point quantised on a 2^21 grid over the mesh bounds: sorting triangles by it puts
// neighbours next to each other, whatever order a mesh file lists them in.
std::uint64_t MortonCode(const Vec3& p, const Vec3& lo, const Vec3& span) {
  std::uint64_t code = 0;
  std::array<std::uint64_t, 3> q{};
  for (int i = 0; i < 3; ++i) {
    const double u = span[i] > 0 ? (p[i] - lo[i]) / span[i] : 0.0;
    q[i] = static_cast<std::uint64_t>(std::clamp(u, 0.0, 1.0) * ((1u << 21) - 1));
  }
  for (int bit = 20; bit >= 0; --bit) {
    for (int i = 0; i < 3; ++i) code = (code << 1) | ((q[i] >> bit) & 1u);
  }
  return code;
}

}  // namespace

HullPressureIntegrator::HullPressureIntegrator(const TriangleMesh& mesh_B) {
  const std::size_t n = mesh_B.triangles.size();
  std::vector<Triangle> unsorted(n);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      unsorted[i].r[k] = mesh_B.vertices[mesh_B.triangles[i][k]];
      lo = lo.cwiseMin(unsorted[i].r[k]);
      hi = hi.cwiseMax(unsorted[i].r[k]);
    }
  }
  std::vector<std::uint64_t> codes(n);
  for (std::size_t i = 0; i < n; ++i) {
    codes[i] = MortonCode((unsorted[i].r[0] + unsorted[i].r[1] + unsorted[i].r[2]) / 3.0, lo, hi - lo);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return codes[a] < codes[b]; });
  triangles_.reserve(n);
  for (std::size_t i : order) {
    Triangle t = unsorted[i];
    t.S = 0.5 * (t.r[1] - t.r[0]).cross(t.r[2] - t.r[0]);
    t.sum = t.r[0] + t.r[1] + t.r[2];
    triangles_.push_back(t);
  }

  // Level 0: runs of kTrianglesPerCluster triangles; level 1: runs of kClustersPerGroup clusters.
  const auto make = [](std::size_t begin, std::size_t end, const Vec3& box_lo, const Vec3& box_hi, const WetSums& sums) {
    Cluster c;
    c.begin = begin;
    c.end = end;
    c.centre = 0.5 * (box_lo + box_hi);
    c.half = 0.5 * (box_hi - box_lo);
    c.sums = sums;
    return c;
  };
  for (std::size_t begin = 0; begin < n; begin += kTrianglesPerCluster) {
    const std::size_t end = std::min(n, begin + kTrianglesPerCluster);
    Vec3 lo_c = Vec3::Constant(1e300), hi_c = Vec3::Constant(-1e300);
    WetSums sums;
    for (std::size_t i = begin; i < end; ++i) {
      const Triangle& t = triangles_[i];
      for (const auto& v : t.r) {
        lo_c = lo_c.cwiseMin(v);
        hi_c = hi_c.cwiseMax(v);
      }
      const double area = t.S.norm();
      if (area == 0.0) continue;
      const Vec3 centroid = t.sum / 3.0;
      sums.S += t.S;
      sums.P += t.S * centroid.transpose();
      sums.Mq += Skew(t.S / area) * TriangleSecondMoment(t.r[0], t.r[1], t.r[2], area);
      sums.m += centroid.cross(t.S);
    }
    clusters_.push_back(make(begin, end, lo_c, hi_c, sums));
  }
  for (std::size_t begin = 0; begin < clusters_.size(); begin += kClustersPerGroup) {
    const std::size_t end = std::min(clusters_.size(), begin + kClustersPerGroup);
    Vec3 lo_g = Vec3::Constant(1e300), hi_g = Vec3::Constant(-1e300);
    WetSums sums;
    for (std::size_t i = begin; i < end; ++i) {
      const Cluster& c = clusters_[i];
      lo_g = lo_g.cwiseMin(c.centre - c.half);
      hi_g = hi_g.cwiseMax(c.centre + c.half);
      sums += c.sums;
    }
    groups_.push_back(make(begin, end, lo_g, hi_g, sums));
  }
}

HullPressureIntegrator::WetSums& HullPressureIntegrator::WetSums::operator+=(const WetSums& o) {
  S += o.S;
  P += o.P;
  Mq += o.Mq;
  m += o.m;
  return *this;
}

int HullPressureIntegrator::Classify(const Cluster& c, const Vec3& w, double pz, double reach, bool calm) {
  const double centre_depth = w.dot(c.centre) + pz;
  const double extent = w.cwiseAbs().dot(c.half);  // half the box's extent along world down
  if (centre_depth + extent + reach <= 0.0) return -1;
  if (calm && centre_depth - extent >= 0.0) return 1;
  return 0;
}

// Inlined into the cluster loop so the running sums stay in registers (bench/decay_run_bench.cpp).
[[gnu::always_inline]] inline void HullPressureIntegrator::AddTriangle(const Triangle& tri,
                                                                      const std::array<double, 3>& d, Wrench& sum) {
  // Accumulates 3 F and 12 M (the constant factors are applied once, in Hydrostatic()).
  const int wet = (d[0] > 0) + (d[1] > 0) + (d[2] > 0);
  if (wet == 0) return;
  // The whole triangle: 3F = -S sum(d), 12M = -(sum d_i r_i + sum(d) sum(r)) x S.
  const double dsum = d[0] + d[1] + d[2];
  const Vec3 arm_full = d[0] * tri.r[0] + d[1] * tri.r[1] + d[2] * tri.r[2] + dsum * tri.sum;
  if (wet == 3) {
    sum.force_B -= tri.S * dsum;
    sum.torque_B -= arm_full.cross(tri.S);
    return;
  }
  // The waterline cuts off the corner at the odd vertex a: p on edge a-b, q on edge a-c, with
  // p - a = s1 (b - a), q - a = s2 (c - a), so the corner triangle (a, p, q) has vector area s1 s2 S
  // and depths (d_a, 0, 0). When a is wet the corner is the wet part; when a is dry the wet part is
  // the whole triangle less the corner, exactly, because d is linear over the whole triangle.
  const bool lone_wet = wet == 1;
  const int ia = ((d[0] > 0) == lone_wet) ? 0 : ((d[1] > 0) == lone_wet) ? 1 : 2;
  const int ib = ia == 2 ? 0 : ia + 1, ic = ia == 0 ? 2 : ia - 1;
  const double s1 = d[ia] / (d[ia] - d[ib]), s2 = d[ia] / (d[ia] - d[ic]);
  const Vec3& a = tri.r[ia];
  const Vec3 S_corner = (s1 * s2) * tri.S;
  // arm of the corner: d_a a + d_a (a + p + q) = d_a (4a + s1 (b - a) + s2 (c - a))
  const Vec3 arm_corner = d[ia] * (4.0 * a + s1 * (tri.r[ib] - a) + s2 * (tri.r[ic] - a));
  const Vec3 force_corner = S_corner * d[ia];
  const Vec3 torque_corner = arm_corner.cross(S_corner);
  if (lone_wet) {
    sum.force_B -= force_corner;
    sum.torque_B -= torque_corner;
  } else {
    sum.force_B -= tri.S * dsum - force_corner;
    sum.torque_B -= arm_full.cross(tri.S) - torque_corner;
  }
}

void HullPressureIntegrator::AddWetTriangle(const WetTriangle& w, Wrench& sum) {
  const Vec3 S = 0.5 * (w.r[1] - w.r[0]).cross(w.r[2] - w.r[0]);
  const double dsum = w.depth[0] + w.depth[1] + w.depth[2];
  sum.force_B -= S * (dsum / 3.0);
  const Vec3 arm = w.depth[0] * w.r[0] + w.depth[1] * w.r[1] + w.depth[2] * w.r[2] + dsum * (w.r[0] + w.r[1] + w.r[2]);
  sum.torque_B -= arm.cross(S) / 12.0;
}


std::array<double, 3> HullPressureIntegrator::Depths(const Triangle& tri, const Pose& pose,
                                                     const WaveField& waves, double t) const {
  std::array<double, 3> d{};
  for (int k = 0; k < 3; ++k) {
    const Vec3 p = pose.R_NB * tri.r[k] + pose.p_NB_N;
    d[k] = p.z() + waves.Elevation(p.x(), p.y(), t);
  }
  return d;
}

Wrench HullPressureIntegrator::Hydrostatic(const Pose& pose, double rho_g, const WaveField& waves, double t,
                                           PressureStats* stats) const {
  const Vec3 w = pose.R_NB.row(2).transpose();  // world down in body axes
  const double pz = pose.p_NB_N.z();
  const bool calm = waves.IsCalm();
  const double reach = waves.MaxElevation();
  Wrench sum;  // accumulated per unit rho g
  WetSums wet;
  PressureStats local;
  for (const Cluster& g : groups_) {
    const int group_state = Classify(g, w, pz, reach, calm);
    if (group_state < 0) {
      ++local.dry_groups;
      continue;
    }
    if (group_state > 0) {
      ++local.wet_groups;
      wet += g.sums;
      continue;
    }
    for (std::size_t ci = g.begin; ci < g.end; ++ci) {
      const Cluster& c = clusters_[ci];
      const int state = Classify(c, w, pz, reach, calm);
      if (state < 0) {
        ++local.dry_clusters;
        continue;
      }
      if (state > 0) {
        ++local.wet_clusters;
        wet += c.sums;
        continue;
      }
      ++local.clipped_clusters;
      for (std::size_t i = c.begin; i < c.end; ++i) {
        const Triangle& tri = triangles_[i];
        std::array<double, 3> d;
        if (calm) {
          for (int k = 0; k < 3; ++k) d[k] = w.dot(tri.r[k]) + pz;
        } else {
          d = Depths(tri, pose, waves, t);
        }
        AddTriangle(tri, d, sum);
      }
      local.clipped_triangles += c.end - c.begin;
    }
  }
  Wrench total;
  total.force_B = rho_g * (sum.force_B / 3.0 - (wet.P * w + pz * wet.S));
  total.torque_B = rho_g * (sum.torque_B / 12.0 + (wet.Mq * w - pz * wet.m));
  if (stats) *stats = local;
  return total;
}

Wrench HullPressureIntegrator::HydrostaticReference(const Pose& pose, double rho_g, const WaveField& waves,
                                                    double t) const {
  Wrench sum;
  for (const Triangle& tri : triangles_) {
    const std::array<double, 3> d = Depths(tri, pose, waves, t);
    std::array<WetTriangle, 2> wet;  // every triangle through the clipper: this is the reference
    const int count = ClipBelowSurface(tri.r, d, wet);
    for (int k = 0; k < count; ++k) AddWetTriangle(wet[k], sum);
  }
  sum.force_B *= rho_g;
  sum.torque_B *= rho_g;
  return sum;
}

}  // namespace vesselsim::hydro
