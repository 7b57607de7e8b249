#pragma once
// `vesselsim autopilot analyze`: the PID heading loop on a yaw-rate model r/delta = num/den (default
// the paper's Nomoto model), given gains or gains designed by pole placement: poles, stability, the
// step response and the stability margins.
#include <optional>
#include <ostream>
#include <string>

#include "command.hpp"

namespace vesselsim::app {

struct AutopilotArgs {
  std::string num = "1.9103,5.799", den = "0.3037,0.7488,-1";  // highest power first
  std::string design;                                          // "wn,zeta": design the gains instead
  std::optional<double> kp, ki, kd;
  bool json = false;
  std::string plots_dir;
  std::string derivative_on = "measurement";  // where the PID takes its derivative: measurement or error
};

// Registers `autopilot` and its one subcommand `analyze`, which is what selects the work.
void AddAutopilotCommand(CLI::App& app, Command& selected);

int DoAutopilotAnalyze(const AutopilotArgs& a, std::ostream& out);

}  // namespace vesselsim::app
