#pragma once
// The Honeywell HMC5883L 3-axis magnetometer as an I2C slave (datasheet rev. E, 2013, "Registers"):
// 7-bit address 0x1E (0x3C write, 0x3D read). Registers: 0x00 configuration A, 0x01 configuration B
// (gain, bits 7-5: 1370, 1090 (default), 820, 660, 440, 390, 330, 230 LSB/gauss), 0x02 mode
// (0 continuous, 1 single, 2/3 idle; 0x01 at power on), 0x03-0x08 data X, Z, Y, each MSB first,
// two's complement in -2048..2047, -4096 on overflow, 0x09 status (bit 1 LOCK, bit 0 RDY), 0x0A-0x0C
// identification 'H' '4' '3'. A write's first byte sets the register pointer; after each access the
// pointer moves on: from 0x08 (reaching 0x09) back to 0x03, from 0x0C or above to 0x00, else + 1.
// While some but not all six data registers are read the data are locked: a new measurement waits
// until all six have been read.
#include <array>
#include <cstdint>

namespace vesselsim::board {

// Copyable value.
class Hmc5883l {
 public:
  static constexpr std::uint8_t kAddress = 0x1E;

  // A new measurement: the field in the chip's axes [gauss]. Placed in the data registers unless
  // they are locked (then kept until the read completes).
  void Measure(double x_gauss, double y_gauss, double z_gauss);

  // The I2C transaction, byte by byte, after the master addressed this part.
  void BeginWrite() { first_write_byte_ = true; }
  void Write(std::uint8_t byte);
  std::uint8_t Read();

  std::uint8_t reg(std::uint8_t address) const { return address < regs_.size() ? regs_[address] : 0; }
  double gain_lsb_per_gauss() const;
  bool continuous() const { return (regs_[2] & 0x03) == 0; }

 private:
  void Advance();
  void Place(const std::array<std::int16_t, 3>& xzy);

  std::array<std::uint8_t, 13> regs_{0x10, 0x20, 0x01, 0, 0, 0, 0, 0, 0, 0, 'H', '4', '3'};
  std::uint8_t pointer_ = 0;
  bool first_write_byte_ = false;
  std::uint8_t data_read_mask_ = 0;           // which of 0x03..0x08 were read since the last update
  bool pending_ = false;                      // a measurement waits for the lock to clear
  std::array<std::int16_t, 3> pending_xzy_{};
};

// Counts of the field [gauss] at a gain: rounded, -4096 outside -2048..2047.
std::int16_t Hmc5883lCounts(double gauss, double lsb_per_gauss);

}  // namespace vesselsim::board
