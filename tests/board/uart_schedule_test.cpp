#include "vesselsim/board/uart_schedule.hpp"

#include <gtest/gtest.h>

namespace vesselsim::board {
namespace {

TEST(UartSchedule, TenBitTimesAByteAt9600Baud) {
  UartSchedule u(9600, 16e6);
  EXPECT_NEAR(u.cycles_per_byte(), 16e6 * 10 / 9600, 1e-9);  // 1.0417 ms
  u.Queue("$G", 1000);
  ASSERT_TRUE(u.next_due());
  EXPECT_EQ(*u.next_due(), 1000u + 16667u);
  EXPECT_FALSE(u.Take(1000 + 16666));  // its stop bit has not ended
  EXPECT_EQ(*u.Take(1000 + 16667), '$');
  EXPECT_EQ(*u.next_due(), 1000u + 33333u);
}

TEST(UartSchedule, AMessageWaitsForTheLineAndAFixOfNmeaTakesItsAirtime) {
  UartSchedule u(9600, 16e6);
  const std::string sentence(72, 'x');  // a $GPRMC is about 70 characters
  u.Queue(sentence, 0);
  u.Queue("y", 10);                     // queued during the first: starts after its last stop bit
  std::uint64_t last = 0;
  while (u.next_due()) last = *u.next_due(), u.Take(last);
  EXPECT_NEAR(static_cast<double>(last) / 16e6, 73 * 10 / 9600.0, 1e-6);  // 76 ms for 73 bytes
}

}  // namespace
}  // namespace vesselsim::board
