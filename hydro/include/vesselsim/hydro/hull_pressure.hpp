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
//   Waves: the wave field is expanded to second order (WaveExpansion) at stations on the hull, in levels
//   of detail: each level is a set of stations (4 to 128 by k-means, or one per group) and carries a band
//   of the components, the longer waves on fewer stations; a component is summed only where it has not
//   decayed (e^{-kz}, ComponentBand). Each station's expansion becomes a quadratic in body coordinates,
//   and a group of clusters adds those of its stations, one per level, into one quadratic depth
//   d = z + zeta and head h = z + q. A wholly wet group or cluster integrates the quadratic head in
//   closed form from its third moments (T = int r_a r_b n dA, U = int r_a r_b (r x n) dA, see
//   SecondSums); only the triangles of the clusters the waterline cuts are clipped, with d and h at
//   their corners. The groups of a run and the clusters of a group are told wet, dry or cut by one
//   linear bound (LinearBound: the quadratic linearised about the enclosing box's centre, its quadratic
//   part over that box the margin), and a streak of wholly wet groups, consecutive in the k-d order,
//   adds its sums as one difference of running sums (calm water too). The error is the expansions'
//   third-order remainder, a (k R)^3 / 6 per component at distance R from its station (LevelError),
//   which is what makes irregular seas affordable: S stations instead of every wet vertex, and short
//   waves only on the levels fine enough for them. Which levels carry which band is the compiler's
//   choice (sim/ ChooseStations): the cheapest within tolerance of the force and moment errors it
//   measures level by level, and of LevelError.
//   Over time (SetReuse): a station's expansion is a space-time one (WaveExpansionInTime) about the
//   nearest point of a lattice fixed in the world, at the middle of the interval of time it falls in;
//   the steps that fall on the same point and interval reuse it, so a step sums the components only at
//   the stations that moved to a new point or entered a new interval (one in ten at Tp 1.5 s, bench/
//   chop_bench.cpp), and its result still depends on the pose and the time alone. Those sums take their
//   sines, cosines and exponentials from rows the lattice's points share along each axis
//   (WaveField::ExpandBandInTimeOnLattice, LatticeRows in Scratch): a point's phasor is the product of
//   its x, y and time rows'.
//   Seas too short even for one station per group, two fallbacks (sim/ ChooseFallback): the field
//   linearised about every cluster's centre, sum a (k r)^2 / 2 (r the radius of the clusters a crest
//   can reach), or about a group's centre where the group lies deep enough for its radius (sum a
//   (k R)^2 / 2 e^{-k D}, DeepBoxDepths) and to second order about a block's of four groups where the
//   block does (sum a (k R)^3 / 6 e^{-k D}, integrated in closed form as the stations' quadratics are),
//   where that is within tolerance or the mesh is coarse for the waves; else the components
//   summed exactly at every vertex of every cluster a crest can reach (by SIMD, LinearWaveField::Heads),
//   every such triangle clipped and integrated: the reference's own evaluation, whose only error is the
//   mesh's linear interpolation of the head between vertices, sum a (k l)^2 / 8 (l the edge), but slower.
//   Both skip what lies above the highest crest (MaxElevation, the sum of the amplitudes); with reuse
//   the per-cluster mode also skips what lies above the crests near each group (MaxElevationNear over
//   the group and a cell of space and time, CrestNear), far lower in a sea of many components. Its
//   fresh expansions take their rows from the same lattice (WaveField::ExpandToFirstOrderInTimeOnLattice).
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "vesselsim/hydro/cluster_clip.hpp"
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
  std::size_t wave_expansions = 0;   // stations (or clusters) whose expansion was used
  std::size_t fresh_expansions = 0;  // of those, summed afresh this call (the rest reused, SetReuse)
  std::size_t wave_points = 0;       // vertices where it was summed exactly (per-vertex mode)
  // Mean orbital velocity and acceleration of the water over the wet stations [m/s, m/s^2], NED: what
  // the damping and the wave-inertia (added-mass) forces see.
  Vec3 water_velocity_N = Vec3::Zero();
  Vec3 water_acceleration_N = Vec3::Zero();
};

