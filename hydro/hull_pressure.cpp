#include "vesselsim/hydro/hull_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <tuple>

#include "vesselsim/base/check.hpp"
#include "vesselsim/hydro/linear_waves.hpp"

namespace vesselsim::hydro {
namespace {

// Orders order[begin, end) into runs of at most `unit` spatially compact entries and appends each
// run's end to `ends`: recursive bisection of the centroids' bounding box at the middle of its widest
// axis (at the median when one side would be empty). Halving space, not the count, keeps every run
// compact on a surface mesh: runs of a fixed count, by a space-filling curve or median splits, were
// 0.3 m across on the SWATH, as thin slabs reaching across several pipes.
void Bisect(std::vector<std::size_t>& order, std::size_t begin, std::size_t end, std::size_t unit,
            const std::vector<Vec3>& centroid, std::vector<std::size_t>& ends) {
  if (end - begin <= unit) {
    if (end > begin) ends.push_back(end);
    return;
  }
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(centroid[order[i]]);
    hi = hi.cwiseMax(centroid[order[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const double middle = 0.5 * (lo[axis] + hi[axis]);
  const auto first = order.begin() + static_cast<std::ptrdiff_t>(begin), last = order.begin() + static_cast<std::ptrdiff_t>(end);
  auto split = std::stable_partition(first, last, [&](std::size_t t) { return centroid[t][axis] < middle; });
  if (split == first || split == last) {  // coincident centroids along the axis: split the count
    split = first + static_cast<std::ptrdiff_t>((end - begin) / 2);
    std::nth_element(first, split, last, [&](std::size_t a, std::size_t b) {
      const double ka = centroid[a][axis], kb = centroid[b][axis];
      return ka < kb || (ka == kb && a < b);  // ties by index: the same halves on every platform
    });
  }
  const auto mid = static_cast<std::size_t>(split - order.begin());
  Bisect(order, begin, mid, unit, centroid, ends);
  Bisect(order, mid, end, unit, centroid, ends);
}

// Deterministic k-means of points into at most `count` centres, seeded by farthest-point sampling.
std::vector<int> Partition(const std::vector<Vec3>& points, int count, std::vector<Vec3>& centres) {
  centres.clear();
  std::vector<int> label(points.size(), 0);
  if (points.empty()) return label;
  centres.push_back(points.front());
  while (static_cast<int>(centres.size()) < std::min<int>(count, static_cast<int>(points.size()))) {
    std::size_t farthest = 0;
    double best = -1;
    for (std::size_t i = 0; i < points.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& c : centres) nearest = std::min(nearest, (points[i] - c).squaredNorm());
      if (nearest > best) {
        best = nearest;
        farthest = i;
      }
    }
    centres.push_back(points[farthest]);
  }
  for (int iter = 0; iter < 50; ++iter) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < centres.size(); ++c) {
        const double d = (points[i] - centres[c]).squaredNorm();
        if (d < best) {
          best = d;
          label[i] = static_cast<int>(c);
        }
      }
    }
    std::vector<Vec3> sum(centres.size(), Vec3::Zero());
    std::vector<int> n(centres.size(), 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      sum[label[i]] += points[i];
      ++n[label[i]];
    }
    for (std::size_t c = 0; c < centres.size(); ++c) {
      if (n[c] > 0) centres[c] = sum[c] / n[c];
    }
  }
  return label;
}

}  // namespace

HullPressureIntegrator::HullPressureIntegrator(const TriangleMesh& mesh_B, int stations, DeepBoxDepths deep)
    : HullPressureIntegrator(mesh_B, {WaveLevel{stations == kPerVertex || stations == kPerCluster ? kDefaultStations
                                                                                                   : std::max(1, stations)}}) {
  per_vertex_ = stations == kPerVertex;
  per_cluster_ = stations == kPerCluster;
  deep_ = deep;
}

HullPressureIntegrator::HullPressureIntegrator(const TriangleMesh& mesh_B, const std::vector<WaveLevel>& levels)
    : vertices_B_(mesh_B.vertices) {
  std::vector<std::size_t> cluster_ends, group_ends, block_ends;
  SortTriangles(mesh_B, cluster_ends, group_ends, block_ends);
  BuildClusters(cluster_ends);
  BuildGroups(group_ends);
  BuildBlocks(block_ends);
  BuildSecondSums();
  BuildClusterClipping();
  std::size_t offset = 0;
  for (const WaveLevel& l : levels) {
    DetailLevel level = PlaceStations(l.stations);
    level.begin = l.begin;
    level.end = l.end;
    level.offset = offset;
    offset += level.stations.size();
    levels_.push_back(std::move(level));
  }
  VESSELSIM_CHECK(!levels_.empty(), "a hull pressure integrator has at least one level of wave stations");
  radii_ = RadiiWithinReach(Pose{}, std::numeric_limits<double>::infinity());
  BuildRuns();
}

void HullPressureIntegrator::SortTriangles(const TriangleMesh& mesh_B, std::vector<std::size_t>& cluster_ends,
                                           std::vector<std::size_t>& group_ends_in_clusters,
                                           std::vector<std::size_t>& block_ends_in_groups) {
  const std::size_t n = mesh_B.triangles.size();
  std::vector<Triangle> unsorted(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) unsorted[i].r[k] = mesh_B.vertices[mesh_B.triangles[i][k]];
  }
  std::vector<Vec3> centroid(n);
  for (std::size_t i = 0; i < n; ++i) centroid[i] = (unsorted[i].r[0] + unsorted[i].r[1] + unsorted[i].r[2]) / 3.0;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Blocks first, then the groups inside each block and the clusters inside each group. Bisect
  // splits a set the same way whatever its unit, so the groups are those of bisecting the whole hull.
  std::vector<std::size_t> block_ends, group_ends;
  Bisect(order, 0, n, kTrianglesPerCluster * kClustersPerGroup * kGroupsPerBlock, centroid, block_ends);
  std::size_t begin = 0;
  for (std::size_t end : block_ends) {
    Bisect(order, begin, end, kTrianglesPerCluster * kClustersPerGroup, centroid, group_ends);
    block_ends_in_groups.push_back(group_ends.size());
    begin = end;
  }
  begin = 0;
  for (std::size_t end : group_ends) {
    Bisect(order, begin, end, kTrianglesPerCluster, centroid, cluster_ends);
    group_ends_in_clusters.push_back(cluster_ends.size());
    begin = end;
  }
  triangles_.reserve(n);
  corners_.reserve(n);
  for (std::size_t i : order) {
    const auto& c = mesh_B.triangles[i];
    corners_.push_back({static_cast<std::size_t>(c[0]), static_cast<std::size_t>(c[1]), static_cast<std::size_t>(c[2])});
    Triangle t = unsorted[i];
    t.S = 0.5 * (t.r[1] - t.r[0]).cross(t.r[2] - t.r[0]);
    t.sum = t.r[0] + t.r[1] + t.r[2];
    triangles_.push_back(t);
  }
}

