// Linear waves against closed forms: dispersion, spectra, the drawn sea's statistics, and the
// Froude-Krylov force on a small body.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <unsupported/Eigen/FFT>

#include "vesselsim/hydro/hull_pressure.hpp"
#include "vesselsim/hydro/hull_shapes.hpp"
#include "vesselsim/hydro/linear_waves.hpp"

namespace vesselsim::hydro {
namespace {

constexpr double kG = 9.81, kPi = std::numbers::pi;

TEST(LinearWaves, DispersionRelationDeepAndFiniteDepth) {
  // w^2 = g k tanh(k h): deep water k = w^2 / g; shallow water k = w / sqrt(g h) (long-wave limit).
  EXPECT_NEAR(WaveNumber(2.0, INFINITY, kG), 4.0 / kG, 1e-15);
  EXPECT_NEAR(WaveNumber(2.0, 1000.0, kG), 4.0 / kG, 1e-15);
  for (double h : {0.5, 2.0, 5.0, 20.0}) {
    for (double w : {0.5, 1.0, 3.0, 8.0}) {
      const double k = WaveNumber(w, h, kG);
      EXPECT_NEAR(kG * k * std::tanh(k * h), w * w, 1e-12 * w * w) << h << " " << w;
    }
  }
  const double h = 0.1, w = 0.2;
  EXPECT_NEAR(WaveNumber(w, h, kG), w / std::sqrt(kG * h), 1e-3 * w / std::sqrt(kG * h));
}

TEST(LinearWaves, SpectraIntegrateToTheirSignificantHeight) {
  // m0 = Hs^2 / 16 for Pierson-Moskowitz exactly; JONSWAP's normalisation (1 - 0.287 ln gamma) keeps it
  // within about 1 % (DNV-RP-C205 3.5.5.4).
  const double hs = 0.3, tp = 3.0;
  double m0_pm = 0, m0_j = 0;
  const double dw = 1e-4;
  for (double w = dw / 2; w < 40; w += dw) {
    m0_pm += PiersonMoskowitz(w, hs, tp) * dw;
    m0_j += Jonswap(w, hs, tp, 3.3) * dw;
  }
  EXPECT_NEAR(4 * std::sqrt(m0_pm), hs, 1e-5 * hs);  // the tail beyond 40 rad/s holds 1e-5 of m0
  EXPECT_NEAR(4 * std::sqrt(m0_j), hs, 0.01 * hs);
  // Peaks at w_p = 2 pi / Tp.
  const double wp = 2 * kPi / tp;
  EXPECT_GT(Jonswap(wp, hs, tp, 3.3), Jonswap(wp * 0.97, hs, tp, 3.3));
  EXPECT_GT(Jonswap(wp, hs, tp, 3.3), Jonswap(wp * 1.03, hs, tp, 3.3));
}

SeaSpec BenchmarkSea(std::uint64_t seed) {
  SeaSpec s;
  s.spectrum = "jonswap";
  s.hs = 0.3;
  s.tp = 3.0;
  s.spreading = 4;
  s.components = 64;
  s.seed = seed;
  return s;
}

// The benchmark sea's spectrum and spreading as Hs 0.1 m river chop of peak period tp [s].
SeaSpec RiverChop(double tp, std::uint64_t seed = 4) {
  SeaSpec s = BenchmarkSea(seed);
  s.hs = 0.1;
  s.tp = tp;
  return s;
}

// Two pontoons and four struts of 0.11 m pipe in the SWATH's proportions, the struts' tops at NED z =
// `strut_top` [m] in `strut_rings` rings of facets.
TriangleMesh TwinHull(double strut_top = -0.2, int strut_rings = 7) {
  TriangleMesh hull;
  for (double y : {-0.4, 0.4}) {
    hull.Append(MakeCylinder(Vec3(-0.5, y, 0.2), Vec3(0.5, y, 0.2), 0.055, 32, 20));
    for (double x : {-0.42, 0.42}) {
      hull.Append(MakeCylinder(Vec3(x, y, 0.145), Vec3(x, y, strut_top), 0.055, 24, strut_rings));
    }
  }
  return hull;
}

// The highest wave number [rad/m] and frequency [rad/s] of a sea's components: the compiler's reuse
// lattice and interval are fractions of their periods.
std::pair<double, double> HighestWaveNumberAndFrequency(const LinearWaveField& sea) {
  double k_max = 0, w_max = 0;
  for (const auto& c : sea.components()) {
    k_max = std::max(k_max, c.k);
    w_max = std::max(w_max, c.omega);
  }
  return {k_max, w_max};
}

// (sum a w^3 / sum a)^(1/3): a regular wave's own frequency; for a = (1, 2) m at w = (1, 2) rad/s,
// (1 + 16) / 3 under the cube root; none without components.
TEST(LinearWaves, MeanCubicFrequencyWeighsTheComponentsByAmplitude) {
  const LinearWaveField regular({{0.05, 3.0, 3.0 * 3.0 / kG, 0.0, 0.0}}, 0.0, 0.0);
  EXPECT_NEAR(regular.MeanCubicFrequency(), 3.0, 1e-12);
  const LinearWaveField two({{1.0, 1.0, 1.0 / kG, 0.0, 0.0}, {2.0, 2.0, 4.0 / kG, 0.0, 0.0}}, 0.0, 0.0);
  EXPECT_NEAR(two.MeanCubicFrequency(), std::cbrt(17.0 / 3.0), 1e-12);
  EXPECT_EQ(LinearWaveField({}, 0.0, 0.0).MeanCubicFrequency(), 0.0);
}

TEST(LinearWaves, DrawnSeaGivesBackItsSignificantHeightAndPeakPeriod) {
  const LinearWaveField sea(DrawSea(BenchmarkSea(11), INFINITY, kG), INFINITY, 0.0);
  // The record at one point over an hour, sampled at 8 Hz: Hs = 4 std(zeta), Tp from the peak of the
  // periodogram smoothed over 9 bins.
  const int n = 8 * 3600;
  std::vector<double> zeta(n);
  double mean = 0;
  for (int i = 0; i < n; ++i) mean += zeta[i] = sea.Elevation(1.0, -2.0, i / 8.0);
  mean /= n;
  double var = 0;
  for (double z : zeta) var += (z - mean) * (z - mean);
  const double hs = 4 * std::sqrt(var / n);
  EXPECT_NEAR(hs, 0.3, 0.02 * 0.3);
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, zeta);
  std::vector<double> power(n / 2);
  for (int i = 0; i < n / 2; ++i) power[i] = std::norm(spectrum[i]);
  int best = 0;
  double best_power = 0;
  for (int i = 5; i + 4 < n / 2; ++i) {
    double p = 0;
    for (int j = -4; j <= 4; ++j) p += power[i + j];
    if (p > best_power) {
      best_power = p;
      best = i;
    }
  }
  const double tp = n / 8.0 / best;
  EXPECT_NEAR(tp, 3.0, 0.05 * 3.0);
}

TEST(LinearWaves, TheSeaRepeatsFromItsSeedAndDiffersAcrossSeeds) {
  const auto a = DrawSea(BenchmarkSea(5), INFINITY, kG), b = DrawSea(BenchmarkSea(5), INFINITY, kG);
  const auto c = DrawSea(BenchmarkSea(6), INFINITY, kG);
  ASSERT_EQ(a.size(), 64u);
  bool all_same = true, any_different = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    all_same &= a[i].phase == b[i].phase && a[i].omega == b[i].omega && a[i].direction == b[i].direction;
    any_different |= a[i].phase != c[i].phase;
  }
  EXPECT_TRUE(all_same);
  EXPECT_TRUE(any_different);
}