// One level of detail of the wave model: `stations` expansions carrying the components [begin, end)
// (in the wave field's order of increasing wave number; both ends on SIMD lane boundaries, see
// ComponentBand).
struct WaveLevel {
  int stations = 0;  // at most one per group
  std::size_t begin = 0, end = static_cast<std::size_t>(-1);
};

// The per-cluster mode's depths [m] below the surface where the short waves have died away enough for
// a whole group of clusters, or a whole block of groups, to take one expansion about its centre.
struct DeepBoxDepths {
  double group = 1e300, block = 1e300;
};

// Built once from a hull mesh in body coordinates (origin at the centre of gravity); immutable once its
// bands are set (SetBands) and cheap to share. Copyable.
class HullPressureIntegrator {
 public:
  static constexpr int kTrianglesPerCluster = 4;  // chosen by bench/decay_run_bench.cpp
  // A cluster's triangles fill at most the lanes of its clipping (cluster_lanes.hpp).
  static_assert(kTrianglesPerCluster <= static_cast<int>(detail::ClusterLanes::kLanes));
  // A group holds at most kTrianglesPerCluster x kClustersPerGroup triangles (a k-d leaf, SortTriangles).
  static constexpr int kClustersPerGroup = 8;
  static constexpr int kDefaultStations = 4;  // wave expansions per step (bench/wave_run_bench.cpp)
  static constexpr int kPerVertex = 0;   // `stations` value: sum the field at every reachable vertex
  static constexpr int kPerCluster = -1; // `stations` value: expand about every cluster instead

  // A block holds at most kGroupsPerBlock groups' worth of triangles (a k-d node above the groups).
  // bench/chop_bench.cpp at Tp 1 s: 4 (0.095 m on the default SWATH) 76.6x, 8 (0.16 m) 73.7x, 16 72.0x.
  static constexpr int kGroupsPerBlock = 4;

  // `stations`: one level of that many stations carrying every component; as many as there are groups
  // makes every group its own station. kPerVertex and kPerCluster keep a level of kDefaultStations
  // stations only for its radius (they expand none, so their damping sees still water).
  // In per-cluster mode, blocks and groups wholly deeper than their `deep` depth take one expansion
  // about their centre (a block's to second order) instead of one a cluster.
  explicit HullPressureIntegrator(const TriangleMesh& mesh_B, int stations = kDefaultStations, DeepBoxDepths deep = {});
  // Levels of detail, coarsest first (see sim/ ChooseStations).
  HullPressureIntegrator(const TriangleMesh& mesh_B, const std::vector<WaveLevel>& levels);

