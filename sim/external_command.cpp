#include "vesselsim/sim/external_command.hpp"

#include "vesselsim/base/check.hpp"

namespace vesselsim::sim {

void CommandPwm(const Model& model, State& state, std::span<const double> pwm_us) {
  VESSELSIM_CHECK(pwm_us.size() == model.thrusters.size(), "one pulse width per thruster");
  state.autopilot.reset();
  state.firmware.reset();
  state.pwm.assign(pwm_us.begin(), pwm_us.end());
}

void CommandThrust(const Model& model, State& state, std::span<const double> thrust_N) {
  VESSELSIM_CHECK(thrust_N.size() == model.thrusters.size(), "one thrust per thruster");
  state.autopilot.reset();
  state.firmware.reset();
  state.pwm.resize(thrust_N.size());
  for (std::size_t i = 0; i < thrust_N.size(); ++i) state.pwm[i] = model.thruster_calibration[i].PwmFor(thrust_N[i]);
}

}  // namespace vesselsim::sim
