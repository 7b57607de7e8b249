#pragma once
// The whole mutable state of a run: a copyable value (DESIGN.md; MuJoCo's mjData). Model + State is
// the simulation: copying a State and stepping both copies gives identical runs.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "vesselsim/controllers/autopilot.hpp"
#include "vesselsim/hydro/geometry.hpp"
#include "vesselsim/sim/logger_state.hpp"

namespace vesselsim::sim {

struct FirmwareBoard;  // firmware_board.hpp

// kFirmware: the emulated board crashed, reset or stopped its servo pulses (firmware_board.hpp).
// kInterrupted: the run driver stopped it on request (a signal), not the physics.
enum class RunStatus { kOk, kDiverged, kCapsized, kSank, kFirmware, kInterrupted };
const char* ToString(RunStatus s);

// The sensors' memory: their random stream, the GPS error's slow part, and the latest readings
// (sensors.hpp).
struct SensorState {
  std::mt19937_64 rng;
  Eigen::Vector2d gps_error_N = Eigen::Vector2d::Zero();  // [m] north, east
  bool gps_error_started = false;
  controllers::SensorReadings latest;
};

struct State {
  double t = 0;                        // [s]
  std::int64_t step = 0;
  hydro::Vec3 p_NB_N = hydro::Vec3::Zero();  // [m] CG in NED
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
  hydro::Vec3 v_NB_N = hydro::Vec3::Zero();  // [m/s] CG velocity in NED
  hydro::Vec3 w_NB_N = hydro::Vec3::Zero();  // [rad/s] angular velocity in NED axes
  std::vector<double> thrust;          // [N] per thruster of the model, after its lag
  std::vector<double> pwm;             // [us] per thruster, as last commanded
  // The Cummins radiation memory's states x (hydro/radiation_memory.hpp; units of its blocks), one per
  // state of Model::radiation, empty without: copied with the State, so a copy resumes exactly.
  std::vector<double> radiation;
  SensorState sensors;
  std::optional<controllers::Autopilot> autopilot;   // the firmware's memory
  controllers::AutopilotOutput autopilot_output;     // its last update
  // The emulated board instead of the built-in autopilot (firmware_board.hpp): shared, not copied.
  std::shared_ptr<FirmwareBoard> firmware;
  LoggerState logger;                  // probes, samples, depth map, radio (logger_state.hpp)
  RunStatus status = RunStatus::kOk;
  std::string reason;                  // why the run ended early

  hydro::Pose pose() const { return {q_NB.toRotationMatrix(), p_NB_N}; }
  // nu = [u v w p q r] in body axes (Fossen).
  hydro::Vec6 BodyVelocity() const;
};

}  // namespace vesselsim::sim