  // f(r) = c0 + c1 x + c2 y + c3 z + c4 x^2 + c5 y^2 + c6 z^2 + c7 x y + c8 x z + c9 y z in body
  // coordinates about the origin: monomials that the depth and the head share at every corner.
  struct QuadraticField {
    std::array<double, 10> c{};
    QuadraticField& operator+=(const QuadraticField& o);
    // Factored by x, y, z: nine products and short chains of sums (detail::FieldAt, which a cut
    // cluster's lanes take too).
    double At(const Vec3& r) const { return detail::FieldAt<10>(c.data(), r.x(), r.y(), r.z()); }
  };
  // One station's expansion of its level's components as body-frame quadratics: elevation zeta and
  // dynamic head q.
  struct StationModel {
    QuadraticField elevation, head;
  };
  // The wave expansions of one evaluation, kept by the caller so that a step allocates nothing.
  // Copyable; one per thread that evaluates.
  struct Scratch {
    std::vector<StationModel> models;  // stations mode: every level's stations
    // Per station, the last space-time expansion it took (SetReuse) and all that it is a function of:
    // the field, its order, the band, the lattice and interval and the cell. A pure memo: an entry is
    // used only where it is what a fresh expansion would give, so a result never depends on what came
    // before it.
    struct Reused {
      std::uint64_t field = 0;  // WaveField::Id, 0: none
      bool first_order = false;  // ExpandToFirstOrderInTime's, else ExpandBandInTime's
      std::size_t begin = 0, end = 0;
      double depth = 0;
      double lattice = 0, interval = 0;
      std::array<std::int64_t, 4> cell{};  // lattice point and interval
      WaveExpansionInTime expansion;
    };
    std::vector<Reused> reused;
    std::vector<Reused> reused_clusters;  // per-cluster mode: per cluster, then per group
    LatticeRows lattice_rows;  // with reuse: what the fresh expansions of its cells share
    // Per-cluster mode with reuse: per group, the highest crest near it (WaveField::MaxElevationNear)
    // over the cell of the crest lattice and interval its centre and time fall in (the cell's height
    // left out), and all that it is a function of besides: the field, the radius and the grid.
    struct Crest {
      std::uint64_t field = 0;  // WaveField::Id, 0: none
      double radius = 0, lattice = 0, interval = 0;
      std::array<std::int64_t, 4> cell{};
      double height = 0;  // [m] above the mean level
    };
    std::vector<Crest> crests;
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
  // Area-weighted mean distances [m], over the clusters a crest `reach` above the mean level can reach
  // in `pose`: from a station of the first level to the corners of the group it serves (station), from
  // the group's centre to them (group) and from the cluster's centre to its own (cluster); the R and r
  // of the fallbacks' estimates. A part no crest reaches (the deck) makes no error, and counting it
  // would let its large facets set the radii (the default SWATH's cluster radius: 0.142 m over the
  // whole hull, half of whose area is deck, 0.030 m within the reach of Tp 1 s chop).
  // The blocks' (block) likewise: the R of the deep blocks' estimate.
  struct Radii {
    double station = 0, group = 0, cluster = 0, block = 0;
  };
  Radii RadiiWithinReach(const Pose& pose, double reach) const;
  // The same over the whole hull.
  double StationRadius() const { return radii_.station; }
  double GroupRadius() const { return radii_.group; }
  // Stations over the levels that carry components.
  std::size_t StationCount() const;
  // The components each level carries, [begin, end) per level (an empty band leaves the level out):
  // for the wave model's choice, which tries bands on one integrator (sim/ ChooseStations).
  void SetBands(const std::vector<std::pair<std::size_t, std::size_t>>& bands);
  std::size_t LevelCount() const { return levels_.size(); }
  WaveLevel Level(std::size_t level) const;
  // The relative error of a component of wave number k [rad/m] carried by `level`: the area-weighted
  // mean over the groups a crest can reach at `rest` (the highest crest `reach` above the mean level)
  // of min(2, (k R)^3 / 6) e^{-k D}, R the distance from the group's station to its far corner, D the
  // depth of its top below the mean level less `lift` (how far the sea raises the water around it).
  // With reuse (SetReuse), R grows by the lattice's half diagonal and the time terms of
  // WaveExpansionInTime (frequency `omega` [rad/s], over half an interval) are added.
  double LevelError(std::size_t level, double k, double omega, const Pose& rest, double reach, double lift) const;
  // Reuse of the stations' expansions over time: each station takes the space-time expansion
  // (WaveField::ExpandBandInTime) about the point of a cubic lattice of spacing `lattice` [m] nearest
  // it, at the middle of the interval of length `interval` [s] (of a grid from t = 0) its time falls
  // in, and evaluates it there; consecutive steps that fall on the same lattice point and interval
  // share one sum over the components. The lattice is fixed in the world and the grid in time, so a
  // result depends on the pose and the time alone (a copied State resumes exactly). 0 (the default):
  // every station is expanded about itself at every call. Fields without time rates are never reused.
  // In per-cluster mode the same holds for the first-order expansions about the clusters' centres.
  void SetReuse(double lattice, double interval);
  double ReuseLattice() const { return reuse_grid_.lattice; }
  double ReuseInterval() const { return reuse_grid_.interval; }
  // How far an expansion's point can be from where it is used: half the lattice cell's diagonal [m].
  static constexpr double kReuseReachPerLattice = 0.8660254037844386;  // sqrt(3) / 2
  double ReuseReach() const { return kReuseReachPerLattice * reuse_grid_.lattice; }
  bool PerVertex() const { return per_vertex_; }
  bool PerCluster() const { return per_cluster_; }
  std::size_t ClusterCount() const { return clusters_.size(); }
  double ClusterRadius() const { return radii_.cluster; }
  std::size_t VertexCount() const { return vertices_B_.size(); }
  // Area-weighted mean edge length [m]: the l of the per-vertex mode's interpolation error; of the
  // triangles a crest `reach` above the mean level can reach in `pose`, or of all.
  double EdgeLength(const Pose& pose, double reach) const;
  double EdgeLength() const { return EdgeLength(Pose{}, std::numeric_limits<double>::infinity()); }
  std::size_t GroupCount() const { return groups_.size(); }

