#pragma once
// Pressure force and moment on a hull mesh clipped at the moving free surface: hydrostatics in calm
// water, Froude-Krylov (hydrostatic + incident-wave pressure) in waves, by one path.
//
// The wet part of the hull is where the depth below the instantaneous surface d = z + zeta is positive;
// over it the pressure is p = rho g h, h = z + q the pressure head (q the waves' dynamic head; h = d in
// calm water). With h linear over a (clipped) triangle of vector area S = A n:
//   F = -rho g S (h0 + h1 + h2) / 3,
//   M = -rho g / 12 (sum_i h_i r_i + (sum_i h_i)(sum_i r_i)) x S          (moment about the origin),
// exact for linear h (the integral of a product of two linear functions over a triangle is
// A/12 (sum f_i g_i + sum f_i sum g_i)).
//
// Speed. Whenever h is linear in body coordinates over a set of triangles wholly under water,
// h = h0 + g . r, the integrals are linear in (g, h0):
//   F = -rho g (P g + h0 S),  M = rho g (Mq g - h0 m),
// with P = sum S c^T, Mq = sum [n]x Q (Q = int r r^T dA), m = sum c x S precomputed per cluster of
// neighbouring triangles and per group of clusters. A cluster wholly wet costs O(1), one wholly dry
// nothing, and in the clusters the waterline crosses only the triangles it crosses are clipped.
//   Calm water: d = h = w . r + p_z with w the world down axis in body coordinates, exactly linear
//   everywhere: the result equals clipping every triangle, to round-off.
//   Waves: at a few stations on the hull the wave field is expanded to second order (WaveExpansion);
//   each group of clusters takes d and h linearised about its own centre from its station's
//   expansion. Evaluating the wave components at S stations instead of at every wet vertex is what
//   makes irregular seas affordable; the error is bounded by the expansion's third-order remainder,
//   sum a k^3 R^3 / 6 (R the station radius), plus the linearisation within a group,
//   sum a k^2 r^2 / 2 (r the group radius): see MaxWaveModelError().
//   Seas too short for that, two fallbacks, whichever the error estimate favours (ChooseWaveStations):
//   on a mesh fine for the waves (river chop on a small hull), the components are summed exactly at
//   every vertex of every cluster a crest can reach (by SIMD, LinearWaveField::Heads) and every such
//   triangle is clipped and integrated: the reference's own evaluation, whose only error is the mesh's
//   linear interpolation of the head between vertices, sum a (k l)^2 / 8 (l the edge); on a coarse mesh,
//   the field expanded about every cluster's centre, sum a (k r)^2 / 2 (r the cluster radius).
#include <cstddef>
#include <utility>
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
  std::size_t wave_expansions = 0;   // stations where the wave field was expanded
  std::size_t wave_points = 0;       // vertices where it was summed exactly (per-vertex mode)
  // Mean orbital velocity and acceleration of the water over the wet stations [m/s, m/s^2], NED: what
  // the damping and the wave-inertia (added-mass) forces see.
  Vec3 water_velocity_N = Vec3::Zero();
  Vec3 water_acceleration_N = Vec3::Zero();
};

// Built once from a hull mesh in body coordinates (origin at the centre of gravity); immutable and
// cheap to share. Copyable.
class HullPressureIntegrator {
 public:
  static constexpr int kTrianglesPerCluster = 4;  // chosen by bench/decay_run_bench.cpp
  static constexpr int kClustersPerGroup = 8;   // bench/wave_run_bench.cpp: waves' group linearisation
  static constexpr int kDefaultStations = 4;  // wave expansions per step (bench/wave_run_bench.cpp)
  static constexpr int kPerVertex = 0;   // `stations` value: sum the field at every reachable vertex
  static constexpr int kPerCluster = -1; // `stations` value: expand about every cluster instead

  // `stations`: how many points the wave field is expanded about; as many as there are groups makes
  // every group its own station (see ChooseWaveStations in sim/). kPerVertex and kPerCluster keep
  // kDefaultStations stations only for the mean water motion (PressureStats).
  // In per-cluster mode, groups wholly deeper than `deep_group_depth` [m] (where the short waves have
  // died away) still take one expansion about their centre.
  explicit HullPressureIntegrator(const TriangleMesh& mesh_B, int stations = kDefaultStations,
                                  double deep_group_depth = 1e300);

  // The wave expansions of one evaluation, kept by the caller so that a step allocates nothing.
  // Copyable; one per thread that evaluates.
  struct Scratch {
    std::vector<WaveExpansion> expansion;
    // Per-vertex mode: the clusters a crest can reach, each vertex's slot in the point arrays (-1: not
    // needed this step; left all -1 after each call), the points in NED and the field there.
    std::vector<std::size_t> reached;
    std::vector<int> slot;
    std::vector<std::size_t> vertex;
    std::vector<double> x, y, z, zeta, q;
  };
  // Pressure wrench (hydrostatic + Froude-Krylov) about the body origin in body axes.
  // rho_g = water density * gravity [N/m^3]. Without `scratch` a local one is used.
  Wrench PressureWrench(const Pose& pose, double rho_g, const WaveField& waves, double t,
                        PressureStats* stats = nullptr, Scratch* scratch = nullptr) const;
  // The same, with the depth and head evaluated exactly at every vertex and every triangle clipped:
  // the reference the shortcuts are tested against.
  Wrench PressureWrenchReference(const Pose& pose, double rho_g, const WaveField& waves, double t) const;

