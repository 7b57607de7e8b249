#include "vesselsim/hydro/linear_waves.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include "vesselsim/base/check.hpp"
#include "vesselsim/base/units.hpp"
#include "vesselsim/hydro/wave_sums.hpp"

namespace vesselsim::hydro {
namespace {

using base::kPi;

// Uniform in [0, 1) from the top 53 bits: the same numbers on every platform, unlike
// std::uniform_real_distribution.
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

double WaveNumber(double omega, double depth, double g) {
  const double deep = omega * omega / g;
  if (!(depth > 0) || !std::isfinite(depth) || deep * depth > 20) return deep;
  // f(k) = g k tanh(k h) - w^2 is increasing and convex; Newton from above converges monotonically.
  double k = std::max(deep, omega / std::sqrt(g * depth));
  for (int i = 0; i < 100; ++i) {
    const double t = std::tanh(k * depth);
    const double f = g * k * t - omega * omega;
    const double df = g * (t + k * depth * (1 - t * t));
    const double step = f / df;
    k -= step;
    if (std::abs(step) < 1e-15 * k) break;
  }
  return k;
}

double PiersonMoskowitz(double omega, double hs, double tp) {
  if (omega <= 0) return 0.0;
  const double wp = 2 * kPi / tp;
  return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) * std::exp(-1.25 * std::pow(wp / omega, 4));
}

double Jonswap(double omega, double hs, double tp, double gamma) {
  if (omega <= 0) return 0.0;
  const double wp = 2 * kPi / tp;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double r = std::exp(-(omega - wp) * (omega - wp) / (2 * sigma * sigma * wp * wp));
  return (1 - 0.287 * std::log(gamma)) * PiersonMoskowitz(omega, hs, tp) * std::pow(gamma, r);
}

std::vector<WaveComponent> DrawSea(const SeaSpec& sea, double depth, double g) {
  double lo = 0, hi = 0;
  std::function<double(double)> density;
  if (sea.spectrum == "table") {
    if (sea.table_omega.size() < 2 || sea.table_omega.size() != sea.table_density.size()) {
      throw std::invalid_argument("a spectrum table needs matching omega and density lists of 2 or more");
    }
    lo = sea.table_omega.front();
    hi = sea.table_omega.back();
    density = [&sea](double w) {
      const auto& x = sea.table_omega;
      const auto it = std::upper_bound(x.begin(), x.end(), w);
      if (it == x.begin() || it == x.end()) return 0.0;
      const std::size_t i = static_cast<std::size_t>(it - x.begin());
      const double s = (w - x[i - 1]) / (x[i] - x[i - 1]);
      return (1 - s) * sea.table_density[i - 1] + s * sea.table_density[i];
    };
  } else {
    const double wp = 2 * kPi / sea.tp;
    lo = sea.omega_min_factor * wp;
    hi = sea.omega_max_factor * wp;
    if (sea.spectrum == "pierson_moskowitz") {
      density = [&sea](double w) { return PiersonMoskowitz(w, sea.hs, sea.tp); };
    } else {
      density = [&sea](double w) { return Jonswap(w, sea.hs, sea.tp, sea.gamma); };
    }
  }
  std::mt19937_64 rng(sea.seed);
  const int n = sea.components;
  const double dw = (hi - lo) / n;
  std::vector<WaveComponent> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    WaveComponent c;
    c.omega = lo + (i + Uniform(rng)) * dw;
    c.amplitude = std::sqrt(2 * density(c.omega) * dw);
    c.k = WaveNumber(c.omega, depth, g);
    c.phase = 2 * kPi * Uniform(rng);
    c.direction = sea.direction;
    if (sea.spreading > 0) {
      // Rejection sampling from D(b) proportional to cos^2s((b - b0) / 2) on (-pi, pi].
      for (;;) {
        const double x = kPi * (2 * Uniform(rng) - 1);
        if (Uniform(rng) <= std::pow(std::cos(x / 2), 2 * sea.spreading)) {
          c.direction = sea.direction + x;
          break;
        }
      }
    }
    out.push_back(c);
  }
  return out;
}