HullPressureIntegrator::Cluster HullPressureIntegrator::MakeCluster(std::size_t begin, std::size_t end,
                                                                    const Vec3& box_lo, const Vec3& box_hi,
                                                                    const WetSums& sums) {
  Cluster c;
  c.begin = begin;
  c.end = end;
  c.centre = 0.5 * (box_lo + box_hi);
  c.half = 0.5 * (box_hi - box_lo);
  c.radius = c.half.norm();
  c.sums = sums;
  return c;
}

// Level 0: the k-d leaves of at most kTrianglesPerCluster triangles.
void HullPressureIntegrator::BuildClusters(const std::vector<std::size_t>& ends) {
  std::size_t begin = 0;
  for (std::size_t end : ends) {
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
    clusters_.push_back(MakeCluster(begin, end, lo_c, hi_c, sums));
    begin = end;
  }
}

// Level 1: the k-d leaves of at most kTrianglesPerCluster x kClustersPerGroup triangles, as runs of clusters.
void HullPressureIntegrator::BuildGroups(const std::vector<std::size_t>& ends) {
  std::size_t begin = 0;
  for (std::size_t end : ends) {
    Vec3 lo_g = Vec3::Constant(1e300), hi_g = Vec3::Constant(-1e300);
    WetSums sums;
    for (std::size_t i = begin; i < end; ++i) {
      const Cluster& c = clusters_[i];
      lo_g = lo_g.cwiseMin(c.centre - c.half);
      hi_g = hi_g.cwiseMax(c.centre + c.half);
      sums += c.sums;
    }
    groups_.push_back(MakeCluster(begin, end, lo_g, hi_g, sums));
    begin = end;
  }
  group_sums_before_.assign(1, WetSums{});
  for (const Cluster& g : groups_) {
    group_sums_before_.push_back(group_sums_before_.back());
    group_sums_before_.back() += g.sums;
  }
}

// Level 2: the k-d nodes of at most kGroupsPerBlock groups' worth of triangles, as runs of groups.
void HullPressureIntegrator::BuildBlocks(const std::vector<std::size_t>& ends) {
  std::size_t begin = 0;
  for (std::size_t end : ends) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (std::size_t i = begin; i < end; ++i) {
      lo = lo.cwiseMin(groups_[i].centre - groups_[i].half);
      hi = hi.cwiseMax(groups_[i].centre + groups_[i].half);
    }
    WetSums sums = group_sums_before_[end];
    sums -= group_sums_before_[begin];
    blocks_.push_back(MakeCluster(begin, end, lo, hi, sums));
    begin = end;
  }
}

// Per triangle (normal n, area A): T_ab = n int r_a r_b dA, and U_ab = (int r_a r_b r dA) x n by the
// seven-point rule exact for cubics (weights 1/20 at the corners, 2/15 at the edge midpoints, 9/20 at the
// centroid; Strang & Fix 1973, An Analysis of the Finite Element Method, table 4.1). Exact, not the
// clipped triangles' linear interpolation between corners: on facets long for the waves (the 0.5 m
// panels of tests/experiments/rao_sweep_test.cpp) interpolation is off by (k l)^2 / 8, 8 % in heave there.
void HullPressureIntegrator::BuildSecondSums() {
  static constexpr int kPairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  cluster_second_.assign(clusters_.size(), SecondSums{});
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    for (std::size_t i = clusters_[c].begin; i < clusters_[c].end; ++i) {
      const Triangle& t = triangles_[i];
      const double area = t.S.norm();
      if (area == 0.0) continue;
      const Vec3 n = t.S / area;
      const Mat3 Q = TriangleSecondMoment(t.r[0], t.r[1], t.r[2], area);
      const std::array<std::pair<Vec3, double>, 7> rule{{{t.r[0], 1.0 / 20},
                                                         {t.r[1], 1.0 / 20},
                                                         {t.r[2], 1.0 / 20},
                                                         {0.5 * (t.r[0] + t.r[1]), 2.0 / 15},
                                                         {0.5 * (t.r[1] + t.r[2]), 2.0 / 15},
                                                         {0.5 * (t.r[2] + t.r[0]), 2.0 / 15},
                                                         {t.sum / 3.0, 9.0 / 20}}};
      for (std::size_t p = 0; p < 6; ++p) {
        const int a = kPairs[p][0], b = kPairs[p][1];
        Vec3 third = Vec3::Zero();
        for (const auto& [x, w] : rule) third += (w * area * x[a] * x[b]) * x;
        cluster_second_[c].T[p] += Q(a, b) * n;
        cluster_second_[c].U[p] += third.cross(n);
      }
    }
  }
  group_second_.assign(groups_.size(), SecondSums{});
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    for (std::size_t c = groups_[g].begin; c < groups_[g].end; ++c) group_second_[g] += cluster_second_[c];
  }
  block_second_.assign(blocks_.size(), SecondSums{});
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    for (std::size_t g = blocks_[b].begin; g < blocks_[b].end; ++g) block_second_[b] += group_second_[g];
  }
}

void HullPressureIntegrator::BuildClusterClipping() {
  // The CPU decides once which build clips, and so which of the two views of a cluster is kept.
  simd_clipping_ = detail::HaveSimdWaveSums();
  if (simd_clipping_) {
    cluster_lanes_.assign(clusters_.size(), detail::ClusterLanes{});
    for (std::size_t ci = 0; ci < clusters_.size(); ++ci) {
      for (std::size_t i = clusters_[ci].begin; i < clusters_[ci].end; ++i) {
        const Triangle& tri = triangles_[i];
        const std::size_t lane = i - clusters_[ci].begin;
        for (std::size_t k = 0; k < 3; ++k) {
          cluster_lanes_[ci].x[k][lane] = tri.r[k].x();
          cluster_lanes_[ci].y[k][lane] = tri.r[k].y();
          cluster_lanes_[ci].z[k][lane] = tri.r[k].z();
        }
        cluster_lanes_[ci].sx[lane] = tri.S.x();
        cluster_lanes_[ci].sy[lane] = tri.S.y();
        cluster_lanes_[ci].sz[lane] = tri.S.z();
      }
    }
    return;
  }
  triangle_corner_.resize(triangles_.size());
  for (const Cluster& c : clusters_) {
    cluster_corner_begin_.push_back(cluster_corners_.size());
    std::vector<std::size_t> seen;  // mesh vertex indices of this cluster's corners
    for (std::size_t i = c.begin; i < c.end; ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        const std::size_t v = corners_[i][k];
        auto it = std::find(seen.begin(), seen.end(), v);
        if (it == seen.end()) {
          seen.push_back(v);
          cluster_corners_.push_back(vertices_B_[v]);
          it = seen.end() - 1;
        }
        triangle_corner_[i][k] = static_cast<std::uint8_t>(it - seen.begin());
      }
    }
  }
  cluster_corner_begin_.push_back(cluster_corners_.size());
}

detail::ClusterCorners HullPressureIntegrator::CornersOf(std::size_t ci) const {
  const Cluster& c = clusters_[ci];
  const std::size_t first = cluster_corner_begin_[ci];
  return {triangles_.data() + c.begin, c.end - c.begin, cluster_corners_.data() + first,
          cluster_corner_begin_[ci + 1] - first, triangle_corner_.data() + c.begin};
}

