#include "probe_compiler.hpp"

#include <numbers>
#include <sstream>

#include "propulsion_compiler.hpp"

namespace vesselsim::sim {

void CompileProbes(Model& m, std::vector<Diagnostic>& problems) {
  const Scenario& s = m.scenario;
  const WaterQualityEnvSpec& wq = s.environment.water_quality;
  ProbeSuite& suite = m.probes;
  for (ProbeSpec p : s.vessel.probes) {
    suite.every.push_back(StepsPerPeriod(p.rate, m.dt, p.rate_mark.file.empty() ? p.mark : p.rate_mark,
                                         "vessel.probes." + p.name + ".rate_hz", problems));
    p.position -= m.cg_V;
    suite.probes.push_back(p);
  }
  if (wq.enabled) {
    suite.field = std::make_shared<hydro::WaterQualityField>(wq.field, m.current_N.head<2>());
  }
  suite.has_bathymetry = wq.has_bathymetry;
  suite.bathymetry = wq.bathymetry;
  // Sample points in water too shallow to float the boat cannot be reached (draft plus 5 cm).
  if (wq.has_bathymetry) {
    const double need = m.hydrostatics.draft_m + 0.05;
    for (std::size_t i = 0; i < s.autopilot.waypoints.size(); ++i) {
      const WaypointSpec& w = s.autopilot.waypoints[i];
      double e = 0, n = 0, u = 0;
      m.sensors.origin.Forward(w.latitude * 180 / std::numbers::pi, w.longitude * 180 / std::numbers::pi,
                               s.environment.origin.height, e, n, u);
      const double depth = wq.bathymetry.DepthAt({n, e});
      if (depth < need) {
        std::ostringstream found;
        found.precision(3);
        found << depth << " m of water at " << w.name << " (" << n << " m north, " << e << " m east)";
        SourceMark at = w.mark;
        at.key_path = "autopilot.mission.waypoints[" + std::to_string(i) + "]";
        problems.push_back({at, "a sample point the boat can reach: at least its draft + 0.05 m = " +
                                    std::to_string(need).substr(0, 5) + " m of water (environment.bathymetry)",
                            found.str(), "move the point towards the channel centre"});
      }
    }
  }
}

}  // namespace vesselsim::sim
