#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "vesselsim/hydro/hull_shapes.hpp"
#include "vesselsim/sim/radio_link.hpp"
#include "vesselsim/base/check.hpp"
#include "vesselsim/sim/model.hpp"
#include "compile_stages.hpp"
#include "vesselsim/base/units.hpp"

namespace vesselsim::sim {
namespace {

using hydro::MassProperties;
using hydro::TriangleMesh;

// Renderer colours of the parametric hulls: off-white PVC pipe, marine plywood.
const Eigen::Vector3f kPvcColor(0.93f, 0.93f, 0.89f), kPlywoodColor(0.66f, 0.48f, 0.30f);

int Segments(double length, double max_edge) { return std::max(1, static_cast<int>(std::ceil(length / max_edge - 1e-9))); }

// The parametric SWATH in the vessel frame: keel (pontoon bottoms) at z = 0, deck on top.
VesselGeometry BuildSwath(const scenario::SwathHull& s, const scenario::VesselSpec& v) {
  VesselGeometry g;
  std::vector<MassProperties> parts;
  const double rp = s.pontoon_diameter / 2, rs = s.strut_diameter / 2;
  const double z_pontoon = -rp, z_strut_bottom = -s.pontoon_diameter;
  const double z_strut_top = z_strut_bottom - s.strut_height;
  for (double side : {-1.0, 1.0}) {
    const double y = side * s.pontoon_spacing / 2;
    const Vec3 aft(-s.pontoon_length / 2, y, z_pontoon), fore(s.pontoon_length / 2, y, z_pontoon);
    const TriangleMesh pontoon = hydro::MakeCylinder(aft, fore, rp, s.around, Segments(s.pontoon_length, s.max_edge));
    g.hull_V.Append(pontoon);
    parts.push_back(hydro::ThinShell(pontoon, v.pvc_density, s.pontoon_wall));  // end caps included
    g.cylinders_V.push_back({aft, fore, rp, true});
    for (double x : s.strut_x) {
      // A strut stands on the pontoon's top line and carries the deck; its flat ends stand for the
      // tee fittings. It meets the curved pontoon only along a line, leaving a sliver of
      // pi rs^4 / (8 rp) uncounted (6 mL for 3-inch pipes), so the union needs no boolean operation.
      const Vec3 bottom(x, y, z_strut_bottom), top(x, y, z_strut_top);
      const TriangleMesh strut = hydro::MakeCylinder(bottom, top, rs, std::max(8, s.around * 3 / 4),
                                                     Segments(s.strut_height, s.max_edge));
      g.hull_V.Append(strut);
      parts.push_back(hydro::ThinShell(strut, v.pvc_density, s.strut_wall));
      g.cylinders_V.push_back({bottom, top, rs, false});
    }
  }
  const Vec3 deck_size(s.deck_length, s.deck_width, s.deck_thickness);
  const Vec3 deck_centre(0, 0, z_strut_top - s.deck_thickness / 2);
  g.surface_parts = {{"pvc", 0, kPvcColor}, {"deck", g.hull_V.triangles.size(), kPlywoodColor}};
  g.hull_V.Append(hydro::MakeBox(deck_centre, deck_size, 2));
  parts.push_back(hydro::SolidBox(v.deck_density * deck_size.prod(), deck_centre, deck_size));
  g.mass_V = hydro::Combine(parts);
  return g;
}

// Strips of a Wigley demihull for strip theory: half-immersed circles of the local waterline beam.
void AddWigleyStrips(const scenario::WigleyHull& w, double centre_y, std::vector<hydro::SlenderCylinder>& out) {
  constexpr int kStrips = 20;
  for (int k = 0; k < kStrips; ++k) {
    const double x0 = w.length * (static_cast<double>(k) / kStrips - 0.5), x1 = x0 + w.length / kStrips;
    const double u = (x0 + x1) / w.length;  // 2 x_mid / L
    hydro::SlenderCylinder c;
    c.start = Vec3(x0, centre_y, -w.draft);
    c.end = Vec3(x1, centre_y, -w.draft);
    c.radius = 0.5 * w.beam * (1 - u * u);
    c.axial_added_mass = false;
    c.fraction = 0.5;
    c.clip_to_waterline = false;
    out.push_back(c);
  }
}

TriangleMesh BuildMeshHull(const scenario::MeshHull& m, std::vector<scenario::SurfacePart>* parts) {
  VESSELSIM_CHECK(m.loaded != nullptr, "a mesh hull reaches the compiler only once its file was read");
  TriangleMesh mesh = m.loaded->mesh;
  *parts = m.loaded->parts;
  // FLU -> FRD is a half turn about x.
  const Mat3 axes = m.axes == "FLU" ? Vec3(1, -1, -1).asDiagonal().toDenseMatrix() : Mat3::Identity();
  mesh.Transform(m.scale * axes, m.offset_V);
  return mesh;
}

// The whole vessel's mass properties: structure, items, payload, or the explicit override.
MassProperties VesselMass(const scenario::VesselSpec& v, const MassProperties& structure) {
  std::vector<MassProperties> parts;
  if (structure.mass > 0) parts.push_back(structure);
  std::vector<scenario::MassItem> items = v.masses;
  if (v.payload.mass > 0) items.push_back(v.payload);
  for (const auto& item : items) {
    parts.push_back(item.size.isZero() ? hydro::PointMass(item.mass, item.position_V)
                                       : hydro::SolidBox(item.mass, item.position_V, item.size));
  }
  MassProperties total = hydro::Combine(parts);
  const scenario::MassOverride& o = v.mass_override;
  if (o.mass) total.mass = *o.mass;
  if (o.cg_V) total.cg = *o.cg_V;
  if (o.inertia) total.inertia_cg = o.inertia->asDiagonal();
  return total;
}

scenario::Diagnostic AtVessel(const scenario::VesselSpec& v, const std::string& key, std::string expected, std::string found) {
  scenario::SourceMark m = v.mark;
  m.key_path = key;
  return {m, std::move(expected), std::move(found), {}};
}

// The struts' wetted part at the equilibrium waterline: a strut is a slender cylinder only below it.
std::vector<hydro::SlenderCylinder> WettedCylinders(const std::vector<hydro::SlenderCylinder>& cylinders_B,
                                                    const hydro::Pose& eq) {
  std::vector<hydro::SlenderCylinder> out;
  const Eigen::RowVector3d down = eq.R_NB.row(2);
  const auto depth = [&](const Vec3& r) { return down.dot(r) + eq.p_NB_N.z(); };
  for (auto c : cylinders_B) {
    if (!c.clip_to_waterline) {
      out.push_back(c);
      continue;
    }
    const double d0 = depth(c.start), d1 = depth(c.end);
    if (d0 <= 0 && d1 <= 0) continue;
    if (d0 > 0 && d1 < 0) c.end = c.start + (c.end - c.start) * (d0 / (d0 - d1));
    if (d0 < 0 && d1 > 0) c.start = c.end + (c.start - c.end) * (d1 / (d1 - d0));
    out.push_back(c);
  }
  return out;
}

NaturalPeriods EstimateNaturalPeriods(const Mat6& M, const hydro::HydrostaticReport& h) {
  // Restored DOFs k = heave, roll, pitch (2, 3, 4); free f = surge, sway, yaw (0, 1, 5).
  const std::array<int, 3> k{2, 3, 4}, f{0, 1, 5};
  Eigen::Matrix3d Mkk, Mkf, Mff;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Mkk(i, j) = M(k[i], k[j]);
      Mkf(i, j) = M(k[i], f[j]);
      Mff(i, j) = M(f[i], f[j]);
    }
  }
  const Eigen::Matrix3d reduced = Mkk - Mkf * Mff.ldlt().solve(Mkf.transpose());
  NaturalPeriods n;
  n.stiffness = {h.heave_stiffness_N_m, h.roll_stiffness_Nm_rad, h.pitch_stiffness_Nm_rad};
  for (int i = 0; i < 3; ++i) {
    n.inertia[i] = reduced(i, i);
    n.period_s[i] = n.stiffness[i] > 0 ? 2 * base::kPi * std::sqrt(n.inertia[i] / n.stiffness[i]) : 0.0;
  }
  return n;
}