void HullPressureIntegrator::SetBands(const std::vector<std::pair<std::size_t, std::size_t>>& bands) {
  VESSELSIM_CHECK(bands.size() == levels_.size(), "a band for every level of wave stations");
  for (std::size_t l = 0; l < levels_.size(); ++l) std::tie(levels_[l].begin, levels_[l].end) = bands[l];
  BuildRuns();
}

void HullPressureIntegrator::BuildRuns() {
  runs_.clear();
  std::map<std::vector<std::size_t>, std::size_t> run_of;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    std::vector<std::size_t> models;
    for (const DetailLevel& level : levels_) {
      if (level.begin < level.end) models.push_back(level.offset + static_cast<std::size_t>(level.group_station[g]));
    }
    const auto [it, added] = run_of.try_emplace(models, runs_.size());
    if (added) runs_.push_back({models, {}, {}, {}, {}, {}});
    runs_[it->second].groups.push_back(g);
  }
  for (StationRun& run : runs_) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    WetSums sums;
    run.sums_before = {sums};
    run.second_before = {run.second};
    for (std::size_t g : run.groups) {
      lo = lo.cwiseMin(groups_[g].centre - groups_[g].half);
      hi = hi.cwiseMax(groups_[g].centre + groups_[g].half);
      sums += groups_[g].sums;
      run.second += group_second_[g];
      run.sums_before.push_back(sums);
      run.second_before.push_back(run.second);
    }
    run.box = MakeCluster(0, 0, lo, hi, sums);
  }
}

HullPressureIntegrator::DetailLevel HullPressureIntegrator::PlaceStations(int stations) const {
  DetailLevel level;
  std::vector<Vec3> group_centres;
  for (const Cluster& g : groups_) group_centres.push_back(g.centre);
  if (static_cast<std::size_t>(stations) >= groups_.size()) {  // every group its own station
    level.stations = group_centres;
    level.group_station.resize(groups_.size());
    std::iota(level.group_station.begin(), level.group_station.end(), 0);
  } else {
    level.group_station = Partition(group_centres, stations, level.stations);
  }
  level.radius.assign(level.stations.size(), -1.0);  // -1: a k-means centre left without groups
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const auto s = static_cast<std::size_t>(level.group_station[g]);
    level.radius[s] = std::max(level.radius[s], (groups_[g].centre - level.stations[s]).norm() + groups_[g].half.norm());
  }
  return level;
}

// Radii for the fallbacks' estimates: area-weighted means over the clusters a crest can reach, each
// box's depth bounded by its half sizes along the world's down axis (the test of EdgeLength and
// OutOfReach), so that a large flat panel above the crests (a deck) does not stand for the hull.
HullPressureIntegrator::Radii HullPressureIntegrator::RadiiWithinReach(const Pose& pose, double reach) const {
  const DetailLevel& first = levels_.front();
  const Mat3 extent = pose.R_NB.cwiseAbs();  // a box's half sizes to its half heights in the world
  Radii sum;
  double area = 0;
  for (const Cluster& block : blocks_) {
    for (std::size_t g = block.begin; g < block.end; ++g) {
      const Cluster& grp = groups_[g];
      const double station = (grp.centre - first.stations[static_cast<std::size_t>(first.group_station[g])]).norm();
      for (std::size_t c = grp.begin; c < grp.end; ++c) {
        const Cluster& cl = clusters_[c];
        const double deepest = (pose.R_NB * cl.centre + pose.p_NB_N).z() + extent.row(2).dot(cl.half);
        if (deepest + reach <= 0) continue;
        double a = 0;
        for (std::size_t i = cl.begin; i < cl.end; ++i) a += triangles_[i].S.norm();
        area += a;
        sum.cluster += a * cl.radius;
        sum.group += a * grp.radius;
        sum.block += a * block.radius;
        sum.station += a * (station + grp.radius);
      }
    }
  }
  if (area > 0) {
    sum.cluster /= area;
    sum.group /= area;
    sum.block /= area;
    sum.station /= area;
  }
  return sum;
}

double HullPressureIntegrator::EdgeLength(const Pose& pose, double reach) const {
  double sum = 0, area = 0;
  for (const Triangle& t : triangles_) {
    double top = -std::numeric_limits<double>::infinity();
    for (const Vec3& r : t.r) top = std::max(top, (pose.R_NB * r + pose.p_NB_N).z());
    if (top + reach <= 0) continue;
    const double edges = (t.r[1] - t.r[0]).norm() + (t.r[2] - t.r[1]).norm() + (t.r[0] - t.r[2]).norm();
    sum += t.S.norm() * edges / 3;
    area += t.S.norm();
  }
  return area > 0 ? sum / area : 0.0;
}

HullPressureIntegrator::WetSums& HullPressureIntegrator::WetSums::operator+=(const WetSums& o) {
  S += o.S;
  P += o.P;
  Mq += o.Mq;
  m += o.m;
  return *this;
}

HullPressureIntegrator::WetSums& HullPressureIntegrator::WetSums::operator-=(const WetSums& o) {
  S -= o.S;
  P -= o.P;
  Mq -= o.Mq;
  m -= o.m;
  return *this;
}

// Inline: called per box in the hot loops below (bench/chop_bench.cpp).
inline bool HullPressureIntegrator::OutOfReach(const Cluster& c, const Pose& pose, double reach) {
  return pose.R_NB.row(2).dot(c.centre) + pose.p_NB_N.z() + c.radius + reach <= 0;
}

inline double HullPressureIntegrator::TopDepth(const Cluster& c, const Pose& pose) {
  return pose.R_NB.row(2).dot(c.centre) + pose.p_NB_N.z() - pose.R_NB.row(2).cwiseAbs().dot(c.half);
}

inline int HullPressureIntegrator::Classify(const Cluster& c, const LinearField& depth, double margin) {
  const double centre_depth = depth.At(c.centre);
  const double extent = depth.gradient.cwiseAbs().dot(c.half) + margin;  // half the box's range of depth
  if (centre_depth + extent <= 0.0) return -1;
  if (centre_depth - extent >= 0.0) return 1;
  return 0;
}

void HullPressureIntegrator::AddWet(const WetSums& w, const LinearField& head, Wrench& sum) {
  sum.force_B -= 3.0 * (w.P * head.gradient + head.value * w.S);
  sum.torque_B += 12.0 * (w.Mq * head.gradient - head.value * w.m);
}

void HullPressureIntegrator::ClipCluster(std::size_t ci, const LinearField& depth, const LinearField& head,
                                         detail::ClipSums& clip) const {
  const std::array<double, 4> d{depth.value, depth.gradient.x(), depth.gradient.y(), depth.gradient.z()};
  const std::array<double, 4> h{head.value, head.gradient.x(), head.gradient.y(), head.gradient.z()};
  if (simd_clipping_) {
    detail::ClipLinearAvx2(cluster_lanes_[ci], d.data(), h.data(), clip);
  } else {
    detail::ClipLinearPortable(CornersOf(ci), d.data(), h.data(), clip);
  }
}

void HullPressureIntegrator::ClipCluster(std::size_t ci, const QuadraticField& depth, const QuadraticField& head,
                                         detail::ClipSums& clip) const {
  if (simd_clipping_) {
    detail::ClipQuadraticAvx2(cluster_lanes_[ci], depth.c.data(), head.c.data(), clip);
  } else {
    detail::ClipQuadraticPortable(CornersOf(ci), depth.c.data(), head.c.data(), clip);
  }
}

