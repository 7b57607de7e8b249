#pragma once
// The water surface that every force and every picture is computed from. One interface, so that the
// physics and the renderer can never disagree about where the water is (REFERENCES.md, Waves).

namespace vesselsim::hydro {

// Free-surface elevation zeta(x, y, t): height of the surface above the mean level [m, positive up],
// at NED horizontal position (x north, y east) [m] and time t [s]. A point at NED depth z is under
// water when z + zeta > 0. Implementations are immutable after construction and safe to share.
// Not copyable through the interface; concrete fields are small values.
class WaveField {
 public:
  WaveField() = default;
  WaveField(const WaveField&) = delete;
  WaveField& operator=(const WaveField&) = delete;
  virtual ~WaveField() = default;

  virtual double Elevation(double x, double y, double t) const = 0;
  // An upper bound of |zeta| over all x, y, t: lets the pressure integration skip hull parts that
  // cannot be reached by the water.
  virtual double MaxElevation() const = 0;
  // True only for the plane zeta = 0: then the hydrostatic pressure is linear in position and whole
  // submerged parts of the hull integrate in closed form.
  virtual bool IsCalm() const { return false; }
};

class CalmWater final : public WaveField {
 public:
  double Elevation(double, double, double) const override { return 0.0; }
  double MaxElevation() const override { return 0.0; }
  bool IsCalm() const override { return true; }
};

}  // namespace vesselsim::hydro