// The error the chosen wave model makes, measured when the scenario is compiled and reported in
// summary.json: on 16 states around the boat's rest (heave within Hs / 2, roll and pitch within 5 deg,
// any heading, any time after the ramp), the RMS difference of its pressure force and moment from the
// exact evaluation at every vertex, each over the RMS fluctuation of the waves' part of the exact one
// (less the calm-water wrench at the same pose): the error relative to the wave forcing itself.
// bench/chop_bench.cpp divides instead by the whole wrench's fluctuation over 10 s runs, which the
// boat's own motion adds to, so its figures are smaller.
constexpr int kWaveErrorStates = 16;

// The sea's shortest wave's number [rad/m]: its last component's (they come in increasing k).
double MaxWaveNumber(const hydro::LinearWaveField& sea) {
  return sea.components().empty() ? 0.0 : sea.components().back().k;
}

// The exact evaluation is the mesh's linear interpolation of the head between vertices, off the
// surface's own Froude-Krylov wrench by about (k l)^2 / 8 (l the edge of the facets a crest can reach,
// k the sea's shortest wave): the resolved evaluation subdivides the hull (hydro::Subdivided, the same
// facets) until that is at most 1 %, up to three times and 400,000 triangles (a finer mesh is left as
// it is, its own error unmeasured). The default SWATH: none at Tp 3 s, three at Tp 1 s, which leave
// about 0.03 % of the exact evaluation's error there (bench/chop_bench.cpp). `on_mesh`: any
// integrator of the hull, for its edges.
int ResolvingSubdivisions(const Model& m, const hydro::HullPressureIntegrator& on_mesh, const hydro::LinearWaveField& sea) {
  const double edge = on_mesh.EdgeLength(m.equilibrium.pose, sea.MaxElevation());
  int times = 0;
  for (double kl = MaxWaveNumber(sea) * edge, triangles = 4.0 * static_cast<double>(m.hull_B.TriangleCount());
       times < 3 && kl * kl / 8 > 0.01 && triangles <= 4e5; kl /= 2, triangles *= 4) {
    ++times;
  }
  return times;
}

struct WaveErrorSample {
  hydro::Pose pose;
  double t = 0;
  hydro::Wrench exact, resolved;
  hydro::Wrench waves, resolved_waves;  // each less the calm water's on its mesh
};

std::vector<WaveErrorSample> SampleWaveStates(const Model& m, const hydro::LinearWaveField& sea, double ramp,
                                              int subdivisions) {
  // The exact evaluation by the per-vertex mode: the reference's own sums, by SIMD (hull_pressure.hpp).
  const hydro::HullPressureIntegrator exact(m.hull_B, hydro::HullPressureIntegrator::kPerVertex);
  std::optional<hydro::HullPressureIntegrator> resolving;
  if (subdivisions > 0) resolving.emplace(hydro::Subdivided(m.hull_B, subdivisions), hydro::HullPressureIntegrator::kPerVertex);
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<WaveErrorSample> samples;
  for (int i = 0; i < kWaveErrorStates; ++i) {
    const double deg = base::kPi / 180;
    WaveErrorSample s;
    s.pose.R_NB = hydro::RotationFromEuler(5 * deg * u(rng), 5 * deg * u(rng), base::kPi * u(rng));
    s.pose.p_NB_N = m.equilibrium.pose.p_NB_N + Vec3(2 * u(rng), 2 * u(rng), 0.5 * sea.SignificantHeight() * u(rng));
    s.t = ramp + 50 * (u(rng) + 1);
    const auto evaluate = [&](const hydro::HullPressureIntegrator& on, hydro::Wrench& wrench, hydro::Wrench& waves) {
      wrench = on.PressureWrench(s.pose, m.rho * m.g, sea, s.t);
      const hydro::Wrench calm = on.PressureWrench(s.pose, m.rho * m.g, hydro::CalmWater{}, s.t);
      waves.force_B = wrench.force_B - calm.force_B;
      waves.torque_B = wrench.torque_B - calm.torque_B;
    };
    evaluate(exact, s.exact, s.waves);
    if (resolving) {
      evaluate(*resolving, s.resolved, s.resolved_waves);
    } else {
      s.resolved = s.exact;
      s.resolved_waves = s.waves;
    }
    samples.push_back(s);
  }
  return samples;
}

// The model against the exact evaluation and against the resolved one, and the exact against the
// resolved: each over the waves' part of its reference.
struct WaveErrors {
  WaveModelError exact, resolved, mesh;
};
WaveErrors MeasureWaveError(const hydro::HullPressureIntegrator& pressure, const Model& m,
                            const hydro::LinearWaveField& sea, const std::vector<WaveErrorSample>& samples) {
  std::vector<hydro::Wrench> model, exact, waves, resolved, resolved_waves;
  hydro::HullPressureIntegrator::Scratch scratch;
  for (const auto& s : samples) {
    model.push_back(pressure.PressureWrench(s.pose, m.rho * m.g, sea, s.t, nullptr, &scratch));
    exact.push_back(s.exact);
    waves.push_back(s.waves);
    resolved.push_back(s.resolved);
    resolved_waves.push_back(s.resolved_waves);
  }
  return {hydro::RelativeRmsError(model, exact, waves), hydro::RelativeRmsError(model, resolved, resolved_waves),
          hydro::RelativeRmsError(exact, resolved, resolved_waves)};
}

struct WaveModelChoice {
  std::shared_ptr<hydro::HullPressureIntegrator> pressure;
  std::string method;  // Model::wave_method
  double error = 0;    // estimated RMS error [m of head]
  WaveModelError estimated;  // stations mode: the estimated force and moment errors (fractions)
  bool within = false;       // every estimate within its tolerance
};

// The relative wrench error the stations mode may make, estimated on the hull at rest (below), against
// the 2 % that issue 13 asks of the run.
constexpr double kWrenchTolerance = 0.02;

// The errors of each level of detail per lane of four components (k ascending), each a fraction squared
// of its tolerance, so that a choice of one level per lane is within every tolerance when each of the
// three sums over the lanes is at most 1.
struct LevelErrors {
  std::vector<std::vector<double>> force, moment, head;  // [lane][level]
  std::vector<double> head_tolerance;  // [m] per lane: what its head error is a fraction of
};