 private:
  using Triangle = detail::ClipTriangle;  // in the body frame
  // Closed-form sums of a wholly wet set of triangles (see above).
  struct WetSums {
    Vec3 S = Vec3::Zero();    // sum of vector areas [m^2]
    Mat3 P = Mat3::Zero();    // sum S c^T [m^3]
    Mat3 Mq = Mat3::Zero();   // sum [n]x Q [m^4]
    Vec3 m = Vec3::Zero();    // sum c x S [m^3]
    WetSums& operator+=(const WetSums& o);
    WetSums& operator-=(const WetSums& o);
  };
  // A run of neighbouring triangles (level 0), of neighbouring clusters (level 1) or of neighbouring
  // groups (level 2), with its axis-aligned bounding box in body axes.
  struct Cluster {
    std::size_t begin = 0, end = 0;  // range in triangles_ (level 0), clusters_ (1) or groups_ (2)
    Vec3 centre = Vec3::Zero();       // [m]
    Vec3 half = Vec3::Zero();         // [m] half sizes
    double radius = 0;                // [m] |half|: how far the box reaches from its centre
    WetSums sums;
  };
  // What waves add to a wholly wet set for a quadratic head: per pair ab of (xx, yy, zz, xy, xz, yz),
  // T_ab = int r_a r_b n dA [m^4] and U_ab = int r_a r_b (r x n) dA [m^5].
  struct SecondSums {
    std::array<Vec3, 6> T, U;
    SecondSums() {
      T.fill(Vec3::Zero());
      U.fill(Vec3::Zero());
    }
    SecondSums& operator+=(const SecondSums& o);
    SecondSums& operator-=(const SecondSums& o);
  };
  // One level of detail: its stations, what each serves, its band of components.
  struct DetailLevel {
    std::vector<Vec3> stations;       // [m] body frame
    std::vector<double> radius;       // [m] per station: the distance to the farthest corner it serves
    std::vector<int> group_station;   // per group
    std::size_t begin = 0, end = static_cast<std::size_t>(-1);
    std::size_t offset = 0;           // its first station in Scratch::models
  };
  // f(r) = value + gradient . r in body coordinates.
  struct LinearField {
    Vec3 gradient = Vec3::Zero();
    double value = 0;
    double At(const Vec3& r) const { return gradient.dot(r) + value; }
  };
  // The constructor's stages: the triangles ordered by a k-d tree so that clusters and groups are
  // compact boxes, their closed-form sums (and third moments for waves), each level's stations by
  // k-means over the groups, the radii of the fallbacks' estimates, and the runs of groups sharing
  // their stations.
  // The triangles in runs of at most kTrianglesPerCluster (ends in cluster_ends), in groups of at most
  // kClustersPerGroup x kTrianglesPerCluster triangles (ends in group_ends, counted in clusters).
  // Blocks of at most kGroupsPerBlock x kClustersPerGroup x kTrianglesPerCluster triangles (ends in
  // block_ends, counted in groups): the same bisection stopped higher, so the groups are the same.
  void SortTriangles(const TriangleMesh& mesh_B, std::vector<std::size_t>& cluster_ends,
                     std::vector<std::size_t>& group_ends, std::vector<std::size_t>& block_ends);
  static Cluster MakeCluster(std::size_t begin, std::size_t end, const Vec3& box_lo, const Vec3& box_hi,
                             const WetSums& sums);
  void BuildClusters(const std::vector<std::size_t>& ends);
  void BuildGroups(const std::vector<std::size_t>& ends);
  void BuildBlocks(const std::vector<std::size_t>& ends);
  void BuildSecondSums();
  DetailLevel PlaceStations(int stations) const;
  // True when the box lies wholly above the highest crest, `reach` above the mean level.
  static bool OutOfReach(const Cluster& c, const Pose& pose, double reach);
  // The depth [m] of the box's top below the mean level.
  static double TopDepth(const Cluster& c, const Pose& pose);
  // -1 wholly dry, +1 wholly wet, 0 cut, for a box against the depth field give or take `margin` [m].
  static int Classify(const Cluster& c, const LinearField& depth, double margin = 0);
  // Adds the closed form of wholly wet sums under a linear head (in the 3F, 12M units of detail::AddClippedTriangle).
  static void AddWet(const WetSums& sums, const LinearField& head, Wrench& sum);
  // Clips and integrates cut cluster `ci` under a linear or quadratic depth and head (cluster_clip.hpp:
  // on AVX2 its triangles one a lane, else triangle by triangle) into `clip`; AddClipped adds those
  // sums to a wrench.
  void ClipCluster(std::size_t ci, const LinearField& depth, const LinearField& head, detail::ClipSums& clip) const;
  void ClipCluster(std::size_t ci, const QuadraticField& depth, const QuadraticField& head,
                   detail::ClipSums& clip) const;
  static void AddClipped(const detail::ClipSums& clip, Wrench& sum);
  // Integrates clusters_[begin, end) in calm water (z the one exact depth and head), each decided whole
  // if it can be, else triangle by triangle; the wholly wet ones go into calm_wet, for one AddWet at the
  // end.
  void IntegrateCalmClusters(std::size_t begin, std::size_t end, const LinearField& z, Wrench& sum, WetSums& calm_wet,
                             PressureStats& stats) const;
  // AddWet for a quadratic head, from the wet set's third moments (SecondSums).
  static void AddWet(const WetSums& sums, const SecondSums& second, const QuadraticField& head, Wrench& sum);
  // A quadratic depth over box `b` and the boxes inside it: its linearisation about b's centre, give or
  // take `margin`, the most its quadratic part can add over b (`curvature`: |c4| ... |c9| of the depth).
  // One linear classification each then decides b (exactly as the quadratic's own bound would) and the
  // boxes inside it.
  struct LinearBound {
    LinearField depth;
    double margin = 0;
  };
  static LinearBound BoundOver(const Cluster& b, const QuadraticField& depth, const std::array<double, 6>& curvature);
  // PressureWrench's stages, each adding 3 F and 12 M to `sum`: calm water (one exact field), and waves
  // (the field expanded at the stations, about every cluster in per-cluster mode, or summed at every
  // vertex a crest can reach in per-vertex mode).
  void IntegrateCalm(const Pose& pose, Wrench& sum, PressureStats& stats) const;
  void IntegrateInWaves(const Pose& pose, const WaveField& waves, double t, Scratch& scratch, Wrench& sum,
                        PressureStats& stats) const;
  // An expansion about its origin (a station, a block's centre, or their lattice point) as the
  // body-frame quadratics of the pose.
  static StationModel InBodyAxes(const WaveExpansion& e, const Pose& pose);
  // Expands the field about every station of every level a wave (up to `reach` above the mean level)
  // can reach, into body-frame quadratics in `scratch.models`; the mean water motion over the wet ones.
  void ExpandAtStations(const Pose& pose, const WaveField& waves, double t, double reach, Scratch& scratch,
                        PressureStats& stats) const;
  // The groups of one run in the stations mode, from their stations' quadratics.
  struct StationRun;
  void IntegrateRunInWaves(const StationRun& run, const Pose& pose, double reach, const std::vector<StationModel>& models,
                           Wrench& sum, detail::ClipSums& clip, PressureStats& stats) const;
  // What the per-cluster mode's stages share in one call.
  struct PerClusterCall {
    const Pose& pose;
    const WaveField& waves;
    double t, ramp;
    Scratch& scratch;
    detail::ClipSums& clip;  // the cut clusters', added once at the end of the call
    PressureStats& stats;
  };
  // The waves' values and gradients at a box's centre (centre_B, at c_N in the world), and from them
  // the depth d = z + zeta and the head h = z + q linearised about it in body coordinates: the depth
  // first, as a dry box needs no head.
  struct CentreWaves {
    WaveValues v;
    Vec3 c_N, centre_B;
    LinearField Depth(const Mat3& R_NB) const;
    LinearField Head(const Mat3& R_NB) const;
  };
  // From the exact sum there (with reuse, from its lattice point's space-time expansion, memoised in
  // `slot` of Scratch::reused_clusters).
  CentreWaves WavesAbout(const Vec3& centre_B, std::size_t slot, const PerClusterCall& at) const;
  // Integrates a group whole if it lies wholly deeper than DeepBoxDepths::group by its own first-order
  // expansion, or a block by its own second-order one (the stations' quadratics, in closed form),
  // tried only where the box's top can be that deep: whether it did.
  bool IntegrateGroupIfDeep(std::size_t group, double reach, const PerClusterCall& at, Wrench& sum) const;
  bool IntegrateBlockIfDeep(std::size_t block, double reach, const PerClusterCall& at, Wrench& sum) const;
  void IntegrateGroupPerCluster(std::size_t group, double reach, const PerClusterCall& at, Wrench& sum) const;
  void IntegratePerVertex(const Pose& pose, const WaveField& waves, double t, double reach, Scratch& scratch,
                          Wrench& sum, PressureStats& stats) const;

