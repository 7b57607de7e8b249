#pragma once
// The water surface that every force and every picture is computed from. One interface, so that the
// physics and the renderer can never disagree about where the water is (REFERENCES.md, Waves).
//
// Conventions: NED world axes; zeta is the surface elevation above the mean level (positive up), so a
// point at NED depth z is under water when z + zeta > 0. The pressure head is p / (rho g): z for calm
// water, z plus the dynamic head q of the incident waves otherwise.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "vesselsim/hydro/geometry.hpp"
#include "vesselsim/hydro/lattice_rows.hpp"

namespace vesselsim::hydro {

// A second-order Taylor model of the incident wave field about one point (world axes): what the hull
// pressure integration evaluates instead of the full sum of wave components at every vertex.
struct WaveExpansion {
  Vec3 origin = Vec3::Zero();                       // [m] NED
  double elevation = 0;                             // zeta [m]
  Eigen::Vector2d elevation_gradient = Eigen::Vector2d::Zero();   // d zeta / d(x, y)
  Eigen::Matrix2d elevation_hessian = Eigen::Matrix2d::Zero();    // [1/m]
  double head = 0;                                  // dynamic pressure head q [m]
  Vec3 head_gradient = Vec3::Zero();                // dq / d(x, y, z)
  Mat3 head_hessian = Mat3::Zero();                 // [1/m]
  Vec3 velocity = Vec3::Zero();                     // [m/s] orbital velocity at the origin, NED
  Vec3 acceleration = Vec3::Zero();                 // [m/s^2] its local time derivative

  // Evaluated at p_N: elevation and its horizontal gradient; dynamic head and its gradient.
  double ElevationAt(const Vec3& p_N, Eigen::Vector2d* gradient = nullptr) const;
  double HeadAt(const Vec3& p_N, Vec3* gradient = nullptr) const;
};

// A field's elevation and dynamic head with their gradients at one point.
struct WaveValues {
  double elevation = 0;                                          // zeta [m]
  Eigen::Vector2d elevation_gradient = Eigen::Vector2d::Zero();  // d zeta / d(x, y)
  double head = 0;                                               // q [m]
  Vec3 head_gradient = Vec3::Zero();                             // dq / d(x, y, z)
};

// The second-order model of a field before its ramp about a point and a time t0, in space and time:
// the WaveExpansion at t0 and the time rates of its elevation, head, gradients, Hessians and velocity,
// with the second rates of the elevation and the head. What the hull pressure computes once and
// reuses over the steps of an interval (hull_pressure.hpp). Of the third-order terms of a component
// of wave number k and frequency w at distance R and time dt it has the (k R)^2 w dt ones (the
// Hessians' rates), so it is off by (k R)^3 / 6 + k R (w dt)^2 / 2 + (w dt)^3 / 6 of its amplitude.
struct WaveExpansionInTime {
  WaveExpansion at;  // at t0, before the ramp
  double t0 = 0;     // [s]
  double elevation_rate = 0, elevation_rate2 = 0;  // d zeta / dt [m/s], d^2 zeta / dt^2 [m/s^2]
  Eigen::Vector2d elevation_gradient_rate = Eigen::Vector2d::Zero();  // [1/s]
  Eigen::Matrix2d elevation_hessian_rate = Eigen::Matrix2d::Zero();   // [1/(m s)]
  double head_rate = 0, head_rate2 = 0;            // dq / dt [m/s], d^2 q / dt^2 [m/s^2]
  Vec3 head_gradient_rate = Vec3::Zero();          // [1/s]
  Mat3 head_hessian_rate = Mat3::Zero();           // [1/(m s)]
  Vec3 acceleration_rate = Vec3::Zero();           // d^2 u / dt^2 [m/s^3]

  // The expansion about the same point at time t, times the field's ramp r there.
  WaveExpansion At(double t, double r) const;
  // Its first-order part at point p_N and time t, times the ramp r: all there is of a first-order
  // expansion (ExpandToFirstOrderInTime's Hessians are zero), without building the whole expansion
  // at t (the per-cluster mode takes one a cluster, every step).
  WaveValues FirstOrderAt(double t, double r, const Vec3& p_N) const;
};

// Which of a field's components an expansion sums: those with index in [begin, end) in order of
// increasing wave number, and of them only the ones not yet decayed to 1 % of their amplitude
// (e^{-k depth} >= 0.01) at `depth` [m] below the mean level, the shallowest depth the expansion serves
// (hull_pressure.hpp's levels of detail; in finite depth cosh decays up to twice slower, so up to 2 %).
// The default is every component.
struct ComponentBand {
  static constexpr double kDecayExponent = 4.605170185988091;  // ln 100
  std::size_t begin = 0, end = static_cast<std::size_t>(-1);
  double depth = -1e300;
};

// Implementations are immutable after construction and safe to share. Not copyable through the
// interface; concrete fields are values.
class WaveField {
 public:
  WaveField();
  WaveField(const WaveField&) = delete;
  WaveField& operator=(const WaveField&) = delete;
  virtual ~WaveField() = default;