// The wrench errors are measured one component at a time, which the linear waves allow: alone, at two
// times a quarter period apart (the real and imaginary parts of its response) and in four poses (the
// boat at rest, turned 90 deg, sunk Hs / 2 so that the water stands where the sea's crests raise it,
// and heeled and trimmed 5 deg at 45 deg, off rest as the compiler's measurement on 16 states is),
// its waves' exact force and moment on the hull (less the calm water's), and the difference of each
// level's from it. Components of other frequencies do not correlate over a run, so the squares add:
// the force error over the waves' force, RMS for RMS, is sqrt(sum of the squared differences / sum of
// the squared forces), and so for the moment. The head error is the sum of the components'
// (a LevelError)^2 / 2 over the tolerance in head, over every group a crest can reach: the backstop for
// the highest crests, where the quadratics grow without bound on waves short for their stations (Tp 1 s
// on the default SWATH, which capsizes without it).
LevelErrors MeasureLevelErrors(hydro::HullPressureIntegrator& pressure, const Model& m, const hydro::LinearWaveField& sea,
                               double head_tolerance, double strict_head_tolerance) {
  const auto& components = sea.components();
  const std::size_t lanes = hydro::detail::ComponentArrays::kLanes;
  const std::size_t lane_count = (components.size() + lanes - 1) / lanes, level_count = pressure.LevelCount();
  LevelErrors e;
  e.force.assign(lane_count, std::vector<double>(level_count, 0.0));
  e.moment = e.head = e.force;
  const hydro::HullPressureIntegrator exact(m.hull_B, hydro::HullPressureIntegrator::kPerVertex);
  constexpr std::size_t kPoses = 4;
  std::array<hydro::Pose, kPoses> poses;
  poses.fill(m.equilibrium.pose);
  poses[1].R_NB = hydro::RotationFromEuler(0, 0, base::kPi / 2) * poses[1].R_NB;
  poses[2].p_NB_N.z() += sea.SignificantHeight() / 2;
  poses[3].R_NB = hydro::RotationFromEuler(5 * base::kPi / 180, 5 * base::kPi / 180, base::kPi / 4) * poses[3].R_NB;
  const double rho_g = m.rho * m.g;
  std::vector<hydro::Wrench> calm;
  for (const auto& pose : poses) calm.push_back(exact.PressureWrench(pose, rho_g, hydro::CalmWater{}, 0.0));
  // exact_waves[component][pose x time]
  std::deque<hydro::LinearWaveField> alone;  // not movable
  std::vector<std::array<hydro::Wrench, 2 * kPoses>> exact_waves(components.size());
  double force2 = 0, moment2 = 0;
  for (std::size_t i = 0; i < components.size(); ++i) {
    alone.emplace_back(std::vector<hydro::WaveComponent>{components[i]}, sea.depth(), 0.0);
    for (std::size_t s = 0; s < 2 * kPoses; ++s) {
      const double t = s % 2 == 0 ? 0.0 : base::kPi / 2 / components[i].omega;
      hydro::Wrench& w = exact_waves[i][s];
      w = exact.PressureWrench(poses[s / 2], rho_g, alone[i], t);
      force2 += (w.force_B - calm[s / 2].force_B).squaredNorm();
      moment2 += (w.torque_B - calm[s / 2].torque_B).squaredNorm();
    }
  }
  // The exact evaluation interpolates the head linearly between vertices, off by about (k l)^2 / 8 (l
  // the mean edge of the triangles a crest can reach at rest): where that is above 5 % the mesh is
  // coarse for the lane, the difference is as much the reference's as the model's (the quadratic heads
  // integrate closer to the truth than the interpolation, see ChooseFallback), and the head estimate
  // alone judges the lane, to the strict tolerance.
  const double edge = pressure.EdgeLength(m.equilibrium.pose, sea.MaxElevation());
  const auto reference_holds = [&](std::size_t i) {
    const double kl = components[std::min(components.size() - 1, (i / lanes + 1) * lanes - 1)].k * edge;
    return kl * kl / 8 <= 0.05;
  };
  const double wrench2 = kWrenchTolerance * kWrenchTolerance;
  for (std::size_t j = 0; j < lane_count; ++j) {
    e.head_tolerance.push_back(reference_holds(j * lanes) ? head_tolerance : strict_head_tolerance);
  }
  hydro::HullPressureIntegrator::Scratch scratch;
  std::vector<std::pair<std::size_t, std::size_t>> bands(level_count);
  for (std::size_t l = 0; l < level_count; ++l) {
    std::fill(bands.begin(), bands.end(), std::pair<std::size_t, std::size_t>{0, 0});
    bands[l] = {0, 1};  // the level alone carries the one component of each field `alone`
    pressure.SetBands(bands);
    for (std::size_t i = 0; i < components.size(); ++i) {
      for (std::size_t s = 0; s < 2 * kPoses && reference_holds(i); ++s) {
        const double t = s % 2 == 0 ? 0.0 : base::kPi / 2 / components[i].omega;
        const hydro::Wrench w = pressure.PressureWrench(poses[s / 2], rho_g, alone[i], t, nullptr, &scratch);
        e.force[i / lanes][l] += (w.force_B - exact_waves[i][s].force_B).squaredNorm() / (force2 * wrench2);
        e.moment[i / lanes][l] += (w.torque_B - exact_waves[i][s].torque_B).squaredNorm() / (moment2 * wrench2);
      }
      const double h = components[i].amplitude * pressure.LevelError(l, components[i].k, components[i].omega, m.equilibrium.pose,
                                                                      sea.MaxElevation(), sea.SignificantHeight() / 2);
      e.head[i / lanes][l] += 0.5 * h * h / (e.head_tolerance[i / lanes] * e.head_tolerance[i / lanes]);
    }
  }
  return e;
}