void HullPressureIntegrator::AddClipped(const detail::ClipSums& clip, Wrench& sum) {
  for (std::size_t i = 0; i < detail::ClusterLanes::kLanes; ++i) {
    sum.force_B += Vec3(clip.fx[i], clip.fy[i], clip.fz[i]);
    sum.torque_B += Vec3(clip.tx[i], clip.ty[i], clip.tz[i]);
  }
}

namespace {
// Adds the sums of the wholly wet boxes [begin, end) of a sequence: one box's own (`own(i)`), or the
// difference of the sequence's running sums (`before[i]`, the sums of the boxes before i). Consecutive
// wet boxes in the k-d order are common (a pontoon under the troughs): a streak costs two additions.
template <class Sums, class Own>
void AddStreak(Sums& to, const std::vector<Sums>& before, std::size_t begin, std::size_t end, const Own& own) {
  if (end - begin == 1) {
    to += own(begin);
  } else if (end > begin) {
    to += before[end];
    to -= before[begin];
  }
}
}  // namespace

void HullPressureIntegrator::IntegrateCalmClusters(std::size_t begin, std::size_t end, const LinearField& z,
                                                   Wrench& sum, WetSums& calm_wet, PressureStats& stats) const {
  for (std::size_t ci = begin; ci < end; ++ci) {
    const Cluster& c = clusters_[ci];
    const int state = Classify(c, z);
    if (state < 0) {
      ++stats.dry_clusters;
      continue;
    }
    if (state > 0) {
      ++stats.wet_clusters;
      calm_wet += c.sums;
      continue;
    }
    ++stats.clipped_clusters;
    for (std::size_t i = c.begin; i < c.end; ++i) {
      const Triangle& tri = triangles_[i];
      const std::array<double, 3> d{z.At(tri.r[0]), z.At(tri.r[1]), z.At(tri.r[2])};
      detail::AddClippedTriangle<true>(tri.r, tri.sum, tri.S, d, d, sum.force_B, sum.torque_B);
    }
    stats.clipped_triangles += c.end - c.begin;
  }
}

// The stages below each add 3 F and 12 M per unit rho g to `sum`; the constant factors are applied once
// here.
Wrench HullPressureIntegrator::PressureWrench(const Pose& pose, double rho_g, const WaveField& waves, double t,
                                              PressureStats* stats, Scratch* scratch) const {
  Wrench sum;
  PressureStats local;
  if (waves.IsCalm()) {
    IntegrateCalm(pose, sum, local);
  } else {
    Scratch local_scratch;
    IntegrateInWaves(pose, waves, t, scratch ? *scratch : local_scratch, sum, local);
  }
  Wrench total;
  total.force_B = rho_g / 3.0 * sum.force_B;
  total.torque_B = rho_g / 12.0 * sum.torque_B;
  if (stats) *stats = local;
  return total;
}

void HullPressureIntegrator::IntegrateCalm(const Pose& pose, Wrench& sum, PressureStats& stats) const {
  // d = h = z = w . r + p_z, w the world down axis in body coordinates: exact and shared, so the wholly
  // wet parts are summed first and integrated once.
  const LinearField z{pose.R_NB.row(2).transpose(), pose.p_NB_N.z()};
  WetSums calm_wet;
  const auto own = [&](std::size_t i) -> const WetSums& { return groups_[i].sums; };
  std::size_t streak = 0;  // groups [streak, g) are wholly wet
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const int state = Classify(groups_[g], z);
    if (state > 0) {
      ++stats.wet_groups;
      continue;
    }
    AddStreak(calm_wet, group_sums_before_, streak, g, own);
    streak = g + 1;
    if (state < 0) {
      ++stats.dry_groups;
      continue;
    }
    IntegrateCalmClusters(groups_[g].begin, groups_[g].end, z, sum, calm_wet, stats);  // cut
  }
  AddStreak(calm_wet, group_sums_before_, streak, groups_.size(), own);
  AddWet(calm_wet, z, sum);
}

void HullPressureIntegrator::IntegrateInWaves(const Pose& pose, const WaveField& waves, double t, Scratch& scratch,
                                              Wrench& sum, PressureStats& stats) const {
  const double reach = waves.MaxElevation();
  if (per_vertex_) {
    IntegratePerVertex(pose, waves, t, reach, scratch, sum, stats);
    return;
  }
  // The fallbacks expand no stations, so their damping sees still water (the mean orbital velocity
  // stays zero): so since the per-cluster mode was written, and the Cummins RAO check
  // (tests/experiments/rao_sweep_test.cpp), whose frequency domain damps absolute velocity, is pinned
  // to it (a finding left open: issue 13's note).
  if (per_cluster_) {
    if (ReuseLattice() > 0) {
      scratch.reused_clusters.resize(clusters_.size() + groups_.size() + blocks_.size());
      scratch.lattice_rows.SetSpan(lattice_span_);
      scratch.crests.resize(groups_.size());
    }
    detail::ClipSums clip;
    const PerClusterCall at{pose, waves, t, waves.Ramp(t), scratch, clip, stats};  // the ramp once: a virtual call
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      // A block below the depth where even the peak's waves have mostly died away (the SWATH's
      // pontoons in Tp 1 s chop) takes one expansion for its groups.
      const Cluster& block = blocks_[b];
      const std::size_t count = block.end - block.begin;
      if (OutOfReach(block, pose, reach)) {
        stats.dry_groups += count;
        continue;
      }
      if (IntegrateBlockIfDeep(b, reach, at, sum)) continue;
      for (std::size_t g = block.begin; g < block.end; ++g) {
        // Cheap culls before any wave model: the box cannot reach the highest crest anywhere, or (with
        // reuse, memoised) the highest crest near it. In Tp 1 s chop of Hs 0.1 m the first is 0.21 m,
        // the second about 0.12 m on average over the default SWATH's groups: a fifth of its
        // expansions a step are left out. The second culls only what is above the mean level (the
        // bound is at least 0), so groups wholly below it (most of a SWATH's) are not bounded.
        const Cluster& box = groups_[g];
        double crest = reach;
        bool dry = OutOfReach(box, pose, crest);
        if (!dry && ReuseLattice() > 0) {
          const Vec3 centre_N = pose.R_NB * box.centre + pose.p_NB_N;
          if (centre_N.z() < box.radius) {
            crest = CrestNear(g, centre_N, waves, t, scratch.crests[g]);
            dry = OutOfReach(box, pose, crest);
          }
        }
        if (dry) {
          ++stats.dry_groups;
          continue;
        }
        IntegrateGroupPerCluster(g, crest, at, sum);
      }
    }
    AddClipped(clip, sum);
    return;
  }
  ExpandAtStations(pose, waves, t, reach, scratch, stats);
  detail::ClipSums clip;
  for (const StationRun& run : runs_) IntegrateRunInWaves(run, pose, reach, scratch.models, sum, clip, stats);
  AddClipped(clip, sum);
}

