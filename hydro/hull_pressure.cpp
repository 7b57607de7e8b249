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
  for (std::size_t i : order) triangles_.push_back(unsorted[i]);

  for (std::size_t begin = 0; begin < n; begin += kClusterSize) {
    Cluster c;
    c.begin = begin;
    c.end = std::min(n, begin + kClusterSize);
    Vec3 clo = Vec3::Constant(1e300), chi = Vec3::Constant(-1e300);
    for (std::size_t i = c.begin; i < c.end; ++i) {
      const auto& r = triangles_[i].r;
      for (const auto& v : r) {
        clo = clo.cwiseMin(v);
        chi = chi.cwiseMax(v);
      }
      const Vec3 S = 0.5 * (r[1] - r[0]).cross(r[2] - r[0]);
      const double area = S.norm();
      if (area == 0.0) continue;
      const Vec3 centroid = (r[0] + r[1] + r[2]) / 3.0;
      c.S += S;
      c.P += S * centroid.transpose();
      c.Mq += Skew(S / area) * TriangleSecondMoment(r[0], r[1], r[2], area);
      c.m += centroid.cross(S);
    }
    c.centre = 0.5 * (clo + chi);
    for (std::size_t i = c.begin; i < c.end; ++i) {
      for (const auto& v : triangles_[i].r) c.radius = std::max(c.radius, (v - c.centre).norm());
    }
    clusters_.push_back(c);
  }
}

void HullPressureIntegrator::AddTriangle(const std::array<Vec3, 3>& r, const std::array<double, 3>& depth,
                                         Wrench& sum) {
  std::array<WetTriangle, 2> wet;
  const int count = ClipBelowSurface(r, depth, wet);
  for (int k = 0; k < count; ++k) {
    const auto& w = wet[k];
    const Vec3 S = 0.5 * (w.r[1] - w.r[0]).cross(w.r[2] - w.r[0]);
    const double dsum = w.depth[0] + w.depth[1] + w.depth[2];
    sum.force_B -= S * (dsum / 3.0);
    const Vec3 moment_arm = w.depth[0] * w.r[0] + w.depth[1] * w.r[1] + w.depth[2] * w.r[2] +
                            dsum * (w.r[0] + w.r[1] + w.r[2]);
    sum.torque_B -= moment_arm.cross(S) / 12.0;
  }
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
  Wrench sum;           // accumulated per unit rho g
  Vec3 wet_S = Vec3::Zero();
  Mat3 wet_P = Mat3::Zero(), wet_Mq = Mat3::Zero();
  Vec3 wet_m = Vec3::Zero();
  PressureStats local;
  for (const Cluster& c : clusters_) {
    const double dc = w.dot(c.centre) + pz;
    if (dc + c.radius + reach <= 0.0) {
      ++local.dry_clusters;
      continue;
    }
    if (calm && dc - c.radius >= 0.0) {
      ++local.wet_clusters;
      wet_S += c.S;
      wet_P += c.P;
      wet_Mq += c.Mq;
      wet_m += c.m;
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
      AddTriangle(tri.r, d, sum);
    }
    local.clipped_triangles += c.end - c.begin;
  }
  sum.force_B -= wet_P * w + pz * wet_S;
  sum.torque_B += wet_Mq * w - pz * wet_m;
  sum.force_B *= rho_g;
  sum.torque_B *= rho_g;
  if (stats) *stats = local;
  return sum;
}

Wrench HullPressureIntegrator::HydrostaticReference(const Pose& pose, double rho_g, const WaveField& waves,
                                                    double t) const {
  Wrench sum;
  for (const Triangle& tri : triangles_) AddTriangle(tri.r, Depths(tri, pose, waves, t), sum);
  sum.force_B *= rho_g;
  sum.torque_B *= rho_g;
  return sum;
}

}  // namespace vesselsim::hydro