// The cheapest choice of a level per lane within every tolerance, the levels non-decreasing with k so
// that each level carries one band. The cost of a choice is what a step evaluates: for each lane its
// level's stations, and for each level in use kStationOverhead lanes' worth per station (its
// quadratics, its runs of groups). Minimising cost + lambda (sum of the three normalised errors) over
// the non-decreasing choices is a shortest path through (lane, level), solved lane by lane; lambda is
// bisected for the cheapest choice whose largest error sum is at most 1. Empty when no choice is
// within tolerance, not even every lane on its most exact level.
std::vector<std::size_t> CheapestLevels(const LevelErrors& e, const std::vector<int>& stations) {
  // bench/chop_bench.cpp, four seas of 64 components (4 to 254 stations, 64 to 1,636 station-lanes): a
  // step took 9.9 us + 0.024 us per station-lane + 0.14 us per station, least squares.
  constexpr double kStationOverhead = 6;
  const std::size_t lanes = e.force.size(), levels = stations.size();
  const auto error = [&](std::size_t j, std::size_t l) { return e.force[j][l] + e.moment[j][l] + e.head[j][l]; };
  const auto choose = [&](double lambda) {
    std::vector<std::vector<double>> best(lanes, std::vector<double>(levels));
    std::vector<std::vector<std::size_t>> from(lanes, std::vector<std::size_t>(levels, 0));
    for (std::size_t j = 0; j < lanes; ++j) {
      for (std::size_t l = 0; l < levels; ++l) {
        const double lane = stations[l] + lambda * error(j, l), open = kStationOverhead * stations[l];
        if (j == 0) {
          best[j][l] = open + lane;
          continue;
        }
        best[j][l] = best[j - 1][l] + lane;
        for (std::size_t p = 0; p < l; ++p) {
          if (best[j - 1][p] + open + lane < best[j][l]) {
            best[j][l] = best[j - 1][p] + open + lane;
            from[j][l] = p + 1;  // 0: the same level as the lane before
          }
        }
      }
    }
    std::vector<std::size_t> level(lanes);
    std::size_t l = static_cast<std::size_t>(std::min_element(best.back().begin(), best.back().end()) - best.back().begin());
    for (std::size_t j = lanes; j-- > 0;) {
      level[j] = l;
      if (j > 0 && from[j][l] > 0) l = from[j][l] - 1;
    }
    return level;
  };
  const auto worst = [&](const std::vector<std::size_t>& level) {
    double f = 0, m = 0, h = 0;
    for (std::size_t j = 0; j < lanes; ++j) {
      f += e.force[j][level[j]];
      m += e.moment[j][level[j]];
      h += e.head[j][level[j]];
    }
    return std::max({f, m, h});
  };
  double lo = 1e-6, hi = 1e12;
  if (lanes == 0 || worst(choose(hi)) > 1) return {};
  if (std::vector<std::size_t> cheapest = choose(lo); worst(cheapest) <= 1) return cheapest;
  for (int i = 0; i < 60; ++i) {
    const double mid = std::sqrt(lo * hi);
    (worst(choose(mid)) <= 1 ? hi : lo) = mid;
  }
  return choose(hi);
}

// The stations' (and the per-cluster fallback's) space-time expansions are reused over a lattice of
// spacing 0.1 / k_max (the sea's shortest wave, HullPressureIntegrator::SetReuse) and intervals of
// 0.25 / w: a station is then at most 0.087 rad of that wave's phase from its expansion's point, and an
// interval's ends 0.125 rad of w from its middle. The time terms left out of the model are k R (w dt)^2
// / 2 and (w dt)^3 / 6 of each component's amplitude, which both estimates bound component by component
// (LevelError, RelativeWaveModelError); w is the amplitude-weighted cubic mean frequency (sum a w^3 /
// sum a)^(1/3), the one at which the sea's (w dt)^3 terms add up as they would at one frequency. The
// levels are measured with the reuse on (the lattice offsets of the four poses, the time offsets of the
// quarter-period samples; the samples at t = 0 sit on an interval's middle).
// bench/chop_bench.cpp, Tp 1.5 s chop: with intervals of 0.25 / w_max, 8.4 of its 52 stations were
// summed a step, and it ran 115x against 66x every step; halving the lattice gave 83x, doubling it 130x
// with the moment error 1.41 % -> 1.67 %. With 0.25 / w (0.46 / w_max there): 5.0 summed a step, 130x,
// the moment error 1.42 % (Tp 2 s 136x -> 146x, 0.7 % -> 1.0 %; Tp 3 s with 256 components 179x ->
// 189x, 1.1 % -> 1.4 %). A regular wave's 0.25 / w is 0.25 / w_max: doubling its interval moved the
// Cummins RAO check (tests/experiments/rao_sweep_test.cpp) by 1 % in pitch at 4 rad/s, to 6.0 % off its
// frequency domain. Intervals of 1.0 / w_max sent Tp 1.5 s to 84 stations, 102x. The clusters took 0.25 / w_max
// until their estimate counted the time terms too: with 0.25 / w (0.46 / w_max) Tp 1 s ran at 18.4x
// against 14.3x, its force and moment 2.44 % and 4.12 % off the exact evaluation (2.43 %, 4.11 %).
struct Reuse {
  double lattice = 0, interval = 0;  // [m], [s]; 0: none (a sea without components)
};
// `per_k` and `per_w`: the lattice's spacing over the shortest wave's 1 / k_max and the interval over
// 1 / w.
Reuse ReuseFor(const hydro::LinearWaveField& sea, double per_k = 0.1, double per_w = 0.25) {
  const double k_max = MaxWaveNumber(sea), w = sea.MeanCubicFrequency();
  return k_max > 0 && w > 0 ? Reuse{per_k / k_max, per_w / w} : Reuse{};
}
// The per-cluster fallback's lattice and interval are coarser: its first-order expansions already
// reach a cluster's radius from their point, 0.030 m on the default SWATH, against the lattice's 0.0024 m
// half diagonal at 0.1 / k_max, and the offsets' error, though its estimate counts it whole, falls on
// every cluster in a random direction. bench/chop_bench.cpp, Tp 1 s chop (lattice per 1 / k_max,
// interval per 1 / w: real time, force / moment off the exact evaluation and off the resolved hull):
// 0.1, 0.25: 78x, 2.45 % / 3.99 %, 1.07 % / 1.43 %; 0.2, 0.25: 85x, 2.45 % / 3.96 %, 1.07 % / 1.40 %;
// 0.1, 0.5: 87x, 2.55 % / 4.01 %, 1.31 % / 1.57 %; 0.4, 0.5: 97x, 2.57 % / 4.02 %, 1.34 % / 1.60 %;
// 0.8, 0.5: 95x; 0.4, 0.6: 99x, 1.38 % / 1.72 % resolved; 0.1, 0.75: 1.94 % / 2.04 % resolved, 88x.
// At 0.4, 0.5 its estimate reads 0.0048 m of head against 0.0050 m (0.0045 m at 0.1, 0.25), and 20
// fresh sums a step against 41.
constexpr double kClusterLatticePerK = 0.4, kClusterIntervalPerW = 0.5;

// Levels of detail: 4 to 128 stations about 15 % apart, and one per group, each carrying a band of the
// components (k ascending, in lanes of four for the SIMD sums): the cheapest choice whose estimated
// force, moment and head errors are within tolerance (MeasureLevelErrors, CheapestLevels). The sizes
// are a trade of compile time for speed (bench/chop_bench.cpp, Tp 1.5 s / 2 s chop): doubling from 4,
// 53x / 65x; these 25, 62x / 81x, and 0.35 s to compile the default sea (3.3 s with 1,024 components).
// `tolerance` in head where the wrench errors are measured, `strict_tolerance` on lanes the head alone
// judges.
WaveModelChoice ChooseStations(const Model& m, const hydro::LinearWaveField& sea, double tolerance,
                               double strict_tolerance) {
  // Counts up to one station per group (a coarse mesh has fewer than 128 groups).
  const int groups = static_cast<int>(hydro::HullPressureIntegrator(m.hull_B, hydro::HullPressureIntegrator::kPerCluster).GroupCount());
  std::vector<hydro::WaveLevel> empty_levels;
  std::vector<int> stations;
  for (int n : {4, 5, 6, 7, 8, 9, 10, 12, 14, 16, 18, 20, 24, 28, 32, 36, 40, 48, 56, 64, 72, 80, 96, 112, 128}) {
    if (n < groups) stations.push_back(n);
  }
  stations.push_back(groups);
  for (int n : stations) empty_levels.push_back({n, 0, 0});
  auto pressure = std::make_shared<hydro::HullPressureIntegrator>(m.hull_B, empty_levels);
  const Reuse reuse = ReuseFor(sea);
  pressure->SetReuse(reuse.lattice, reuse.interval);
  const LevelErrors e = MeasureLevelErrors(*pressure, m, sea, tolerance, strict_tolerance);
  std::vector<std::size_t> level = CheapestLevels(e, stations);
  const bool within = !level.empty();
  if (!within) level.assign(e.force.size(), stations.size() - 1);
  const auto& components = sea.components();
  const std::size_t lanes = hydro::detail::ComponentArrays::kLanes;
  std::vector<std::pair<std::size_t, std::size_t>> bands(stations.size(), {0, 0});
  double force = 0, moment = 0, head = 0;
  for (std::size_t j = 0; j < level.size(); ++j) {
    auto& band = bands[level[j]];
    if (band.first == band.second) band.first = j * lanes;
    band.second = std::min(components.size(), (j + 1) * lanes);
    force += e.force[j][level[j]];
    moment += e.moment[j][level[j]];
    head += e.head[j][level[j]] * e.head_tolerance[j] * e.head_tolerance[j];
  }
  pressure->SetBands(bands);
  return {pressure, "stations", std::sqrt(head),
          {kWrenchTolerance * std::sqrt(force), kWrenchTolerance * std::sqrt(moment)}, within};
}