void HullPressureIntegrator::SetReuse(double lattice, double interval) {
  VESSELSIM_CHECK(lattice >= 0 && interval >= 0 && (lattice > 0) == (interval > 0),
                  "reuse takes a lattice and an interval, both positive, or neither");
  reuse_grid_ = lattice > 0 ? CellGrid(lattice, interval) : CellGrid();
  crest_grid_ = lattice > 0 ? CellGrid(kCrestLatticePerReuse * lattice, kCrestIntervalPerReuse * interval) : CellGrid();
  double radius = 0;
  for (const Cluster& g : groups_) radius = std::max(radius, g.centre.norm() + g.radius);
  lattice_span_ = lattice > 0 ? static_cast<std::size_t>(std::min(2 * radius / lattice, 1e9)) + 3 : 0;
}

// Inline: per station and per cluster every step (bench/chop_bench.cpp: 6 % of a Tp 1 s step out of line).
[[gnu::always_inline]] inline HullPressureIntegrator::ReuseCell HullPressureIntegrator::CellOf(const Vec3& at, double t,
                                                                                         const CellGrid& grid) {
  ReuseCell c;
  // Nearest by floor(x + 0.5) in two instructions, not libm's llround call; |x| < 2^63 for any
  // lattice and interval the compiler sets.
  const auto nearest = [](double x) {
    const double y = x + 0.5;
    const auto i = static_cast<std::int64_t>(y);
    return i - static_cast<std::int64_t>(y < static_cast<double>(i));
  };
  c.index = {nearest(at.x() * grid.per_lattice), nearest(at.y() * grid.per_lattice),
             nearest(at.z() * grid.per_lattice), nearest(t * grid.per_interval)};
  c.point = grid.lattice * Vec3(static_cast<double>(c.index[0]), static_cast<double>(c.index[1]),
                                static_cast<double>(c.index[2]));
  c.t0 = grid.interval * static_cast<double>(c.index[3]);
  return c;
}

[[gnu::always_inline]] inline HullPressureIntegrator::ReuseCell HullPressureIntegrator::CellOf(const Vec3& at,
                                                                                         double t) const {
  return CellOf(at, t, reuse_grid_);
}

LatticePoint HullPressureIntegrator::PointOf(const ReuseCell& cell) const {
  return {cell.point, cell.t0, cell.index, reuse_grid_.lattice, reuse_grid_.interval};
}

double HullPressureIntegrator::CrestNear(std::size_t group, const Vec3& centre_N, const WaveField& waves, double t,
                                         Scratch::Crest& crest) const {
  // The box is within |half| of its centre, the centre within half a cell's diagonal of the cell's
  // point horizontally (the cell's height does not matter: it is not in the key).
  const ReuseCell cell = CellOf(centre_N, t, crest_grid_);
  const double radius = groups_[group].radius + kHalfDiagonalPerLattice2D * crest_grid_.lattice;
  const auto& i = cell.index;
  const auto& j = crest.cell;
  if (i[0] == j[0] && i[1] == j[1] && i[3] == j[3] && crest.field == waves.Id() && crest.radius == radius &&
      crest.lattice == crest_grid_.lattice && crest.interval == crest_grid_.interval) {
    return crest.height;
  }
  crest.height = waves.MaxElevationNear(cell.point.x(), cell.point.y(), cell.t0, radius, 0.5 * crest_grid_.interval);
  crest.field = waves.Id();
  crest.radius = radius;
  crest.lattice = crest_grid_.lattice;
  crest.interval = crest_grid_.interval;
  crest.cell = cell.index;
  return crest.height;
}

template <class ExpandInTime>
bool HullPressureIntegrator::Recall(Scratch::Reused& reused, const WaveField& waves, const ReuseCell& cell,
                                    const ComponentBand& band, bool first_order, PressureStats& stats,
                                    const ExpandInTime& expand) const {
  // The cell first, element by element (std::array's == calls memcmp): it is what changes.
  const auto& i = cell.index;
  const auto& j = reused.cell;
  if (i[0] == j[0] && i[1] == j[1] && i[2] == j[2] && i[3] == j[3] && reused.field == waves.Id() &&
      reused.first_order == first_order && reused.lattice == ReuseLattice() && reused.interval == ReuseInterval() &&
      reused.begin == band.begin && reused.end == band.end && reused.depth == band.depth) {
    return true;
  }
  const bool rates = expand(&reused.expansion);
  reused.field = rates ? waves.Id() : 0;
  reused.first_order = first_order;
  reused.begin = band.begin;
  reused.end = band.end;
  reused.depth = band.depth;
  reused.lattice = ReuseLattice();
  reused.interval = ReuseInterval();
  reused.cell = cell.index;
  if (rates) ++stats.fresh_expansions;
  return rates;
}

WaveExpansion HullPressureIntegrator::ExpandBandAbout(const Vec3& at, std::size_t begin, std::size_t end,
                                                      double radius, const WaveField& waves, double t,
                                                      Scratch& scratch, Scratch::Reused* reused,
                                                      PressureStats& stats) const {
  ++stats.wave_expansions;
  if (reused) {
    const ReuseCell cell = CellOf(at, t);
    // The band's depth from the lattice point, so that the memo's key determines it: the station is
    // within half a diagonal of it.
    const ComponentBand band{begin, end, cell.point.z() - radius - ReuseReach()};
    if (Recall(*reused, waves, cell, band, false, stats, [&](WaveExpansionInTime* e) {
          return waves.ExpandBandInTimeOnLattice(PointOf(cell), band, scratch.lattice_rows, e);
        })) {
      return reused->expansion.At(t, waves.Ramp(t));
    }
  }
  ++stats.fresh_expansions;
  return waves.ExpandBand(at, t, ComponentBand{begin, end, at.z() - radius});
}

namespace {
// f(r) = value + g . (A r) + (A r)^T H (A r) / 2 as a quadratic in body coordinates r, A the map from
// body axes to the expansion's (R, or its horizontal rows): the Hessian A^T H A from its six distinct
// entries, H being symmetric (a station's conversion is most of its cost once its sum is reused).
template <int N>
HullPressureIntegrator::QuadraticField Rotated(double value, const Eigen::Matrix<double, N, 1>& g,
                                               const Eigen::Matrix<double, N, N>& H,
                                               const Eigen::Matrix<double, N, 3>& A) {
  const Eigen::Matrix<double, N, 3> HA = H * A;
  const Vec3 gradient = A.transpose() * g;
  const auto entry = [&](int i, int j) { return A.col(i).dot(HA.col(j)); };
  return {{value, gradient.x(), gradient.y(), gradient.z(), 0.5 * entry(0, 0), 0.5 * entry(1, 1), 0.5 * entry(2, 2),
           entry(0, 1), entry(0, 2), entry(1, 2)}};
}
}  // namespace

HullPressureIntegrator::StationModel HullPressureIntegrator::InBodyAxes(const WaveExpansion& e, const Pose& pose) {
  // The expansion about its origin o (a station, a block's centre, or their lattice point) as quadratics
  // in body coordinates r, at NED point R r + p:
  // f(r) = f(o) + grad f . (R r + delta) + (R r + delta)^T H (R r + delta) / 2, delta = p - o.
  const Mat3& R = pose.R_NB;
  const Vec3 delta = pose.p_NB_N - e.origin;
  const Eigen::Vector2d dh = delta.head<2>();
  return {Rotated<2>(e.elevation + e.elevation_gradient.dot(dh) + 0.5 * dh.dot(e.elevation_hessian * dh),
                     e.elevation_gradient + e.elevation_hessian * dh, e.elevation_hessian, R.topRows<2>()),
          Rotated<3>(e.head + e.head_gradient.dot(delta) + 0.5 * delta.dot(e.head_hessian * delta),
                     e.head_gradient + e.head_hessian * delta, e.head_hessian, R)};
}

