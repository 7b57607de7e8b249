#pragma once
// The whole mutable state of a run: a copyable value (DESIGN.md; MuJoCo's mjData). Model + State is
// the simulation: copying a State and stepping both copies gives identical runs.
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::sim {

enum class RunStatus { kOk, kDiverged, kCapsized, kSank };
const char* ToString(RunStatus s);

struct State {
  double t = 0;                        // [s]
  std::int64_t step = 0;
  hydro::Vec3 p_NB_N = hydro::Vec3::Zero();  // [m] CG in NED
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
  hydro::Vec3 v_NB_N = hydro::Vec3::Zero();  // [m/s] CG velocity in NED
  hydro::Vec3 w_NB_N = hydro::Vec3::Zero();  // [rad/s] angular velocity in NED axes
  RunStatus status = RunStatus::kOk;
  std::string reason;                  // why the run ended early

  hydro::Pose pose() const { return {q_NB.toRotationMatrix(), p_NB_N}; }
  // nu = [u v w p q r] in body axes (Fossen).
  hydro::Vec6 BodyVelocity() const;
};

}  // namespace vesselsim::sim