LinearWaveField::LinearWaveField(std::vector<WaveComponent> components, double depth, double ramp_time)
    : components_(std::move(components)), depth_(depth), ramp_time_(ramp_time), max_elevation_(0) {
  std::stable_sort(components_.begin(), components_.end(),
                   [](const WaveComponent& a, const WaveComponent& b) { return a.k < b.k; });
  for (const auto& c : components_) {
    max_elevation_ += std::abs(c.amplitude);
    const double cb = std::cos(c.direction), sb = std::sin(c.direction);
    // Beyond k h = 20 the bottom is invisible to the wave (e^{-40}): deep water.
    const double bottom = std::isfinite(depth_) && c.k * depth_ <= 20 ? std::exp(-2 * c.k * depth_) : 0.0;
    constants_.push_back({cb, sb, c.k * cb, c.k * sb, bottom});
  }
  std::vector<detail::ComponentTable::Entry> entries;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const Constants& k = constants_[i];
    entries.push_back({c.amplitude, c.omega, c.phase, c.k, k.cb, k.sb, k.bottom});
  }
  table_ = detail::ComponentTable(entries);
}

// Depth profiles at NED depth z below the mean level (z < 0 continues them above it), for wave number
// k over water of depth h, written with decaying exponentials so that deep water does not overflow:
//   ch = cosh(k (h - z)) / cosh(k h), sh = sinh(k (h - z)) / cosh(k h),
//   cs = cosh(k (h - z)) / sinh(k h), ss = sinh(k (h - z)) / sinh(k h),
// with e^{-k (2h - z)} = e^{-2kh} / e^{-kz}: one exponential per component and point.
LinearWaveField::Profile LinearWaveField::DepthProfile(const WaveComponent& c, const Constants& k, double z) const {
  const double a = std::exp(-c.k * z);
  const double b = k.bottom / a;
  const double c1 = 1 + k.bottom, c2 = 1 - k.bottom;
  return {(a + b) / c1, (a - b) / c1, (a + b) / c2, (a - b) / c2};
}

double LinearWaveField::Ramp(double t) const {
  if (ramp_time_ <= 0 || t >= ramp_time_) return 1.0;
  if (t <= 0) return 0.0;
  return 0.5 * (1 - std::cos(kPi * t / ramp_time_));
}

double LinearWaveField::SignificantHeight() const {
  double m0 = 0;
  for (const auto& c : components_) m0 += 0.5 * c.amplitude * c.amplitude;
  return 4 * std::sqrt(m0);
}

double LinearWaveField::MeanCubicFrequency() const {
  double a = 0, a_w3 = 0;
  for (const auto& c : components_) {
    a += c.amplitude;
    a_w3 += c.amplitude * c.omega * c.omega * c.omega;
  }
  return a > 0 ? std::cbrt(a_w3 / a) : 0.0;
}

double LinearWaveField::Elevation(double x, double y, double t) const {
  double zeta = 0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    zeta += c.amplitude * std::cos(c.omega * t - constants_[i].kx * x - constants_[i].ky * y + c.phase);
  }
  return Ramp(t) * zeta;
}

double LinearWaveField::DynamicHead(const Vec3& p, double t) const {
  double q = 0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const Constants& k = constants_[i];
    q += c.amplitude * std::cos(c.omega * t - k.kx * p.x() - k.ky * p.y() + c.phase) * DepthProfile(c, k, p.z()).ch;
  }
  return Ramp(t) * q;
}

Vec3 LinearWaveField::Velocity(const Vec3& p, double t) const {
  Vec3 v = Vec3::Zero();
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const Constants& k = constants_[i];
    const double cb = k.cb, sb = k.sb;
    const double theta = c.omega * t - k.kx * p.x() - k.ky * p.y() + c.phase;
    const Profile f = DepthProfile(c, k, p.z());
    const double horizontal = c.amplitude * c.omega * f.cs * std::cos(theta);
    v += Vec3(horizontal * cb, horizontal * sb, -c.amplitude * c.omega * f.ss * std::sin(theta));
  }
  return Ramp(t) * v;
}

