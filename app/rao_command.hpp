#pragma once
// `vesselsim rao SCENARIO --periods A:B:N`: response amplitude operators of the scenario's vessel by
// a regular-wave sweep; writes rao.csv and rao.json.
#include <ostream>
#include <string>

#include "command.hpp"

namespace vesselsim::app {

struct RaoArgs {
  std::string scenario, periods, out_dir;  // periods: "A:B:N"
  double height = 0.05;                    // regular wave height [m]
  bool quiet = false;
  int jobs = 1;                            // periods run at once (--jobs)
};

void AddRaoCommand(CLI::App& app, Command& selected);

int DoRao(const RaoArgs& a, std::ostream& out, std::ostream& err);  // err: the progress line

}  // namespace vesselsim::app
