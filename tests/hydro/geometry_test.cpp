#include "vesselsim/hydro/geometry.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace vesselsim::hydro {
namespace {

TEST(RelativeRmsError, IsTheOffsetOverTheFluctuationOfTheScale) {
  // exact: a force of 3 +- 2 N along x and a moment of -1 +- 4 N m about z, alternating, so that each
  // fluctuates with RMS 2 and 4 about its mean. The model is off by (0.1, 0, 0) N and (0, 0.3, 0.4) N m
  // throughout: errors 0.1 / 2 and 0.5 / 4. Against a scale that does not fluctuate: 0.
  std::vector<Wrench> exact, model, still;
  for (int i = 0; i < 10; ++i) {
    const double sign = i % 2 == 0 ? 1.0 : -1.0;
    Wrench w;
    w.force_B = Vec3(3 + 2 * sign, 0, 0);
    w.torque_B = Vec3(0, 0, -1 + 4 * sign);
    exact.push_back(w);
    w.force_B += Vec3(0.1, 0, 0);
    w.torque_B += Vec3(0, 0.3, 0.4);
    model.push_back(w);
    still.push_back(Wrench{});
  }
  const WrenchError e = RelativeRmsError(model, exact, exact);
  EXPECT_NEAR(e.force, 0.05, 1e-12);
  EXPECT_NEAR(e.moment, 0.125, 1e-12);
  const WrenchError none = RelativeRmsError(model, exact, still);
  EXPECT_EQ(none.force, 0.0);
  EXPECT_EQ(none.moment, 0.0);
}

}  // namespace
}  // namespace vesselsim::hydro
