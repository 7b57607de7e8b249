#pragma once
// Bytes on a serial line at the sender's baud rate: 8N1 is 10 bit times a byte (start, 8 data, stop),
// 1.0417 ms at 9600 baud. A message queued at cycle c starts when the line is free and its bytes
// complete at successive byte times; a byte is handed to the receiver when its stop bit ends.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace vesselsim::board {

// Copyable value.
class UartSchedule {
 public:
  UartSchedule(double baud, double f_cpu_hz, int bits_per_byte = 10);

  void Queue(const std::string& bytes, std::uint64_t now_cycle);
  // The cycle at which the next byte is complete, if any is queued.
  std::optional<std::uint64_t> next_due() const;
  // Takes the next byte if it is complete at `cycle`.
  std::optional<std::uint8_t> Take(std::uint64_t cycle);

  double cycles_per_byte() const { return cycles_per_byte_; }
  std::size_t queued() const { return bytes_.size(); }

 private:
  double cycles_per_byte_;
  double line_free_ = 0;  // [cycles] when the last queued byte's stop bit ends
  std::deque<std::pair<std::uint64_t, std::uint8_t>> bytes_;  // completion cycle, byte
};

}  // namespace vesselsim::board