TEST(LinearWaves, SpreadingDrawsDirectionsAroundTheMean) {
  SeaSpec s = BenchmarkSea(3);
  s.direction = 1.0;
  s.spreading = 10;
  s.components = 400;
  double sum_sin = 0, sum_cos = 0;
  for (const auto& c : DrawSea(s, INFINITY, kG)) {
    sum_sin += std::sin(c.direction - 1.0);
    sum_cos += std::cos(c.direction - 1.0);
  }
  EXPECT_NEAR(std::atan2(sum_sin, sum_cos), 0.0, 0.05);
  // cos^2s((b - b0) / 2) has E[cos(b - b0)] = s / (s + 1) (Longuet-Higgins et al. 1963).
  EXPECT_NEAR(sum_cos / 400, 10.0 / 11.0, 0.03);
}

TEST(LinearWaves, ExpansionMatchesTheFieldToSecondOrder) {
  const LinearWaveField sea(DrawSea(BenchmarkSea(2), 8.0, kG), 8.0, 0.0);
  const Vec3 at(0.3, -0.2, 0.15);
  const WaveExpansion e = sea.Expand(at, 12.3);
  EXPECT_NEAR(e.elevation, sea.Elevation(at.x(), at.y(), 12.3), 1e-12);
  EXPECT_NEAR(e.head, sea.DynamicHead(at, 12.3), 1e-12);
  EXPECT_NEAR((e.velocity - sea.Velocity(at, 12.3)).norm(), 0.0, 1e-12);
  // The first-order model is the same expansion without its second derivatives and velocities.
  const WaveExpansion first = sea.ExpandToFirstOrder(at, 12.3);
  EXPECT_NEAR(first.elevation, e.elevation, 1e-13);
  EXPECT_NEAR((first.elevation_gradient - e.elevation_gradient).norm(), 0.0, 1e-13);
  EXPECT_NEAR(first.head, e.head, 1e-13);
  EXPECT_NEAR((first.head_gradient - e.head_gradient).norm(), 0.0, 1e-13);
  EXPECT_EQ(first.head_hessian, Mat3::Zero());
  EXPECT_EQ(first.velocity, Vec3::Zero());
  // A step h away the quadratic model is off by O(h^3).
  for (double h : {0.02, 0.01}) {
    const Vec3 p = at + Vec3(h, -h, 0.5 * h);
    const double err = std::abs(e.HeadAt(p) - sea.DynamicHead(p, 12.3));
    const double err_z = std::abs(e.ElevationAt(p) - sea.Elevation(p.x(), p.y(), 12.3));
    EXPECT_LT(err, 0.5 * MaxWaveModelError(sea.components(), 1.5 * h, 0.0)) << h;
    EXPECT_LT(err_z, 0.5 * MaxWaveModelError(sea.components(), 1.5 * h, 0.0)) << h;
  }
}