void HullPressureIntegrator::ExpandAtStations(const Pose& pose, const WaveField& waves, double t, double reach,
                                              Scratch& scratch, PressureStats& stats) const {
  std::vector<StationModel>& models = scratch.models;
  models.resize(levels_.back().offset + levels_.back().stations.size());
  if (ReuseLattice() > 0) {
    scratch.reused.resize(models.size());
    scratch.lattice_rows.SetSpan(lattice_span_);
  }
  const Mat3& R = pose.R_NB;
  for (const DetailLevel& level : levels_) {
    if (level.begin >= level.end) continue;  // a level left out (SetBands)
    Vec3 velocity = Vec3::Zero(), acceleration = Vec3::Zero();
    int wet_stations = 0;
    for (std::size_t s = 0; s < level.stations.size(); ++s) {
      StationModel& model = models[level.offset + s];
      const Vec3 at = R * level.stations[s] + pose.p_NB_N;
      // A station farther above the mean level than any wave can reach serves only dry groups: its model
      // is zero (calm water), which leaves them dry, and depends on the pose alone, not on an old call.
      if (level.radius[s] < 0 || at.z() + reach + level.radius[s] < 0) {
        model = StationModel{};
        continue;
      }
      Scratch::Reused* reused = ReuseLattice() > 0 ? &scratch.reused[level.offset + s] : nullptr;
      const WaveExpansion e =
          ExpandBandAbout(at, level.begin, level.end, level.radius[s], waves, t, scratch, reused, stats);
      model = InBodyAxes(e, pose);
      // A wet station: the water moves the hull there. With reuse the velocity is its expansion's point's,
      // up to 0.087 rad of the shortest wave away (the velocity's gradient is not summed).
      if (at.z() + e.ElevationAt(at) > 0) {
        velocity += e.velocity;
        acceleration += e.acceleration;
        ++wet_stations;
      }
    }
    // Each level carries its own band: the mean motion is the sum of the levels' means.
    if (wet_stations > 0) {
      stats.water_velocity_N += velocity / wet_stations;
      stats.water_acceleration_N += acceleration / wet_stations;
    }
  }
}

[[gnu::always_inline]] inline HullPressureIntegrator::QuadraticField& HullPressureIntegrator::QuadraticField::operator+=(
    const QuadraticField& o) {
  for (std::size_t i = 0; i < c.size(); ++i) c[i] += o.c[i];
  return *this;
}

HullPressureIntegrator::SecondSums& HullPressureIntegrator::SecondSums::operator+=(const SecondSums& o) {
  for (std::size_t p = 0; p < 6; ++p) {
    T[p] += o.T[p];
    U[p] += o.U[p];
  }
  return *this;
}

HullPressureIntegrator::SecondSums& HullPressureIntegrator::SecondSums::operator-=(const SecondSums& o) {
  for (std::size_t p = 0; p < 6; ++p) {
    T[p] -= o.T[p];
    U[p] -= o.U[p];
  }
  return *this;
}

HullPressureIntegrator::LinearBound HullPressureIntegrator::BoundOver(const Cluster& b, const QuadraticField& depth,
                                                                      const std::array<double, 6>& curvature) {
  // f(o + e) = f(o) + grad f(o) . e + (the quadratic part in e): the first two terms are the linear
  // field, the third is at most the margin over the box (|e_i| <= half_i).
  const auto& c = depth.c;
  const Vec3& o = b.centre;
  const Vec3& e = b.half;
  const Vec3 gradient(c[1] + 2 * c[4] * o.x() + c[7] * o.y() + c[8] * o.z(),
                      c[2] + 2 * c[5] * o.y() + c[7] * o.x() + c[9] * o.z(),
                      c[3] + 2 * c[6] * o.z() + c[8] * o.x() + c[9] * o.y());
  const double margin = curvature[0] * e.x() * e.x() + curvature[1] * e.y() * e.y() + curvature[2] * e.z() * e.z() +
                        curvature[3] * e.x() * e.y() + curvature[4] * e.x() * e.z() + curvature[5] * e.y() * e.z();
  return {{gradient, depth.At(o) - gradient.dot(o)}, margin};
}

void HullPressureIntegrator::AddWet(const WetSums& w, const SecondSums& second, const QuadraticField& head, Wrench& sum) {
  const auto& c = head.c;
  const Vec3 gradient(c[1], c[2], c[3]);
  Vec3 force = w.P * gradient + c[0] * w.S, torque = w.Mq * gradient - c[0] * w.m;
  for (std::size_t p = 0; p < 6; ++p) {
    force += c[p + 4] * second.T[p];
    torque -= c[p + 4] * second.U[p];
  }
  sum.force_B -= 3.0 * force;
  sum.torque_B += 12.0 * torque;
}

void HullPressureIntegrator::IntegrateRunInWaves(const StationRun& run, const Pose& pose, double reach,
                                                 const std::vector<StationModel>& models, Wrench& sum,
                                                 detail::ClipSums& clip, PressureStats& stats) const {
  // d = z + zeta and h = z + q, z = w . r + p_z exactly, the waves from the run's station on each level
  // (zero from a station too high for any crest, ExpandAtStations).
  if (OutOfReach(run.box, pose, reach)) {
    stats.dry_groups += run.groups.size();
    return;
  }
  const Mat3& R = pose.R_NB;
  QuadraticField depth{{pose.p_NB_N.z(), R(2, 0), R(2, 1), R(2, 2)}};  // z, linear
  QuadraticField head = depth;
  for (std::size_t m : run.models) {
    depth += models[m].elevation;
    head += models[m].head;
  }
  std::array<double, 6> curvature;
  for (std::size_t i = 0; i < 6; ++i) curvature[i] = std::abs(depth.c[i + 4]);
  // The run's box against the quadratic itself (its bound over the box is the quadratic's own), then its
  // groups against that bound.
  const LinearBound run_bound = BoundOver(run.box, depth, curvature);
  if (const int run_state = Classify(run.box, run_bound.depth, run_bound.margin); run_state != 0) {
    (run_state < 0 ? stats.dry_groups : stats.wet_groups) += run.groups.size();
    if (run_state > 0) AddWet(run.box.sums, run.second, head, sum);
    return;
  }
  WetSums wet;
  SecondSums wet_second;
  std::size_t streak = 0;  // the run's groups [streak, j) are wholly wet
  const auto add_streak = [&](std::size_t j) {
    AddStreak(wet, run.sums_before, streak, j,
              [&](std::size_t i) -> const WetSums& { return groups_[run.groups[i]].sums; });
    AddStreak(wet_second, run.second_before, streak, j,
              [&](std::size_t i) -> const SecondSums& { return group_second_[run.groups[i]]; });
  };
  for (std::size_t j = 0; j < run.groups.size(); ++j) {
    const std::size_t gi = run.groups[j];
    const Cluster& g = groups_[gi];
    // A group the bound leaves cut may still lie above the highest crest: then it is dry.
    int group_state = Classify(g, run_bound.depth, run_bound.margin);
    if (group_state == 0 && OutOfReach(g, pose, reach)) group_state = -1;
    if (group_state > 0) {
      ++stats.wet_groups;
      continue;
    }
    add_streak(j);
    streak = j + 1;
    if (group_state < 0) {
      ++stats.dry_groups;
      continue;
    }
    const LinearBound group_bound = BoundOver(g, depth, curvature);
    for (std::size_t ci = g.begin; ci < g.end; ++ci) {
      const Cluster& c = clusters_[ci];
      const int state = Classify(c, group_bound.depth, group_bound.margin);
      if (state < 0) {
        ++stats.dry_clusters;
        continue;
      }
      if (state > 0) {
        ++stats.wet_clusters;
        wet += c.sums;
        wet_second += cluster_second_[ci];
        continue;
      }
      ++stats.clipped_clusters;
      ClipCluster(ci, depth, head, clip);
      stats.clipped_triangles += c.end - c.begin;
    }
  }
  add_streak(run.groups.size());
  AddWet(wet, wet_second, head, sum);  // nothing wet: zero sums add nothing
}

