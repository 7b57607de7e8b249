#pragma once
// The water surface that every force and every picture is computed from. One interface, so that the
// physics and the renderer can never disagree about where the water is (REFERENCES.md, Waves).
//
// Conventions: NED world axes; zeta is the surface elevation above the mean level (positive up), so a
// point at NED depth z is under water when z + zeta > 0. The pressure head is p / (rho g): z for calm
// water, z plus the dynamic head q of the incident waves otherwise.
#include <Eigen/Core>
#include <cstddef>

#include "vesselsim/hydro/geometry.hpp"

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
  WaveField() = default;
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
  // zeta at (x_j, y_j) and q at (x_j, y_j, z_j) for n NED points at once: by default point by point
  // through Elevation and DynamicHead; a field of many components does it faster.
  virtual void Heads(const double* x, const double* y, const double* z, std::size_t n, double t, double* zeta,
                     double* q) const;
  // An upper bound of |zeta| over all x, y, t: lets the pressure integration skip hull parts that
  // cannot be reached by the water.
  virtual double MaxElevation() const = 0;
  // True only for the plane zeta = 0: then the pressure is rho g z, linear in position, and whole
  // submerged parts of the hull integrate in closed form without any wave model.
  virtual bool IsCalm() const { return false; }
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