  std::vector<Vec3> vertices_B_;  // [m] the mesh's vertices, shared by its triangles
  std::vector<Triangle> triangles_;
  // triangles_[i]'s corners as indices into vertices_B_, for the per-vertex mode; apart from Triangle
  // so that the calm-water loop does not carry them (bench/decay_run_bench.cpp).
  std::vector<std::array<std::size_t, 3>> corners_;
  std::vector<Cluster> clusters_;  // level 0
  std::vector<Cluster> groups_;    // level 1
  std::vector<Cluster> blocks_;    // level 2 (ranges in groups_): the per-cluster mode's deep boxes
  // The sums of the groups before each (GroupCount() + 1): calm water sums a streak of wholly wet groups
  // as one difference.
  std::vector<WetSums> group_sums_before_;
  std::vector<SecondSums> cluster_second_, group_second_, block_second_;  // beside clusters_, groups_, blocks_
  // For the clipping of a cut cluster (ClipCluster), one of two views, as the CPU has AVX2 + FMA
  // (simd_clipping_) or not: per cluster its triangles one a lane; or its distinct corners (from
  // cluster_corner_begin_[c] in cluster_corners_) and each of its triangles' corners as indices among them.
  bool simd_clipping_ = false;
  std::vector<detail::ClusterLanes> cluster_lanes_;
  std::vector<std::size_t> cluster_corner_begin_;
  std::vector<Vec3> cluster_corners_;
  std::vector<std::array<std::uint8_t, 3>> triangle_corner_;  // beside triangles_
  void BuildClusterClipping();
  detail::ClusterCorners CornersOf(std::size_t ci) const;
  std::vector<DetailLevel> levels_;
  // Groups that have the same station on every level share one quadratic depth and head, and their
  // wholly wet parts are summed before one closed-form integration. A run wholly dry or wholly wet as a
  // box is decided at once, without its groups (most of a SWATH's pontoons are under the troughs).
  struct StationRun {
    std::vector<std::size_t> models;  // per level, the index in Scratch::models
    std::vector<std::size_t> groups;
    Cluster box;          // the groups' bounding box and their closed-form sums
    SecondSums second;
    // The sums of the groups before each (groups.size() + 1 of them): a streak of wholly wet groups
    // [i, j) adds the difference of entries j and i.
    std::vector<WetSums> sums_before;
    std::vector<SecondSums> second_before;
  };
  std::vector<StationRun> runs_;
  void BuildRuns();
  Radii radii_;  // over the whole hull
  bool per_vertex_ = false;   // waves: the field is summed at every vertex a crest can reach
  bool per_cluster_ = false;  // waves: the field is expanded about every cluster's centre
  DeepBoxDepths deep_;
  // Reuse: the lattice point nearest a NED point and the middle of the interval of a time.
  struct ReuseCell {
    std::array<std::int64_t, 4> index;
    Vec3 point;  // [m] NED
    double t0;   // [s]
  };
  // A lattice and an interval with their inverses (CellOf multiplies: four a station and a cluster
  // every step).
  struct CellGrid {
    double lattice = 0, interval = 0, per_lattice = 0, per_interval = 0;
    CellGrid() = default;
    CellGrid(double l, double i) : lattice(l), interval(i), per_lattice(1.0 / l), per_interval(1.0 / i) {}
  };
  CellGrid reuse_grid_, crest_grid_;  // SetReuse's lattice and interval (zero: no reuse), and the crests'
  // Lattice points across the hull along any world axis (its diameter about the origin over the
  // lattice, and one either side): the span of Scratch::lattice_rows (LatticeRows::SetSpan).
  std::size_t lattice_span_ = 0;
  ReuseCell CellOf(const Vec3& at, double t) const;
  LatticePoint PointOf(const ReuseCell& cell) const;  // a reuse cell as the wave field's lattice point
  static ReuseCell CellOf(const Vec3& at, double t, const CellGrid& grid);
  // Per-cluster mode: the crests near a group are bounded over cells this many times the reuse's
  // lattice and interval, so that a group's bound is recomputed every few tens of steps and stays
  // tight where it counts, on the peak's waves (bench/chop_bench.cpp at Tp 1 s: 4 and 2 measured
  // against 8 and 2, 8 and 4, 16 and 4, within the machine's noise of each other).
  static constexpr double kCrestLatticePerReuse = 4, kCrestIntervalPerReuse = 2;
  static constexpr double kHalfDiagonalPerLattice2D = 0.7071067811865476;  // sqrt(2) / 2
  // The highest crest that can reach `group` (its centre at centre_N) at t: MaxElevationNear over the
  // group's radius and its crest cell, memoised per cell in `crest` (a pure function of the cell, like
  // Recall's).
  double CrestNear(std::size_t group, const Vec3& centre_N, const WaveField& waves, double t,
                   Scratch::Crest& crest) const;
  // Whether `reused` holds the expansion of `waves` for (cell, band), computing it by `expand(&e)` if
  // not: false for a field without time rates.
  template <class ExpandInTime>
  bool Recall(Scratch::Reused& reused, const WaveField& waves, const ReuseCell& cell, const ComponentBand& band,
              bool first_order, PressureStats& stats, const ExpandInTime& expand) const;
  // The second-order expansion of components [begin, end) at NED point `at`, for a station or box
  // reaching `radius` from it (the components decayed there left out): with reuse, of its lattice
  // point, memoised in `reused` (its slot in `scratch`; null without reuse), its fresh sums from
  // `scratch.lattice_rows`.
  WaveExpansion ExpandBandAbout(const Vec3& at, std::size_t begin, std::size_t end, double radius,
                                const WaveField& waves, double t, Scratch& scratch, Scratch::Reused* reused,
                                PressureStats& stats) const;
};

// Bound on the difference between the wave model the integrator uses and the exact sum of components,
// in pressure head or elevation [m]: sum a k^3 R^3 / 6 + sum a k^2 r^2 / 2 (Taylor remainders).
// Per component the relative error of the model is at most e_i = (k R)^3 / 6 + (k r)^2 / 2, plus, for an
// expansion reused over `interval` [s] (SetReuse; w t = w interval / 2 at its ends), the time terms
// (k R + k r) (w t)^2 / 2 + (w t)^3 / 6 that its rates leave out (capped at 2); MaxWaveModelError adds
// a_i e_i as if all were in phase, RmsWaveModelError takes the components' random phases into account:
// sqrt(sum (a_i e_i)^2 / 2), comparable with the sea's standard deviation. RelativeWaveModelError is e_i
// for a component of wave number k [rad/m] and frequency omega [rad/s].
struct WaveComponent;
double RelativeWaveModelError(double k, double omega, double station_radius, double group_radius, double interval = 0);
double MaxWaveModelError(const std::vector<WaveComponent>& components, double station_radius, double group_radius,
                         double interval = 0);
double RmsWaveModelError(const std::vector<WaveComponent>& components, double station_radius, double group_radius,
                         double interval = 0);

}  // namespace vesselsim::hydro