  std::size_t TriangleCount() const { return triangles_.size(); }
  // Area-weighted mean distance from a station to the corners of the groups it serves, and from a
  // group's centre to its corners [m]: the R and r of the error estimate.
  double StationRadius() const { return station_radius_; }
  double GroupRadius() const { return group_radius_; }
  std::size_t StationCount() const { return stations_.size(); }
  bool PerVertex() const { return per_vertex_; }
  bool PerCluster() const { return per_cluster_; }
  std::size_t ClusterCount() const { return clusters_.size(); }
  double ClusterRadius() const { return cluster_radius_; }
  std::size_t VertexCount() const { return vertices_B_.size(); }
  // Area-weighted mean edge length [m]: the l of the per-vertex mode's interpolation error.
  double EdgeLength() const { return edge_length_; }
  std::size_t GroupCount() const { return groups_.size(); }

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
    int station = 0;                  // level 1: the wave station that serves it
  };
  // f(r) = value + gradient . r in body coordinates.
  struct LinearField {
    Vec3 gradient = Vec3::Zero();
    double value = 0;
    double At(const Vec3& r) const { return gradient.dot(r) + value; }
  };
  // The constructor's stages: the triangles in Morton order (neighbours next to each other), clusters
  // and groups of them with their closed-form sums, the wave stations by k-means over the groups, and
  // the radii of the error estimate.
  void SortTriangles(const TriangleMesh& mesh_B);
  static Cluster MakeCluster(std::size_t begin, std::size_t end, const Vec3& box_lo, const Vec3& box_hi,
                             const WetSums& sums);
  void BuildClusters();
  void BuildGroups();
  void PlaceStations(int stations);
  void MeasureRadii();
  // Adds 3 F and 12 M (per unit rho g) of one triangle with vertex depths d and heads h; kHeadIsDepth
  // when h = d (calm water).
  template <bool kHeadIsDepth>
  static void AddTriangle(const Triangle& tri, const std::array<double, 3>& d, const std::array<double, 3>& h,
                          Wrench& sum);
  // -1 wholly dry, +1 wholly wet, 0 cut, for a box against the depth field.
  static int Classify(const Cluster& c, const LinearField& depth);
  // Adds the closed form of wholly wet sums under a linear head (in the 3F, 12M units of AddTriangle).
  static void AddWet(const WetSums& sums, const LinearField& head, Wrench& sum);
  // Integrates one group; fields_at(centre_B, station) gives the linear depth and head about a point.
  // In calm water (one exact field for all) wholly wet parts go into calm_wet, for one AddWet at the end.
  template <bool kCalm, class FieldsAt>
  void IntegrateGroup(const Cluster& g, const FieldsAt& fields_at, Wrench& sum, WetSums& calm_wet,
                      PressureStats& stats) const;
  // PressureWrench's stages, each adding 3 F and 12 M to `sum`: calm water (one exact field), and waves
  // (the field expanded at the stations, or about every cluster in per-cluster mode).
  void IntegrateCalm(const Pose& pose, Wrench& sum, PressureStats& stats) const;
  void IntegrateInWaves(const Pose& pose, const WaveField& waves, double t, Scratch& scratch, Wrench& sum,
                        PressureStats& stats) const;
  // Expands the field about every station a wave (up to `reach` above the mean level) can reach; the
  // mean water motion over the wet ones.
  void ExpandAtStations(const Pose& pose, const WaveField& waves, double t, double reach,
                        std::vector<WaveExpansion>& expansion, PressureStats& stats) const;
  void IntegrateGroupPerCluster(const Cluster& g, const Pose& pose, const WaveField& waves, double t, double reach,
                                Wrench& sum, PressureStats& stats) const;
  void IntegratePerVertex(const Pose& pose, const WaveField& waves, double t, double reach, Scratch& scratch,
                          Wrench& sum, PressureStats& stats) const;
  // Depth d = z + zeta and head h = z + q linearised about a body point from an expansion (its station's,
  // or its own), in body coordinates.
  static std::pair<LinearField, LinearField> Linearise(const WaveExpansion& e, const Vec3& centre_B, const Pose& pose);

  std::vector<Vec3> vertices_B_;  // [m] the mesh's vertices, shared by its triangles
  std::vector<Triangle> triangles_;
  // triangles_[i]'s corners as indices into vertices_B_, for the per-vertex mode; apart from Triangle
  // so that the calm-water loop does not carry them (bench/decay_run_bench.cpp).
  std::vector<std::array<std::size_t, 3>> corners_;
  std::vector<Cluster> clusters_;  // level 0
  std::vector<Cluster> groups_;    // level 1
  std::vector<Vec3> stations_;     // [m] body frame
  double station_radius_ = 0, group_radius_ = 0, cluster_radius_ = 0, edge_length_ = 0;
  bool per_vertex_ = false;   // waves: the field is summed at every vertex a crest can reach
  bool per_cluster_ = false;  // waves: the field is expanded about every cluster's centre
  double deep_group_depth_ = 1e300;
};

// Bound on the difference between the wave model the integrator uses and the exact sum of components,
// in pressure head or elevation [m]: sum a k^3 R^3 / 6 + sum a k^2 r^2 / 2 (Taylor remainders).
// Per component the relative error of the model is at most e_i = (k R)^3 / 6 + (k r)^2 / 2 (capped at
// 2); MaxWaveModelError adds a_i e_i as if all were in phase, RmsWaveModelError takes the components'
// random phases into account: sqrt(sum (a_i e_i)^2 / 2), comparable with the sea's standard deviation.
struct WaveComponent;
double MaxWaveModelError(const std::vector<WaveComponent>& components, double station_radius, double group_radius);
double RmsWaveModelError(const std::vector<WaveComponent>& components, double station_radius, double group_radius);

}  // namespace vesselsim::hydro
