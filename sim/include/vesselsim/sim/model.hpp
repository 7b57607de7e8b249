#pragma once
// The compiled, immutable simulation model: everything derived from a scenario, computed once by
// Compile() and never in the step (DESIGN.md, one run as data; MuJoCo's mjModel).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vesselsim/hydro/damping.hpp"
#include "vesselsim/hydro/hull_drag.hpp"
#include "vesselsim/hydro/wind.hpp"
#include "vesselsim/hydro/hull_pressure.hpp"
#include "vesselsim/hydro/hydrostatics.hpp"
#include "vesselsim/hydro/mass_properties.hpp"
#include "vesselsim/hydro/wave_field.hpp"
#include "vesselsim/controllers/autopilot.hpp"
#include "vesselsim/controllers/heading_pid.hpp"
#include "vesselsim/hydro/thruster.hpp"
#include "vesselsim/sim/scenario.hpp"
#include "vesselsim/sim/mesh_file.hpp"
#include "vesselsim/sim/probes.hpp"
#include "vesselsim/sim/sensors.hpp"

namespace vesselsim::sim {

using hydro::Mat3;
using hydro::Mat6;
using hydro::Vec6;

// Undamped natural periods estimated from the hydrostatics and the inertia, with the DOFs that have
// no restoring force (surge, sway, yaw) left free: inertia M_kk - M_kf M_ff^-1 M_fk (a Schur
// complement), so that the sway added mass of pontoons below the CG shortens the roll period as it
// does in the water.
struct NaturalPeriods {
  std::array<double, 3> inertia{};  // [kg], [kg m^2], [kg m^2]: heave, roll, pitch effective inertia
  std::array<double, 3> stiffness{};  // [N/m], [N m/rad], [N m/rad]
  std::array<double, 3> period_s{};   // 2 pi sqrt(inertia / stiffness); 0 where stiffness <= 0
};

// Copyable; the large parts are shared and immutable.
struct Model {
  Scenario scenario;                   // the spec it was compiled from
  hydro::TriangleMesh hull_B;          // [m] hull surface, body frame (origin at the CG)
  double hull_radius = 0;              // [m] largest distance of a hull vertex from the CG
  Vec3 cg_V = Vec3::Zero();            // [m] CG in the vessel frame
  hydro::MassProperties mass;          // body frame: cg = 0
  std::shared_ptr<const hydro::HullPressureIntegrator> pressure;
  std::shared_ptr<const hydro::WaveField> waves;
  Mat6 rigid_body_mass = Mat6::Zero();   // M_RB about the CG
  Mat6 added_mass = Mat6::Zero();        // M_A about the CG
  Mat6 total_mass_inverse = Mat6::Zero();  // (M_RB + M_A)^-1
  hydro::Damping damping;
  hydro::Equilibrium equilibrium;
  hydro::HydrostaticReport hydrostatics;
  NaturalPeriods natural;
  double rho = 1000, g = 9.81;         // [kg/m^3], [m/s^2]
  double dt = 0.002;                   // [s]
  std::int64_t steps = 0;              // physics steps in the run
  int log_every = 1;                   // physics steps per log row
  std::string decay_signal;            // heave, roll, pitch or empty
  Vec3 current_N = Vec3::Zero();       // [m/s] uniform current, NED
  enum class DragModel { kStrips, kPanels, kPaper };
  DragModel drag_model = DragModel::kStrips;  // scenario.hpp, DampingSpec::drag_model
  std::shared_ptr<const hydro::PanelDrag> panel_drag;  // panels
  hydro::PaperDrag paper_drag;                          // paper
  std::shared_ptr<const hydro::Wind> wind;              // null without wind
  hydro::DryProfile dry;                                // at equilibrium, for the wind load
  std::vector<hydro::Thruster> thrusters;  // positions in the body frame
  std::vector<int> thruster_spin;          // +1 / -1 (scenario.hpp)
  SensorSuite sensors;
  // The firmware's configuration (null without an autopilot), its period in physics steps, and which
  // model thruster each of the autopilot's outputs drives.
  std::shared_ptr<const controllers::AutopilotConfig> autopilot;
  std::int64_t autopilot_every = 0;
  std::vector<std::size_t> autopilot_thrusters;
  controllers::PidGains heading_gains;
  ProbeSuite probes;                        // water-quality probes, the river's field and bed      // as given or designed on the vessel's Nomoto model
  std::vector<NamedPoint> points_B;    // reported points, body frame; bow and stern by default
  std::vector<std::string> warnings;   // valid but doubtful input (a sea too steep for linear theory)
  // The wave model of the pressure integration: how many stations, and its estimated RMS error in
  // pressure head against evaluating every component at every vertex (hull_pressure.hpp).
  int wave_stations = 0;
  double wave_model_error_m = 0, wave_model_tolerance_m = 0;
};

// Builds the model; throws InputError for specs that cannot be simulated (a hull that sinks, a mesh
// that is not closed, rates that are not whole multiples of the step).
std::shared_ptr<const Model> Compile(const Scenario& scenario);

// The wave field a scenario describes (calm water for type none), drawn from the scenario's seed.
std::shared_ptr<const hydro::WaveField> MakeWaveField(const Scenario& scenario, std::vector<std::string>* warnings);

// The vessel's hull surface and mass properties in the vessel frame, before the shift to the CG.
struct VesselGeometry {
  hydro::TriangleMesh hull_V;
  hydro::MassProperties mass_V;
  std::vector<hydro::SlenderCylinder> cylinders_V;  // pontoons and struts, for strip theory
  std::vector<SurfacePart> surface_parts;  // coloured parts of hull_V for the renderer (PVC, deck, materials)
};
VesselGeometry BuildVesselGeometry(const VesselSpec& vessel);

}  // namespace vesselsim::sim
