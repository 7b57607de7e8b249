#include "vesselsim/hydro/hull_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "vesselsim/hydro/linear_waves.hpp"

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

HullPressureIntegrator::HullPressureIntegrator(const TriangleMesh& mesh_B, int stations, double deep_group_depth)
    : vertices_B_(mesh_B.vertices),
      per_vertex_(stations == kPerVertex),
      per_cluster_(stations == kPerCluster),
      deep_group_depth_(deep_group_depth) {
  SortTriangles(mesh_B);
  BuildClusters();
  BuildGroups();
  PlaceStations(per_vertex_ || per_cluster_ ? kDefaultStations : std::max(1, stations));
  MeasureRadii();
}

void HullPressureIntegrator::SortTriangles(const TriangleMesh& mesh_B) {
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
  c.sums = sums;
  return c;
}

// Level 0: runs of kTrianglesPerCluster triangles.
void HullPressureIntegrator::BuildClusters() {
  const std::size_t n = triangles_.size();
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
    clusters_.push_back(MakeCluster(begin, end, lo_c, hi_c, sums));
  }
}

// Level 1: runs of kClustersPerGroup clusters.
void HullPressureIntegrator::BuildGroups() {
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
    groups_.push_back(MakeCluster(begin, end, lo_g, hi_g, sums));
  }
}

void HullPressureIntegrator::PlaceStations(int stations) {
  std::vector<Vec3> group_centres;
  for (const Cluster& g : groups_) group_centres.push_back(g.centre);
  const std::vector<int> label = Partition(group_centres, stations, stations_);
  for (std::size_t g = 0; g < groups_.size(); ++g) groups_[g].station = label[g];
}

// Radii for the error estimate: area-weighted means over the groups, so that one large flat panel
// (a deck, usually dry) does not stand for the whole hull.
void HullPressureIntegrator::MeasureRadii() {
  double area = 0;
  for (const Cluster& grp : groups_) {
    double a = 0;
    for (std::size_t c = grp.begin; c < grp.end; ++c) {
      for (std::size_t i = clusters_[c].begin; i < clusters_[c].end; ++i) a += triangles_[i].S.norm();
    }
    area += a;
    group_radius_ += a * grp.half.norm();
    for (std::size_t c = grp.begin; c < grp.end; ++c) {
      double ac = 0;
      for (std::size_t i = clusters_[c].begin; i < clusters_[c].end; ++i) ac += triangles_[i].S.norm();
      cluster_radius_ += ac * clusters_[c].half.norm();
      for (std::size_t i = clusters_[c].begin; i < clusters_[c].end; ++i) {
        const Triangle& t = triangles_[i];
        const double edges = (t.r[1] - t.r[0]).norm() + (t.r[2] - t.r[1]).norm() + (t.r[0] - t.r[2]).norm();
        edge_length_ += t.S.norm() * edges / 3;
      }
    }
    station_radius_ += a * ((grp.centre - stations_[static_cast<std::size_t>(grp.station)]).norm() + grp.half.norm());
  }
  if (area > 0) {
    group_radius_ /= area;
    station_radius_ /= area;
    cluster_radius_ /= area;
    edge_length_ /= area;
  }
}

HullPressureIntegrator::WetSums& HullPressureIntegrator::WetSums::operator+=(const WetSums& o) {
  S += o.S;
  P += o.P;
  Mq += o.Mq;
  m += o.m;
  return *this;
}

int HullPressureIntegrator::Classify(const Cluster& c, const LinearField& depth) {
  const double centre_depth = depth.At(c.centre);
  const double extent = depth.gradient.cwiseAbs().dot(c.half);  // half the box's range of depth
  if (centre_depth + extent <= 0.0) return -1;
  if (centre_depth - extent >= 0.0) return 1;
  return 0;
}

void HullPressureIntegrator::AddWet(const WetSums& w, const LinearField& head, Wrench& sum) {
  sum.force_B -= 3.0 * (w.P * head.gradient + head.value * w.S);
  sum.torque_B += 12.0 * (w.Mq * head.gradient - head.value * w.m);
}

