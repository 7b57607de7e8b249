#include "vesselsim/hydro/linear_waves.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>

namespace vesselsim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// Uniform in [0, 1) from the top 53 bits: the same numbers on every platform, unlike
// std::uniform_real_distribution.
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Depth profiles at NED depth z below the mean level (z < 0 continues them above it), for wave number
// k over water of depth h, written with decaying exponentials so that deep water does not overflow:
//   ch = cosh(k (h - z)) / cosh(k h), sh = sinh(k (h - z)) / cosh(k h),
//   cs = cosh(k (h - z)) / sinh(k h), ss = sinh(k (h - z)) / sinh(k h).
struct Profile {
  double ch, sh, cs, ss;
};
Profile DepthProfile(double k, double h, double z) {
  const double a = std::exp(-k * z);
  const double b = std::isfinite(h) ? std::exp(-k * (2 * h - z)) : 0.0;
  const double c = std::isfinite(h) ? std::exp(-2 * k * h) : 0.0;
  return {(a + b) / (1 + c), (a - b) / (1 + c), (a + b) / (1 - c), (a - b) / (1 - c)};
}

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
  for (const auto& c : components_) max_elevation_ += std::abs(c.amplitude);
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

double LinearWaveField::Depth(double k) const { return k * depth_ > 20 ? INFINITY : depth_; }

double LinearWaveField::Elevation(double x, double y, double t) const {
  double zeta = 0;
  for (const auto& c : components_) {
    zeta += c.amplitude * std::cos(c.omega * t - c.k * (x * std::cos(c.direction) + y * std::sin(c.direction)) + c.phase);
  }
  return Ramp(t) * zeta;
}

double LinearWaveField::DynamicHead(const Vec3& p, double t) const {
  double q = 0;
  for (const auto& c : components_) {
    const double theta = c.omega * t - c.k * (p.x() * std::cos(c.direction) + p.y() * std::sin(c.direction)) + c.phase;
    q += c.amplitude * std::cos(theta) * DepthProfile(c.k, Depth(c.k), p.z()).ch;
  }
  return Ramp(t) * q;
}

Vec3 LinearWaveField::Velocity(const Vec3& p, double t) const {
  Vec3 v = Vec3::Zero();
  for (const auto& c : components_) {
    const double cb = std::cos(c.direction), sb = std::sin(c.direction);
    const double theta = c.omega * t - c.k * (p.x() * cb + p.y() * sb) + c.phase;
    const Profile f = DepthProfile(c.k, Depth(c.k), p.z());
    const double horizontal = c.amplitude * c.omega * f.cs * std::cos(theta);
    v += Vec3(horizontal * cb, horizontal * sb, -c.amplitude * c.omega * f.ss * std::sin(theta));
  }
  return Ramp(t) * v;
}

WaveExpansion LinearWaveField::Expand(const Vec3& p, double t) const {
  WaveExpansion e;
  e.origin = p;
  for (const auto& c : components_) {
    const double cb = std::cos(c.direction), sb = std::sin(c.direction);
    const double theta = c.omega * t - c.k * (p.x() * cb + p.y() * sb) + c.phase;
    const double co = std::cos(theta), si = std::sin(theta);
    const Profile f = DepthProfile(c.k, Depth(c.k), p.z());
    const double a = c.amplitude, k = c.k;
    const Eigen::Vector2d dir(cb, sb);
    // zeta = a cos(theta): d/dx_h = a k dir sin(theta), d2/dx_h2 = -a k^2 dir dir^T cos(theta).
    e.elevation += a * co;
    e.elevation_gradient += a * k * si * dir;
    e.elevation_hessian -= a * k * k * co * dir * dir.transpose();
    // q = a cos(theta) ch(z), d ch/dz = -k sh, d sh/dz = -k ch.
    const Vec3 dir3(cb, sb, 0);
    e.head += a * co * f.ch;
    e.head_gradient += a * k * (si * f.ch * dir3 - co * f.sh * Vec3::UnitZ());
    Mat3 h = -co * f.ch * dir3 * dir3.transpose();
    const Vec3 xz = -si * f.sh * dir3;
    h.col(2) += xz;
    h.row(2) += xz.transpose();
    h(2, 2) += co * f.ch;
    e.head_hessian += a * k * k * h;
    const double horizontal = a * c.omega * f.cs * co;
    e.velocity += Vec3(horizontal * cb, horizontal * sb, -a * c.omega * f.ss * si);
  }
  const double r = Ramp(t);
  e.elevation *= r;
  e.elevation_gradient *= r;
  e.elevation_hessian *= r;
  e.head *= r;
  e.head_gradient *= r;
  e.head_hessian *= r;
  e.velocity *= r;
  return e;
}

}  // namespace vesselsim::hydro
