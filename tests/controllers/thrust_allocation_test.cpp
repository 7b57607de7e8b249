// Thrust allocation for the paper's four-thruster layout: exact inside the limits, predictable beyond.
#include <gtest/gtest.h>

#include <cmath>

#include "vesselsim/controllers/thrust_allocation.hpp"

namespace vesselsim::controllers {
namespace {

// Four thrusters at (+-0.45, +-0.40) m, toed out by 15 deg so that they also give sway force, each
// 20 N forward and 14 N reverse (the paper's SWATH, assets/vessels/paper_swath.yaml).
ThrustAllocator PaperLayout() {
  const double a = 15 * 3.141592653589793 / 180;
  return ThrustAllocator({{"port_fore", 0.45, -0.40, -a, 20, 14}, {"starboard_fore", 0.45, 0.40, a, 20, 14},
                          {"port_aft", -0.45, -0.40, a, 20, 14}, {"starboard_aft", -0.45, 0.40, -a, 20, 14}});
}

TEST(ThrustAllocation, ReproducesTheRequestWithinTheLimits) {
  const ThrustAllocator alloc = PaperLayout();
  const Allocation a = alloc.Allocate(30.0, 2.0, 4.0);
  EXPECT_FALSE(a.saturated);
  EXPECT_NEAR(a.achieved[0], 30.0, 1e-9);
  EXPECT_NEAR(a.achieved[1], 2.0, 1e-9);
  EXPECT_NEAR(a.achieved[2], 4.0, 1e-9);
  // The paper's eqs. by hand for the port/starboard pair: X = T_P cos a_P + T_S cos a_S.
  double x = 0;
  for (std::size_t i = 0; i < 4; ++i) x += a.thrust[i] * std::cos(alloc.thrusters()[i].azimuth);
  EXPECT_NEAR(x, 30.0, 1e-9);
}

TEST(ThrustAllocation, PureYawMomentIsDifferentialThrust) {
  const ThrustAllocator alloc = PaperLayout();
  const Allocation a = alloc.Allocate(0.0, 0.0, 5.0);
  // Positive N (turn to starboard): port thrusters push ahead, starboard ones astern.
  EXPECT_GT(a.thrust[0] * std::cos(alloc.thrusters()[0].azimuth), 0);
  EXPECT_LT(a.thrust[1] * std::cos(alloc.thrusters()[1].azimuth), 0);
  EXPECT_NEAR(a.achieved[0], 0.0, 1e-9);
  EXPECT_NEAR(a.achieved[2], 5.0, 1e-9);
}

TEST(ThrustAllocation, BeyondTheLimitsYawIsKeptAndSurgeGivesWay) {
  const ThrustAllocator alloc = PaperLayout();
  const double n = 0.5 * alloc.MaxYawMoment();
  const Allocation a = alloc.Allocate(1000.0, 0.0, n);  // far more surge than four thrusters give
  EXPECT_TRUE(a.saturated);
  EXPECT_NEAR(a.achieved[2], n, 1e-9);                  // yaw moment in full
  EXPECT_GT(a.achieved[0], 0.0);                        // surge reduced, same sign
  EXPECT_LT(a.achieved[0], alloc.MaxSurgeForce());
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LE(a.thrust[i], 20 + 1e-9);
    EXPECT_GE(a.thrust[i], -14 - 1e-9);
  }
  // A yaw moment beyond what the thrusters give is scaled down to the largest that fits (the
  // astern-running pair at its 14 N reverse limit); surge still fits in the room the forward limit of
  // 20 N leaves: 10 N adds 10 / (4 cos 15 deg) = 2.6 N to each thruster.
  const Allocation b = alloc.Allocate(10.0, 0.0, 10 * alloc.MaxYawMoment());
  EXPECT_NEAR(b.achieved[2], alloc.MaxYawMoment(), 1e-9);
  EXPECT_NEAR(b.achieved[0], 10.0, 1e-9);
  EXPECT_NEAR(b.scale[0], 0.1, 1e-9);
}

TEST(ThrustAllocation, MaximaByHand) {
  // Forward: all four at 20 N, X = 4 * 20 cos 15 deg. Yaw: limited by the 14 N reverse thrusters.
  const ThrustAllocator alloc = PaperLayout();
  EXPECT_NEAR(alloc.MaxSurgeForce(), 80 * std::cos(15 * 3.141592653589793 / 180), 1e-6);
  EXPECT_GT(alloc.MaxYawMoment(), 0.0);
  // Rank-deficient layouts (all four straight ahead: no sway) still allocate surge and yaw.
  const ThrustAllocator straight({{"a", 0.45, -0.4, 0, 20, 14}, {"b", 0.45, 0.4, 0, 20, 14},
                                  {"c", -0.45, -0.4, 0, 20, 14}, {"d", -0.45, 0.4, 0, 20, 14}});
  const Allocation s = straight.Allocate(10, 3, 2);
  EXPECT_NEAR(s.achieved[0], 10, 1e-9);
  EXPECT_NEAR(s.achieved[1], 0, 1e-9);
  EXPECT_NEAR(s.achieved[2], 2, 1e-9);
  EXPECT_NEAR(straight.MaxYawMoment(), 4 * 14 * 0.4, 1e-6);  // all four at the reverse limit's magnitude
}

}  // namespace
}  // namespace vesselsim::controllers