TEST(LinearWaves, SpaceTimeExpansionFollowsTheFieldOverItsInterval) {
  // WaveExpansionInTime about (p, t0), evaluated dt later, against the field's own expansion about p
  // at t0 + dt, in the ramp so that the ramp's factor is in it: equal at t0; off by at most the Taylor
  // remainders in time of a component, (w dt)^3 / 6 of its value and (w dt)^2 / 2 of its Hessian (the
  // rates of value, gradient and Hessian are in the model, the second rates of the value too).
  const LinearWaveField sea(DrawSea(BenchmarkSea(2), 8.0, kG), 8.0, 20.0);
  const Vec3 at(0.3, -0.2, 0.15);
  const double t0 = 12.3;
  WaveExpansionInTime model;
  ASSERT_TRUE(sea.ExpandBandInTime(at, t0, ComponentBand{}, &model));
  // sum over the components of weight(c) a (w |dt|)^power / power!
  const auto bound = [&](double dt, int power, const auto& weight) {
    double sum = 0;
    for (const auto& c : sea.components()) {
      sum += weight(c) * c.amplitude * std::pow(c.omega * std::abs(dt), power) / (power == 3 ? 6 : 2);
    }
    return sum;
  };
  const auto one = [](const WaveComponent&) { return 1.0; };
  const auto k = [](const WaveComponent& c) { return c.k; };
  const auto kk = [](const WaveComponent& c) { return c.k * c.k; };
  const auto w = [](const WaveComponent& c) { return c.omega; };
  for (double dt : {0.0, 0.01, -0.01, 0.02}) {
    const double t = t0 + dt;
    const WaveExpansion e = model.At(t, sea.Ramp(t)), exact = sea.Expand(at, t);
    EXPECT_EQ(e.origin, at);
    EXPECT_NEAR(e.elevation, exact.elevation, bound(dt, 3, one) + 1e-13) << dt;
    EXPECT_NEAR(e.head, exact.head, bound(dt, 3, one) + 1e-13) << dt;
    EXPECT_NEAR((e.head_gradient - exact.head_gradient).norm(), 0.0, 2 * bound(dt, 2, k) + 1e-12) << dt;
    EXPECT_NEAR((e.head_hessian - exact.head_hessian).norm(), 0.0, 3 * bound(dt, 2, kk) + 1e-12) << dt;
    EXPECT_NEAR((e.elevation_hessian - exact.elevation_hessian).norm(), 0.0, 2 * bound(dt, 2, kk) + 1e-12) << dt;
    EXPECT_NEAR((e.velocity - exact.velocity).norm(), 0.0, 2 * bound(dt, 3, w) + 1e-12) << dt;
    if (dt == 0) {
      EXPECT_NEAR(e.elevation, exact.elevation, 1e-14);
      EXPECT_NEAR((e.head_hessian - exact.head_hessian).norm(), 0.0, 1e-13);
    }
  }
  // Halving dt cuts the value's error eightfold: third order.
  const auto error = [&](double dt) {
    return std::abs(model.At(t0 + dt, sea.Ramp(t0 + dt)).head - sea.Expand(at, t0 + dt).head);
  };
  EXPECT_NEAR(error(0.04) / error(0.02), 8.0, 1.5);
}

TEST(LinearWaves, FirstOrderSpaceTimeExpansionStaysWithinItsEstimate) {
  // The per-cluster fallback's model: the first-order expansion about (p, t0), reused at points up to r
  // from p and times up to half an interval from t0. Per component its error is at most
  // RelativeWaveModelError(k, w, 0, r, interval) of the amplitude: (k r)^2 / 2 in space, and the time
  // terms k r (w dt)^2 / 2 + (w dt)^3 / 6 that the rates leave out. One component, sampled over the
  // sphere of radius r and the interval: never above the estimate and close to it at worst (measured
  // 3.23e-4 m against 3.29e-4 m), and above the estimate of space alone (3.07e-4 m), so the time
  // terms are needed. FirstOrderAt, the per-cluster mode's shortcut, gives the same values.
  const double a = 0.01, w = 9.0, k = w * w / kG;  // a 0.76 m wave, as in Tp 1 s chop
  const LinearWaveField sea({{a, w, k, 0.4, 1.1}}, INFINITY, 0.0);
  const Vec3 p(0.3, -0.2, 0.0);
  const double t0 = 5.0, r = 0.03, interval = 0.25 / w;  // the cluster radius; ReuseFor's interval
  WaveExpansionInTime model;
  ASSERT_TRUE(sea.ExpandToFirstOrderInTime(p, t0, &model));
  const double estimate = a * RelativeWaveModelError(k, w, 0.0, r, interval);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const double dt = 0.5 * interval * unit(rng);
    Vec3 u(unit(rng), unit(rng), unit(rng));
    u *= r / u.norm();
    const Vec3 at = p + u;
    const WaveExpansion e = model.At(t0 + dt, 1.0);
    worst = std::max({worst, std::abs(e.ElevationAt(at) - sea.Elevation(at.x(), at.y(), t0 + dt)),
                      std::abs(e.HeadAt(at) - sea.DynamicHead(at, t0 + dt))});
    // The mode's shortcut to the same values, without the whole expansion at t.
    const WaveValues v = model.FirstOrderAt(t0 + dt, 1.0, at);
    Eigen::Vector2d slope;
    Vec3 head_gradient;
    EXPECT_NEAR(v.elevation, e.ElevationAt(at, &slope), 1e-15);
    EXPECT_NEAR(v.head, e.HeadAt(at, &head_gradient), 1e-15);
    EXPECT_NEAR((v.elevation_gradient - slope).norm(), 0.0, 1e-15);
    EXPECT_NEAR((v.head_gradient - head_gradient).norm(), 0.0, 1e-15);
  }
  EXPECT_LE(worst, estimate);
  EXPECT_GT(worst, 0.9 * estimate);
  EXPECT_GT(worst, a * RelativeWaveModelError(k, w, 0.0, r));
}

