// Guidance geometry: angle wrap, the flat-earth projection, line of sight, and the mission machine.
#include <gtest/gtest.h>

#include <cmath>

#include "vesselsim/controllers/angles.hpp"
#include "vesselsim/controllers/local_tangent_plane.hpp"
#include "vesselsim/controllers/los_guidance.hpp"
#include "vesselsim/controllers/mission.hpp"

namespace vesselsim::controllers {
namespace {

TEST(Angles, WrapTakesTheShortWayRound) {
  EXPECT_NEAR(WrapAngle((350 - 10) * kDegToRad), -20 * kDegToRad, 1e-12);
  EXPECT_NEAR(WrapAngle((10 - 350) * kDegToRad), 20 * kDegToRad, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(CompassAngle(-90 * kDegToRad), 270 * kDegToRad, 1e-12);
}

TEST(LocalTangentPlane, OneMinuteOfLatitudeIsANauticalMileNearTheEquator) {
  // At 3.25 N the WGS84 meridional radius gives 1' of latitude = 1842.9 m (M = 6335.9 km);
  // the round trip returns the coordinates.
  const double lat0 = 3.25 * kDegToRad, lon0 = 101.73 * kDegToRad;
  const LocalTangentPlane plane(lat0, lon0);
  const Eigen::Vector2d ne = plane.NorthEast(lat0 + kDegToRad / 60, lon0);
  EXPECT_NEAR(ne.x(), 1842.9, 0.5);
  const Eigen::Vector2d back = plane.LatitudeLongitude(Eigen::Vector2d(120, -80));
  EXPECT_NEAR(plane.NorthEast(back.x(), back.y()).x(), 120, 1e-9);
  EXPECT_NEAR(plane.NorthEast(back.x(), back.y()).y(), -80, 1e-9);
}

TEST(LineOfSight, CrossTrackAndCourseByHand) {
  // Leg due east; the boat 3 m north of it (port side): e = -3, chi = 90 deg + atan(3 / 5).
  const LosCommand c = LineOfSight({0, 0}, {0, 100}, {3, 20}, 5.0);
  EXPECT_NEAR(c.cross_track, -3.0, 1e-12);
  EXPECT_NEAR(c.along_track, 20.0, 1e-12);
  EXPECT_NEAR(c.course, kPi / 2 + std::atan(3.0 / 5.0), 1e-12);
  // On the line it steers the leg's course.
  EXPECT_NEAR(LineOfSight({0, 0}, {100, 100}, {50, 50}, 5.0).course, kPi / 4, 1e-12);
}

TEST(Mission, WalksThroughItsPhases) {
  MissionConfig c;
  c.waypoints = {{"a", {10, 0}, 5.0}, {"b", {10, 10}, 0.0}};
  c.acceptance_radius = 2.0;
  c.leg_timeout = 100;
  Mission m(c);
  m.Update(0, {0, 0});
  EXPECT_EQ(m.phase(), MissionPhase::kTransit);
  EXPECT_EQ(m.index(), 0);
  m.Update(10, {8.5, 0});  // within 2 m of a
  EXPECT_EQ(m.phase(), MissionPhase::kHold);
  m.Update(14, {9, 0});
  EXPECT_EQ(m.phase(), MissionPhase::kHold);
  m.Update(15, {9, 0});  // held 5 s: sampled, on to b
  EXPECT_EQ(m.phase(), MissionPhase::kTransit);
  EXPECT_EQ(m.index(), 1);
  EXPECT_EQ(m.leg_start(), Eigen::Vector2d(10, 0));
  m.Update(20, {10, 9});
  m.Update(20.1, {10, 9});  // hold 0 s
  EXPECT_EQ(m.phase(), MissionPhase::kReturn);
  m.Update(40, {1, 1});
  EXPECT_EQ(m.phase(), MissionPhase::kDone);
  ASSERT_EQ(m.events().size(), 5u);
  EXPECT_EQ(m.events()[4].what, "home");
  EXPECT_FALSE(m.aborted());
}

TEST(Mission, AbortsOnTimeoutAndGoesHome) {
  MissionConfig c;
  c.waypoints = {{"far", {500, 0}, 10.0}};
  c.leg_timeout = 60;
  Mission m(c);
  m.Update(0, {0, 0});
  m.Update(61, {30, 0});
  EXPECT_TRUE(m.aborted());
  EXPECT_EQ(m.phase(), MissionPhase::kReturn);
  EXPECT_EQ(m.events().back().what, "timeout");
  c.return_home = false;
  Mission n(c);
  n.Update(0, {0, 0});
  n.Update(61, {30, 0});
  EXPECT_EQ(n.phase(), MissionPhase::kAborted);
}

}  // namespace
}  // namespace vesselsim::controllers
