#pragma once
// The part of Compile() that builds thrusters, sensors and the autopilot's configuration
// (model_compiler.cpp calls it once the mass properties are known). Internal to sim/.
#include <string>
#include <vector>

#include "vesselsim/sim/input_error.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::sim {

// Physics steps per period of a rate [Hz]; a problem is added where the period is not a whole
// multiple of dt (DESIGN.md: everything runs on the physics clock).
std::int64_t StepsPerPeriod(double rate_hz, double dt, const SourceMark& mark, const std::string& key,
                            std::vector<Diagnostic>& problems);

// Fills m.thrusters, m.sensors, m.autopilot and friends from m.scenario (m.cg_V must be set).
void CompilePropulsion(Model& m, std::vector<Diagnostic>& problems);

}  // namespace vesselsim::sim