TEST(LinearWaves, LatticeExpansionIsThePointExpansionWhateverItsRowsHeld) {
  // ExpandToFirstOrderInTimeOnLattice (the per-cluster mode's fresh expansions) against
  // ExpandToFirstOrderInTime at the same point and time, in Tp 1 s chop on its lattice: equal to
  // round-off; bit for bit the same whether its rows were held, evicted by a point 1024 cells along
  // (the slots are direct-mapped, 1024 by default) or emptied by another field's, so the rows never
  // change a result; a point whose rows are all held fills none; and over a span of 2048 slots the two
  // points keep their rows; so through the time axis's two slots (three intervals in turn) and the z
  // axis's eviction, and from a copy, which starts empty. ExpandBandInTimeOnLattice (the stations') is
  // ExpandBandInTime to round-off, for a band that starts past the first lane and loses its decayed
  // components.
  const LinearWaveField sea(DrawSea(RiverChop(1.0), INFINITY, kG), INFINITY, 0.0);
  const LinearWaveField other(DrawSea(RiverChop(1.0, 5), INFINITY, kG), INFINITY, 0.0);
  const auto [k_max, w_max] = HighestWaveNumberAndFrequency(sea);
  const double lattice = 0.1 / k_max, interval = 0.25 / sea.MeanCubicFrequency();
  const auto point = [&](std::int64_t ix, std::int64_t iy, std::int64_t iz, std::int64_t it) {
    return LatticePoint{lattice * Vec3(double(ix), double(iy), double(iz)), interval * double(it), {ix, iy, iz, it},
                        lattice, interval};
  };
  const auto values = [](const WaveExpansionInTime& e) {
    return std::array<double, 8>{e.at.elevation,         e.at.head,          e.at.head_gradient.z(),
                                 e.at.elevation_gradient.x(), e.elevation_rate, e.head_rate,
                                 e.elevation_rate2,      e.head_gradient_rate.y()};
  };
  double amplitudes = 0;  // a scale for the sums' round-off: sum a k w
  for (const auto& c : sea.components()) amplitudes += c.amplitude * c.k * c.omega;
  LatticeRows rows;
  const LatticePoint p = point(-37, 211, 12, 900), far = point(-37 + 1024, 211, 12, 900);
  WaveExpansionInTime first, again, evicted, emptied, direct, unused;
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(p, rows, &first));
  ASSERT_TRUE(sea.ExpandToFirstOrderInTime(p.p_N, p.t0, &direct));
  const auto a = values(first), d = values(direct);
  for (std::size_t f = 0; f < a.size(); ++f) EXPECT_NEAR(a[f], d[f], 1e-12 * amplitudes) << f;
  EXPECT_EQ(first.at.origin, p.p_N);
  EXPECT_EQ(first.t0, p.t0);
  const std::size_t fills = rows.Fills();
  EXPECT_EQ(fills, 4u);  // x, y, t and z
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(p, rows, &again));
  EXPECT_EQ(rows.Fills(), fills);
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(far, rows, &unused));
  EXPECT_EQ(rows.Fills(), fills + 1);  // its x row took p's slot
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(p, rows, &evicted));
  ASSERT_TRUE(other.ExpandToFirstOrderInTimeOnLattice(p, rows, &unused));
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(p, rows, &emptied));
  EXPECT_EQ(values(again), a);
  EXPECT_EQ(values(evicted), a);
  EXPECT_EQ(values(emptied), a);
  EXPECT_NE(values(unused), a);  // the other sea's rows were not this one's
  const ComponentBand band{8, 48, 0.3};  // e^{-kz} below 1 % from k = 15 on, about the band's last 10
  WaveExpansionInTime banded, banded_direct;
  ASSERT_TRUE(sea.ExpandBandInTimeOnLattice(p, band, rows, &banded));
  ASSERT_TRUE(sea.ExpandBandInTime(p.p_N, p.t0, band, &banded_direct));
  const auto b = values(banded), bd = values(banded_direct);
  for (std::size_t f = 0; f < b.size(); ++f) EXPECT_NEAR(b[f], bd[f], 1e-12 * amplitudes) << f;
  EXPECT_NEAR(banded.at.head_hessian(0, 2), banded_direct.at.head_hessian(0, 2), 1e-12 * amplitudes * k_max);
  EXPECT_NEAR(banded.acceleration_rate.x(), banded_direct.acceleration_rate.x(), 1e-12 * amplitudes * w_max * w_max);
  EXPECT_NE(b, a);  // the band leaves components out
  rows.SetSpan(2048);
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(p, rows, &again));
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(far, rows, &unused));
  const std::size_t both = rows.Fills();
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(p, rows, &again));
  EXPECT_EQ(rows.Fills(), both);
  EXPECT_EQ(values(again), a);
  for (const LatticePoint& q : {point(-37, 211, 12, 901), point(-37, 211, 12, 902), point(-37, 211, 12 + 2048, 900)}) {
    ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(q, rows, &unused));
  }
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(p, rows, &evicted));
  EXPECT_EQ(values(evicted), a);
  LatticeRows copy = rows;
  EXPECT_EQ(copy.Fills(), 0u);
  ASSERT_TRUE(sea.ExpandToFirstOrderInTimeOnLattice(p, copy, &emptied));
  EXPECT_EQ(copy.Fills(), 4u);
  EXPECT_EQ(values(emptied), a);
}

TEST(LinearWaves, BandsOfComponentsAddUpToTheWholeSeaAndDropOnlyWhatHasDecayed) {
  // The components come sorted by wave number; expansions of the bands [0, 20) and [20, 64) add up to
  // the whole. At 2 m a band drops the components with e^{-2 k} < 1 %: what it leaves out is
  // within 1 % of their amplitudes, and in deep water a band whose depth kills all of it is empty.
  const LinearWaveField sea(DrawSea(BenchmarkSea(2), INFINITY, kG), INFINITY, 0.0);
  const auto& c = sea.components();
  for (std::size_t i = 1; i < c.size(); ++i) EXPECT_LE(c[i - 1].k, c[i].k);
  const Vec3 at(0.3, -0.2, 2.0);
  const WaveExpansion all = sea.Expand(at, 7.1);
  const WaveExpansion low = sea.ExpandBand(at, 7.1, {0, 20});
  const WaveExpansion high = sea.ExpandBand(at, 7.1, {20, c.size()});
  EXPECT_NEAR(low.head + high.head, all.head, 1e-12);
  EXPECT_NEAR(low.elevation + high.elevation, all.elevation, 1e-12);
  EXPECT_NEAR((low.head_hessian + high.head_hessian - all.head_hessian).norm(), 0.0, 1e-12);
  EXPECT_NEAR((low.velocity + high.velocity - all.velocity).norm(), 0.0, 1e-12);
  const WaveExpansion culled = sea.ExpandBand(at, 7.1, {0, c.size(), 2.0});
  double dropped = 0;
  std::size_t kept = 0;
  for (const auto& w : c) {
    if (w.k * 2.0 > ComponentBand::kDecayExponent) {
      dropped += w.amplitude * std::exp(-w.k * 2.0);
    } else {
      ++kept;
    }
  }
  ASSERT_LT(kept, c.size());  // the test sea has components that decay there
  EXPECT_LE(std::abs(culled.head - all.head), dropped + 1e-12);
  EXPECT_LE(dropped, 0.01 * sea.MaxElevation());
  const WaveExpansion none = sea.ExpandBand(at, 7.1, {c.size() - 4, c.size(), 50.0});
  EXPECT_EQ(none.head, 0.0);
}

