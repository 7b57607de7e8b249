#include "vesselsim/board/hmc5883l.hpp"

#include <cmath>

namespace vesselsim::board {

namespace {
constexpr std::uint8_t kDataFirst = 0x03, kDataLast = 0x08, kStatus = 0x09;
constexpr std::uint8_t kAllData = 0x3F;  // six bits, one per data register
}  // namespace

std::int16_t Hmc5883lCounts(double gauss, double lsb_per_gauss) {
  const double counts = std::round(gauss * lsb_per_gauss);
  if (counts < -2048 || counts > 2047) return -4096;
  return static_cast<std::int16_t>(counts);
}

double Hmc5883l::gain_lsb_per_gauss() const {
  static constexpr std::array<double, 8> kGain{1370, 1090, 820, 660, 440, 390, 330, 230};
  return kGain[regs_[1] >> 5];
}

void Hmc5883l::Place(const std::array<std::int16_t, 3>& xzy) {
  for (std::size_t i = 0; i < 3; ++i) {
    const auto v = static_cast<std::uint16_t>(xzy[i]);
    regs_[kDataFirst + 2 * i] = static_cast<std::uint8_t>(v >> 8);
    regs_[kDataFirst + 2 * i + 1] = static_cast<std::uint8_t>(v & 0xFF);
  }
  regs_[kStatus] = 0x01;  // RDY
  data_read_mask_ = 0;
  pending_ = false;
}

void Hmc5883l::Measure(double x, double y, double z) {
  if ((regs_[2] & 0x03) >= 2) return;  // idle: no measurements
  const double g = gain_lsb_per_gauss();
  const std::array<std::int16_t, 3> xzy{Hmc5883lCounts(x, g), Hmc5883lCounts(z, g), Hmc5883lCounts(y, g)};
  if (data_read_mask_ != 0 && data_read_mask_ != kAllData) {  // locked mid-read
    pending_ = true;
    pending_xzy_ = xzy;
    regs_[kStatus] = 0x02 | (regs_[kStatus] & 0x01);
    return;
  }
  Place(xzy);
  if ((regs_[2] & 0x03) == 1) regs_[2] = (regs_[2] & ~0x03) | 0x03;  // single measurement: then idle
}

void Hmc5883l::Advance() {
  if (pointer_ == kDataLast) pointer_ = kDataFirst;
  else if (pointer_ >= 12) pointer_ = 0;
  else ++pointer_;
}

void Hmc5883l::Write(std::uint8_t byte) {
  if (first_write_byte_) {
    pointer_ = byte;
    first_write_byte_ = false;
    return;
  }
  if (pointer_ <= 2) {
    regs_[pointer_] = byte;
    if (pointer_ == 0 || pointer_ == 2) {  // configuration or mode changed: the lock clears
      data_read_mask_ = 0;
      if (pending_) Place(pending_xzy_);
    }
  }
  Advance();
}

std::uint8_t Hmc5883l::Read() {
  const std::uint8_t value = pointer_ < regs_.size() ? regs_[pointer_] : 0;
  if (pointer_ >= kDataFirst && pointer_ <= kDataLast) {
    data_read_mask_ |= static_cast<std::uint8_t>(1u << (pointer_ - kDataFirst));
    if (data_read_mask_ == kAllData) {
      regs_[kStatus] &= static_cast<std::uint8_t>(~0x01);  // RDY clears once the data are read
      if (pending_) Place(pending_xzy_);
      else data_read_mask_ = kAllData;
    } else {
      regs_[kStatus] |= 0x02;  // LOCK
    }
  }
  Advance();
  return value;
}

}  // namespace vesselsim::board
