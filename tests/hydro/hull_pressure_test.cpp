// Pressure integration over clipped hulls: Archimedes, the centre of buoyancy of a heeled box, and
// the cluster shortcut against clipping every triangle, in calm water and under a curved surface.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "vesselsim/hydro/hull_pressure.hpp"
#include "vesselsim/hydro/hull_shapes.hpp"
#include "vesselsim/hydro/hydrostatics.hpp"
#include "vesselsim/hydro/linear_waves.hpp"

namespace vesselsim::hydro {
namespace {

constexpr double kRhoG = 1000.0 * 9.81;

// A SWATH-like hull of two pontoons and four struts, origin near its centre of gravity.
TriangleMesh TwinHull() {
  TriangleMesh m;
  for (double y : {-0.4, 0.4}) {
    m.Append(MakeCylinder(Vec3(-0.5, y, 0.2), Vec3(0.5, y, 0.2), 0.055, 32, 20));
    for (double x : {-0.4, 0.4}) m.Append(MakeCylinder(Vec3(x, y, 0.145), Vec3(x, y, -0.2), 0.05, 24, 7));
  }
  m.Append(MakeBox(Vec3(0, 0, -0.205), Vec3(0.6, 0.9, 0.01), 2));
  return m;
}

Pose MakePose(double z, double roll, double pitch, double yaw = 0.0) {
  return {RotationFromEuler(roll, pitch, yaw), Vec3(0.3, -1.2, z)};
}

TEST(HullPressure, FloatingBoxObeysArchimedes) {
  // Box 2 x 1 x 0.5 m, origin at its centre, floating with the centre 0.1 m above the surface:
  // draft 0.15 m, displaced volume 0.3 m^3, force rho g V up, acting on the centreline.
  const HullPressureIntegrator hull(MakeBox(Vec3::Zero(), Vec3(2, 1, 0.5), 4));
  const Wrench w = hull.PressureWrench(MakePose(-0.1, 0, 0), kRhoG, CalmWater{}, 0.0);
  EXPECT_NEAR(w.force_B.z(), -kRhoG * 0.3, 1e-9 * kRhoG);
  EXPECT_NEAR(w.force_B.head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(w.torque_B.norm(), 0.0, 1e-9);
}

TEST(HullPressure, FullySubmergedBodyFeelsItsWholeVolumeWhateverItsAttitude) {
  const TriangleMesh mesh = TwinHull();
  const HullPressureIntegrator hull(mesh);
  const VolumeIntegrals v = IntegrateVolume(mesh);
  const Pose pose = MakePose(3.0, 0.4, -0.3, 1.0);
  const Wrench w = hull.PressureWrench(pose, kRhoG, CalmWater{}, 0.0);
  const Vec3 up_B = -pose.R_NB.transpose() * Vec3::UnitZ();
  EXPECT_NEAR((w.force_B - kRhoG * v.volume * up_B).norm(), 0.0, 1e-9 * kRhoG * v.volume);
  // Acting at the centroid of the volume.
  const Vec3 centroid = v.first / v.volume;
  EXPECT_NEAR((w.torque_B - centroid.cross(w.force_B)).norm(), 0.0, 1e-9 * kRhoG * v.volume);
}

TEST(HullPressure, HeeledWallSidedBoxCentreOfBuoyancyMatchesTheClosedForm) {
  // Box of beam b floating at draft T, heeled phi about the waterline centre O (body origin) without
  // immersing the deck or emerging the bilge: the centre of buoyancy moves by BM tan(phi) across and
  // BM tan(phi)^2 / 2 up in body axes, BM = b^2 / (12 T) (wall-sided formula, e.g. Biran & Lopez-Pulido,
  // Ship Hydrostatics and Stability, 2014, section 6.2).
  const double L = 2.0, b = 1.0, H = 1.0, T = 0.4;
  const HullPressureIntegrator hull(MakeBox(Vec3(0, 0, T - H / 2), Vec3(L, b, H), 6));
  const TriangleMesh mesh = MakeBox(Vec3(0, 0, T - H / 2), Vec3(L, b, H), 6);
  const double bm = b * b / (12 * T);
  for (double phi : {0.05, 0.2, 0.4}) {
    const Pose pose{RotationFromEuler(phi, 0, 0), Vec3::Zero()};
    const SubmergedGeometry sub = AnalyseSubmerged(mesh, pose);
    EXPECT_NEAR(sub.volume, L * b * T, 1e-12);
    const Vec3 cob_B = pose.R_NB.transpose() * sub.centre_of_buoyancy;
    EXPECT_NEAR(cob_B.y(), bm * std::tan(phi), 1e-12) << phi;
    EXPECT_NEAR(cob_B.z(), T / 2 - 0.5 * bm * std::tan(phi) * std::tan(phi), 1e-12) << phi;
    // The pressure wrench agrees: buoyancy rho g V up through that point.
    const Wrench w = hull.PressureWrench(pose, kRhoG, CalmWater{}, 0.0);
    EXPECT_NEAR((w.torque_B - cob_B.cross(w.force_B)).norm(), 0.0, 1e-9 * kRhoG);
  }
}

TEST(HullPressure, ClusterShortcutEqualsClippingEveryTriangle) {
  const HullPressureIntegrator hull(TwinHull());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> z(-0.3, 0.3), angle(-0.6, 0.6), yaw(-3, 3);
  for (int i = 0; i < 200; ++i) {
    const Pose pose = MakePose(z(rng), angle(rng), angle(rng), yaw(rng));
    PressureStats stats;
    const Wrench fast = hull.PressureWrench(pose, kRhoG, CalmWater{}, 0.0, &stats);
    const Wrench ref = hull.PressureWrenchReference(pose, kRhoG, CalmWater{}, 0.0);
    const double scale = 1.0 + ref.force_B.norm();
    EXPECT_NEAR((fast.force_B - ref.force_B).norm(), 0.0, 1e-9 * scale) << i;
    EXPECT_NEAR((fast.torque_B - ref.torque_B).norm(), 0.0, 1e-9 * scale) << i;
  }
}

TEST(HullPressure, ShortcutSkipsWhatTheWaterlineDoesNotTouch) {
  const HullPressureIntegrator hull(TwinHull());
  PressureStats stats;
  hull.PressureWrench(MakePose(0.0, 0.0, 0.0), kRhoG, CalmWater{}, 0.0, &stats);
  // Only the strut rings at the waterline are cut; most of the hull is decided cluster by cluster.
  EXPECT_LT(stats.clipped_triangles, hull.TriangleCount() / 5);
  EXPECT_GT(stats.wet_groups + stats.wet_clusters, 0u);
  EXPECT_GT(stats.dry_groups + stats.dry_clusters, 0u);
}

// A field of constant elevation and a dynamic head of one quadratic in NED, q(x) = q0 + g . x +
// x^T H x / 2: exactly what one station's expansion holds.
class QuadraticHeadField final : public WaveField {
 public:
  QuadraticHeadField(double zeta, double q0, Vec3 g, Mat3 H) : zeta_(zeta), q0_(q0), g_(std::move(g)), H_(std::move(H)) {}
  double Elevation(double, double, double) const override { return zeta_; }
  double DynamicHead(const Vec3& p, double) const override { return q0_ + g_.dot(p) + 0.5 * p.dot(H_ * p); }
  Vec3 Velocity(const Vec3&, double) const override { return Vec3::Zero(); }
  WaveExpansion Expand(const Vec3& p, double t) const override {
    WaveExpansion e;
    e.origin = p;
    e.elevation = zeta_;
    e.head = DynamicHead(p, t);
    e.head_gradient = g_ + H_ * p;
    e.head_hessian = H_;
    return e;
  }
  double MaxElevation() const override { return std::abs(zeta_); }

 private:
  double zeta_, q0_;
  Vec3 g_;
  Mat3 H_;
};

Mat3 SomeHessian() {
  Mat3 H;
  H << 0.8, 0.3, -0.2, 0.3, -0.5, 0.4, -0.2, 0.4, 0.6;
  return H;
}
const Vec3 kSomeGradient(0.1, -0.3, 0.2);

QuadraticHeadField SomeQuadraticHead(double zeta) { return QuadraticHeadField(zeta, 0.05, kSomeGradient, SomeHessian()); }

// Where the field is one quadratic and the box is cut by the surface in a heeled pose, the stations
// mode (closed forms over wet clusters, the clipped triangles' heads linear between corners) and the
// reference (linear between corners everywhere) differ only by the interpolation over the wet facets,
// O(l^2 H): 0.1 m facets, within 1 %.
TEST(HullPressure, StationsIntegrateAQuadraticHeadCutByTheSurfaceAsTheReferenceDoes) {
  const HullPressureIntegrator hull(MakeBox(Vec3(0.2, -0.1, 0.0), Vec3(0.8, 0.3, 0.2), 8), 4);
  const QuadraticHeadField field = SomeQuadraticHead(0.0);
  const Pose pose{RotationFromEuler(0.2, -0.1, 0.7), Vec3(0.3, -0.4, 0.02)};
  PressureStats stats;
  const Wrench w = hull.PressureWrench(pose, kRhoG, field, 0.0, &stats);
  const Wrench ref = hull.PressureWrenchReference(pose, kRhoG, field, 0.0);
  EXPECT_GT(stats.wet_groups + stats.wet_clusters, 0u);
  EXPECT_GT(stats.clipped_triangles, 0u);
  EXPECT_LT((w.force_B - ref.force_B).norm(), 0.01 * ref.force_B.norm());
  EXPECT_LT((w.torque_B - ref.torque_B).norm(), 0.01 * ref.torque_B.norm());
}

// A curved surface, zeta(x, y) = zeta0 + s . (x, y) + (x, y)^T E (x, y) / 2, over a dynamic head linear
// in NED: one station's expansion holds it exactly, so every path of the stations mode is exact (the
// closed forms over wholly wet boxes, the clipped triangles' depth and head linear between corners as
// the reference's are). Stations and reference then agree to round-off, whatever the pose: that pins
// the classification against the depth's linear bound (a box called wet with a corner dry, or a box
// skipped as dry with a corner wet, is off by its facets' wrench) and the streaks of wet groups summed
// as differences of running sums.
class CurvedSurfaceField final : public WaveField {
 public:
  double Elevation(double x, double y, double) const override {
    const Eigen::Vector2d r(x, y);
    return kZeta0 + kSlope.dot(r) + 0.5 * r.dot(Curvature() * r);
  }
  double DynamicHead(const Vec3& p, double) const override { return kHead0 + kHeadGradient.dot(p); }
  Vec3 Velocity(const Vec3&, double) const override { return Vec3::Zero(); }
  WaveExpansion Expand(const Vec3& p, double t) const override {
    WaveExpansion e;
    e.origin = p;
    e.elevation = Elevation(p.x(), p.y(), t);
    e.elevation_gradient = kSlope + Curvature() * p.head<2>();
    e.elevation_hessian = Curvature();
    e.head = DynamicHead(p, t);
    e.head_gradient = kHeadGradient;
    return e;
  }
  double MaxElevation() const override { return 0.5; }  // over the poses below, |zeta| < 0.2

 private:
  static Eigen::Matrix2d Curvature() { return (Eigen::Matrix2d() << 0.5, 0.2, 0.2, -0.3).finished(); }
  static constexpr double kZeta0 = 0.02, kHead0 = 0.01;
  inline static const Eigen::Vector2d kSlope{0.05, -0.08};
  inline static const Vec3 kHeadGradient{0.02, -0.03, 0.01};
};

TEST(HullPressure, StationsEqualClippingEveryTriangleUnderACurvedSurface) {
  const HullPressureIntegrator hull(TwinHull(), 4);
  const CurvedSurfaceField field;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> z(-0.15, 0.15), angle(-0.4, 0.4), yaw(-3, 3);
  PressureStats seen;
  for (int i = 0; i < 200; ++i) {
    const Pose pose = MakePose(z(rng), angle(rng), angle(rng), yaw(rng));
    PressureStats stats;
    const Wrench w = hull.PressureWrench(pose, kRhoG, field, 0.0, &stats);
    const Wrench ref = hull.PressureWrenchReference(pose, kRhoG, field, 0.0);
    const double scale = 1.0 + ref.force_B.norm();
    EXPECT_NEAR((w.force_B - ref.force_B).norm(), 0.0, 1e-9 * scale) << i;
    EXPECT_NEAR((w.torque_B - ref.torque_B).norm(), 0.0, 1e-9 * scale) << i;
    seen.wet_groups += stats.wet_groups;
    seen.clipped_triangles += stats.clipped_triangles;
    seen.dry_clusters += stats.dry_clusters;
  }
  // Every kind of decision was taken along the way.
  EXPECT_GT(seen.wet_groups, 0u);
  EXPECT_GT(seen.clipped_triangles, 0u);
  EXPECT_GT(seen.dry_clusters, 0u);
}

// A field without time rates (this one's) cannot have its expansions reused: with reuse asked for, the
// integrator expands every station afresh and gives the same wrench.
TEST(HullPressure, ReuseLeavesAFieldWithoutTimeRatesAsItIs) {
  const TriangleMesh box = MakeBox(Vec3(0.2, -0.1, 0.0), Vec3(0.8, 0.3, 0.2), 8);
  const HullPressureIntegrator plain(box, 4);
  HullPressureIntegrator reusing(box, 4);
  reusing.SetReuse(0.01, 0.02);
  const QuadraticHeadField field = SomeQuadraticHead(0.0);
  const Pose pose{RotationFromEuler(0.2, -0.1, 0.7), Vec3(0.3, -0.4, 0.02)};
  HullPressureIntegrator::Scratch scratch;
  for (int i = 0; i < 2; ++i) {
    PressureStats stats;
    const Wrench w = reusing.PressureWrench(pose, kRhoG, field, 0.001 * i, &stats, &scratch);
    const Wrench p = plain.PressureWrench(pose, kRhoG, field, 0.001 * i);
    EXPECT_EQ(w.force_B, p.force_B);
    EXPECT_EQ(w.torque_B, p.torque_B);
    EXPECT_GT(stats.wave_expansions, 0u);
    EXPECT_EQ(stats.fresh_expansions, stats.wave_expansions);
  }
}

// Wholly under water, the closed form is exact: by Gauss, over a closed wet surface -int h n dA =
// -int_V grad h dV and -int h (r x n) dA = -int_V r x grad h dV; for the box of centre c, volume V and
// sizes s, grad h = e_z + g + H r gives F = -rho g V (e_z + g + H c) and
// M = -rho g (V c x (e_z + g) + int r x H r dV), int r_j r_l dV = V (c_j c_l + delta_jl s_j^2 / 12).
TEST(HullPressure, StationsIntegrateAQuadraticHeadOverAWetBodyAsGaussSays) {
  const Vec3 c(0.2, -0.1, 0.3), size(0.8, 0.3, 0.2);
  const HullPressureIntegrator hull(MakeBox(c, size, 3), 4);
  const QuadraticHeadField field = SomeQuadraticHead(10.0);
  const Mat3 H = SomeHessian();
  const Vec3& g = kSomeGradient;
  const Wrench w = hull.PressureWrench(Pose{Mat3::Identity(), Vec3::Zero()}, kRhoG, field, 0.0);
  const double V = size.prod();
  const Mat3 J = V * (c * c.transpose() + Mat3(size.cwiseProduct(size).asDiagonal()) / 12);
  const Vec3 grad = Vec3::UnitZ() + g;
  Vec3 rHr = Vec3::Zero();  // int r x H r dV: e_ijk H_kl J_jl
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    for (int l = 0; l < 3; ++l) rHr[i] += H(k, l) * J(j, l) - H(j, l) * J(k, l);
  }
  const Vec3 force = -kRhoG * V * (grad + H * c), torque = -kRhoG * (V * c.cross(grad) + rHr);
  EXPECT_LT((w.force_B - force).norm(), 1e-10 * force.norm());
  EXPECT_LT((w.torque_B - torque).norm(), 1e-10 * torque.norm());
}

TEST(HullPressure, TheEstimatesRadiiCountOnlyWhatACrestCanReach) {
  // The twin hull's deck (0.2 m above its origin) has the largest facets. Sunk 10 m, every cluster is
  // under water and the radii are the whole hull's; lifted 10 m, none can be reached; floating with
  // crests of 0.1 m, the deck is out of reach and the radii shrink to the struts' and pontoons'.
  const HullPressureIntegrator hull(TwinHull(), HullPressureIntegrator::kPerCluster);
  const auto at = [&](double z, double reach) { return hull.RadiiWithinReach(MakePose(z, 0, 0), reach); };
  const HullPressureIntegrator::Radii sunk = at(10, 0.1), lifted = at(-10, 0.1), afloat = at(0, 0.1);
  EXPECT_DOUBLE_EQ(sunk.cluster, hull.ClusterRadius());
  EXPECT_DOUBLE_EQ(sunk.group, hull.GroupRadius());
  EXPECT_DOUBLE_EQ(sunk.station, hull.StationRadius());
  EXPECT_EQ(lifted.cluster, 0.0);
  EXPECT_EQ(lifted.group, 0.0);
  EXPECT_LT(afloat.cluster, 0.8 * hull.ClusterRadius());
  EXPECT_GT(afloat.cluster, 0.0);
  EXPECT_EQ(lifted.station, 0.0);
  EXPECT_DOUBLE_EQ(at(0, INFINITY).cluster, hull.ClusterRadius());
  // Heeled 90 degrees the deck stands on edge and its half width reaches down past the waterline: its
  // clusters count again and the radius grows back.
  EXPECT_GT(hull.RadiiWithinReach(MakePose(0, std::numbers::pi / 2, 0), 0.1).cluster, afloat.cluster);
}

TEST(HullPressure, ExactEvaluationConvergesOnTheSubdividedHullToGaussAsTheEdgeSquared) {
  // The exact evaluation interpolates the head linearly between vertices: on facets long for the wave
  // it is off the true Froude-Krylov force by about a (k l)^2 / 8, and Subdivided halves l. A box wholly
  // under a regular deep-water wave (k l = 2.1 along the wave on the coarse mesh) against Gauss:
  // F = -rho g int grad h dV, with h = z + q, q = a e^{-kz} cos(w t - k x + phi) (linear_waves.hpp),
  // grad q = a k e^{-kz} (sin theta, 0, -cos theta).
  const double a = 0.05, k = 8.0, x0 = -0.4, x1 = 0.4, y0 = -0.15, y1 = 0.15, z0 = 0.1, z1 = 0.3;
  const LinearWaveField wave({WaveComponent{a, std::sqrt(k * 9.81), k, 0.0, 0.3}}, INFINITY, 0.0);
  const double t = 0.7, w = std::sqrt(k * 9.81);
  const double th0 = w * t - k * x0 + 0.3, th1 = w * t - k * x1 + 0.3;
  const double Z = (std::exp(-k * z0) - std::exp(-k * z1)) / k, W = y1 - y0;
  const Vec3 gauss = -kRhoG * a * W * Z * Vec3(std::cos(th1) - std::cos(th0), 0.0, std::sin(th1) - std::sin(th0));
  const TriangleMesh box = MakeBox(Vec3(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)), Vec3(x1 - x0, y1 - y0, z1 - z0), 3);
  double last = 0;
  for (int times = 0; times <= 3; ++times) {
    const HullPressureIntegrator hull(Subdivided(box, times), HullPressureIntegrator::kPerVertex);
    const Vec3 waves = hull.PressureWrenchReference(Pose{}, kRhoG, wave, t).force_B -
                       hull.PressureWrenchReference(Pose{}, kRhoG, CalmWater{}, t).force_B;
    const double error = (waves - gauss).norm() / gauss.norm();
    if (times == 0) {
      EXPECT_GT(error, 0.3);  // (k l)^2 / 8 = 0.57 on the facets along the wave
    } else {
      EXPECT_NEAR(last / error, 4.0, 0.4) << times;  // second order in the edge
    }
    RecordProperty("error_" + std::to_string(times), std::to_string(error));
    last = error;
  }
  EXPECT_LT(last, 0.007);  // measured 0.40, 0.094, 0.023 and 0.0058 of the force (ratios 4.3, 4.1, 4.0)
}

}  // namespace
}  // namespace vesselsim::hydro
