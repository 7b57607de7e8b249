#pragma once
// A scenario as plain data in SI units: what LoadScenario reads from YAML and Compile turns into a
// Model. Angles are radians here; the YAML carries degrees with a _deg suffix (DESIGN.md, units).
//
// The vessel frame V, in which hull dimensions and masses are given: x forward, y starboard, z down,
// origin midships on the centreline at the keel (the lowest point of the hull). Points above the keel
// have negative z.
#include <array>
#include <memory>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "vesselsim/base/dof.hpp"
#include "vesselsim/hydro/added_mass.hpp"
#include "vesselsim/hydro/triangle_mesh.hpp"
#include "vesselsim/hydro/linear_waves.hpp"
#include "vesselsim/hydro/thruster.hpp"
#include "vesselsim/hydro/water_quality.hpp"
#include "vesselsim/scenario/input_error.hpp"

namespace vesselsim::scenario {

using Vec3 = Eigen::Vector3d;

// Two submerged pontoons joined to a deck by vertical struts (the paper's PVC SWATH).
struct SwathHull {
  double pontoon_diameter = 0, pontoon_length = 0, pontoon_spacing = 0, pontoon_wall = 0;  // [m]
  double strut_diameter = 0, strut_wall = 0, strut_height = 0;  // [m] height: pontoon top to deck underside
  std::vector<double> strut_x;                                  // [m] strut centres along each pontoon
  double deck_length = 0, deck_width = 0, deck_thickness = 0;   // [m]
  int around = 32;            // facets round each pipe
  double max_edge = 0.05;     // [m] longest facet edge along a pipe
};
struct BoxHull {
  double length = 0, beam = 0, height = 0;  // [m]
  int per_edge = 8;                          // facets along each edge
};
// A vertical circular cylinder (a spar buoy).
struct CylinderHull {
  double diameter = 0, height = 0;  // [m]
  int around = 48, along = 24;
};
// A coloured part of a hull surface: its triangles run from first_triangle to the next part's.
struct SurfacePart {
  std::string name;
  std::size_t first_triangle = 0;
  Eigen::Vector3f color = Eigen::Vector3f(0.93f, 0.93f, 0.89f);  // linear RGB 0-1
};
// A hull mesh as its file gives it: file units and axes, one coloured part per material.
struct LoadedMesh {
  hydro::TriangleMesh mesh;
  std::vector<SurfacePart> parts;
};
// Any closed mesh file assimp reads (OBJ, STL, glTF, ...), read at load time.
struct MeshHull {
  std::string path;          // resolved against the file that names it
  SourceMark path_mark;
  std::shared_ptr<const LoadedMesh> loaded;  // null only when the file could not be read
  double scale = 1.0;        // file units to metres
  std::string axes = "FLU";  // the file's axes: FLU (x forward, y left, z up) or FRD
  Vec3 offset_V = Vec3::Zero();  // [m] where the file's origin lies in V
};
// A Wigley monohull (a kayak-like round-bilge form with closed-form geometry).
struct WigleyHull {
  double length = 0, beam = 0, draft = 0, depth = 0;  // [m] draft: design waterline above the keel
  int along = 40, down = 16;
};
// Two Wigley demihulls joined by a deck.
struct CatamaranHull {
  WigleyHull demihull;
  double spacing = 0;                                  // [m] centre to centre
  double deck_length = 0, deck_width = 0, deck_thickness = 0;
};
using HullSpec = std::variant<SwathHull, BoxHull, CylinderHull, MeshHull, WigleyHull, CatamaranHull>;

// A point mass (size zero) or a uniform solid box.
struct MassItem {
  std::string name;
  double mass = 0;                 // [kg]
  Vec3 position_V = Vec3::Zero();  // [m] in V
  Vec3 size = Vec3::Zero();        // [m]
};

// Replaces the computed mass properties of the whole vessel (for reference cases).
struct MassOverride {
  std::optional<double> mass;       // [kg]
  std::optional<Vec3> cg_V;         // [m] in V
  std::optional<Vec3> inertia;      // [kg m^2] principal moments about the CG
};

// Degrees of freedom in Fossen's order: surge, sway, heave, roll, pitch, yaw.
using PerDof = std::array<std::optional<double>, 6>;

struct DampingSpec {
  std::array<double, 3> ratio{0.05, 0.02, 0.03};           // heave, roll, pitch linear damping ratios
  std::array<double, 3> time_constant{5.0, 5.0, 5.0};      // [s] surge, sway, yaw: D = (M + A) / T
  PerDof linear;      // explicit values replace the derived ones
  PerDof quadratic;
  hydro::DragCoefficients drag;
  // strips: per-DOF quadratic cross-flow drag of the hull's cylinders (default); panels: per-triangle
  // pressure drag and skin friction; paper: the seed paper's eqs. 12 and 13 (hydro/hull_drag.hpp).
  std::string drag_model = "strips";
};

// vessel.hydrodynamics: where the vessel's added mass, radiation damping and wave diffraction come from
// (the scenario key `hydrodynamics`; the vessel owns its coefficients, so it lives under
// vessel:, and vessel files carry it). Read by scenario/hydrodynamics_spec_reader.cpp, compiled by
// sim/hydrodynamics_compiler.cpp (which documents the defaults):
//   strip:  strip theory on the hull's slender cylinders (SWATH pontoons and struts; Wigley sections);
//   panels: the panel method on the hull's own wetted mesh (hydro/panel_method.hpp);
//   file:   a Capytaine NetCDF (.nc) or WAMIT (.1, with .3 and .hst beside it) result.
// Not given: strip for the SWATH, panels with A_inf only (no frequency domain) for every other hull.
struct HydrodynamicsSpec {
  std::string model;            // strip, panels, file; empty: not given (the hull's default)
  std::string file;             // file: resolved against the YAML file that names it
  std::string format;           // file: capytaine or wamit (from the extension .nc / .1 when not given)
  double wamit_ulen = 1;        // [m] file, wamit: ULEN the .1/.3/.hst numbers are made dimensionless with
  int panels = 0;               // target wetted panel count; 0: the compiler's default (800)
  std::optional<bool> radiation_memory;  // Cummins memory (and diffraction); not given: on for panels/file
  std::vector<double> omega;    // [rad/s] ascending sweep from omega_rad_s [min, max, count]; empty: default
  std::vector<double> directions;  // [rad] wave directions of the excitation, clockwise from the bow
  std::optional<Vec3> origin_V;  // [m] file: where the file's origin lies in the vessel frame V (default 0)
  SourceMark mark, model_mark, file_mark, panels_mark, omega_mark, directions_mark;
};

// A named point on the vessel whose motion is reported (bow, stern, a sensor mount).
struct NamedPoint {
  std::string name;
  Vec3 position_V = Vec3::Zero();  // [m] in V
};

// A thruster on its mount: a preset (btd150, t200) or custom numbers, placed in the vessel frame and
// pointing `azimuth` from the bow towards starboard in the horizontal plane.
struct ThrusterMountSpec {
  std::string name;
  std::string model = "btd150";
  Vec3 position_V = Vec3::Zero();  // [m] in V
  double azimuth = 0;            // [rad]
  int spin = 1;                  // +1: right-handed propeller (reaction torque about -direction), -1: left
  hydro::ThrusterSpec spec;      // the preset's numbers with the scenario's overrides (position in V)
  SourceMark mark;
};

// Sensors as the boat's drivers deliver them. Rates are in Hz and must divide the physics rate.
struct GpsSpec {
  bool enabled = true;
  double rate = 5;                // [Hz] (u-blox NEO-6M class receivers: 1-5 Hz)
  double noise = 1.0;             // [m] 1-sigma per horizontal axis
  double correlation_time = 20;   // [s] first-order Gauss-Markov wander of the fix; 0: white noise
  Vec3 antenna_V = Vec3::Zero();  // [m] in V
  SourceMark rate_mark;
};
struct CompassSpec {
  bool enabled = true;
  double rate = 10;               // [Hz]
  double noise = 1.0 * 3.141592653589793 / 180;  // [rad] 1-sigma
  double bias = 0;                // [rad] constant error (uncompensated hard iron)
  double mounting = 0;            // [rad] the sensor's forward axis, clockwise from the bow
  SourceMark rate_mark;
};
struct ImuSpec {
  bool enabled = true;
  double rate = 50;               // [Hz]
  double gyro_noise = 0.3 * 3.141592653589793 / 180;  // [rad/s] 1-sigma
  double gyro_bias = 0;           // [rad/s]
  SourceMark rate_mark;
};
struct SensorsSpec {
  GpsSpec gps;
  CompassSpec compass;
  ImuSpec imu;
};

// First-order Nomoto model of the vessel, yaw moment in: r / N = K / (1 + T s) (from
// `vesselsim manoeuvre`); the autopilot designs its heading gains on it.
struct NomotoSpec {
  std::optional<double> K;  // [rad/s per N m]
  std::optional<double> T;  // [s]
  SourceMark mark;
};

// A water-quality probe or the depth sounder on its mount (sim/probes.hpp).
struct ProbeSpec {
  std::string name;
  std::string kind;              // ph, ec, temperature, do, turbidity, depth
  Vec3 position_V = Vec3::Zero();  // [m] in V: the sensing tip
  double rate = 1;               // [Hz] readings
  double time_constant = 5;      // [s] first-order response (63 % after one time constant)
  double noise = 0;              // 1-sigma, in the reading's unit
  double resolution = 0;         // the reading's last digit (0: none)
  double offset = 0;             // calibration error, in the reading's unit (pH: in pH units at 25 C)
  double drift_per_hour = 0;     // added to the offset per hour of the run
  SourceMark rate_mark, mark;
};

struct VesselSpec {
  std::string name;
  std::vector<ThrusterMountSpec> thrusters;
  std::vector<ProbeSpec> probes;
  SensorsSpec sensors;
  NomotoSpec nomoto;
  std::vector<NamedPoint> points;
  HullSpec hull;
  double pvc_density = 1400;   // [kg/m^3] (rigid PVC, ASTM D1784 class 12454: 1.40 g/cm^3)
  double deck_density = 600;   // [kg/m^3] (marine plywood)
  std::vector<MassItem> masses;
  MassItem payload;
  SourceMark payload_mark;
  MassOverride mass_override;
  PerDof added_mass;           // [kg] or [kg m^2] diagonal overrides
  DampingSpec damping;
  HydrodynamicsSpec hydrodynamics;
  SourceMark mark;             // the vessel mapping, for errors found while compiling
};

// The sea: none (calm), one regular Airy wave, or an irregular sea drawn from a spectrum.
struct WavesSpec {
  std::string type = "none";   // none, regular, irregular
  double height = 0;           // [m] regular: crest to trough
  double period = 0;           // [s] regular
  hydro::SeaSpec sea;          // irregular (direction and seed are filled in for regular too)
  double direction = 0;        // [rad] toward which the waves travel, clockwise from north
  double ramp = 10;            // [s] ramp-up time
  SourceMark mark;
};

// A uniform current, and a wind with gusts.
struct CurrentSpec {
  double speed = 0;            // [m/s]
  double direction = 0;        // [rad] toward which it flows, clockwise from north
};

struct WindSpec {
  double speed = 0;            // [m/s] mean, at 10 m
  double from = 0;             // [rad] the direction it blows from, clockwise from north
  bool gusts = true;           // Harris spectrum
  int gust_components = 64;
  double air_density = 1.225;  // [kg/m^3]
  double cd = 1.0;             // drag coefficient of the dry area
};

// Where the NED origin lies on the earth (the mission's home point).
struct OriginSpec {
  double latitude_rad = 3.2513 * 3.141592653589793 / 180;     // [rad] default: Sungai Pasu at IIUM Gombak
  double longitude_rad = 101.7363 * 3.141592653589793 / 180;  // [rad]
  double height_m = 60;                                       // [m] above the WGS84 ellipsoid
};

// The river's chemistry (hydro/water_quality.hpp) and bed, with positions in NED metres.
struct WaterQualityEnvSpec {
  bool enabled = false;
  hydro::WaterQualitySpec field;
  double lab_temperature = 21;   // [deg C] where bottle samples are measured (the paper's lab)
  bool has_bathymetry = false;
  hydro::Bathymetry bathymetry;
};

struct EnvironmentSpec {
  OriginSpec origin;
  WaterQualityEnvSpec water_quality;
  double water_density = 1000;  // [kg/m^3] fresh water
  double gravity = 9.81;        // [m/s^2]
  double depth = 100;           // [m] water depth (finite-depth waves)
  WavesSpec waves;
  CurrentSpec current;
  WindSpec wind;
};

// Offsets from the equilibrium floating position at release, at rest.
struct InitialSpec {
  double heave = 0;    // [m] down
  double roll = 0, pitch = 0, heading = 0;  // [rad]
};

struct SimulationSpec {
  double dt = 0.002;        // [s] physics step
  double duration = 60;     // [s]
  std::uint64_t seed = 1;
  // stop: duration (run for duration_s) or mission_done (end the run once the mission is over, done or
  // aborted, duration_s then being the limit); mission_done needs autopilot.mode: mission.
  bool stop_when_mission_done = false;
};

struct OutputSpec {
  double log_rate = 100;    // [Hz]
};

struct AnalysisSpec {
  std::string decay = "auto";  // heave, roll, pitch, none, or auto (the DOF of the initial offset)
  int skip_cycles = 0;
  double transient = -1;       // [s] response statistics start here; < 0: the wave ramp + 10 s
};

struct WaypointSpec {
  std::string name;
  double latitude_rad = 0, longitude_rad = 0;  // [rad]
  double hold = 0;                     // [s] station keeping while the sample is taken
  SourceMark mark;
};

// The embedded autopilot (controllers/autopilot.hpp) and what it is told to do.
struct AutopilotSpec {
  bool enabled = false;
  double rate = 10;                    // [Hz] loop rate
  SourceMark rate_mark, mark;
  std::string mode = "heading";        // heading, mission, manoeuvre
  std::string heading_sensor = "compass", rate_sensor = "imu";  // compass or gps; imu or compass
  std::vector<std::string> thrusters;  // the thrusters it drives (empty: all); the others stay off
  // Heading PID: explicit gains, or designed on the vessel's Nomoto model at (wn, zeta).
  std::optional<double> kp, ki, kd;    // [N m/rad], [N m/(rad s)], [N m s/rad]
  double wn = 2.0, zeta = 1.0;         // [rad/s], [-] (fast enough to hold the open-loop unstable SWATH)
  double derivative_filter = 0.05;     // [s]
  double cruise_surge = 20;            // [N]
  double slow_radius = 8, lookahead = 5, hold_gain = 2.0, hold_damping = 10.0;  // m, m, N/m, N s/m
  struct Step {
    double t = 0, heading = 0;         // [s], [rad]
  };
  std::vector<Step> heading_steps;
  // Mission mode.
  std::vector<WaypointSpec> waypoints;
  double acceptance_radius = 3, leg_timeout = 300, max_range = 5000;  // [m], [s], [m] from the origin
  bool return_home = true;
  double sample_average = 10;          // [s] probe readings averaged over the end of each hold
  // Manoeuvre mode: an approach at cruise_surge holding the initial heading, then at `start` an open
  // loop yaw command of `delta` (in "rudder degrees": delta / 35 deg of the largest yaw moment the
  // thrusters give), switched at +-switch_heading for a zig-zag.
  std::string manoeuvre = "step";      // step, zigzag, turn
  double manoeuvre_start = 20, delta = 20 * 3.141592653589793 / 180, switch_heading = 20 * 3.141592653589793 / 180;
  // Firmware in the loop (sim/firmware_board.hpp): an ELF built for the ATmega2560 or an Arduino sketch
  // folder (built and cached), resolved against the scenario file; empty: the built-in autopilot. The
  // sketch flies its own gains and waypoints; the ones above are what the run's reports judge it by.
  std::string firmware;
  SourceMark firmware_mark;
};

// Frames of the run (render/, drawn by the command line after the run).
struct RenderSpec {
  bool frames = false;              // write DIR/frames/000000.png ... after the run
  std::string camera = "chase";     // a camera preset: chase, side, bow, stern, top
  SourceMark camera_mark;
  int width = 1280, height = 720;   // [px]
  double fps = 10;                  // [frames per simulated second]
  bool video = true;                // run.mp4 and run.gif when ffmpeg is installed
};

// The boat-to-shore radio (sim/radio_link.hpp): an XBee-class serial link.
struct RadioSpec {
  bool enabled = false;
  double baud = 9600;            // [bit/s] the serial rate (XBee S1/S2 default 9600)
  int sample_bytes = 96;         // [B] a sample packet, framing included
  int telemetry_bytes = 48;      // [B] a position/heading packet
  double telemetry_rate = 1;     // [Hz]
  double range = 120;            // [m] where half of the packets are lost (XBee S1 outdoors: ~100 m)
  double range_width = 20;       // [m] how sharply the loss rises around `range`
  double latency = 0.02;         // [s] fixed, on top of the serial time
  double retry = 1.0;            // [s] resend an unacknowledged sample after
  struct Outage {
    double start = 0, duration = 0;  // [s]
  };
  std::vector<Outage> outages;   // no packet gets through
  Vec3 shore_N = Vec3::Zero();   // [m] the shore station (default: the origin)
};

struct NmeaSpec {
  bool enabled = false;          // DIR/nmea.txt: GGA, RMC, HDT at the GPS rate
  std::string start_utc = "2021-06-15T02:00:00Z";  // the run's t = 0 (10:00 Malaysia time)
};

struct Scenario {
  std::string path;  // the file it was read from
  std::string name, description;
  VesselSpec vessel;
  EnvironmentSpec environment;
  InitialSpec initial;
  SimulationSpec simulation;
  OutputSpec output;
  AnalysisSpec analysis;
  AutopilotSpec autopilot;
  RenderSpec render;
  RadioSpec radio;
  NmeaSpec nmea;
  SourceMark dt_mark, log_rate_mark, stop_mark;
};

// A value set over the scenario file's own before it is read, checked as if the file held it: the key
// path as diagnostics name it (vessel.payload.mass_kg, autopilot.waypoints[2].hold_s; a list index may
// also be written .2), the value as YAML text ("4.0", "[1, 2]", "{mass_kg: 3}"), and where the override
// was written (a sweep file's line, "--set", a Python call): diagnostics about the value name that.
struct Override {
  std::string key;
  std::string value;
  SourceMark origin;
};

// Reads and validates a scenario file. Throws InputError naming every problem found.
Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides = {});
// The same from text, with `path` used for messages and for resolving relative file names.
Scenario LoadScenarioFromString(const std::string& yaml, const std::string& path,
                                const std::vector<Override>& overrides = {});

}  // namespace vesselsim::scenario
