#pragma once
// The standard plots of a run, as PNG in DIR/plots: motions for every run; the decay with its peaks
// and fitted envelope for a decay run; response spectra for a wave run; heading against its set point
// and the thruster commands for an autopilot run; the track with the waypoints for a mission; and the
// root locus, step response and Bode plots of `vesselsim autopilot analyze`.
#include <string>
#include <vector>

#include "vesselsim/controllers/heading_loop.hpp"

#include "vesselsim/controllers/heading_pid.hpp"
#include "vesselsim/sim/model.hpp"
#include "vesselsim/record/run.hpp"

namespace vesselsim::pictures {

// Returns the files written.
std::vector<std::string> WriteRunPlots(const sim::Model& model, const record::RunResult& result, const std::string& dir);

// root_locus.png, step.png (the derivative where `derivative_on` puts it) and bode.png of the heading loop.
std::vector<std::string> WriteAutopilotPlots(const controllers::TransferFunction& plant, const controllers::PidGains& gains,
                                             const std::string& dir,
                                             controllers::DerivativeOn derivative_on = controllers::DerivativeOn::kMeasurement);

}  // namespace vesselsim::pictures
