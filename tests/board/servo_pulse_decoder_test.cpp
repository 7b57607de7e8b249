#include "vesselsim/board/servo_pulse_decoder.hpp"

#include <gtest/gtest.h>

namespace vesselsim::board {
namespace {

TEST(ServoPulseDecoder, WidthAndPeriodFromEdgesAt16MHz) {
  ServoPulseDecoder d(16e6);
  // Two 50 Hz frames (320000 cycles) with 1500 us (24000 cycles) and 1100 us pulses.
  d.Edge(true, 1000);
  d.Edge(false, 1000 + 24000);
  ASSERT_TRUE(d.width_us());
  EXPECT_DOUBLE_EQ(*d.width_us(), 1500);
  d.Edge(true, 321000);
  d.Edge(false, 321000 + 17600);
  EXPECT_DOUBLE_EQ(*d.width_us(), 1100);
  EXPECT_DOUBLE_EQ(*d.period_us(), 20000);
  EXPECT_EQ(d.pulses(), 2);
  EXPECT_EQ(*d.last_pulse_cycle(), 338600u);
}

TEST(ServoPulseDecoder, RepeatedLevelsAndImplausibleWidthsAreNotPulses) {
  ServoPulseDecoder d(16e6);
  d.Edge(false, 10);          // falling without a rise
  d.Edge(true, 100);
  d.Edge(true, 5000);         // same level again: not an edge
  d.Edge(false, 100 + 1600);  // 100 us: a toggled pin, not a servo pulse
  EXPECT_FALSE(d.width_us());
  EXPECT_EQ(d.pulses(), 0);
}

}  // namespace
}  // namespace vesselsim::board
