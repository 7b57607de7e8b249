#include "vesselsim/board/hmc5883l.hpp"

#include <gtest/gtest.h>

namespace vesselsim::board {
namespace {

// A register read as the sketch's Wire code does it: write the pointer, then read n bytes.
std::vector<std::uint8_t> ReadFrom(Hmc5883l& c, std::uint8_t reg, int n) {
  c.BeginWrite();
  c.Write(reg);
  std::vector<std::uint8_t> out;
  for (int i = 0; i < n; ++i) out.push_back(c.Read());
  return out;
}

TEST(Hmc5883l, IdentificationAndPowerOnRegistersAsTheDatasheet) {
  Hmc5883l c;
  EXPECT_EQ(ReadFrom(c, 0x0A, 3), (std::vector<std::uint8_t>{'H', '4', '3'}));
  EXPECT_EQ(ReadFrom(c, 0x00, 3), (std::vector<std::uint8_t>{0x10, 0x20, 0x01}));  // CRA, CRB, single mode
  EXPECT_DOUBLE_EQ(c.gain_lsb_per_gauss(), 1090);
}

TEST(Hmc5883l, DataInOrderXZYBigEndianAtTheConfiguredGain) {
  Hmc5883l c;
  c.BeginWrite();
  c.Write(0x01);
  c.Write(0x40);  // CRB gain 2: 820 LSB/gauss
  c.Write(0x00);  // the pointer moved on to the mode register: continuous
  EXPECT_TRUE(c.continuous());
  c.Measure(0.5, -0.25, 0.1);
  const auto d = ReadFrom(c, 0x03, 6);
  const auto word = [&](int i) { return static_cast<std::int16_t>((d[2 * i] << 8) | d[2 * i + 1]); };
  EXPECT_EQ(word(0), 410);   // X = 0.5 * 820
  EXPECT_EQ(word(1), 82);    // Z
  EXPECT_EQ(word(2), -205);  // Y
}

TEST(Hmc5883l, PointerRollsFromTheLastDataRegisterBackToX) {
  Hmc5883l c;
  c.Measure(0.1, 0.2, 0.3);
  const auto d = ReadFrom(c, 0x03, 8);
  EXPECT_EQ(d[6], d[0]);  // after 0x08 comes 0x03 again
  EXPECT_EQ(d[7], d[1]);
}

TEST(Hmc5883l, OverflowReadsMinus4096) {
  EXPECT_EQ(Hmc5883lCounts(2.0, 1090), -4096);   // 2180 counts > 2047
  EXPECT_EQ(Hmc5883lCounts(-1.8, 1090), -1962);
}

TEST(Hmc5883l, DataLockedUntilAllSixAreRead) {
  Hmc5883l c;
  c.BeginWrite();
  c.Write(0x02);
  c.Write(0x00);
  c.Measure(0.1, 0, 0);
  ReadFrom(c, 0x03, 2);   // X only: locked
  EXPECT_EQ(c.reg(0x09) & 0x02, 0x02);
  c.Measure(0.2, 0, 0);   // waits
  EXPECT_EQ(c.reg(0x03) << 8 | c.reg(0x04), 109);
  c.Read(), c.Read(), c.Read(), c.Read();  // Z, Y: all six read, the waiting one is placed
  EXPECT_EQ(c.reg(0x03) << 8 | c.reg(0x04), 218);
}

}  // namespace
}  // namespace vesselsim::board