  // zeta(x, y, t) [m].
  virtual double Elevation(double x, double y, double t) const = 0;
  // Dynamic pressure head q at NED point p and time t [m]: the total pressure is rho g (z + q).
  virtual double DynamicHead(const Vec3& p_N, double t) const = 0;
  // Orbital velocity of the water at p [m/s], NED.
  virtual Vec3 Velocity(const Vec3& p_N, double t) const = 0;
  // The Taylor model about p.
  virtual WaveExpansion Expand(const Vec3& p_N, double t) const = 0;
  // The same, of a band of the components alone; by default (a field without components) of all.
  virtual WaveExpansion ExpandBand(const Vec3& p_N, double t, const ComponentBand&) const { return Expand(p_N, t); }
  // The elevation and the head with their gradients alone, the Hessians, velocity and acceleration
  // left zero: the first-order model the per-cluster fallback linearises (hull_pressure.hpp), cheaper
  // than Expand for a field of many components; by default Expand's.
  virtual WaveExpansion ExpandToFirstOrder(const Vec3& p_N, double t) const { return Expand(p_N, t); }
  // The space-time model of a band about (p, t0) before the ramp, into `e`; false (and `e` untouched)
  // for a field that has no time rates, whose expansions cannot be reused over time.
  virtual bool ExpandBandInTime(const Vec3& /*p_N*/, double /*t0*/, const ComponentBand&,
                                WaveExpansionInTime* /*e*/) const {
    return false;
  }
  // The first-order model in space (ExpandToFirstOrder's) with its time rates, the Hessians and their
  // rates left zero; false (and `e` untouched) for a field that has no time rates.
  virtual bool ExpandToFirstOrderInTime(const Vec3& /*p_N*/, double /*t0*/, WaveExpansionInTime* /*e*/) const {
    return false;
  }
  // ExpandBandInTime and ExpandToFirstOrderInTime at a lattice point, from rows its lattice's points
  // share (memoised in `rows`): the same expansions to round-off, functions of the point alone. By
  // default ExpandBandInTime and ExpandToFirstOrderInTime.
  virtual bool ExpandBandInTimeOnLattice(const LatticePoint& point, const ComponentBand& band, LatticeRows& /*rows*/,
                                         WaveExpansionInTime* e) const {
    return ExpandBandInTime(point.p_N, point.t0, band, e);
  }
  virtual bool ExpandToFirstOrderInTimeOnLattice(const LatticePoint& point, LatticeRows& /*rows*/,
                                                 WaveExpansionInTime* e) const {
    return ExpandToFirstOrderInTime(point.p_N, point.t0, e);
  }
  // The factor the field is ramped in by at t: what WaveExpansionInTime::At takes.
  virtual double Ramp(double /*t*/) const { return 1.0; }
  // Distinct for every field a process creates: a cache of a field's expansions is keyed on it.
  std::uint64_t Id() const { return id_; }
  // zeta at (x_j, y_j) and q at (x_j, y_j, z_j) for n NED points at once: by default point by point
  // through Elevation and DynamicHead; a field of many components does it faster.
  virtual void Heads(const double* x, const double* y, const double* z, std::size_t n, double t, double* zeta,
                     double* q) const;
  // An upper bound of |zeta| over all x, y, t: lets the pressure integration skip hull parts that
  // cannot be reached by the water.
  virtual double MaxElevation() const = 0;
  // An upper bound of zeta anywhere within horizontal distance `radius` [m] of NED (x, y) at any time
  // within `half_interval` [s] of t, at most MaxElevation() and at least 0: lets the pressure
  // integration skip the hull parts above the crests near them, not only above the highest crest
  // anywhere (a sea of many components reaches nowhere near the sum of their amplitudes). By default
  // MaxElevation().
  virtual double MaxElevationNear(double /*x*/, double /*y*/, double /*t*/, double /*radius*/,
                                  double /*half_interval*/) const {
    return MaxElevation();
  }
  // True only for the plane zeta = 0: then the pressure is rho g z, linear in position, and whole
  // submerged parts of the hull integrate in closed form without any wave model.
  virtual bool IsCalm() const { return false; }

 private:
  std::uint64_t id_;
};

class CalmWater final : public WaveField {
 public:
  double Elevation(double, double, double) const override { return 0.0; }
  double DynamicHead(const Vec3&, double) const override { return 0.0; }
  Vec3 Velocity(const Vec3&, double) const override { return Vec3::Zero(); }
  WaveExpansion Expand(const Vec3& p_N, double) const override {
    WaveExpansion e;
    e.origin = p_N;
    return e;
  }
  double MaxElevation() const override { return 0.0; }
  bool IsCalm() const override { return true; }
};

}  // namespace vesselsim::hydro
