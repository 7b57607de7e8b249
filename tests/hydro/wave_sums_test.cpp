// The two builds of the wave-component sums (hydro/wave_sums.hpp) against each other, the first-order
// and the heads kernels against the full one, the time rates against differences in time, and the
// table's padding: the AVX2 kernel with SLEEF's vector sin/cos/exp must give the scalar kernel's sums
// to round-off, for any number of components (a multiple of the lane width or not), in deep and finite
// depth, above and below the mean level.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "vesselsim/hydro/geometry.hpp"
#include "vesselsim/hydro/linear_waves.hpp"
#include "vesselsim/hydro/wave_sums.hpp"

namespace vesselsim::hydro {
namespace {

// The table a wave field builds for its own sums.
detail::ComponentTable Table(const std::vector<WaveComponent>& components, double depth) {
  return LinearWaveField(components, depth, 0.0).table();
}

// Hs 0.1 m, Tp 1.5 s river chop, short-crested.
SeaSpec Chop(int components) {
  SeaSpec sea;
  sea.hs = 0.1;
  sea.tp = 1.5;
  sea.spreading = 4;
  sea.components = components;
  return sea;
}

std::array<double, 22> Fields(const detail::WaveSums& s) {
  return {s.z,   s.zx,  s.zy,  s.zxx, s.zxy, s.zyy, s.q,  s.qx, s.qy, s.qz, s.qxx,
          s.qxy, s.qyy, s.qxz, s.qyz, s.qzz, s.u,   s.v,  s.w,  s.ut, s.vt, s.wt};
}

TEST(WaveSums, SimdKernelEqualsTheScalarOneToRoundOff) {
  if (!detail::HaveSimdWaveSums()) GTEST_SKIP() << "this CPU or build has no AVX2+FMA wave kernel";
  SeaSpec sea = Chop(0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> where(-2.0, 2.0), depth_at(-0.1, 0.6);
  for (int n : {1, 3, 4, 63, 64, 257}) {
    for (double depth : {double(INFINITY), 1.5}) {
      sea.components = n;
      const auto components = DrawSea(sea, depth, 9.81);
      const detail::ComponentTable table = Table(components, depth);
      // A scale for each sum's round-off: its terms' magnitudes, a (1 + k + w)^2 e^{k |z|}.
      for (int trial = 0; trial < 5; ++trial) {
        const double x = where(rng), y = where(rng), z = depth_at(rng), t = 100 * (where(rng) + 2);
        double scale = 0;
        for (const auto& c : components) {
          scale += c.amplitude * std::pow(1 + c.k + c.omega, 2) * std::exp(c.k * std::abs(z));
        }
        const auto scalar = Fields(detail::SumComponentsScalar(table.View(), x, y, z, t));
        const auto simd = Fields(detail::SumComponentsAvx2(table.View(), x, y, z, t));
        for (std::size_t f = 0; f < scalar.size(); ++f) {
          EXPECT_NEAR(simd[f], scalar[f], 1e-13 * scale) << "n " << n << " depth " << depth << " sum " << f;
        }
        // The first-order kernel is the full kernel's elevation, head and their gradients.
        const detail::WaveGradients first[2] = {detail::SumGradientsScalar(table.View(), x, y, z, t),
                                                detail::SumGradientsAvx2(table.View(), x, y, z, t)};
        for (const detail::WaveGradients& g : first) {
          const double gradient_fields[7] = {g.z, g.zx, g.zy, g.q, g.qx, g.qy, g.qz};
          const std::size_t in_full[7] = {0, 1, 2, 6, 7, 8, 9};
          for (std::size_t f = 0; f < 7; ++f) {
            EXPECT_NEAR(gradient_fields[f], scalar[in_full[f]], 1e-13 * scale) << "n " << n << " gradient sum " << f;
          }
        }
        double zeta[2], q[2];
        double zeta_simd[2], q_simd[2];
        const double xs[2] = {x, -x}, ys[2] = {y, 0.5 * y}, zs[2] = {z, 0.3};
        detail::SumHeadsScalar(table.View(), xs, ys, zs, 2, t, zeta, q);
        detail::SumHeadsAvx2(table.View(), xs, ys, zs, 2, t, zeta_simd, q_simd);
        EXPECT_NEAR(zeta[0], scalar[0], 1e-13 * scale);  // the heads kernel is the full kernel's z and q
        EXPECT_NEAR(q[0], scalar[6], 1e-13 * scale);
        for (int j = 0; j < 2; ++j) {
          EXPECT_NEAR(zeta_simd[j], zeta[j], 1e-13 * scale);
          EXPECT_NEAR(q_simd[j], q[j], 1e-13 * scale);
        }
      }
    }
  }
}

TEST(WaveSums, SimdElevationBoundEqualsTheScalarOneToRoundOff) {
  if (!detail::HaveSimdWaveSums()) GTEST_SKIP() << "this CPU or build has no AVX2+FMA wave kernel";
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> where(-2.0, 2.0);
  for (int n : {1, 5, 64, 257}) {
    const auto components = DrawSea(Chop(n), INFINITY, 9.81);
    const detail::ComponentTable table = Table(components, INFINITY);
    double amplitudes = 0;
    for (const auto& c : components) amplitudes += c.amplitude;
    for (int trial = 0; trial < 5; ++trial) {
      const double x = where(rng), y = where(rng), t = 100 * (where(rng) + 2);
      // From a point (radius 0) to past every component's half wavelength (radius 2 m). The phases at
      // t of hundreds of seconds round to about 1e-12 rad, so a sum of n terms to n 1e-12 a at worst.
      for (double radius : {0.0, 0.05, 2.0}) {
        EXPECT_NEAR(detail::ElevationBoundAvx2(table.View(), x, y, t, radius, 0.01),
                    detail::ElevationBoundScalar(table.View(), x, y, t, radius, 0.01), 1e-11 * amplitudes)
            << n << " " << radius;
      }
    }
  }
}

TEST(WaveSums, LatticeSumsAreThePointSumsToRoundOff) {
  // SumGradientsInTimeOnLattice and SumComponentsInTimeOnLattice from the rows of a lattice point
  // (LatticeRow) against SumGradientsInTime and SumComponentsInTime at the point itself, in both
  // builds, for lane counts whole and not, in deep and finite depth, above and below the mean level, at
  // indices either side of the origin: the product of the rows' phasors is the point's phasor to
  // round-off of each row's phase (a few 1e-13 rad at the thousands of radians of w t of a few hundred
  // seconds). And for one component, the elevation is a cos(theta) in closed form.
  {
    const WaveComponent one{0.02, 6.0, 6.0 * 6.0 / 9.81, 0.7, 0.3};
    const detail::ComponentTable table = Table({one}, INFINITY);
    const detail::ComponentArrays arrays = table.View();
    std::vector<double> rows(8 * arrays.size);
    const double x = 0.0028 * -417, y = 0.0028 * 1203, t = 0.028 * 7001, coordinate[4] = {x, y, t, 0.0};
    for (int axis = 0; axis < 4; ++axis) {
      double* re = rows.data() + 2 * axis * arrays.size;
      detail::LatticeRow(arrays, axis, coordinate[axis], re, re + arrays.size);
    }
    const double* r = rows.data();
    const std::size_t m = arrays.size;
    const detail::LatticePhasors phasors{r, r + m, r + 2 * m, r + 3 * m, r + 4 * m, r + 5 * m, r + 6 * m};
    const double theta =
        one.omega * t + one.phase - one.k * (x * std::cos(one.direction) + y * std::sin(one.direction));
    EXPECT_NEAR(detail::SumGradientsInTimeOnLattice(arrays, phasors).at.z, one.amplitude * std::cos(theta), 1e-14);
  }
  std::mt19937_64 rng(6);
  std::uniform_int_distribution<std::int64_t> index(-3000, 3000);
  const double lattice = 0.0028, interval = 0.028;  // about Tp 1 s chop's (ReuseFor), on Tp 1.5 s chop
  for (int n : {1, 5, 64, 257}) {
    for (double depth : {double(INFINITY), 1.5}) {
      const auto components = DrawSea(Chop(n), depth, 9.81);
      const detail::ComponentTable table = Table(components, depth);
      const detail::ComponentArrays arrays = table.View();
      for (int trial = 0; trial < 4; ++trial) {
        const std::int64_t ix = index(rng), iy = index(rng), iz = index(rng) / 30, it = 5000 + index(rng);
        const double x = lattice * double(ix), y = lattice * double(iy), z = lattice * double(iz);
        const double t = interval * double(it);
        double scale = 0;  // of the rates' terms, as TimeRatesAreTheSumsDerivativesInTime's
        for (const auto& c : components) {
          scale += c.amplitude * std::pow(1 + c.k + c.omega, 2) * c.omega * std::exp(c.k * std::max(0.0, -z));
        }
        const detail::WaveGradientsInTime point = detail::SumGradientsInTimeScalar(arrays, x, y, z, t);
        for (bool simd : {false, true}) {
          if (simd && !detail::HaveSimdWaveSums()) continue;
          std::vector<double> rows(8 * arrays.size);
          const double coordinate[4] = {x, y, t, z};
          for (int axis = 0; axis < 4; ++axis) {
            double* re = rows.data() + 2 * axis * arrays.size;
            (simd ? detail::LatticeRowAvx2 : detail::LatticeRowScalar)(arrays, axis, coordinate[axis], re,
                                                                      re + arrays.size);
          }
          const double* r = rows.data();
          const std::size_t m = arrays.size;
          const detail::LatticePhasors phasors{r, r + m, r + 2 * m, r + 3 * m, r + 4 * m, r + 5 * m, r + 6 * m};
          const detail::WaveGradientsInTime on_lattice =
              (simd ? detail::SumGradientsInTimeOnLatticeAvx2 : detail::SumGradientsInTimeOnLatticeScalar)(arrays,
                                                                                                          phasors);
          const auto fields = [](const detail::WaveGradientsInTime& g) {
            return std::array<double, 16>{g.at.z,    g.at.zx,   g.at.zy,   g.at.q,   g.at.qx,   g.at.qy,
                                          g.at.qz,   g.rate.z,  g.rate.zx, g.rate.zy, g.rate.q, g.rate.qx,
                                          g.rate.qy, g.rate.qz, g.ztt,     g.qtt};
          };
          const auto expected = fields(point), found = fields(on_lattice);
          for (std::size_t f = 0; f < expected.size(); ++f) {
            EXPECT_NEAR(found[f], expected[f], 1e-12 * scale) << "n " << n << " depth " << depth << " simd " << simd
                                                              << " sum " << f;
          }
          const detail::WaveSumsInTime full = detail::SumComponentsInTimeScalar(arrays, x, y, z, t);
          const detail::WaveSumsInTime full_on_lattice =
              (simd ? detail::SumComponentsInTimeOnLatticeAvx2 : detail::SumComponentsInTimeOnLatticeScalar)(arrays,
                                                                                                            phasors);
          const auto at = Fields(full.at), rate = Fields(full.rate);
          const auto at_lattice = Fields(full_on_lattice.at), rate_lattice = Fields(full_on_lattice.rate);
          for (std::size_t f = 0; f < at.size(); ++f) {
            EXPECT_NEAR(at_lattice[f], at[f], 1e-12 * scale) << "n " << n << " simd " << simd << " full sum " << f;
            EXPECT_NEAR(rate_lattice[f], rate[f], 1e-12 * scale) << "n " << n << " simd " << simd << " full rate " << f;
          }
          EXPECT_NEAR(full_on_lattice.ztt, full.ztt, 1e-12 * scale);
          EXPECT_NEAR(full_on_lattice.qtt, full.qtt, 1e-12 * scale);
        }
      }
    }
  }
}

TEST(WaveSums, TimeRatesAreTheSumsDerivativesInTime) {
  // SumComponentsInTime: its sums are SumComponents', its rates their time derivatives (central
  // differences, off by (w h)^2 / 6 of a rate's terms), its second rates of zeta and q their second
  // differences; in both builds, in deep water and over a bottom, above and below the mean level.
  const SeaSpec sea = Chop(63);
  for (double depth : {double(INFINITY), 1.5}) {
    const auto components = DrawSea(sea, depth, 9.81);
    const detail::ComponentTable table = Table(components, depth);
    for (const Vec3& p : {Vec3(0.3, -0.7, 0.2), Vec3(-1.1, 0.4, -0.05)}) {
      const double t = 123.4, h = 1e-4, h2 = 1e-3;
      double scale = 0;  // of the terms of the rates: a (1 + k + w)^2 w e^{-k z} (above the mean level)
      for (const auto& c : components) {
        scale += c.amplitude * std::pow(1 + c.k + c.omega, 2) * c.omega * std::exp(c.k * std::max(0.0, -p.z()));
      }
      const auto sums = [&](double at) { return Fields(detail::SumComponentsScalar(table.View(), p.x(), p.y(), p.z(), at)); };
      const auto now = sums(t), later = sums(t + h), earlier = sums(t - h);
      const auto later2 = sums(t + h2), earlier2 = sums(t - h2);
      std::vector<detail::WaveSumsInTime> builds{detail::SumComponentsInTimeScalar(table.View(), p.x(), p.y(), p.z(), t)};
      if (detail::HaveSimdWaveSums()) builds.push_back(detail::SumComponentsInTimeAvx2(table.View(), p.x(), p.y(), p.z(), t));
      for (const auto& in_time : builds) {
        const auto at = Fields(in_time.at), rate = Fields(in_time.rate);
        for (std::size_t f = 0; f < at.size(); ++f) {
          EXPECT_NEAR(at[f], now[f], 1e-13 * scale) << "depth " << depth << " sum " << f;
          EXPECT_NEAR(rate[f], (later[f] - earlier[f]) / (2 * h), 1e-5 * scale) << "depth " << depth << " rate " << f;
        }
        // The second rates: zeta is sum 0, q sum 6.
        EXPECT_NEAR(in_time.ztt, (later2[0] - 2 * now[0] + earlier2[0]) / (h2 * h2), 1e-4 * scale);
        EXPECT_NEAR(in_time.qtt, (later2[6] - 2 * now[6] + earlier2[6]) / (h2 * h2), 1e-4 * scale);
        // The velocity's rates repeat the sums' accelerations.
        for (std::size_t f = 16; f < 19; ++f) EXPECT_NEAR(rate[f], at[f + 3], 1e-13 * scale);
      }
    }
  }
}

TEST(WaveSums, DeepComponentsLeaveTheBottomOutAndGiveThePlainSums) {
  // In 1.5 m of water the longer components feel the bottom and the shorter ones (k h > 20) do not:
  // the table's deep part starts on the first lane of those, and the kernel's two paths together give
  // the field's plain per-component loops (linear_waves.cpp), within round-off.
  const SeaSpec sea = Chop(64);
  const double depth = 1.5;
  const LinearWaveField field(DrawSea(sea, depth, 9.81), depth, 0.0);
  const detail::ComponentArrays c = field.table().View();
  ASSERT_GT(c.deep_begin, 0u);
  ASSERT_LT(c.deep_begin, c.size);
  EXPECT_EQ(c.deep_begin % detail::ComponentArrays::kLanes, 0u);
  EXPECT_GT(*std::max_element(c.bottom + c.deep_begin - detail::ComponentArrays::kLanes, c.bottom + c.deep_begin), 0.0);
  for (std::size_t i = c.deep_begin; i < c.size; ++i) EXPECT_EQ(c.bottom[i], 0.0) << i;
  const Vec3 at(0.4, -0.7, 0.12);
  const double t = 31.7;
  const detail::WaveSums s = detail::SumComponents(c, at.x(), at.y(), at.z(), t);
  EXPECT_NEAR(s.z, field.Elevation(at.x(), at.y(), t), 1e-13);
  EXPECT_NEAR(s.q, field.DynamicHead(at, t), 1e-13);
  EXPECT_NEAR((Vec3(s.u, s.v, s.w) - field.Velocity(at, t)).norm(), 0.0, 1e-13);
  // A slice that starts inside the deep part has no finite-depth lanes.
  const std::size_t lanes = detail::ComponentArrays::kLanes;
  EXPECT_EQ(c.Slice(c.deep_begin + lanes, c.size).deep_begin, 0u);
  EXPECT_EQ(c.Slice(0, c.deep_begin).deep_begin, c.deep_begin);
}

TEST(WaveSums, PaddingAddsNothing) {
  // Three components padded to four: the sums equal the plain loop over the three.
  const std::vector<WaveComponent> three = {{0.05, 3.0, 0.9, 0.0, 0.3}, {0.02, 5.0, 2.5, 1.0, 1.1}, {0.01, 8.0, 6.5, 2.0, 4.0}};
  const detail::ComponentTable table = Table(three, INFINITY);
  EXPECT_EQ(table.View().size, 4u);
  const double x = 0.4, y = -0.3, t = 7.0;
  double z = 0;
  for (const auto& c : three) z += c.amplitude * std::cos(c.omega * t - c.k * (x * std::cos(c.direction) + y * std::sin(c.direction)) + c.phase);
  EXPECT_NEAR(detail::SumComponents(table.View(), x, y, 0.2, t).z, z, 1e-15);
  EXPECT_NEAR(detail::SumComponentsScalar(table.View(), x, y, 0.2, t).z, z, 1e-15);
}

}  // namespace
}  // namespace vesselsim::hydro