// Inlined into the cluster loop so the running sums stay in registers (bench/decay_run_bench.cpp).
template <bool kHeadIsDepth>
[[gnu::always_inline]] inline void HullPressureIntegrator::AddTriangle(const Triangle& tri,
                                                                      const std::array<double, 3>& d,
                                                                      const std::array<double, 3>& h,
                                                                      Wrench& sum) {
  // Accumulates 3 F and 12 M (the constant factors are applied once, in PressureWrench()).
  const int wet = (d[0] > 0) + (d[1] > 0) + (d[2] > 0);
  if (wet == 0) return;
  // The whole triangle: 3F = -S sum(h), 12M = -(sum h_i r_i + sum(h) sum(r)) x S.
  const double hsum = h[0] + h[1] + h[2];
  const Vec3 arm_full = h[0] * tri.r[0] + h[1] * tri.r[1] + h[2] * tri.r[2] + hsum * tri.sum;
  if (wet == 3) {
    sum.force_B -= tri.S * hsum;
    sum.torque_B -= arm_full.cross(tri.S);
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
  const Vec3& a = tri.r[ia];
  const Vec3 ab = s1 * (tri.r[ib] - a), ac = s2 * (tri.r[ic] - a);  // p = a + ab, q = a + ac
  const double ha = h[ia];
  const Vec3 S_corner = (s1 * s2) * tri.S;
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
    sum.force_B -= force_corner;
    sum.torque_B -= torque_corner;
  } else {
    sum.force_B -= tri.S * hsum - force_corner;
    sum.torque_B -= arm_full.cross(tri.S) - torque_corner;
  }
}