// Seas short for the groups: the field expanded about every cluster's centre (exact to first order
// there), or summed at every vertex a crest can reach (exactly what the reference evaluation does,
// leaving only the mesh's linear interpolation between vertices). The clusters are the cheaper (fewer
// points than vertices, and reused over time) and serve whenever their estimate is within tolerance;
// else the vertices, if their estimate sits well inside it: on facets long for the waves the vertices'
// interpolation integrates worse than the clusters' centred expansions (the box of
// tests/experiments/rao_sweep_test.cpp, 0.5 m facets, 15 % off in pitch with vertices at an estimate of
// 0.85 tolerance, within 4 % with clusters); else the clusters, out of tolerance.
// The estimates take the edges and radii of the part of the hull a crest can reach at rest: the dry
// deck's large facets make no error.
WaveModelChoice ChooseFallback(const hydro::TriangleMesh& hull, const hydro::Pose& rest, const hydro::LinearWaveField& sea,
                               double tolerance) {
  const double reach = sea.MaxElevation();
  // Below some depth even the shortest waves have decayed (e^{-kz}) enough for a group to take one
  // expansion: the shallowest depth where the group linearisation's RMS error is within tolerance;
  // and for a block of groups to take one second-order expansion, the stations' (sum a (k R)^3 / 6
  // e^{-k D}). Not first-order blocks: blocks of four groups (0.095 m on the default SWATH) linearised
  // below their own depth by the groups' estimate (0.05 m) ran Tp 1 s chop at 87x against 72x
  // (bench/chop_bench.cpp), but its force and moment 3.4 % and 4.8 % off the exact evaluation (2.4 %,
  // 3.9 %) and 2.5 % and 3.1 % off the resolved hull (1.0 %, 1.5 %): a first-order box's error in the
  // wrench outgrows the head estimate as the box grows. At half the tolerance (0.11 m) they gained
  // nothing.
  // The clusters' expansions are reused as the stations' are; each is then about a lattice point up to
  // half a cell's diagonal from the centre, which the estimates add to the boxes' radii, and over an
  // interval of time, whose terms they add too (ReuseFor): the coarse lattice and interval where the
  // estimate stays within tolerance with them, else the stations' (the 0.5 m facets of the box of
  // tests/experiments/rao_sweep_test.cpp, out of tolerance either way: its regular waves' k r (w t)^2 / 2
  // at the coarse interval's ends moved its pitch 13 % off the frequency domain at 6 rad/s).
  // The groups and clusters, and so the radii and edges, are the same in every mode.
  const hydro::HullPressureIntegrator shape(hull, hydro::HullPressureIntegrator::kPerCluster);
  const hydro::HullPressureIntegrator::Radii radii = shape.RadiiWithinReach(rest, reach);
  struct ClusterEstimate {
    Reuse reuse;
    hydro::DeepBoxDepths deep;
    double error = 0;  // [m of head]
  };
  const auto estimate = [&](const Reuse& reuse) {
    const double lattice_reach = hydro::HullPressureIntegrator::kReuseReachPerLattice * reuse.lattice;
    // The RMS head error at `depth` of an expansion reaching `second_order` (its cubic remainder) or
    // `first_order` (its quadratic one) from its point.
    const auto deep_error = [&](double second_order, double first_order, double depth) {
      double sum = 0;
      for (const auto& c : sea.components()) {
        const double e = c.amplitude * std::exp(-c.k * depth) *
                         hydro::RelativeWaveModelError(c.k, c.omega, second_order, first_order, reuse.interval);
        sum += 0.5 * e * e;
      }
      return std::sqrt(sum);
    };
    const auto deep_enough = [&](double second_order, double first_order) {
      double deep = 0;
      while (deep < 100 && deep_error(second_order, first_order, deep) > tolerance) deep += 0.01;
      return deep;
    };
    const double group_radius = radii.group + lattice_reach, block_radius = radii.block + lattice_reach;
    const hydro::DeepBoxDepths deep{deep_enough(0.0, group_radius), deep_enough(block_radius, 0.0)};
    const double error =
        std::max({hydro::RmsWaveModelError(sea.components(), 0.0, radii.cluster + lattice_reach, reuse.interval),
                  deep_error(0.0, group_radius, deep.group), deep_error(block_radius, 0.0, deep.block)});
    return ClusterEstimate{reuse, deep, error};
  };
  ClusterEstimate e = estimate(ReuseFor(sea, kClusterLatticePerK, kClusterIntervalPerW));
  if (e.error > tolerance) e = estimate(ReuseFor(sea));
  const auto clusters = [&] {
    auto per_cluster = std::make_shared<hydro::HullPressureIntegrator>(hull, hydro::HullPressureIntegrator::kPerCluster, e.deep);
    per_cluster->SetReuse(e.reuse.lattice, e.reuse.interval);
    return WaveModelChoice{per_cluster, "clusters", e.error, {}};
  };
  if (e.error <= tolerance) return clusters();
  const double vertex_error = hydro::RmsWaveModelError(sea.components(), 0.0, shape.EdgeLength(rest, reach) / 2);
  if (vertex_error <= 0.25 * tolerance) {
    return {std::make_shared<hydro::HullPressureIntegrator>(hull, hydro::HullPressureIntegrator::kPerVertex), "vertices",
            vertex_error, {}};
  }
  return clusters();
}