void HullPressureIntegrator::IntegratePerVertex(const Pose& pose, const WaveField& waves, double t, double reach,
                                                Scratch& scratch, Wrench& sum, PressureStats& stats) const {
  // The clusters a crest can reach, and their vertices, each to be evaluated once.
  scratch.reached.clear();
  scratch.vertex.clear();
  scratch.slot.resize(vertices_B_.size(), -1);  // all -1 between calls: reset below, slot by slot
  for (const Cluster& g : groups_) {
    if (OutOfReach(g, pose, reach)) {
      ++stats.dry_groups;
      continue;
    }
    for (std::size_t ci = g.begin; ci < g.end; ++ci) {
      if (OutOfReach(clusters_[ci], pose, reach)) {
        ++stats.dry_clusters;
        continue;
      }
      scratch.reached.push_back(ci);
      for (std::size_t i = clusters_[ci].begin; i < clusters_[ci].end; ++i) {
        for (std::size_t v : corners_[i]) {
          if (scratch.slot[v] >= 0) continue;
          scratch.slot[v] = static_cast<int>(scratch.vertex.size());
          scratch.vertex.push_back(v);
        }
      }
    }
  }
  const std::size_t n = scratch.vertex.size();
  for (auto* column : {&scratch.x, &scratch.y, &scratch.z, &scratch.zeta, &scratch.q}) column->resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Vec3 p = pose.R_NB * vertices_B_[scratch.vertex[j]] + pose.p_NB_N;
    scratch.x[j] = p.x();
    scratch.y[j] = p.y();
    scratch.z[j] = p.z();
  }
  waves.Heads(scratch.x.data(), scratch.y.data(), scratch.z.data(), n, t, scratch.zeta.data(), scratch.q.data());
  stats.wave_points += n;
  for (std::size_t ci : scratch.reached) {
    ++stats.clipped_clusters;
    for (std::size_t i = clusters_[ci].begin; i < clusters_[ci].end; ++i) {
      const Triangle& tri = triangles_[i];
      std::array<double, 3> d, h;
      for (int k = 0; k < 3; ++k) {
        const auto j = static_cast<std::size_t>(scratch.slot[corners_[i][static_cast<std::size_t>(k)]]);
        d[k] = scratch.z[j] + scratch.zeta[j];
        h[k] = scratch.z[j] + scratch.q[j];
      }
      detail::AddClippedTriangle<false>(tri.r, tri.sum, tri.S, d, h, sum.force_B, sum.torque_B);
    }
    stats.clipped_triangles += clusters_[ci].end - clusters_[ci].begin;
  }
  for (std::size_t v : scratch.vertex) scratch.slot[v] = -1;
}

// The exact field and its gradient at a box's centre, for seas whose shortest waves are short for the
// hull's groups.
HullPressureIntegrator::CentreWaves HullPressureIntegrator::WavesAbout(const Vec3& centre_B, std::size_t slot,
                                                                       const PerClusterCall& at) const {
  const Pose& pose = at.pose;
  const WaveField& waves = at.waves;
  ++at.stats.wave_expansions;
  const Vec3 c_N = pose.R_NB * centre_B + pose.p_NB_N;
  if (ReuseLattice() > 0) {
    const ReuseCell cell = CellOf(c_N, at.t);
    Scratch::Reused& reused = at.scratch.reused_clusters[slot];
    if (Recall(reused, waves, cell, ComponentBand{}, true, at.stats, [&](WaveExpansionInTime* e) {
          return waves.ExpandToFirstOrderInTimeOnLattice(PointOf(cell), at.scratch.lattice_rows, e);
        })) {
      return {reused.expansion.FirstOrderAt(at.t, at.ramp, c_N), c_N, centre_B};
    }
  }
  ++at.stats.fresh_expansions;
  const WaveExpansion e = waves.ExpandToFirstOrder(c_N, at.t);  // about c_N itself
  return {{e.elevation, e.elevation_gradient, e.head, e.head_gradient}, c_N, centre_B};
}

bool HullPressureIntegrator::IntegrateGroupIfDeep(std::size_t group, double reach, const PerClusterCall& at,
                                                  Wrench& sum) const {
  const Cluster& b = groups_[group];
  const double deep = deep_.group;
  // Its linearised depth over the box is at most the depth at its top, at most z there plus the highest
  // crest: a box shallower than that is not expanded at all.
  if (TopDepth(b, at.pose) + reach < deep) return false;
  const CentreWaves waves = WavesAbout(b.centre, clusters_.size() + group, at);
  const LinearField depth = waves.Depth(at.pose.R_NB);
  if (depth.At(b.centre) - depth.gradient.cwiseAbs().dot(b.half) < deep) return false;
  ++at.stats.wet_groups;
  AddWet(b.sums, waves.Head(at.pose.R_NB), sum);
  return true;
}

bool HullPressureIntegrator::IntegrateBlockIfDeep(std::size_t block, double reach, const PerClusterCall& at,
                                                  Wrench& sum) const {
  const Cluster& b = blocks_[block];
  const Pose& pose = at.pose;
  const Vec3 c_N = pose.R_NB * b.centre + pose.p_NB_N;
  if (TopDepth(b, pose) + reach < deep_.block) return false;  // as a group's
  // The field to second order about the block's centre (with reuse, its lattice point's space-time
  // expansion, memoised after the groups' slots), without the components decayed at its top.
  Scratch::Reused* reused =
      ReuseLattice() > 0 ? &at.scratch.reused_clusters[clusters_.size() + groups_.size() + block] : nullptr;
  const WaveExpansion e = ExpandBandAbout(c_N, 0, static_cast<std::size_t>(-1), b.radius, at.waves, at.t, at.scratch,
                                          reused, at.stats);
  const StationModel model = InBodyAxes(e, pose);
  const Mat3& R = pose.R_NB;
  QuadraticField depth{{pose.p_NB_N.z(), R(2, 0), R(2, 1), R(2, 2)}};  // z, linear
  QuadraticField head = depth;
  depth += model.elevation;
  head += model.head;
  std::array<double, 6> curvature;
  for (std::size_t i = 0; i < 6; ++i) curvature[i] = std::abs(depth.c[i + 4]);
  const LinearBound bound = BoundOver(b, depth, curvature);
  if (bound.depth.At(b.centre) - bound.depth.gradient.cwiseAbs().dot(b.half) - bound.margin < deep_.block) {
    return false;
  }
  at.stats.wet_groups += b.end - b.begin;
  AddWet(b.sums, block_second_[block], head, sum);
  return true;
}