TEST(LinearWaves, RampStartsTheSeaSmoothly) {
  const LinearWaveField sea(DrawSea(BenchmarkSea(2), INFINITY, kG), INFINITY, 10.0);
  EXPECT_EQ(sea.Ramp(0.0), 0.0);
  EXPECT_NEAR(sea.Ramp(5.0), 0.5, 1e-15);
  EXPECT_EQ(sea.Ramp(10.0), 1.0);
  EXPECT_EQ(sea.Elevation(0.0, 0.0, 0.0), 0.0);
}

// MaxElevationNear: a component's phase over a disc of radius R about a point and the times within H
// of t spans theta +- (k R + w H) exactly (the disc's diameter along the direction of travel), so for
// one component the bound is the surface's own maximum there, or 0 where that is below the mean level
// (sampled on that diameter, within the sampling's (d theta)^2 / 2); for a sea it is above every
// sample and is 0 at least. Over a 0.1 m disc and 0.04 s in Tp 1 s chop it is 0.12 m on average,
// against MaxElevation's 0.21 m (the sum of the amplitudes): what lets the per-cluster mode leave the
// hull parts above the crests near them.
TEST(LinearWaves, MaxElevationNearBoundsTheSurfaceAndIsItsMaximumForOneComponent) {
  const double radius = 0.1, half = 0.02;
  for (const double a : {0.05, -0.03}) {
    const double k = 4.0, w = std::sqrt(k * kG), b = 0.3;
    const LinearWaveField one({WaveComponent{a, w, k, b, 0.7}}, INFINITY, 0.0);
    const double x = 0.2, y = -0.1;
    // theta = w t + 0.7 - k (x cos b + y sin b): a crest (theta = 0) and a trough (theta = pi) at the
    // centre, each the surface's highest point there for one sign of a, and times in between.
    const double at_centre = 0.7 - k * (x * std::cos(b) + y * std::sin(b));
    for (const double t : {0.0, 0.11, 0.4, 1.3, (2 * kPi - at_centre) / w, (3 * kPi - at_centre) / w}) {
      double sampled = -1;
      for (int i = -200; i <= 200; ++i) {
        for (int j = -20; j <= 20; ++j) {
          const double s = radius * i / 200.0;
          sampled = std::max(sampled, one.Elevation(x + s * std::cos(b), y + s * std::sin(b), t + half * j / 20.0));
        }
      }
      const double bound = one.MaxElevationNear(x, y, t, radius, half);
      EXPECT_GE(bound, sampled - 1e-15) << a << " " << t;
      EXPECT_NEAR(bound, std::max(0.0, sampled), 2e-5 * std::abs(a)) << a << " " << t;
    }
  }
  const LinearWaveField sea(DrawSea(RiverChop(1.0, 7), INFINITY, kG), INFINITY, 0.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double mean_bound = 0;
  for (int centre = 0; centre < 20; ++centre) {
    const double x = 3 * unit(rng), y = 3 * unit(rng), t = 50 + 20 * unit(rng);
    const double bound = sea.MaxElevationNear(x, y, t, radius, half);
    EXPECT_LE(bound, sea.MaxElevation());
    EXPECT_NEAR(sea.MaxElevationNear(x, y, t, 0.0, 0.0), std::max(0.0, sea.Elevation(x, y, t)), 1e-12);
    for (int sample = 0; sample < 2000; ++sample) {
      double dx, dy;
      do {
        dx = unit(rng);
        dy = unit(rng);
      } while (dx * dx + dy * dy > 1);
      EXPECT_LE(sea.Elevation(x + radius * dx, y + radius * dy, t + half * unit(rng)), bound) << centre;
    }
    mean_bound += bound / 20;
  }
  EXPECT_LT(mean_bound, 0.65 * sea.MaxElevation());
  if (std::getenv("VESSELSIM_PRINT_TABLES")) {
    std::printf("crest near a 0.1 m disc over 0.04 s, Tp 1 s chop: mean %.4f m, sum of amplitudes %.4f m\n", mean_bound,
                sea.MaxElevation());
  }
}

// A field that forwards everything to another but leaves MaxElevationNear at its default (the
// highest crest anywhere): the per-cluster mode without its local cull.
class WithoutLocalCrests final : public WaveField {
 public:
  explicit WithoutLocalCrests(const WaveField& f) : f_(f) {}
  double Elevation(double x, double y, double t) const override { return f_.Elevation(x, y, t); }
  double DynamicHead(const Vec3& p, double t) const override { return f_.DynamicHead(p, t); }
  Vec3 Velocity(const Vec3& p, double t) const override { return f_.Velocity(p, t); }
  WaveExpansion Expand(const Vec3& p, double t) const override { return f_.Expand(p, t); }
  WaveExpansion ExpandToFirstOrder(const Vec3& p, double t) const override { return f_.ExpandToFirstOrder(p, t); }
  bool ExpandToFirstOrderInTime(const Vec3& p, double t0, WaveExpansionInTime* e) const override {
    return f_.ExpandToFirstOrderInTime(p, t0, e);
  }
  double Ramp(double t) const override { return f_.Ramp(t); }
  double MaxElevation() const override { return f_.MaxElevation(); }

 private:
  const WaveField& f_;
};

TEST(FroudeKrylov, CrestsNearTheHullCullOnlyWhatTheyCannotReach) {
  // The twin hull with struts standing 0.35 m out of Tp 1 s chop (Hs 0.1 m, 64 components: the sum of
  // the amplitudes is 0.2 m) in the per-cluster mode with reuse, drifting and rocking for 0.5 s: with
  // the crests near each group bounded, the upper struts are left without an expansion, and every
  // wrench is the one the highest crest anywhere gives, to round-off. What is culled is dry; the
  // clusters' first-order model could still have wetted some of it (a crest linearised beyond its
  // top), and on this run it wets none.
  const TriangleMesh hull = TwinHull(-0.35, 12);
  const SeaSpec chop = RiverChop(1.0);
  const LinearWaveField sea(DrawSea(chop, 20.0, kG), 20.0, 0.0);
  const WithoutLocalCrests anywhere(sea);
  const auto [k_max, w_max] = HighestWaveNumberAndFrequency(sea);
  HullPressureIntegrator integrator(hull, HullPressureIntegrator::kPerCluster);
  integrator.SetReuse(0.1 / k_max, 0.25 / w_max);
  HullPressureIntegrator::Scratch near_scratch, anywhere_scratch;
  std::size_t near_expansions = 0, anywhere_expansions = 0;
  for (int i = 0; i < 250; ++i) {
    const double t = 20 + 0.002 * i;
    const Pose pose{RotationFromEuler(0.05 * std::sin(3 * t), 0.03 * std::cos(4 * t), 0.2 + 0.1 * t),
                    Vec3(0.1 * t, 0.02 * std::sin(2 * t), -0.02 + 0.02 * std::sin(5 * t))};
    PressureStats near_stats, anywhere_stats;
    const Wrench near = integrator.PressureWrench(pose, 1000 * kG, sea, t, &near_stats, &near_scratch);
    const Wrench far = integrator.PressureWrench(pose, 1000 * kG, anywhere, t, &anywhere_stats, &anywhere_scratch);
    EXPECT_NEAR((near.force_B - far.force_B).norm(), 0.0, 1e-12 * far.force_B.norm()) << t;
    EXPECT_NEAR((near.torque_B - far.torque_B).norm(), 0.0, 1e-12 * far.torque_B.norm()) << t;
    near_expansions += near_stats.wave_expansions;
    anywhere_expansions += anywhere_stats.wave_expansions;
  }
  EXPECT_LT(10 * near_expansions, 9 * anywhere_expansions);
  if (std::getenv("VESSELSIM_PRINT_TABLES")) {
    std::printf("crests near the hull: %zu expansions, highest crest anywhere: %zu\n", near_expansions,
                anywhere_expansions);
  }
}

TEST(FroudeKrylov, DeepBoxesTakeOneExpansionWithinTheClustersError) {
  // The twin hull afloat (struts through the surface, pontoons 0.1 to 0.2 m down) in Tp 1 s chop, per
  // cluster with reuse, drifting and rocking for 0.5 s, three ways: every cluster expanded on its own;
  // groups 2 cm below the linearised surface taking one first-order expansion each; and blocks of four
  // groups 3 cm below the quadratic surface taking one second-order expansion each as well (the
  // compiler's depths for the default SWATH there, sim/model_compiler.cpp ChooseFallback: where each
  // model's remainder over the box, a (k R)^2 / 2 or a (k R)^3 / 6 e^{-k D} per component, is within
  // tolerance). Each step fewer expansions than the last, and against the reference evaluation at every
  // vertex an error hardly larger (measured, force / moment over the waves' own: 2.99 % / 3.09 %,
  // 3.54 % / 3.70 %, 3.76 % / 3.88 %; expansions 306k, 94k, 71k); the blocks' memo, like the clusters',
  // gives what a fresh scratch does, bit for bit.
  const TriangleMesh hull = TwinHull(-0.35, 12);
  const SeaSpec chop = RiverChop(1.0);
  const LinearWaveField sea(DrawSea(chop, 20.0, kG), 20.0, 0.0);
  const auto [k_max, w_max] = HighestWaveNumberAndFrequency(sea);
  const double rho_g = 1000 * kG;
  const HullPressureIntegrator plain(hull);
  struct Way {
    HullPressureIntegrator integrator;
    HullPressureIntegrator::Scratch scratch;
    std::size_t expansions = 0;
    double force2 = 0, torque2 = 0;
  };
  std::vector<Way> ways;
  for (const DeepBoxDepths deep : {DeepBoxDepths{}, DeepBoxDepths{0.02, 1e300}, DeepBoxDepths{0.02, 0.03}}) {
    ways.push_back({HullPressureIntegrator(hull, HullPressureIntegrator::kPerCluster, deep), {}});
    ways.back().integrator.SetReuse(0.1 / k_max, 0.25 / w_max);
  }
  double force2 = 0, torque2 = 0;
  for (int i = 0; i < 250; ++i) {
    const double t = 20 + 0.002 * i;
    const Pose pose{RotationFromEuler(0.05 * std::sin(3 * t), 0.03 * std::cos(4 * t), 0.2 + 0.1 * t),
                    Vec3(0.1 * t, 0.02 * std::sin(2 * t), -0.02 + 0.02 * std::sin(5 * t))};
    const bool compared = i % 25 == 0;
    const Wrench exact = compared ? plain.PressureWrenchReference(pose, rho_g, sea, t) : Wrench{};
    const Wrench calm = plain.PressureWrench(pose, rho_g, CalmWater{}, t);
    for (Way& way : ways) {
      PressureStats stats;
      const Wrench w = way.integrator.PressureWrench(pose, rho_g, sea, t, &stats, &way.scratch);
      way.expansions += stats.wave_expansions;
      if (&way == &ways.back()) {
        const Wrench alone = way.integrator.PressureWrench(pose, rho_g, sea, t);
        ASSERT_EQ(w.force_B, alone.force_B) << t;
        ASSERT_EQ(w.torque_B, alone.torque_B) << t;
      }
      if (!compared) continue;
      way.force2 += (w.force_B - exact.force_B).squaredNorm();
      way.torque2 += (w.torque_B - exact.torque_B).squaredNorm();
    }
    if (!compared) continue;
    force2 += (exact.force_B - calm.force_B).squaredNorm();
    torque2 += (exact.torque_B - calm.torque_B).squaredNorm();
  }
  for (std::size_t j = 0; j < ways.size(); ++j) {
    const Way& way = ways[j];
    if (std::getenv("VESSELSIM_PRINT_TABLES")) {
      std::printf("deep boxes (%zu): %zu expansions, force / moment error %.3g / %.3g of the waves' (RMS)\n", j,
                  way.expansions, std::sqrt(way.force2 / force2), std::sqrt(way.torque2 / torque2));
    }
    if (j == 0) continue;
    const Way& last = ways[j - 1];
    EXPECT_LT(10 * way.expansions, (j == 1 ? 5 : 9) * last.expansions) << j;
    EXPECT_LT(std::sqrt(way.force2), 1.25 * std::sqrt(last.force2)) << j;
    EXPECT_LT(std::sqrt(way.torque2), 1.25 * std::sqrt(last.torque2)) << j;
  }
}

TEST(FroudeKrylov, SmallSubmergedBodyFeelsTheLinearClosedForm) {
  // A 0.1 m cube at 1 m depth in a regular deep-water wave (a = 0.05 m, T = 2 s, kL = 0.1): by the
  // divergence theorem F = -rho g V grad(z + q), so the dynamic heave force is
  // rho g V k a e^{-k z} cos(theta) (positive down, NED), up to O((kL)^2).
  const double a = 0.05, T = 2.0, w = 2 * kPi / T, k = w * w / kG, V = 1e-3, rho_g = 1000 * kG;
  const LinearWaveField wave({{a, w, k, 0.0, 0.0}}, INFINITY, 0.0);
  const HullPressureIntegrator cube(MakeBox(Vec3::Zero(), Vec3::Constant(0.1), 2));
  for (double t : {0.0, 0.3, 0.7, 1.1}) {
    const Pose pose{Mat3::Identity(), Vec3(0, 0, 1.0)};
    const double expected = rho_g * V * k * a * std::exp(-k * 1.0) * std::cos(w * t);
    const double fast = cube.PressureWrench(pose, rho_g, wave, t).force_B.z() + rho_g * V;
    const double exact = cube.PressureWrenchReference(pose, rho_g, wave, t).force_B.z() + rho_g * V;
    const double scale = rho_g * V * k * a;
    EXPECT_NEAR(exact, expected, 0.01 * scale) << t;
    EXPECT_NEAR(fast, expected, 0.01 * scale) << t;
    // Surge: F_x = -rho g V dq/dx = -rho g V k a e^{-kz} sin(theta).
    const double fx = cube.PressureWrench(pose, rho_g, wave, t).force_B.x();
    EXPECT_NEAR(fx, -rho_g * V * k * a * std::exp(-k * 1.0) * std::sin(w * t), 0.01 * scale) << t;
  }
}

TEST(FroudeKrylov, StationModelStaysWithinItsErrorBoundOnTheSwathHull) {
  // The integrator's station-and-group wave model against exact per-vertex evaluation, on a twin hull
  // in the benchmark sea. The Taylor bound (MaxWaveModelError) adds every component's remainder in
  // phase and is far above what happens; what the model must meet is the measured difference: under
  // 5 % of the mean wave force at every sampled instant and 2 % on average (1.3 % measured).
  const TriangleMesh hull = TwinHull();
  const HullPressureIntegrator integrator(hull);
  const LinearWaveField sea(DrawSea(BenchmarkSea(4), INFINITY, kG), INFINITY, 0.0);
  const double bound = MaxWaveModelError(sea.components(), integrator.StationRadius(), integrator.GroupRadius());
  const double wetted = IntegrateSurface(hull).area;
  const double rho_g = 1000 * kG;
  double worst = 0, typical = 0, scale_sum = 0;
  std::vector<double> errors;
  for (int i = 0; i < 12; ++i) {
    const double t = 1.23 * i;
    const Pose pose{RotationFromEuler(0.05 * std::sin(t), 0.03 * std::cos(t), 0.2), Vec3(0.1 * t, 0.0, -0.05)};
    const Wrench fast = integrator.PressureWrench(pose, rho_g, sea, t);
    const Wrench exact = integrator.PressureWrenchReference(pose, rho_g, sea, t);
    const double err = (fast.force_B - exact.force_B).norm();
    scale_sum += (exact.force_B - integrator.PressureWrench(pose, rho_g, CalmWater{}, t).force_B).norm() / 12;
    worst = std::max(worst, err);
    typical += err / 12;
    EXPECT_LT(err, rho_g * wetted * bound) << t;
    errors.push_back(err);
  }
  for (double e : errors) EXPECT_LT(e, 0.05 * scale_sum);
  EXPECT_LT(typical, 0.02 * scale_sum);
  if (std::getenv("VESSELSIM_PRINT_TABLES")) {
    std::printf("station model: worst force error %.4g N, mean %.4g N, mean wave force %.4g N, bound %.4g N (head bound %.4g m)\n",
                worst, typical, scale_sum, rho_g * wetted * bound, bound);
  }
  RecordProperty("worst_force_error_N", std::to_string(worst));
  RecordProperty("mean_force_error_N", std::to_string(typical));
}

TEST(FroudeKrylov, ReusedExpansionsArePureAndKeepTheModelsAccuracy) {
  // The twin hull drifting and rocking for 1 s at 500 Hz in Tp 1.5 s chop, with its expansions reused
  // (SetReuse, with the compiler's lattice 0.1 / k_max and intervals of 0.25 / w, w the
  // amplitude-weighted cubic mean frequency for the stations and the highest for the clusters), on 24
  // stations and in the per-cluster mode:
  // - every wrench is bit for bit the one a fresh scratch gives, so that a result depends on the pose
  //   and the time alone (what a copied State resuming exactly needs);
  // - most steps reuse their expansions;
  // - the reuse moves the force by a small part of the model's own error against the reference
  //   evaluation at every vertex (each expansion's point is then at most 0.087 rad of the shortest
  //   wave from where it is used, and its time 0.125 rad of w).
  const TriangleMesh hull = TwinHull();
  const SeaSpec chop = RiverChop(1.5);
  const LinearWaveField sea(DrawSea(chop, 20.0, kG), 20.0, 0.0);
  const auto [k_max, w_max] = HighestWaveNumberAndFrequency(sea);
  const double rho_g = 1000 * kG;
  for (int mode : {24, HullPressureIntegrator::kPerCluster}) {
    const HullPressureIntegrator plain(hull, mode);
    HullPressureIntegrator reusing(hull, mode);
    const double interval = 0.25 / (mode == HullPressureIntegrator::kPerCluster ? w_max : sea.MeanCubicFrequency());
    reusing.SetReuse(0.1 / k_max, interval);
    HullPressureIntegrator::Scratch scratch;
    std::size_t fresh = 0, expansions = 0;
    double moved2 = 0, error2 = 0, waves2 = 0;
    for (int i = 0; i < 500; ++i) {
      const double t = 20 + 0.002 * i;
      const Pose pose{RotationFromEuler(0.05 * std::sin(3 * t), 0.03 * std::cos(4 * t), 0.2 + 0.1 * t),
                      Vec3(0.1 * t, 0.02 * std::sin(2 * t), -0.05 + 0.02 * std::sin(5 * t))};
      PressureStats stats;
      const Wrench w = reusing.PressureWrench(pose, rho_g, sea, t, &stats, &scratch);
      const Wrench alone = reusing.PressureWrench(pose, rho_g, sea, t);
      for (int j = 0; j < 3; ++j) {
        ASSERT_EQ(w.force_B[j], alone.force_B[j]) << mode << " " << t;
        ASSERT_EQ(w.torque_B[j], alone.torque_B[j]) << mode << " " << t;
      }
      fresh += stats.fresh_expansions;
      expansions += stats.wave_expansions;
      if (i % 25 != 0) continue;
      const Wrench p = plain.PressureWrench(pose, rho_g, sea, t);
      const Wrench exact = plain.PressureWrenchReference(pose, rho_g, sea, t);
      const Wrench calm = plain.PressureWrench(pose, rho_g, CalmWater{}, t);
      moved2 += (w.force_B - p.force_B).squaredNorm();
      error2 += (p.force_B - exact.force_B).squaredNorm();
      waves2 += (exact.force_B - calm.force_B).squaredNorm();
    }
    EXPECT_GT(expansions, 0u) << mode;
    EXPECT_LT(fresh, expansions / 3) << mode;
    if (std::getenv("VESSELSIM_PRINT_TABLES")) {
      std::printf("reuse (%d): %zu of %zu expansions fresh; moved %.3g, model error %.3g of the waves' force (RMS)\n",
                  mode, fresh, expansions, std::sqrt(moved2 / waves2), std::sqrt(error2 / waves2));
    }
    EXPECT_LT(std::sqrt(moved2), 0.25 * std::sqrt(error2)) << mode;
    // The memo is keyed on the lattice and interval too: near the world's origin the cells of a lattice
    // 1 % coarser mostly have the same indices, and the same scratch gives what a fresh one does.
    HullPressureIntegrator coarser(hull, mode);
    coarser.SetReuse(0.101 / k_max, interval);
    const Pose near{RotationFromEuler(0.02, 0.01, 0.3), Vec3(0.01, -0.02, -0.05)};
    reusing.PressureWrench(near, rho_g, sea, 20.5, nullptr, &scratch);
    const Wrench shared = coarser.PressureWrench(near, rho_g, sea, 20.5, nullptr, &scratch);
    EXPECT_EQ(shared.force_B, coarser.PressureWrench(near, rho_g, sea, 20.5).force_B) << mode;
  }
}

TEST(FroudeKrylov, PerVertexModeIsTheReferenceEvaluationInRiverChop) {
  // Tp 1 s chop (wavelengths 0.2 to 1.6 m) on the twin hull is too short for expansions; per-vertex mode
  // sums the components (by SIMD) at the very vertices the reference does, so the two agree to round-off
  // at any pose, and a hull lifted clear of any crest evaluates nothing.
  const TriangleMesh hull = TwinHull();
  const HullPressureIntegrator integrator(hull, HullPressureIntegrator::kPerVertex);
  const SeaSpec chop = RiverChop(1.0);
  const LinearWaveField sea(DrawSea(chop, 2.0, kG), 2.0, 0.0);
  const double rho_g = 1000 * kG;
  HullPressureIntegrator::Scratch scratch;
  for (int i = 0; i < 8; ++i) {
    const double t = 0.71 * i;
    const Pose pose{RotationFromEuler(0.1 * std::sin(t), 0.08 * std::cos(t), 0.3 * i), Vec3(0.2 * t, -0.1, -0.02)};
    PressureStats stats;
    const Wrench fast = integrator.PressureWrench(pose, rho_g, sea, t, &stats, &scratch);
    const Wrench exact = integrator.PressureWrenchReference(pose, rho_g, sea, t);
    const double scale = exact.force_B.norm();
    EXPECT_NEAR((fast.force_B - exact.force_B).norm(), 0.0, 1e-10 * scale) << t;
    EXPECT_NEAR((fast.torque_B - exact.torque_B).norm(), 0.0, 1e-10 * scale) << t;
    EXPECT_GT(stats.wave_points, 0u);
    EXPECT_LE(stats.wave_points, integrator.VertexCount());
  }
  PressureStats lifted;
  const Pose high{Mat3::Identity(), Vec3(0, 0, -1.0 - sea.MaxElevation())};
  EXPECT_EQ(integrator.PressureWrench(high, rho_g, sea, 1.0, &lifted).force_B.norm(), 0.0);
  EXPECT_EQ(lifted.wave_points, 0u);
}

}  // namespace
}  // namespace vesselsim::hydro
