#pragma once
// Servo pulse widths from a pin's edges, as an ESC reads them: a rising edge starts a pulse, the
// falling edge ends it; the width in microseconds is (fall - rise) / f_cpu. Pulses outside a
// plausible servo range (400-2600 us) are not pulses (a pin toggled by other code) and are ignored.
#include <cstdint>
#include <optional>

namespace vesselsim::board {

// Copyable value.
class ServoPulseDecoder {
 public:
  explicit ServoPulseDecoder(double f_cpu_hz) : f_cpu_(f_cpu_hz) {}

  void Edge(bool high, std::uint64_t cycle);

  std::optional<double> width_us() const { return width_us_; }   // the last good pulse
  std::optional<std::uint64_t> last_pulse_cycle() const { return last_pulse_; }  // when it ended
  std::optional<double> period_us() const { return period_us_; }  // between the last two rising edges
  long pulses() const { return pulses_; }

 private:
  double f_cpu_;
  bool high_ = false;
  std::optional<std::uint64_t> rise_, previous_rise_, last_pulse_;
  std::optional<double> width_us_, period_us_;
  long pulses_ = 0;
};

}  // namespace vesselsim::board
