#pragma once
// `vesselsim manoeuvre zigzag|turn|step SCENARIO`: standard manoeuvres flown by the boat's own
// autopilot on the 6-DOF model, each with a Nomoto identification; writes manoeuvre.json and a log
// per test.
#include <ostream>
#include <string>

#include "command.hpp"

namespace vesselsim::app {

struct ManoeuvreArgs {
  std::string type, scenario, out_dir, angles;  // angles: rudder degrees, comma-separated
  double approach = 20, duration = 90;          // [s] before the manoeuvre, and after it
  bool json = false;
};

void AddManoeuvreCommand(CLI::App& app, Command& selected);

int DoManoeuvre(const ManoeuvreArgs& a, std::ostream& out, std::ostream& err);  // err: the progress line

}  // namespace vesselsim::app