namespace {
// The elevation and the head with their gradients about p from the sums (WaveSums or WaveGradients),
// times the ramp r; the rest left zero.
template <class Sums>
WaveExpansion FirstOrderExpansion(const Vec3& p, const Sums& s, double r) {
  WaveExpansion e;
  e.origin = p;
  e.elevation = r * s.z;
  e.elevation_gradient = r * Eigen::Vector2d(s.zx, s.zy);
  e.head = r * s.q;
  e.head_gradient = r * Vec3(s.qx, s.qy, s.qz);
  return e;
}
}  // namespace

WaveExpansion LinearWaveField::Expand(const Vec3& p, double t) const { return ExpandBand(p, t, ComponentBand{}); }

bool LinearWaveField::BandTable(const ComponentBand& band, detail::ComponentArrays* arrays,
                                std::size_t* band_begin) const {
  // The table in lanes: a band starts on a lane boundary and ends on one or with the components, and
  // the decayed components (the band's far end, k ascending) are dropped a lane at a time.
  const std::size_t lanes = detail::ComponentArrays::kLanes, n = components_.size();
  const std::size_t begin = std::min(band.begin, n);
  std::size_t end = std::min(band.end, n);
  if (begin >= end) return false;
  VESSELSIM_CHECK(begin % lanes == 0 && (end == n || end % lanes == 0) && begin <= end,
                  "a component band starts and ends on SIMD lane boundaries");
  if (band.depth > 0) {
    const double k_decayed = ComponentBand::kDecayExponent / band.depth;
    const auto first = components_.begin() + static_cast<std::ptrdiff_t>(begin);
    end = static_cast<std::size_t>(std::upper_bound(first, components_.begin() + static_cast<std::ptrdiff_t>(end),
                                                    k_decayed, [](double k, const WaveComponent& c) { return k < c.k; }) -
                                   components_.begin());
  }
  end = (end + lanes - 1) / lanes * lanes;  // at most the band's end, or the padding after the last
  *arrays = table_.View().Slice(begin, end);
  if (band_begin) *band_begin = begin;
  return true;
}

namespace {
// The second-order expansion about p from the sums, times r.
WaveExpansion SecondOrderExpansion(const Vec3& p, const detail::WaveSums& s, double r) {
  WaveExpansion e = FirstOrderExpansion(p, s, r);
  e.elevation_hessian << r * s.zxx, r * s.zxy, r * s.zxy, r * s.zyy;
  e.head_hessian << s.qxx, s.qxy, s.qxz, s.qxy, s.qyy, s.qyz, s.qxz, s.qyz, s.qzz;
  e.head_hessian *= r;
  e.velocity = r * Vec3(s.u, s.v, s.w);
  e.acceleration = r * Vec3(s.ut, s.vt, s.wt);
  return e;
}

// The space-time model from the expansions of the sums and of their rates (whose velocity is the
// acceleration's and whose acceleration the velocity's second rate) and the second rates of zeta and q.
WaveExpansionInTime InTime(double t0, const WaveExpansion& at, const WaveExpansion& rate, double ztt, double qtt) {
  WaveExpansionInTime e;
  e.at = at;
  e.t0 = t0;
  e.elevation_rate = rate.elevation;
  e.elevation_rate2 = ztt;
  e.elevation_gradient_rate = rate.elevation_gradient;
  e.elevation_hessian_rate = rate.elevation_hessian;
  e.head_rate = rate.head;
  e.head_rate2 = qtt;
  e.head_gradient_rate = rate.head_gradient;
  e.head_hessian_rate = rate.head_hessian;
  e.acceleration_rate = rate.acceleration;
  return e;
}
}  // namespace

WaveExpansion LinearWaveField::ExpandBand(const Vec3& p, double t, const ComponentBand& band) const {
  detail::ComponentArrays arrays{};
  if (!BandTable(band, &arrays)) {  // no components: a still field (every member zero)
    WaveExpansion none;
    none.origin = p;
    return none;
  }
  return SecondOrderExpansion(p, detail::SumComponents(arrays, p.x(), p.y(), p.z(), t), Ramp(t));
}

