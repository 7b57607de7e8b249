#include "vesselsim/board/servo_pulse_decoder.hpp"

namespace vesselsim::board {

void ServoPulseDecoder::Edge(bool high, std::uint64_t cycle) {
  if (high == high_) return;  // not an edge
  high_ = high;
  if (high) {
    if (rise_) previous_rise_ = rise_;
    rise_ = cycle;
    if (previous_rise_) period_us_ = static_cast<double>(cycle - *previous_rise_) * 1e6 / f_cpu_;
    return;
  }
  if (!rise_) return;
  const double width = static_cast<double>(cycle - *rise_) * 1e6 / f_cpu_;
  if (width < 400 || width > 2600) return;
  width_us_ = width;
  last_pulse_ = cycle;
  ++pulses_;
}

}  // namespace vesselsim::board