template <bool kCalm, class FieldsAt>
void HullPressureIntegrator::IntegrateGroup(const Cluster& g, const FieldsAt& fields_at, Wrench& sum,
                                            WetSums& calm_wet, PressureStats& stats) const {
  const auto [depth, head] = fields_at(g.centre, g.station);
  const int group_state = Classify(g, depth);
  if (group_state < 0) {
    ++stats.dry_groups;
    return;
  }
  if (group_state > 0) {
    ++stats.wet_groups;
    if constexpr (kCalm) {
      calm_wet += g.sums;
    } else {
      AddWet(g.sums, head, sum);
    }
    return;
  }
  for (std::size_t ci = g.begin; ci < g.end; ++ci) {
    const Cluster& c = clusters_[ci];
    const LinearField& cd = depth;
    const LinearField& ch = head;
    const int state = Classify(c, cd);
    if (state < 0) {
      ++stats.dry_clusters;
      continue;
    }
    if (state > 0) {
      ++stats.wet_clusters;
      if constexpr (kCalm) {
        calm_wet += c.sums;
      } else {
        AddWet(c.sums, ch, sum);
      }
      continue;
    }
    ++stats.clipped_clusters;
    for (std::size_t i = c.begin; i < c.end; ++i) {
      const Triangle& tri = triangles_[i];
      const std::array<double, 3> d{cd.At(tri.r[0]), cd.At(tri.r[1]), cd.At(tri.r[2])};
      const std::array<double, 3> h =
          kCalm ? d : std::array<double, 3>{ch.At(tri.r[0]), ch.At(tri.r[1]), ch.At(tri.r[2])};
      AddTriangle<kCalm>(tri, d, h, sum);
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
  const auto fields_at = [&z](const Vec3&, int) { return std::pair{z, z}; };
  WetSums calm_wet;
  for (const Cluster& g : groups_) IntegrateGroup<true>(g, fields_at, sum, calm_wet, stats);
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
  std::vector<WaveExpansion>& expansion = scratch.expansion;
  if (!per_cluster_) ExpandAtStations(pose, waves, t, reach, expansion, stats);
  const auto fields_at = [&](const Vec3& centre_B, int station) {
    return Linearise(expansion[static_cast<std::size_t>(station)], centre_B, pose);
  };
  WetSums unused;  // only calm water gathers wholly wet parts for the end
  for (const Cluster& g : groups_) {
    // Cheap cull before any wave model: the box cannot reach the highest crest.
    if ((pose.R_NB * g.centre + pose.p_NB_N).z() + g.half.norm() + reach <= 0) {
      ++stats.dry_groups;
      continue;
    }
    if (per_cluster_) {
      IntegrateGroupPerCluster(g, pose, waves, t, reach, sum, stats);
    } else {
      IntegrateGroup<false>(g, fields_at, sum, unused, stats);
    }
  }
}

void HullPressureIntegrator::ExpandAtStations(const Pose& pose, const WaveField& waves, double t, double reach,
                                              std::vector<WaveExpansion>& expansion, PressureStats& stats) const {
  expansion.resize(stations_.size());
  int wet_stations = 0;
  for (std::size_t s = 0; s < stations_.size(); ++s) {
    const Vec3 at = pose.R_NB * stations_[s] + pose.p_NB_N;
    // A station farther above the mean level than any wave can reach serves only dry groups.
    if (at.z() + reach + station_radius_ < 0) continue;
    expansion[s] = waves.Expand(at, t);
    ++stats.wave_expansions;
    if (at.z() + expansion[s].elevation > 0) {  // a wet station: the water moves the hull there
      stats.water_velocity_N += expansion[s].velocity;
      stats.water_acceleration_N += expansion[s].acceleration;
      ++wet_stations;
    }
  }
  if (wet_stations > 0) {
    stats.water_velocity_N /= wet_stations;
    stats.water_acceleration_N /= wet_stations;
  }
}

void HullPressureIntegrator::IntegratePerVertex(const Pose& pose, const WaveField& waves, double t, double reach,
                                                Scratch& scratch, Wrench& sum, PressureStats& stats) const {
  // The clusters a crest can reach, and their vertices, each to be evaluated once.
  const auto out_of_reach = [&](const Cluster& c) {
    return (pose.R_NB * c.centre + pose.p_NB_N).z() + c.half.norm() + reach <= 0;
  };
  scratch.reached.clear();
  scratch.vertex.clear();
  scratch.slot.resize(vertices_B_.size(), -1);  // all -1 between calls: reset below, slot by slot
  for (const Cluster& g : groups_) {
    if (out_of_reach(g)) {
      ++stats.dry_groups;
      continue;
    }
    for (std::size_t ci = g.begin; ci < g.end; ++ci) {
      if (out_of_reach(clusters_[ci])) {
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
      AddTriangle<false>(tri, d, h, sum);
    }
    stats.clipped_triangles += clusters_[ci].end - clusters_[ci].begin;
  }
  for (std::size_t v : scratch.vertex) scratch.slot[v] = -1;
}

void HullPressureIntegrator::IntegrateGroupPerCluster(const Cluster& g, const Pose& pose, const WaveField& waves,
                                                      double t, double reach, Wrench& sum,
                                                      PressureStats& stats) const {
  // The exact field and its gradient at a box's centre, for seas whose shortest waves are short for the
  // hull's groups.
  const auto exact_at = [&](const Vec3& centre_B) {
    return Linearise(waves.Expand(pose.R_NB * centre_B + pose.p_NB_N, t), centre_B, pose);
  };
  WetSums unused;
  {
    // A group wholly below the depth where the short waves have died away takes one expansion.
    ++stats.wave_expansions;
    // The pair is captured whole: clang before 16 cannot capture structured bindings in a lambda.
    const auto at = exact_at(g.centre);
    const auto& depth = at.first;
    if (depth.At(g.centre) - depth.gradient.cwiseAbs().dot(g.half) >= deep_group_depth_) {
      IntegrateGroup<false>(g, [&](const Vec3&, int) { return at; }, sum, unused, stats);
      return;
    }
  }
  for (std::size_t ci = g.begin; ci < g.end; ++ci) {
    const Cluster& c = clusters_[ci];
    if ((pose.R_NB * c.centre + pose.p_NB_N).z() + c.half.norm() + reach <= 0) {
      ++stats.dry_clusters;
      continue;
    }
    ++stats.wave_expansions;
    const auto at = exact_at(c.centre);
    Cluster single = c;  // a group of one cluster: the same classification and integration
    single.begin = ci;
    single.end = ci + 1;
    IntegrateGroup<false>(single, [&](const Vec3&, int) { return at; }, sum, unused, stats);
  }
}

std::pair<HullPressureIntegrator::LinearField, HullPressureIntegrator::LinearField> HullPressureIntegrator::Linearise(
    const WaveExpansion& e, const Vec3& centre_B, const Pose& pose) {
  const Mat3& R = pose.R_NB;
  const Vec3 c_N = R * centre_B + pose.p_NB_N;
  Eigen::Vector2d slope;
  Vec3 head_gradient;
  const double zeta = e.ElevationAt(c_N, &slope);
  const double q = e.HeadAt(c_N, &head_gradient);
  const Vec3 depth_gradient_B = R.transpose() * Vec3(slope.x(), slope.y(), 1.0);
  const Vec3 head_gradient_B = R.transpose() * (head_gradient + Vec3::UnitZ());
  return {LinearField{depth_gradient_B, c_N.z() + zeta - depth_gradient_B.dot(centre_B)},
          LinearField{head_gradient_B, c_N.z() + q - head_gradient_B.dot(centre_B)}};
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

namespace {
double RelativeModelError(double k, double station_radius, double group_radius) {
  const double kr = k * station_radius, kg = k * group_radius;
  return std::min(2.0, kr * kr * kr / 6 + kg * kg / 2);
}
}  // namespace

double MaxWaveModelError(const std::vector<WaveComponent>& components, double station_radius, double group_radius) {
  double bound = 0;
  for (const auto& c : components) bound += std::abs(c.amplitude) * RelativeModelError(c.k, station_radius, group_radius);
  return bound;
}

double RmsWaveModelError(const std::vector<WaveComponent>& components, double station_radius, double group_radius) {
  double sum = 0;
  for (const auto& c : components) {
    const double e = c.amplitude * RelativeModelError(c.k, station_radius, group_radius);
    sum += 0.5 * e * e;
  }
  return std::sqrt(sum);
}

}  // namespace vesselsim::hydro