void ChooseWaveStations(Model& m, double ramp) {
  const auto* sea = dynamic_cast<const hydro::LinearWaveField*>(m.waves.get());
  if (!sea) {  // a wave field without components to estimate from: the default stations
    m.pressure = std::make_shared<hydro::HullPressureIntegrator>(m.hull_B);
    return;
  }
  // The tolerance in pressure head, a fraction of the sea's standard deviation: two tenths where the
  // head estimate alone judges (the fallbacks; the stations on lanes where the mesh is coarse for the
  // reference, MeasureLevelErrors), three tenths as the stations' backstop beside the force and moment
  // they are chosen on (two tenths sent Tp 1.5 s chop to 254 stations where 80 hold the moment within
  // 1.6 %; with four tenths Tp 1 s capsizes, bench/chop_bench.cpp).
  const double sigma = sea->SignificantHeight() / 4;
  m.wave_model_tolerance_m = 0.3 * sigma;
  WaveModelChoice choice = ChooseStations(m, *sea, m.wave_model_tolerance_m, 0.2 * sigma);
  if (!choice.within) {
    m.wave_model_tolerance_m = 0.2 * sigma;
    choice = ChooseFallback(m.hull_B, m.equilibrium.pose, *sea, m.wave_model_tolerance_m);
    m.warnings.push_back(choice.method == "vertices"
                             ? "the sea's short waves need the wave field at every hull vertex a crest can reach (of " +
                                   std::to_string(choice.pressure->VertexCount()) + "): slower"
                             : "the sea's short waves need the wave field at every hull cluster the crests near it can "
                               "reach (of " +
                                   std::to_string(choice.pressure->ClusterCount()) + "): slower");
  }
  const auto& chosen = choice.pressure;
  m.wave_method = choice.method;
  m.pressure = chosen;
  m.wave_stations = m.wave_method == "stations" ? static_cast<int>(chosen->StationCount()) : 0;
  if (m.wave_method == "stations") {
    for (std::size_t l = 0; l < chosen->LevelCount(); ++l) {
      const hydro::WaveLevel level = chosen->Level(l);
      if (level.begin < level.end) m.wave_levels.push_back({level.stations, static_cast<int>(level.end - level.begin)});
    }
  }
  m.wave_points = m.wave_method == "vertices"   ? static_cast<int>(chosen->VertexCount())
                  : m.wave_method == "clusters" ? static_cast<int>(chosen->ClusterCount())
                                                : 0;
  m.wave_model_error_m = choice.error;
  if (m.wave_method == "stations") {
    m.wave_estimated_error = choice.estimated;
    m.wave_wrench_tolerance = kWrenchTolerance;
  }
  m.wave_resolving_subdivisions = ResolvingSubdivisions(m, *chosen, *sea);
  const WaveErrors measured = MeasureWaveError(*chosen, m, *sea, SampleWaveStates(m, *sea, ramp, m.wave_resolving_subdivisions));
  m.wave_measured_error = measured.exact;
  m.wave_resolved_error = measured.resolved;
  m.wave_mesh_error = measured.mesh;
  if (std::max(measured.mesh.force, measured.mesh.moment) > kWrenchTolerance) {
    m.warnings.push_back("the hull mesh is coarse for the sea's short waves: the exact evaluation at its vertices is " +
                         scenario::FormatNumber(100 * measured.mesh.force, 2) + " % (force) and " +
                         scenario::FormatNumber(100 * measured.mesh.moment, 2) + " % (moment) off the hull subdivided " +
                         std::to_string(m.wave_resolving_subdivisions) + " times, the wave model " +
                         scenario::FormatNumber(100 * measured.resolved.force, 2) + " % and " +
                         scenario::FormatNumber(100 * measured.resolved.moment, 2) +
                         " %; refine the hull mesh for the waves' own force");
  }
  if (choice.error > m.wave_model_tolerance_m) {
    m.warnings.push_back("the sea's shortest waves (" + scenario::FormatNumber(2 * base::kPi / MaxWaveNumber(*sea), 3) +
                         " m) are short for the hull mesh: estimated RMS error " + scenario::FormatNumber(choice.error, 3) +
                         " m of pressure head, above the tolerance of " + scenario::FormatNumber(m.wave_model_tolerance_m, 3) +
                         " m (force and moment measured " + scenario::FormatNumber(100 * m.wave_measured_error.force, 2) +
                         " % and " + scenario::FormatNumber(100 * m.wave_measured_error.moment, 2) +
                         " % off the exact evaluation); narrow waves.band or refine the hull mesh");
  }
}

}  // namespace

std::shared_ptr<const hydro::WaveField> MakeWaveField(const scenario::Scenario& s, std::vector<std::string>* warnings) {
  const scenario::WavesSpec& w = s.environment.waves;
  const double g = s.environment.gravity, depth = s.environment.depth;
  std::vector<hydro::WaveComponent> components;
  double steepness = 0;  // H / lambda of the regular wave, Hs / lambda_p of a sea
  if (w.type == "regular") {
    const double omega = 2 * base::kPi / w.period;
    const double k = hydro::WaveNumber(omega, depth, g);
    components.push_back({w.height / 2, omega, k, w.direction, 0.0});
    steepness = w.height * k / (2 * base::kPi);
  } else if (w.type == "irregular") {
    hydro::SeaSpec sea = w.sea;
    sea.direction = w.direction;
    sea.seed = s.simulation.seed;
    components = hydro::DrawSea(sea, depth, g);
    if (sea.spectrum != "table") {
      steepness = sea.hs * hydro::WaveNumber(2 * base::kPi / sea.tp, depth, g) / (2 * base::kPi);
    }
  } else {
    return std::make_shared<hydro::CalmWater>();
  }
  // Linear (Airy) theory is an expansion in steepness; past 1/20 its error is no longer small, and
  // waves break near 1/7 (Michell 1893).
  if (warnings && steepness > 1.0 / 20) {
    warnings->push_back("the sea is steep for linear wave theory: steepness H/lambda = " + scenario::FormatNumber(steepness, 3) +
                        " (> 0.05; waves break near 0.14)");
  }
  // The sea is ramped in over w.ramp seconds (from rest, so no start-up transient): a run that ends
  // before it has built up has never met the sea its scenario names.
  if (warnings && s.simulation.duration < w.ramp) {
    std::string note = "the run (";
    note.append(scenario::FormatNumber(s.simulation.duration)).append(" s) ends before the waves' ramp (");
    note.append(scenario::FormatNumber(w.ramp)).append(" s, environment.waves.ramp_s): the sea has not built up");
    warnings->push_back(note);
  }
  return std::make_shared<hydro::LinearWaveField>(std::move(components), depth, w.ramp);
}