void HullPressureIntegrator::IntegrateGroupPerCluster(std::size_t group, double reach, const PerClusterCall& at,
                                                      Wrench& sum) const {
  const Cluster& g = groups_[group];
  if (IntegrateGroupIfDeep(group, reach, at, sum)) return;
  for (std::size_t ci = g.begin; ci < g.end; ++ci) {
    const Cluster& c = clusters_[ci];
    if (OutOfReach(c, at.pose, reach)) {
      ++at.stats.dry_clusters;
      continue;
    }
    const CentreWaves waves = WavesAbout(c.centre, ci, at);
    const LinearField depth = waves.Depth(at.pose.R_NB);
    const int state = Classify(c, depth);
    if (state < 0) {
      ++at.stats.dry_clusters;
      continue;
    }
    if (state > 0) {
      ++at.stats.wet_clusters;
      AddWet(c.sums, waves.Head(at.pose.R_NB), sum);
      continue;
    }
    ++at.stats.clipped_clusters;
    ClipCluster(ci, depth, waves.Head(at.pose.R_NB), at.clip);
    at.stats.clipped_triangles += c.end - c.begin;
  }
}

HullPressureIntegrator::LinearField HullPressureIntegrator::CentreWaves::Depth(const Mat3& R_NB) const {
  const Vec3 gradient_B = R_NB.transpose() * Vec3(v.elevation_gradient.x(), v.elevation_gradient.y(), 1.0);
  return {gradient_B, c_N.z() + v.elevation - gradient_B.dot(centre_B)};
}

HullPressureIntegrator::LinearField HullPressureIntegrator::CentreWaves::Head(const Mat3& R_NB) const {
  const Vec3 gradient_B = R_NB.transpose() * (v.head_gradient + Vec3::UnitZ());
  return {gradient_B, c_N.z() + v.head - gradient_B.dot(centre_B)};
}

Wrench HullPressureIntegrator::PressureWrenchReference(const Pose& pose, double rho_g, const WaveField& waves,
                                                    double t) const {
  // Independent of the shortcuts: the general clipper, the head interpolated barycentrically at the
  // cut points, and the plain linear-pressure triangle formula.
  Wrench sum;
  for (const Triangle& tri : triangles_) {
    std::array<double, 3> d, h;
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = pose.R_NB * tri.r[k] + pose.p_NB_N;
      d[k] = p.z() + waves.Elevation(p.x(), p.y(), t);
      h[k] = p.z() + waves.DynamicHead(p, t);
    }
    std::array<WetTriangle, 2> wet;
    const int count = ClipBelowSurface(tri.r, d, wet);
    const double area2 = tri.S.squaredNorm();
    for (int w = 0; w < count; ++w) {
      std::array<double, 3> hw;
      for (int k = 0; k < 3; ++k) {
        const Vec3& x = wet[w].r[k];
        // Barycentric weights of r1 and r2: the areas of (r0, x, r2) and (r0, r1, x) over the whole.
        const double l1 = 0.5 * (x - tri.r[0]).cross(tri.r[2] - tri.r[0]).dot(tri.S) / area2;
        const double l2 = 0.5 * (tri.r[1] - tri.r[0]).cross(x - tri.r[0]).dot(tri.S) / area2;
        hw[k] = (1 - l1 - l2) * h[0] + l1 * h[1] + l2 * h[2];
      }
      const auto& r = wet[w].r;
      const Vec3 S = 0.5 * (r[1] - r[0]).cross(r[2] - r[0]);
      const double hsum = hw[0] + hw[1] + hw[2];
      sum.force_B -= S * (hsum / 3.0);
      sum.torque_B -= (hw[0] * r[0] + hw[1] * r[1] + hw[2] * r[2] + hsum * (r[0] + r[1] + r[2])).cross(S) / 12.0;
    }
  }
  sum.force_B *= rho_g;
  sum.torque_B *= rho_g;
  return sum;
}

std::size_t HullPressureIntegrator::StationCount() const {
  std::size_t count = 0;
  for (const DetailLevel& level : levels_) count += level.begin < level.end ? level.stations.size() : 0;
  return count;
}

WaveLevel HullPressureIntegrator::Level(std::size_t level) const {
  const DetailLevel& l = levels_.at(level);
  return {static_cast<int>(l.stations.size()), l.begin, l.end};
}

double HullPressureIntegrator::LevelError(std::size_t level, double k, double omega, const Pose& rest, double reach,
                                          double lift) const {
  const double lattice_reach = ReuseReach();
  const DetailLevel& l = levels_.at(level);
  double area = 0, error = 0;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const Cluster& grp = groups_[g];
    const double z = (rest.R_NB * grp.centre + rest.p_NB_N).z(), half = grp.half.norm();
    if (z + half + reach <= 0) continue;  // never wet
    double a = 0;
    for (std::size_t c = grp.begin; c < grp.end; ++c) {
      for (std::size_t i = clusters_[c].begin; i < clusters_[c].end; ++i) a += triangles_[i].S.norm();
    }
    const auto s = static_cast<std::size_t>(l.group_station[g]);
    const double r = (grp.centre - l.stations[s]).norm() + half + lattice_reach;
    const double depth = std::max(0.0, z - half - lift);
    area += a;
    error += a * RelativeWaveModelError(k, omega, r, 0.0, ReuseInterval()) * std::exp(-k * depth);
  }
  return area > 0 ? error / area : 0.0;
}

double RelativeWaveModelError(double k, double omega, double station_radius, double group_radius, double interval) {
  const double kr = k * station_radius, kg = k * group_radius, wt = 0.5 * omega * interval;
  return std::min(2.0, kr * kr * kr / 6 + kg * kg / 2 + (kr + kg) * wt * wt / 2 + wt * wt * wt / 6);
}

double MaxWaveModelError(const std::vector<WaveComponent>& components, double station_radius, double group_radius,
                         double interval) {
  double bound = 0;
  for (const auto& c : components) {
    bound += std::abs(c.amplitude) * RelativeWaveModelError(c.k, c.omega, station_radius, group_radius, interval);
  }
  return bound;
}

double RmsWaveModelError(const std::vector<WaveComponent>& components, double station_radius, double group_radius,
                         double interval) {
  double sum = 0;
  for (const auto& c : components) {
    const double e = c.amplitude * RelativeWaveModelError(c.k, c.omega, station_radius, group_radius, interval);
    sum += 0.5 * e * e;
  }
  return std::sqrt(sum);
}

}  // namespace vesselsim::hydro
