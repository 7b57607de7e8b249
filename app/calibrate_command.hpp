#pragma once
// `vesselsim calibrate SCENARIO --signal DOF (--peaks CSV | --table-row ...)`: fits that DOF's damping
// (and with --inertia its added inertia) so the simulated decay matches a measured one; writes
// damping.yaml and calibration.json.
#include <ostream>
#include <string>

#include "command.hpp"

namespace vesselsim::app {

struct CalibrateArgs {
  std::string scenario, signal = "roll", peaks, table_row, out_dir;  // exactly one of peaks, table_row
  bool linear_only = false, inertia = false, quiet = false;
  int jobs = 1;  // trial runs at once (--jobs)
};

void AddCalibrateCommand(CLI::App& app, Command& selected);

int DoCalibrate(const CalibrateArgs& a, std::ostream& out, std::ostream& err);  // err: the progress line

}  // namespace vesselsim::app