VesselGeometry BuildVesselGeometry(const scenario::VesselSpec& v) {
  VesselGeometry g;
  if (const auto* s = std::get_if<scenario::SwathHull>(&v.hull)) {
    g = BuildSwath(*s, v);
  } else if (const auto* b = std::get_if<scenario::BoxHull>(&v.hull)) {
    g.hull_V = hydro::MakeBox(Vec3(0, 0, -b->height / 2), Vec3(b->length, b->beam, b->height), b->per_edge);
  } else if (const auto* c = std::get_if<scenario::CylinderHull>(&v.hull)) {
    g.hull_V = hydro::MakeCylinder(Vec3::Zero(), Vec3(0, 0, -c->height), c->diameter / 2, c->around, c->along);
  } else if (const auto* m = std::get_if<scenario::MeshHull>(&v.hull)) {
    g.hull_V = BuildMeshHull(*m, &g.surface_parts);
  } else if (const auto* w = std::get_if<scenario::WigleyHull>(&v.hull)) {
    g.hull_V = hydro::MakeWigleyHull(w->length, w->beam, w->draft, w->depth, 0.0, w->along, w->down);
    AddWigleyStrips(*w, 0.0, g.cylinders_V);
  } else if (const auto* cat = std::get_if<scenario::CatamaranHull>(&v.hull)) {
    const scenario::WigleyHull& demi = cat->demihull;
    for (double side : {-1.0, 1.0}) {
      g.hull_V.Append(hydro::MakeWigleyHull(demi.length, demi.beam, demi.draft, demi.depth, side * cat->spacing / 2,
                                            demi.along, demi.down));
      AddWigleyStrips(demi, side * cat->spacing / 2, g.cylinders_V);
    }
    const Vec3 deck_size(cat->deck_length, cat->deck_width, cat->deck_thickness);
    const Vec3 deck_centre(0, 0, -demi.depth - cat->deck_thickness / 2);
    g.surface_parts = {{"hull", 0, kPvcColor}, {"deck", g.hull_V.triangles.size(), kPlywoodColor}};
    g.hull_V.Append(hydro::MakeBox(deck_centre, deck_size, 2));
    g.mass_V = hydro::SolidBox(v.deck_density * deck_size.prod(), deck_centre, deck_size);
  }
  g.mass_V = VesselMass(v, g.mass_V);
  return g;
}

namespace {

// The numbers of the run itself: constants, the clock, the seed, the release and the run driver's part.
void CompileSettings(const scenario::Scenario& s, Model& m, std::vector<scenario::Diagnostic>& problems) {
  m.rho = s.environment.water_density;
  m.g = s.environment.gravity;
  m.dt = s.simulation.dt;
  m.seed = s.simulation.seed;
  m.log_every = static_cast<int>(StepsPerPeriod(
      s.output.log_rate, m.dt,
      s.log_rate_mark.file.empty() ? scenario::SourceMark{s.path, 0, 0, "outputs.log_rate_hz"} : s.log_rate_mark,
      "outputs.log_rate_hz", problems));
  m.steps = static_cast<std::int64_t>(std::llround(s.simulation.duration / m.dt));
  m.initial_heave = s.initial.heave;
  m.initial_roll = s.initial.roll;
  m.initial_pitch = s.initial.pitch;
  m.initial_heading = s.initial.heading;

  RunConfig& r = m.run;
  r.name = s.name;
  r.scenario_path = s.path.empty() ? std::string() : std::filesystem::absolute(s.path).string();
  r.seed = s.simulation.seed;
  if (s.analysis.decay == "auto") {
    if (s.initial.heave != 0) r.decay = base::Dof::kHeave;
    else if (s.initial.roll != 0) r.decay = base::Dof::kRoll;
    else if (s.initial.pitch != 0) r.decay = base::Dof::kPitch;
  } else if (s.analysis.decay != "none") {
    r.decay = base::DofFromName(s.analysis.decay);
  }
  r.skip_cycles = s.analysis.skip_cycles;
  r.response_from_s = s.analysis.transient >= 0 ? s.analysis.transient : s.environment.waves.ramp + 10.0;
  r.radio = s.radio.enabled;
  r.nmea = s.nmea.enabled;
  r.stop_when_mission_done = s.simulation.stop_when_mission_done;
  r.sampling = s.environment.water_quality.enabled || r.radio || r.nmea;
  r.nmea_start_utc = s.nmea.start_utc;
  r.origin_height_m = s.environment.origin.height_m;
  r.lab_temperature_c = s.environment.water_quality.lab_temperature;
  r.acceptance_radius_m = s.autopilot.acceptance_radius;
  r.autopilot_mode = s.autopilot.mode;
  if (s.vessel.nomoto.K && s.vessel.nomoto.T) r.nomoto_first_order = std::array<double, 2>{*s.vessel.nomoto.K, *s.vessel.nomoto.T};
}

// A vessel that can be simulated at all: closed, with a positive mass and inertia.
void CheckVessel(const scenario::VesselSpec& v, const VesselGeometry& geometry, std::vector<scenario::Diagnostic>& problems) {
  const hydro::MeshClosure closure = hydro::CheckClosure(geometry.hull_V);
  if (!closure.closed()) {
    problems.push_back(AtVessel(v, "vessel.hull", "a closed (watertight) hull mesh",
                                std::to_string(closure.boundary_edges) + " open edges and " +
                                    std::to_string(closure.nonmanifold_edges) + " non-manifold edges"));
  }
  const hydro::MassProperties& mv = geometry.mass_V;
  if (mv.mass <= 0) {
    problems.push_back(AtVessel(v, "vessel.masses", "a vessel with a positive mass (masses, or mass_properties.mass_kg)",
                                scenario::FormatNumber(mv.mass) + " kg"));
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> inertia_check(mv.inertia_cg);
  if (mv.mass > 0 && inertia_check.eigenvalues().minCoeff() <= 0) {
    problems.push_back(AtVessel(v, "vessel.mass_properties", "a positive definite inertia tensor",
                                "smallest principal moment " + scenario::FormatNumber(inertia_check.eigenvalues().minCoeff()) +
                                    " kg m^2"));
  }
}

// The body frame: the hull, the reported points and the mass about the CG; what the renderer draws.
void PlaceAtCg(const scenario::VesselSpec& v, const VesselGeometry& geometry, Model& m) {
  const hydro::MassProperties& mv = geometry.mass_V;
  m.cg_V = mv.cg;
  m.hull_B = geometry.hull_V;
  m.hull_B.Transform(Mat3::Identity(), -mv.cg);
  for (const auto& p : m.hull_B.vertices) m.hull_radius = std::max(m.hull_radius, p.norm());
  // Reported points: the vessel's own, else bow and stern on the centreline at the top of the hull.
  if (v.points.empty()) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const auto& p : geometry.hull_V.vertices) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    m.points_B.push_back({"bow", Vec3(hi.x(), 0, lo.z()) - mv.cg});
    m.points_B.push_back({"stern", Vec3(lo.x(), 0, lo.z()) - mv.cg});
  }
  for (const auto& p : v.points) m.points_B.push_back({p.name, p.position_V - mv.cg});
  m.mass = mv;
  m.mass.cg = Vec3::Zero();
  m.surface_parts = geometry.surface_parts;
  m.mass_items_V = v.masses;
}

// The water around the hull: waves and the pressure integration that carries them, current, wind.
void CompileEnvironment(const scenario::Scenario& s, Model& m) {
  m.waves = MakeWaveField(s, &m.warnings);
  if (m.waves->IsCalm()) {
    m.pressure = std::make_shared<hydro::HullPressureIntegrator>(m.hull_B);
  } else {
    ChooseWaveStations(m, s.environment.waves.ramp);
  }
  const scenario::CurrentSpec& current = s.environment.current;
  m.current_N = Vec3(current.speed * std::cos(current.direction), current.speed * std::sin(current.direction), 0.0);
}

