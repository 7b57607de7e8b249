#include "vesselsim/board/uart_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace vesselsim::board {

UartSchedule::UartSchedule(double baud, double f_cpu_hz, int bits_per_byte)
    : cycles_per_byte_(bits_per_byte * f_cpu_hz / baud) {}

void UartSchedule::Queue(const std::string& bytes, std::uint64_t now) {
  double t = std::max(line_free_, static_cast<double>(now));
  for (char c : bytes) {
    t += cycles_per_byte_;
    bytes_.emplace_back(static_cast<std::uint64_t>(std::llround(t)), static_cast<std::uint8_t>(c));
  }
  line_free_ = t;
}

std::optional<std::uint64_t> UartSchedule::next_due() const {
  if (bytes_.empty()) return std::nullopt;
  return bytes_.front().first;
}

std::optional<std::uint8_t> UartSchedule::Take(std::uint64_t cycle) {
  if (bytes_.empty() || bytes_.front().first > cycle) return std::nullopt;
  const std::uint8_t b = bytes_.front().second;
  bytes_.pop_front();
  return b;
}

}  // namespace vesselsim::board
