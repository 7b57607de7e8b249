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
// neighbouring triangles. Each step, a cluster whose bounding box is wholly wet costs O(1), one that
// is wholly dry costs nothing, and in the clusters the waterline passes through only the triangles it
// crosses are clipped. The result is the same as clipping every triangle, to round-off.
#include <cstddef>
#include <vector>

#include "vesselsim/hydro/free_surface_clip.hpp"
#include "vesselsim/hydro/triangle_mesh.hpp"
#include "vesselsim/hydro/wave_field.hpp"

namespace vesselsim::hydro {

// What one evaluation touched: for diagnostics and benchmarks.
struct PressureStats {
  std::size_t wet_groups = 0, dry_groups = 0;  // whole groups of clusters decided at once
  std::size_t wet_clusters = 0;      // integrated in closed form
  std::size_t dry_clusters = 0;      // skipped
  std::size_t clipped_clusters = 0;  // integrated triangle by triangle
  std::size_t clipped_triangles = 0;  // in clipped clusters, whether the waterline crosses them or not
};

// Built once from a hull mesh in body coordinates (origin at the centre of gravity); immutable and
// cheap to share. Copyable.
class HullPressureIntegrator {
 public:
  static constexpr int kTrianglesPerCluster = 4;  // chosen by bench/decay_run_bench.cpp
  static constexpr int kClustersPerGroup = 16;

  explicit HullPressureIntegrator(const TriangleMesh& mesh_B);

  // Pressure wrench about the body origin in body axes. rho_g = water density * gravity [N/m^3].
  Wrench Hydrostatic(const Pose& pose, double rho_g, const WaveField& waves, double t,
                     PressureStats* stats = nullptr) const;
  // The same, clipping every triangle one by one: the reference the cluster shortcut is tested against.
  Wrench HydrostaticReference(const Pose& pose, double rho_g, const WaveField& waves, double t) const;

  std::size_t TriangleCount() const { return triangles_.size(); }

 private:
  struct Triangle {
    std::array<Vec3, 3> r;   // [m] body frame
    Vec3 S = Vec3::Zero();   // [m^2] vector area
    Vec3 sum = Vec3::Zero(); // [m] r0 + r1 + r2
  };
  // Closed-form sums of a wholly wet set of triangles (see above).
  struct WetSums {
    Vec3 S = Vec3::Zero();    // sum of vector areas [m^2]
    Mat3 P = Mat3::Zero();    // sum S c^T [m^3]
    Mat3 Mq = Mat3::Zero();   // sum [n]x Q [m^4]
    Vec3 m = Vec3::Zero();    // sum c x S [m^3]
    WetSums& operator+=(const WetSums& o);
  };
  // A run of neighbouring triangles (level 0) or of neighbouring clusters (level 1), with its
  // axis-aligned bounding box in body axes.
  struct Cluster {
    std::size_t begin = 0, end = 0;  // range in triangles_ (level 0) or clusters_ (level 1)
    Vec3 centre = Vec3::Zero();       // [m]
    Vec3 half = Vec3::Zero();         // [m] half sizes
    WetSums sums;
  };
  // Adds the pressure wrench (per unit rho g) of one triangle whose vertices have the given depths.
  static void AddTriangle(const Triangle& tri, const std::array<double, 3>& depth, Wrench& sum);
  static void AddWetTriangle(const WetTriangle& wet, Wrench& sum);
  std::array<double, 3> Depths(const Triangle& tri, const Pose& pose, const WaveField& waves, double t) const;

  // Classifies a box against the surface: -1 wholly dry, +1 wholly wet (calm water only), 0 cut.
  static int Classify(const Cluster& c, const Vec3& w, double pz, double reach, bool calm);

  std::vector<Triangle> triangles_;
  std::vector<Cluster> clusters_;  // level 0
  std::vector<Cluster> groups_;    // level 1
};

}  // namespace vesselsim::hydro
