#pragma once
// A scenario as plain data in SI units: what LoadScenario reads from YAML and Compile turns into a
// Model. Angles are radians here; the YAML carries degrees with a _deg suffix (DESIGN.md, units).
//
// The vessel frame V, in which hull dimensions and masses are given: x forward, y starboard, z down,
// origin midships on the centreline at the keel (the lowest point of the hull). Points above the keel
// have negative z.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "vesselsim/hydro/added_mass.hpp"
#include "vesselsim/hydro/linear_waves.hpp"
#include "vesselsim/sim/input_error.hpp"

namespace vesselsim::sim {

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
// Any closed mesh file assimp reads (OBJ, STL, glTF, ...).
struct MeshHull {
  std::string path;          // resolved against the file that names it
  SourceMark path_mark;
  double scale = 1.0;        // file units to metres
  std::string axes = "FLU";  // the file's axes: FLU (x forward, y left, z up) or FRD
  Vec3 offset = Vec3::Zero();  // [m] where the file's origin lies in V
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
  Vec3 position = Vec3::Zero();    // [m] in V
  Vec3 size = Vec3::Zero();        // [m]
};

// Replaces the computed mass properties of the whole vessel (for reference cases).
struct MassOverride {
  std::optional<double> mass;       // [kg]
  std::optional<Vec3> cg;           // [m] in V
  std::optional<Vec3> inertia;      // [kg m^2] principal moments about the CG
};

// Degrees of freedom in Fossen's order: surge, sway, heave, roll, pitch, yaw.
using PerDof = std::array<std::optional<double>, 6>;
inline const std::array<const char*, 6> kDofNames = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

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

// A named point on the vessel whose motion is reported (bow, stern, a sensor mount).
struct NamedPoint {
  std::string name;
  Vec3 position = Vec3::Zero();  // [m] in V
};

struct VesselSpec {
  std::string name;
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

struct EnvironmentSpec {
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
};

struct OutputSpec {
  double log_rate = 100;    // [Hz]
};

struct AnalysisSpec {
  std::string decay = "auto";  // heave, roll, pitch, none, or auto (the DOF of the initial offset)
  int skip_cycles = 0;
  double transient = -1;       // [s] response statistics start here; < 0: the wave ramp + 10 s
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
  SourceMark dt_mark, log_rate_mark;
};

// Reads and validates a scenario file. Throws InputError naming every problem found.
Scenario LoadScenario(const std::string& path);
// The same from text, with `path` used for messages and for resolving relative file names.
Scenario LoadScenarioFromString(const std::string& yaml, const std::string& path);

}  // namespace vesselsim::sim