// Where it floats; throws when the loading sinks the hull.
void CompileHydrostatics(const scenario::VesselSpec& v, Model& m) {
  m.equilibrium = hydro::FindEquilibrium(m.hull_B, m.mass.mass, m.rho);
  if (!m.equilibrium.floats) {
    const double capacity = m.rho * m.equilibrium.hull_volume;
    scenario::SourceMark at = v.payload.mass > 0 ? v.payload_mark : v.mark;
    if (v.payload.mass <= 0) at.key_path = "vessel";
    throw scenario::InputError(
        {{at, "a loading the hull can float (at most " + scenario::FormatNumber(capacity) + " kg displaced when fully submerged)",
          "a vessel of " + scenario::FormatNumber(m.mass.mass) + " kg, which sinks", {}}});
  }
  m.hydrostatics = hydro::AnalyseHydrostatics(m.hull_B, m.equilibrium, m.rho, m.g);
  // A loading that floats but cannot stand upright is a scenario worth running (a capsize study), so it is
  // a warning, in every command's output and the run's summary, not an input error.
  if (m.hydrostatics.gm_transverse_m <= 0 || m.hydrostatics.gm_longitudinal_m <= 0) {
    std::string w = "negative metacentric height (GM transverse ";
    w.append(scenario::FormatNumber(m.hydrostatics.gm_transverse_m, 3)).append(" m, longitudinal ");
    w.append(scenario::FormatNumber(m.hydrostatics.gm_longitudinal_m, 3));
    w.append(" m): the vessel is unstable upright and will capsize");
    m.warnings.push_back(w);
  }
}

// M_RB, M_A (CompileHydrodynamics' with the vessel's own diagonal over it), their inverse and the
// natural periods.
void CompileInertia(const scenario::VesselSpec& v, Model& m) {
  m.rigid_body_mass.topLeftCorner<3, 3>() = m.mass.mass * Mat3::Identity();
  m.rigid_body_mass.bottomRightCorner<3, 3>() = m.mass.inertia_cg;
  for (int i = 0; i < 6; ++i) {
    if (v.added_mass[i]) m.added_mass(i, i) = *v.added_mass[i];
  }
  const Mat6 total = m.rigid_body_mass + m.added_mass;
  Eigen::LLT<Mat6> llt(total);
  if (llt.info() != Eigen::Success) {
    throw scenario::InputError({AtVessel(v, "vessel.added_mass", "added mass that keeps M_RB + M_A positive definite",
                                         "a matrix that is not")});
  }
  m.total_mass_inverse = llt.solve(Mat6::Identity());
  m.natural = EstimateNaturalPeriods(total, m.hydrostatics);
}

// Damping: quadratic from cross flow on the wetted cylinders; linear from the damping ratios of the
// restored DOFs and the time constants of the free ones; explicit values override both.
void CompileDamping(const scenario::DampingSpec& ds, const std::vector<hydro::SlenderCylinder>& wetted, Model& m) {
  const Mat6 total = m.rigid_body_mass + m.added_mass;
  m.damping.quadratic = hydro::CrossFlowQuadraticDamping(wetted, m.rho, ds.drag);
  for (int i = 0; i < 3; ++i) {
    const int restored = base::Index(base::kRestoredDofs[static_cast<std::size_t>(i)]);
    const int free = base::Index(base::kFreeDofs[static_cast<std::size_t>(i)]);
    m.damping.linear[restored] = hydro::LinearDampingFromRatio(ds.ratio[i], m.natural.stiffness[i], m.natural.inertia[i]);
    m.damping.linear[free] = total(free, free) / ds.time_constant[i];
  }
  // The other drag models replace the strips' quadratic terms of the DOFs they cover.
  if (ds.drag_model == "panels") {
    m.drag_model = Model::DragModel::kPanels;
    m.panel_drag = std::make_shared<hydro::PanelDrag>(m.hull_B, ds.drag.normal, ds.drag.skin_friction);
    m.damping.quadratic.setZero();
  } else if (ds.drag_model == "paper") {
    m.drag_model = Model::DragModel::kPaper;
    const hydro::UnderwaterProfile u = hydro::Underwater(m.hull_B, m.equilibrium.pose);
    m.paper_drag = {ds.drag.skin_friction, u.wetted_area, ds.drag.normal,
                    u.x_fore > u.x_aft ? u.lateral_area / (u.x_fore - u.x_aft) : 0.0, u.x_aft, u.x_fore};
    m.damping.quadratic[0] = m.damping.quadratic[1] = m.damping.quadratic[5] = 0;
  }
  for (int i = 0; i < 6; ++i) {
    if (ds.linear[i]) m.damping.linear[i] = *ds.linear[i];
    if (ds.quadratic[i]) m.damping.quadratic[i] = *ds.quadratic[i];
  }
}

void CompileWind(const scenario::Scenario& s, Model& m) {
  const scenario::WindSpec& ws = s.environment.wind;
  if (ws.speed <= 0) return;
  m.wind = std::make_shared<hydro::Wind>(ws.speed, ws.from, ws.gusts, ws.gust_components, s.simulation.seed);
  m.air_density = ws.air_density;
  m.wind_cd = ws.cd;
  m.dry = hydro::DryArea(m.hull_B, m.equilibrium.pose);
}

// The radio's configuration; the water-quality probes, the river's field and its bed.
void CompileSampling(const scenario::Scenario& s, Model& m) {
  std::vector<scenario::Diagnostic> problems;
  CompileProbes(s, m, problems);
  if (!problems.empty()) throw scenario::InputError(problems);
  m.sample_average_s = s.autopilot.sample_average;
  m.logger_enabled = s.environment.water_quality.enabled || s.radio.enabled || s.nmea.enabled;
  if (s.radio.enabled) {
    m.radio = std::make_shared<const scenario::RadioSpec>(s.radio);
    for (const std::string& w : RadioCapacityWarnings(s.radio)) m.warnings.push_back(w);
  }
}

// The strip-theory cylinders in the body frame, cut at the equilibrium waterline.
std::vector<hydro::SlenderCylinder> WettedCylindersAtCg(const VesselGeometry& geometry, const Model& m) {
  std::vector<hydro::SlenderCylinder> cylinders_B = geometry.cylinders_V;
  for (auto& c : cylinders_B) {
    c.start -= m.cg_V;
    c.end -= m.cg_V;
  }
  return WettedCylinders(cylinders_B, m.equilibrium.pose);
}

}  // namespace

std::shared_ptr<const Model> Compile(const scenario::Scenario& s) {
  auto model = std::make_shared<Model>();
  Model& m = *model;
  std::vector<scenario::Diagnostic> problems;
  CompileSettings(s, m, problems);
  const VesselGeometry geometry = BuildVesselGeometry(s.vessel);
  CheckVessel(s.vessel, geometry, problems);
  m.cg_V = geometry.mass_V.cg;
  CompileThrusters(s.vessel, m);
  CompileSensors(s, m, problems);
  CompileAutopilot(s, m, problems);
  if (!problems.empty()) throw scenario::InputError(problems);

  PlaceAtCg(s.vessel, geometry, m);
  CompileHydrostatics(s.vessel, m);  // the wave model's estimate takes the hull at rest
  CompileEnvironment(s, m);
  CompileSampling(s, m);
  const std::vector<hydro::SlenderCylinder> wetted = WettedCylindersAtCg(geometry, m);
  CompileHydrodynamics(s, geometry, wetted, m);
  CompileInertia(s.vessel, m);
  CompileDamping(s.vessel.damping, wetted, m);
  CompileWind(s, m);
  return model;
}

}  // namespace vesselsim::sim
