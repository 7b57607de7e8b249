#pragma once
// The part of Compile() that builds the probes, the river's water-quality field and bed, and checks
// that the mission's sample points are water the boat can float in. Internal to sim/.
#include <vector>

#include "vesselsim/sim/input_error.hpp"
#include "vesselsim/sim/model.hpp"

namespace vesselsim::sim {

// Needs m.cg_V, m.sensors (origin), m.hydrostatics (draft) and m.current_N.
void CompileProbes(Model& m, std::vector<Diagnostic>& problems);

}  // namespace vesselsim::sim
