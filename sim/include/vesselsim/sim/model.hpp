#pragma once
// The compiled, immutable simulation model: everything derived from a scenario, computed once by
// Compile() and never in the step (DESIGN.md, one run as data; MuJoCo's mjModel).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vesselsim/base/dof.hpp"
#include "vesselsim/hydro/damping.hpp"
#include "vesselsim/hydro/hull_drag.hpp"
#include "vesselsim/hydro/wind.hpp"
#include "vesselsim/hydro/hull_pressure.hpp"
#include "vesselsim/hydro/hydrostatics.hpp"
#include "vesselsim/hydro/mass_properties.hpp"
#include "vesselsim/hydro/wave_field.hpp"
#include "vesselsim/hydro/hydrodynamic_coefficients.hpp"
#include "vesselsim/hydro/radiation_memory.hpp"
#include "vesselsim/hydro/wave_excitation.hpp"
#include "vesselsim/controllers/autopilot.hpp"
#include "vesselsim/controllers/heading_pid.hpp"
#include "vesselsim/hydro/thruster.hpp"
#include "vesselsim/scenario/scenario.hpp"
#include "vesselsim/sim/firmware_board.hpp"
#include "vesselsim/sim/probes.hpp"
#include "vesselsim/sim/sensors.hpp"

namespace vesselsim::sim {

using hydro::Mat3;
using hydro::Vec3;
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

// A waypoint of the mission as the run judges it: its true NED position from the geodetic one
// through GeographicLib (the firmware has its own flat-earth projection).
struct MissionPoint {
  std::string name;
  double latitude_deg = 0, longitude_deg = 0;
  Eigen::Vector2d p_N = Eigen::Vector2d::Zero();  // [m] north, east of the origin
  double hold_s = 0;                               // [s] station keeping there
};

// A point of the vessel whose motion is reported, compiled into body axes (the spec's
// scenario::NamedPoint gives it in the vessel frame V).
struct BodyPoint {
  std::string name;
  Vec3 position_B = Vec3::Zero();  // [m] body frame, from the CG
};

// What only the run driver and its reports read (record/), compiled from the scenario's name, its
// outputs and analysis sections. Copyable.
struct RunConfig {
  std::string name;                    // the scenario's name
  std::string scenario_path;           // absolute; empty for a scenario given as text
  std::uint64_t seed = 1;
  std::optional<base::Dof> decay;      // heave, roll or pitch: the free decay to analyse
  int skip_cycles = 0;                 // decay cycles dropped before the analysis
  double response_from_s = 0;          // [s] wave runs: response statistics from here on
  bool sampling = false;               // probes, radio or NMEA: the sampling reports
  bool radio = false;
  bool nmea = false;
  std::string nmea_start_utc;          // ISO 8601 UTC of t = 0
  double origin_height_m = 0;          // [m] the origin's height above the ellipsoid, for GGA
  double lab_temperature_c = 21;       // [deg C] where the lab measures the bottles
  double acceptance_radius_m = 0;      // [m] a waypoint counts as reached within it
  std::string autopilot_mode;          // heading, mission or manoeuvre, as the scenario names it
  bool stop_when_mission_done = false; // simulation.stop: mission_done
  std::optional<std::array<double, 2>> nomoto_first_order;  // K [rad/s per N m], T [s] of the vessel
};

// How far a wave model's pressure force and moment are from the exact evaluation (fractions).
using WaveModelError = hydro::WrenchError;

// Copyable; the large parts are shared and immutable. Holds no scenario: everything the step and the
// reports read is compiled into typed members (DESIGN.md, one run as data, step 2).
struct Model {
  hydro::TriangleMesh hull_B;          // [m] hull surface, body frame (origin at the CG)
  double hull_radius = 0;              // [m] largest distance of a hull vertex from the CG
  Vec3 cg_V = Vec3::Zero();            // [m] CG in the vessel frame
  hydro::MassProperties mass;          // body frame: cg = 0
  std::shared_ptr<const hydro::HullPressureIntegrator> pressure;
  std::shared_ptr<const hydro::WaveField> waves;
  Mat6 rigid_body_mass = Mat6::Zero();   // M_RB about the CG
  Mat6 added_mass = Mat6::Zero();        // M_A about the CG, body axes: strip theory, or A_inf (panels, file)
  Mat6 total_mass_inverse = Mat6::Zero();  // (M_RB + M_A)^-1
  hydro::Damping damping;
  // Where M_A, the radiation damping and the diffraction came from (sim/hydrodynamics_compiler.cpp).
  struct Hydrodynamics {
    std::string model = "strip";  // strip, panels, file
    std::string source;           // "strip theory, 4 slender cylinders", "panel method, 812 panels, ...", a path
    int panels = 0;               // panel count of the solve (0: strip theory, or a file without it)
  };
  Hydrodynamics hydrodynamics;
  // Cummins radiation memory (its states live in State::radiation); null without. Its A_inf is added_mass
  // (up to the vessel's explicit diagonal overrides).
  std::shared_ptr<const hydro::RadiationMemory> radiation;
  // Linear diffraction force over the wave components, replacing M_A a_water; null without.
  std::shared_ptr<const hydro::WaveExcitation> diffraction;
  // The coefficients behind added_mass / radiation / diffraction, body axes about the CG; null for strip.
  std::shared_ptr<const hydro::HydrodynamicCoefficients> coefficients;
  hydro::Equilibrium equilibrium;
  hydro::HydrostaticReport hydrostatics;
  NaturalPeriods natural;
  double rho = 1000, g = 9.81;         // [kg/m^3], [m/s^2]
  double dt = 0.002;                   // [s]
  std::int64_t steps = 0;              // physics steps in the run
  int log_every = 1;                   // physics steps per log row
  std::uint64_t seed = 1;              // of every random stream of the run
  // Offsets from equilibrium at release: heave [m], roll, pitch [rad], and the heading [rad].
  double initial_heave = 0, initial_roll = 0, initial_pitch = 0, initial_heading = 0;
  Vec3 current_N = Vec3::Zero();       // [m/s] uniform current, NED
  enum class DragModel { kStrips, kPanels, kPaper };
  DragModel drag_model = DragModel::kStrips;  // scenario.hpp, DampingSpec::drag_model
  std::shared_ptr<const hydro::PanelDrag> panel_drag;  // panels
  hydro::PaperDrag paper_drag;                          // paper
  std::shared_ptr<const hydro::Wind> wind;              // null without wind
  double air_density = 1.2;            // [kg/m^3] for the wind load
  double wind_cd = 1.0;                // drag coefficient of the dry profile (wind.hpp)
  hydro::DryProfile dry;                                // at equilibrium, for the wind load
  std::vector<hydro::Thruster> thrusters;  // positions in the body frame
  std::vector<int> thruster_spin;          // +1 / -1 (scenario.hpp)
  // Each thruster's steady thrust -> PWM table (its own curve inverted): the firmware's calibration,
  // and how a thrust commanded from outside it becomes a pulse width (external_command.hpp).
  std::vector<controllers::PwmCalibration> thruster_calibration;
  // Each thruster as thrust allocation sees it (controllers/thrust_allocation.hpp): name, position,
  // azimuth, steady thrust limits at full forward and full reverse pulse.
  std::vector<controllers::ThrusterGeometry> thruster_geometry;
  SensorSuite sensors;
  bool sensors_always = false;         // read the sensors even without an autopilot (NMEA output)
  // The firmware's configuration (null without an autopilot), its period in physics steps, and which
  // model thruster each of the autopilot's outputs drives.
  std::shared_ptr<const controllers::AutopilotConfig> autopilot;
  std::int64_t autopilot_every = 0;
  std::vector<std::size_t> autopilot_thrusters;
  // The emulated board that flies instead of the built-in autopilot (autopilot.firmware); null without.
  // `autopilot` stays: the reports judge the firmware by the scenario's autopilot settings.
  std::shared_ptr<const FirmwareConfig> firmware;
  controllers::PidGains heading_gains;  // as given or designed on the vessel's Nomoto model
  std::vector<MissionPoint> mission;    // the autopilot's waypoints, judged on the true track
  ProbeSuite probes;                    // water-quality probes, the river's field and bed
  double sample_average_s = 10;         // [s] a sample averages the probes over the hold's last part
  bool logger_enabled = false;          // the on-board logger runs (water quality, radio or NMEA)
  std::shared_ptr<const scenario::RadioSpec> radio;  // null without a radio
  std::vector<BodyPoint> points_B;     // reported points, body frame; bow and stern by default
  // What the renderer draws: the hull's coloured parts (vessel frame) and the named mass items.
  std::vector<scenario::SurfacePart> surface_parts;
  std::vector<scenario::MassItem> mass_items_V;
  std::vector<std::string> warnings;   // valid but doubtful input (a sea too steep for linear theory)
  // The wave model of the pressure integration (hull_pressure.hpp): "stations" (expansions about
  // wave_stations points), "clusters" (a first-order expansion about each of wave_points clusters) or
  // "vertices" (the components summed at each of wave_points hull vertices, those a crest can reach),
  // and its estimated RMS error in pressure head against the exact field.
  std::string wave_method = "stations";
  int wave_stations = 0, wave_points = 0;
  // Stations mode: its levels of detail, coarsest first, as (stations, components carried).
  std::vector<std::pair<int, int>> wave_levels;
  // The model's pressure force and moment against the exact evaluation, measured when compiled (RMS
  // of the difference over RMS of the exact one's fluctuation, on states around rest).
  WaveModelError wave_measured_error;
  // The exact evaluation interpolates the head linearly between the mesh's vertices; on waves short
  // for its facets it is itself off the Froude-Krylov wrench of the hull's surface. The same
  // measurement against the evaluation on the hull subdivided wave_resolving_subdivisions times (0:
  // the mesh is fine for the waves, or too large to subdivide, and these equal wave_measured_error and
  // zero), and the exact evaluation's own difference from it (the mesh's error).
  int wave_resolving_subdivisions = 0;
  WaveModelError wave_resolved_error, wave_mesh_error;
  // Stations mode: the force and moment errors the levels were chosen on (estimated on the hull at
  // rest, as fractions of the waves' own force and moment), and their tolerance.
  WaveModelError wave_estimated_error;
  double wave_wrench_tolerance = 0;
  double wave_model_error_m = 0, wave_model_tolerance_m = 0;
  RunConfig run;                       // the run driver's part (record/)
};

// Builds the model; throws InputError for specs that cannot be simulated (a hull that sinks, a mesh
// that is not closed, rates that are not whole multiples of the step).
std::shared_ptr<const Model> Compile(const scenario::Scenario& scenario);

// The wave field a scenario describes (calm water for type none), drawn from the scenario's seed.
std::shared_ptr<const hydro::WaveField> MakeWaveField(const scenario::Scenario& scenario, std::vector<std::string>* warnings);

// The vessel's hull surface and mass properties in the vessel frame, before the shift to the CG.
struct VesselGeometry {
  hydro::TriangleMesh hull_V;
  hydro::MassProperties mass_V;
  std::vector<hydro::SlenderCylinder> cylinders_V;  // pontoons and struts, for strip theory
  std::vector<scenario::SurfacePart> surface_parts;  // coloured parts of hull_V for the renderer (PVC, deck, materials)
};
VesselGeometry BuildVesselGeometry(const scenario::VesselSpec& vessel);

}  // namespace vesselsim::sim
