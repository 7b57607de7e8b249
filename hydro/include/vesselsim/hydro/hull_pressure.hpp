#pragma once
// Pressure force and moment on a hull mesh clipped at the moving free surface.
//
// Hydrostatic pressure p = rho g d, d the depth below the instantaneous surface, integrated over the
// wetted part of each triangle. With p linear over a (clipped) triangle of vector area S = A n:
//   F = -rho g S (d0 + d1 + d2) / 3,
//   M = -rho g / 12 (sum_i d_i r_i + (sum_i d_i)(sum_i r_i)) x S          (moment about the origin),
// exact for a flat surface (the integral of a product of two linear functions over a triangle is
// A/12 (sum f_i g_i + sum f_i sum g_i)).
//
// Speed: in calm water d = w . r + p_z with w the world down axis in body coordinates, so over a
// triangle that is wholly under water the integrals are linear in (w, p_z):
//   F = -rho g (P w + p_z S),  M = rho g (Mq w - p_z m),
// with P = sum S c^T, Mq = sum [n]x Q (Q = int r r^T dA), m = sum c x S precomputed per cluster of
// neighbouring triangles. Each step, a cluster whose bounding sphere is wholly wet costs O(1), one that
// is wholly dry costs nothing, and only clusters the waterline passes through are clipped triangle by
// triangle. The result is the same as clipping every triangle, to round-off.
#include <cstddef>
#include <vector>

#include "vesselsim/hydro/triangle_mesh.hpp"
#include "vesselsim/hydro/wave_field.hpp"

namespace vesselsim::hydro {

// What one evaluation touched: for diagnostics and benchmarks.
struct PressureStats {
  std::size_t wet_clusters = 0;      // integrated in closed form
  std::size_t dry_clusters = 0;      // skipped
  std::size_t clipped_clusters = 0;  // integrated triangle by triangle
  std::size_t clipped_triangles = 0;
};

// Built once from a hull mesh in body coordinates (origin at the centre of gravity); immutable and
// cheap to share. Copyable.
class HullPressureIntegrator {
 public:
  static constexpr int kClusterSize = 16;

  explicit HullPressureIntegrator(const TriangleMesh& mesh_B);

  // Pressure wrench about the body origin in body axes. rho_g = water density * gravity [N/m^3].
  Wrench Hydrostatic(const Pose& pose, double rho_g, const WaveField& waves, double t,
                     PressureStats* stats = nullptr) const;
  // The same, clipping every triangle one by one: the reference the cluster shortcut is tested against.
  Wrench HydrostaticReference(const Pose& pose, double rho_g, const WaveField& waves, double t) const;

  std::size_t TriangleCount() const { return triangles_.size(); }

 private:
  struct Triangle {
    std::array<Vec3, 3> r;  // [m] body frame
  };
  struct Cluster {
    std::size_t begin = 0, end = 0;  // range in triangles_
    Vec3 centre = Vec3::Zero();       // bounding sphere [m]
    double radius = 0;
    Vec3 S = Vec3::Zero();            // sum of vector areas [m^2]
    Mat3 P = Mat3::Zero();            // sum S c^T [m^3]
    Mat3 Mq = Mat3::Zero();           // sum [n]x Q [m^4]
    Vec3 m = Vec3::Zero();            // sum c x S [m^3]
  };
  // Adds the pressure wrench of one triangle whose vertices have the given depths (any sign).
  static void AddTriangle(const std::array<Vec3, 3>& r, const std::array<double, 3>& depth, Wrench& sum);
  std::array<double, 3> Depths(const Triangle& tri, const Pose& pose, const WaveField& waves, double t) const;

  std::vector<Triangle> triangles_;
  std::vector<Cluster> clusters_;
};

}  // namespace vesselsim::hydro