bool LinearWaveField::ExpandBandInTime(const Vec3& p, double t0, const ComponentBand& band,
                                       WaveExpansionInTime* e) const {
  detail::ComponentArrays arrays{};
  if (!BandTable(band, &arrays)) {  // a still field
    *e = WaveExpansionInTime{};
    e->at.origin = p;
    e->t0 = t0;
    return true;
  }
  const detail::WaveSumsInTime s = detail::SumComponentsInTime(arrays, p.x(), p.y(), p.z(), t0);
  *e = InTime(t0, SecondOrderExpansion(p, s.at, 1.0), SecondOrderExpansion(p, s.rate, 1.0), s.ztt, s.qtt);
  return true;
}

WaveExpansion LinearWaveField::ExpandToFirstOrder(const Vec3& p, double t) const {
  return FirstOrderExpansion(p, detail::SumGradients(table_.View(), p.x(), p.y(), p.z(), t), Ramp(t));
}

bool LinearWaveField::ExpandToFirstOrderInTime(const Vec3& p, double t0, WaveExpansionInTime* e) const {
  const detail::WaveGradientsInTime s = detail::SumGradientsInTime(table_.View(), p.x(), p.y(), p.z(), t0);
  *e = InTime(t0, FirstOrderExpansion(p, s.at, 1.0), FirstOrderExpansion(p, s.rate, 1.0), s.ztt, s.qtt);
  return true;
}

detail::LatticePhasors LinearWaveField::PhasorsAt(const LatticePoint& point, LatticeRows& rows) const {
  const detail::ComponentArrays arrays = table_.View();
  const LatticeRows::Key key{Id(), point.lattice, point.interval, arrays.size};
  const std::size_t lattice_axis[4] = {0, 1, 3, 2};  // the rows' x, y, t, z in LatticePoint::index
  const double* row[4];
  for (int axis = 0; axis < 4; ++axis) {
    const std::int64_t index = point.index[lattice_axis[axis]];
    row[axis] = rows.Row(key, axis, index, [&](double* re, double* im) {
      // From the index alone, as the rows are tagged (the same bits as p_N and t0 of a point built as
      // LatticePoint says).
      const double spacing = axis == 2 ? point.interval : point.lattice;
      detail::LatticeRow(arrays, axis, spacing * static_cast<double>(index), re, im);
    });
  }
  const std::size_t n = arrays.size;
  return {row[0], row[0] + n, row[1], row[1] + n, row[2], row[2] + n, row[3]};
}

bool LinearWaveField::ExpandBandInTimeOnLattice(const LatticePoint& point, const ComponentBand& band,
                                                LatticeRows& rows, WaveExpansionInTime* e) const {
  detail::ComponentArrays arrays{};
  std::size_t begin = 0;
  if (!BandTable(band, &arrays, &begin)) return ExpandBandInTime(point.p_N, point.t0, band, e);  // a still field
  const detail::WaveSumsInTime s = detail::SumComponentsInTimeOnLattice(arrays, PhasorsAt(point, rows).From(begin));
  *e = InTime(point.t0, SecondOrderExpansion(point.p_N, s.at, 1.0), SecondOrderExpansion(point.p_N, s.rate, 1.0),
              s.ztt, s.qtt);
  return true;
}

bool LinearWaveField::ExpandToFirstOrderInTimeOnLattice(const LatticePoint& point, LatticeRows& rows,
                                                        WaveExpansionInTime* e) const {
  const detail::WaveGradientsInTime s = detail::SumGradientsInTimeOnLattice(table_.View(), PhasorsAt(point, rows));
  *e = InTime(point.t0, FirstOrderExpansion(point.p_N, s.at, 1.0), FirstOrderExpansion(point.p_N, s.rate, 1.0),
              s.ztt, s.qtt);
  return true;
}

void LinearWaveField::Heads(const double* x, const double* y, const double* z, std::size_t n, double t, double* zeta,
                            double* q) const {
  detail::SumHeads(table_.View(), x, y, z, n, t, zeta, q);
  const double r = Ramp(t);
  for (std::size_t j = 0; j < n; ++j) {
    zeta[j] *= r;
    q[j] *= r;
  }
}

double LinearWaveField::MaxElevationNear(double x, double y, double t, double radius, double half_interval) const {
  // The ramp is within [0, 1]: it scales a positive bound down and a negative one up to at most 0.
  return std::clamp(detail::ElevationBound(table_.View(), x, y, t, radius, half_interval), 0.0, max_elevation_);
}

}  // namespace vesselsim::hydro
