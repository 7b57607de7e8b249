#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include <GeographicLib/LocalCartesian.hpp>

#include "vesselsim/controllers/local_tangent_plane.hpp"
#include "vesselsim/scenario/scenario.hpp"
#include "mesh_file.hpp"
#include "yaml_reader.hpp"
#include "hydrodynamics_spec_reader.hpp"
#include "scenario_overrides.hpp"
#include "vesselsim/base/units.hpp"

namespace vesselsim::scenario {
namespace {

namespace fs = std::filesystem;
using base::kDegToRad;

std::string Resolve(const std::string& relative, const std::string& against_file) {
  const fs::path p(relative);
  if (p.is_absolute()) return p.string();
  return (fs::path(against_file).parent_path() / p).lexically_normal().string();
}

PerDof ReadPerDof(YamlReader& r, const std::array<const char*, 6>& keys, const Range& range) {
  PerDof out;
  for (int i = 0; i < 6; ++i) out[i] = r.OptionalNumber(keys[i], range);
  r.Finish();
  return out;
}

MassItem ReadMassItem(YamlReader& r, bool named) {
  MassItem m;
  if (named) m.name = r.Text("name", "");
  m.mass = named ? r.Number("mass_kg", Range::Positive(1e6)) : r.Number("mass_kg", Range::NonNegative(1e6));
  if (!r.Has("position_m")) r.Error("position_m", "a list of 3 numbers [x, y, z] in the vessel frame", "no value");
  m.position_V = r.Vector3("position_m", Range{}, Vec3::Zero());
  m.size = r.Vector3("size_m", Range::NonNegative(100), Vec3::Zero());
  r.Finish();
  return m;
}

SwathHull ReadSwath(YamlReader& hull) {
  SwathHull s;
  if (auto p = hull.Map("pontoons")) {
    s.pontoon_diameter = p->Number("diameter_m", Range::Positive(10));
    s.pontoon_length = p->Number("length_m", Range::Positive(100));
    s.pontoon_spacing = p->Number("spacing_m", Range::Positive(100));
    s.pontoon_wall = p->Number("wall_m", Range::Positive(1));
    p->Finish();
    if (s.pontoon_wall * 2 >= s.pontoon_diameter) {
      p->Error("wall_m", "a wall thinner than half the diameter (" + std::to_string(s.pontoon_diameter / 2) + " m)",
               std::to_string(s.pontoon_wall));
    }
    if (s.pontoon_spacing <= s.pontoon_diameter) {
      p->Error("spacing_m", "a centre-to-centre spacing larger than the diameter", std::to_string(s.pontoon_spacing));
    }
  } else {
    hull.Error("pontoons", "a mapping with diameter_m, length_m, spacing_m, wall_m", "no value");
  }
  if (auto st = hull.Map("struts")) {
    s.strut_diameter = st->Number("diameter_m", Range::Positive(10));
    s.strut_wall = st->Number("wall_m", Range::Positive(1));
    s.strut_height = st->Number("height_m", Range::Positive(100));
    s.strut_x = st->NumberList("x_m", Range{}, {});
    if (s.strut_x.empty()) st->Error("x_m", "a list of strut positions along each pontoon", "no value");
    for (double x : s.strut_x) {
      if (std::abs(x) + s.strut_diameter / 2 > s.pontoon_length / 2) {
        st->Error("x_m", "strut positions within the pontoon length (|x| + radius <= " +
                             std::to_string(s.pontoon_length / 2) + " m)", std::to_string(x));
      }
    }
    st->Finish();
    if (s.strut_wall * 2 >= s.strut_diameter) {
      st->Error("wall_m", "a wall thinner than half the diameter (" + FormatNumber(s.strut_diameter / 2) + " m)",
                FormatNumber(s.strut_wall));
    }
    if (s.strut_diameter > s.pontoon_diameter) {
      st->Error("diameter_m", "a strut no wider than the pontoon (" + std::to_string(s.pontoon_diameter) + " m)",
                std::to_string(s.strut_diameter));
    }
  } else {
    hull.Error("struts", "a mapping with diameter_m, wall_m, height_m, x_m", "no value");
  }
  if (auto d = hull.Map("deck")) {
    s.deck_length = d->Number("length_m", Range::Positive(100));
    s.deck_width = d->Number("width_m", Range::Positive(100));
    s.deck_thickness = d->Number("thickness_m", Range::Positive(1));
    d->Finish();
  } else {
    hull.Error("deck", "a mapping with length_m, width_m, thickness_m", "no value");
  }
  if (auto m = hull.Map("mesh")) {
    s.around = m->Integer("around", 8, 256, s.around);
    s.max_edge = m->Number("max_edge_m", Range::Positive(10), s.max_edge);
    m->Finish();
  }
  return s;
}

WigleyHull ReadWigley(YamlReader& r) {
  WigleyHull w;
  w.length = r.Number("length_m", Range::Positive(1000));
  w.beam = r.Number("beam_m", Range::Positive(1000));
  w.draft = r.Number("draft_m", Range::Positive(1000));
  w.depth = r.Number("depth_m", Range::Positive(1000));
  w.along = r.Integer("along", 4, 512, w.along);
  w.down = r.Integer("down", 2, 512, w.down);
  if (w.draft >= w.depth) r.Error("draft_m", "a design draft below the deck (< depth_m = " + std::to_string(w.depth) + ")",
                                  std::to_string(w.draft));
  return w;
}

HullSpec ReadHull(YamlReader& hull) {
  const std::string type = hull.Choice("type", {"swath", "box", "cylinder", "mesh", "wigley", "catamaran"}, "");
  if (!hull.Has("type")) hull.Error("type", "one of swath, box, cylinder, mesh, wigley, catamaran", "no value");
  HullSpec spec;
  if (type == "swath") {
    spec = ReadSwath(hull);
  } else if (type == "box") {
    BoxHull b;
    b.length = hull.Number("length_m", Range::Positive(1000));
    b.beam = hull.Number("beam_m", Range::Positive(1000));
    b.height = hull.Number("height_m", Range::Positive(1000));
    b.per_edge = hull.Integer("per_edge", 1, 64, b.per_edge);
    spec = b;
  } else if (type == "cylinder") {
    CylinderHull c;
    c.diameter = hull.Number("diameter_m", Range::Positive(1000));
    c.height = hull.Number("height_m", Range::Positive(1000));
    c.around = hull.Integer("around", 8, 512, c.around);
    c.along = hull.Integer("along", 1, 512, c.along);
    spec = c;
  } else if (type == "wigley") {
    spec = ReadWigley(hull);
  } else if (type == "catamaran") {
    CatamaranHull c;
    if (auto d = hull.Map("demihull")) {
      c.demihull = ReadWigley(*d);
      d->Finish();
    } else {
      hull.Error("demihull", "a mapping with length_m, beam_m, draft_m, depth_m", "no value");
    }
    c.spacing = hull.Number("spacing_m", Range::Positive(1000));
    if (c.spacing <= c.demihull.beam) hull.Error("spacing_m", "demihulls apart (spacing > beam)", std::to_string(c.spacing));
    if (auto d = hull.Map("deck")) {
      c.deck_length = d->Number("length_m", Range::Positive(1000));
      c.deck_width = d->Number("width_m", Range::Positive(1000));
      c.deck_thickness = d->Number("thickness_m", Range::Positive(1));
      d->Finish();
    } else {
      hull.Error("deck", "a mapping with length_m, width_m, thickness_m", "no value");
    }
    spec = c;
  } else if (type == "mesh") {
    MeshHull m;
    m.path_mark = hull.MarkOf("file");
    const auto max_triangles = static_cast<std::size_t>(
        hull.Integer("max_triangles", 4, 50000000, static_cast<int>(kDefaultMaxTriangles)));
    const std::string file = hull.Text("file", "");
    if (file.empty()) {
      hull.Error("file", "the path of a closed mesh file (OBJ, STL, glTF)", "no value");
    } else {
      m.path = Resolve(file, m.path_mark.file);
      std::error_code ec;
      if (!fs::is_regular_file(m.path, ec)) {
        hull.Error("file", "an existing mesh file", MissingFile(m.path, ec));
      } else {
        try {
          auto loaded = std::make_shared<LoadedMesh>();
          loaded->mesh = LoadMeshFile(m.path, m.path_mark, &loaded->parts, max_triangles);
          m.loaded = std::move(loaded);
        } catch (const InputError& e) {
          for (const Diagnostic& d : e.diagnostics()) hull.diagnostics().Add(d);
        }
      }
    }
    m.scale = hull.Number("scale", Range::Positive(1e6), 1.0);
    m.axes = hull.Choice("axes", {"FLU", "FRD"}, "FLU");
    m.offset_V = hull.Vector3("offset_m", Range{}, Vec3::Zero());
    spec = m;
  }
  hull.Finish();
  return spec;
}

WavesSpec ReadWaves(YamlReader& w) {
  WavesSpec spec;
  spec.mark = w.Mark();
  spec.type = w.Choice("type", {"none", "regular", "irregular"}, "none");
  if (!w.Has("type")) w.Error("type", "one of none, regular, irregular", "no value");
  spec.direction = w.Number("direction_deg", Range::Between(-360, 360), 0.0) * kDegToRad;
  spec.ramp = w.Number("ramp_s", Range::NonNegative(3600), spec.ramp);
  hydro::SeaSpec& sea = spec.sea;
  if (spec.type == "regular") {
    spec.height = w.Number("height_m", Range::Positive(20));
    spec.period = w.Number("period_s", {0.2, 60, false, false});
  } else if (spec.type == "irregular") {
    sea.spectrum = w.Choice("spectrum", {"jonswap", "pierson_moskowitz", "table"}, "jonswap");
    if (sea.spectrum == "table") {
      if (auto t = w.Map("table")) {
        sea.table_omega = t->NumberList("omega_rad_s", Range::Positive(100), {});
        sea.table_density = t->NumberList("density_m2_s_rad", Range::NonNegative(100), {});
        if (sea.table_omega.size() < 2) t->Error("omega_rad_s", "a list of at least 2 increasing frequencies", "fewer");
        if (sea.table_omega.size() != sea.table_density.size()) {
          t->Error("density_m2_s_rad", "as many densities as frequencies (" + std::to_string(sea.table_omega.size()) + ")",
                   std::to_string(sea.table_density.size()));
        }
        for (std::size_t i = 1; i < sea.table_omega.size(); ++i) {
          if (!(sea.table_omega[i] > sea.table_omega[i - 1])) {
            t->Error("omega_rad_s", "strictly increasing frequencies", "a list that is not");
            break;
          }
        }
        t->Finish();
      } else {
        w.Error("table", "a mapping with omega_rad_s and density_m2_s_rad lists", "no value");
      }
    } else {
      sea.hs = w.Number("hs_m", Range::Positive(20));
      sea.tp = w.Number("tp_s", {0.5, 30, false, false});
      sea.gamma = w.Number("gamma", Range::Between(1, 10), sea.gamma);
      const auto band = w.NumberList("band", Range::Positive(20), {sea.omega_min_factor, sea.omega_max_factor});
      if (band.size() != 2 || !(band[0] < band[1])) {
        w.Error("band", "[low, high] multiples of the peak frequency, low < high", "another list");
      } else {
        sea.omega_min_factor = band[0];
        sea.omega_max_factor = band[1];
      }
    }
    sea.spreading = w.Number("spreading_s", Range::Between(0, 100), 0.0);
    sea.components = w.Integer("components", 1, 1024, sea.components);
  }
  w.Finish();
  return spec;
}

// A name that must be one of `known` (a thruster, a sensor); unknown ones get a "did you mean".
void CheckName(YamlReader& r, const std::string& key, const std::string& name, const std::vector<std::string>& known,
               const std::string& what) {
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list, closest;
  std::size_t best = 1000;
  for (const auto& k : known) {
    list += (list.empty() ? "" : ", ") + k;
    const std::size_t d = EditDistance(name, k);
    if (d < best) best = d, closest = k;
  }
  r.Error(key, "the name of a " + what + " (" + (list.empty() ? std::string("none defined") : list) + ")",
          "'" + name + "'", best <= 3 ? "did you mean '" + closest + "'?" : "");
}

ThrusterMountSpec ReadThruster(YamlReader& r) {
  ThrusterMountSpec t;
  t.mark = r.Mark();
  t.name = r.Text("name", "");
  if (t.name.empty()) r.Error("name", "a name for the thruster", "no value");
  t.model = r.Choice("model", {"btd150", "t200", "custom"}, "btd150");
  t.spec = t.model == "t200" ? hydro::T200Spec() : hydro::Btd150Spec();
  if (!r.Has("position_m")) r.Error("position_m", "a list of 3 numbers [x, y, z] in the vessel frame", "no value");
  t.position_V = r.Vector3("position_m", Range::Between(-100, 100), Vec3::Zero());
  t.azimuth = r.Number("azimuth_deg", Range::Between(-180, 180), 0.0) * kDegToRad;
  t.spin = r.Integer("spin", -1, 1, 1);
  if (t.spin == 0) r.Error("spin", "1 (right-handed propeller) or -1 (left-handed)", "0");
  hydro::ThrusterSpec& s = t.spec;
  s.name = t.name;
  s.diameter = r.Number("diameter_m", Range::Positive(2), s.diameter);
  s.kt_forward = r.Number("kt_forward", Range::Positive(2), s.kt_forward);
  s.kt_reverse = r.Number("kt_reverse", Range::Positive(2), s.kt_reverse);
  s.kq = r.Number("kq", Range::NonNegative(1), s.kq);
  s.max_rps = r.Number("max_rps", Range::Positive(1000), s.max_rps);
  s.time_constant = r.Number("time_constant_s", Range::NonNegative(10), s.time_constant);
  const auto pwm = r.NumberList("pwm_range_us", Range::Between(500, 2500), {s.pwm_min, s.pwm_neutral, s.pwm_max});
  const auto band = r.NumberList("deadband_us", Range::Between(500, 2500), {s.deadband_low, s.deadband_high});
  if (pwm.size() != 3 || !(pwm[0] < pwm[1] && pwm[1] < pwm[2])) {
    r.Error("pwm_range_us", "[min, neutral, max] pulse widths in increasing order", "another list");
  } else if (band.size() != 2 || !(pwm[0] < band[0] && band[0] <= pwm[1] && pwm[1] <= band[1] && band[1] < pwm[2])) {
    r.Error("deadband_us", "[low, high] around the neutral pulse width, inside the PWM range", "another list");
  } else {
    s.pwm_min = pwm[0], s.pwm_neutral = pwm[1], s.pwm_max = pwm[2];
    s.deadband_low = band[0], s.deadband_high = band[1];
  }
  if (auto table = r.Map("table")) {
    s.table_pwm = table->NumberList("pwm_us", Range::Between(500, 2500), {});
    s.table_thrust = table->NumberList("thrust_N", Range::Between(-1e4, 1e4), {});
    if (s.table_pwm.size() < 2 || s.table_pwm.size() != s.table_thrust.size()) {
      table->Error("thrust_N", "as many thrusts as pulse widths (at least 2)", std::to_string(s.table_thrust.size()));
    }
    for (std::size_t i = 1; i < s.table_pwm.size() && i < s.table_thrust.size(); ++i) {
      if (!(s.table_pwm[i] > s.table_pwm[i - 1]) || s.table_thrust[i] < s.table_thrust[i - 1]) {
        table->Error("pwm_us", "increasing pulse widths with non-decreasing thrust", "a table that is not");
        break;
      }
    }
    table->Finish();
  } else if (t.model == "custom") {
    s.table_pwm.clear(), s.table_thrust.clear();
  }
  r.Finish();
  return t;
}

// A sensor's rate [Hz], with its mark kept for the whole-multiple-of-dt check in Compile.
double ReadRate(YamlReader& r, double fallback, SourceMark& mark) {
  mark = r.MarkOf("rate_hz");
  return r.Number("rate_hz", Range::Positive(1000), fallback);
}

SensorsSpec ReadSensors(YamlReader& r) {
  SensorsSpec s;
  if (auto g = r.Map("gps")) {
    s.gps.enabled = g->Boolean("enabled", true);
    s.gps.rate = ReadRate(*g, s.gps.rate, s.gps.rate_mark);
    s.gps.noise = g->Number("noise_m", Range::NonNegative(100), s.gps.noise);
    s.gps.correlation_time = g->Number("correlation_time_s", Range::NonNegative(1e5), s.gps.correlation_time);
    s.gps.antenna_V = g->Vector3("antenna_m", Range::Between(-100, 100), s.gps.antenna_V);
    g->Finish();
  }
  if (auto c = r.Map("compass")) {
    s.compass.enabled = c->Boolean("enabled", true);
    s.compass.rate = ReadRate(*c, s.compass.rate, s.compass.rate_mark);
    s.compass.noise = c->Number("noise_deg", Range::NonNegative(90), s.compass.noise / kDegToRad) * kDegToRad;
    s.compass.bias = c->Number("bias_deg", Range::Between(-180, 180), 0.0) * kDegToRad;
    s.compass.mounting = c->Number("mounting_deg", Range::Between(-180, 180), 0.0) * kDegToRad;
    c->Finish();
  }
  if (auto i = r.Map("imu")) {
    s.imu.enabled = i->Boolean("enabled", true);
    s.imu.rate = ReadRate(*i, s.imu.rate, s.imu.rate_mark);
    s.imu.gyro_noise = i->Number("gyro_noise_deg_s", Range::NonNegative(100), s.imu.gyro_noise / kDegToRad) * kDegToRad;
    s.imu.gyro_bias = i->Number("gyro_bias_deg_s", Range::Between(-100, 100), 0.0) * kDegToRad;
    i->Finish();
  }
  r.Finish();
  return s;
}

// autopilot.mission: waypoints checked against the mission's range from the origin.
void ReadMission(YamlReader& m, const OriginSpec& origin, AutopilotSpec& a) {
  a.acceptance_radius = m.Number("acceptance_radius_m", Range::Positive(1e4), a.acceptance_radius);
  a.leg_timeout = m.Number("leg_timeout_s", Range::Positive(1e7), a.leg_timeout);
  a.max_range = m.Number("max_range_m", Range::Positive(1e6), a.max_range);
  a.return_home = m.Boolean("return_home", true);
  a.sample_average = m.Number("sample_average_s", Range::Positive(3600), a.sample_average);
  const controllers::LocalTangentPlane plane(origin.latitude_rad, origin.longitude_rad);
  for (auto& w : m.MapList("waypoints")) {
    WaypointSpec wp;
    wp.mark = w.Mark();
    wp.name = w.Text("name", "waypoint_" + std::to_string(a.waypoints.size() + 1));
    wp.latitude_rad = w.Number("latitude_deg", Range::Between(-90, 90)) * kDegToRad;
    wp.longitude_rad = w.Number("longitude_deg", Range::Between(-180, 180)) * kDegToRad;
    wp.hold = w.Number("hold_s", Range::NonNegative(1e6), 0.0);
    const double range = plane.NorthEast(wp.latitude_rad, wp.longitude_rad).norm();
    if (range > a.max_range) {
      w.Error("latitude_deg", "a waypoint within mission.max_range_m = " + std::to_string(static_cast<int>(a.max_range)) +
                                  " m of the origin (environment.origin)",
              std::to_string(static_cast<long>(range)) + " m away", "check the sign and order of latitude/longitude");
    }
    w.Finish();
    a.waypoints.push_back(wp);
  }
  if (a.waypoints.empty()) m.Error("waypoints", "a list of waypoints with latitude_deg, longitude_deg", "none");
  m.Finish();
}

// autopilot.firmware: the path must exist here; what it holds is checked when the model compiles
// (sim/autopilot_compiler.cpp: an AVR ELF for the ATmega2560, or a sketch that builds).
void ReadFirmware(YamlReader& r, AutopilotSpec& a) {
  a.firmware_mark = r.MarkOf("firmware");
  const std::string file = r.Text("firmware", "");
  if (file.empty()) return;
  a.firmware = Resolve(file, a.firmware_mark.file);
  std::error_code ec;
  if (!fs::exists(a.firmware, ec)) {
    r.Error("firmware", "an ELF built for the ATmega2560 or an Arduino sketch folder", MissingFile(a.firmware, ec));
  }
  if (a.mode == "manoeuvre") {
    r.Error("mode", "heading or mission with a firmware (the sketch flies those two: its mode switch)", "manoeuvre");
  }
}

// The autopilot section; thruster and sensor names are checked against the vessel.
AutopilotSpec ReadAutopilot(YamlReader& r, const VesselSpec& vessel, const OriginSpec& origin) {
  AutopilotSpec a;
  a.enabled = true;
  a.mark = r.Mark();
  a.rate = ReadRate(r, a.rate, a.rate_mark);
  a.mode = r.Choice("mode", {"heading", "mission", "manoeuvre"}, a.mode);
  a.heading_sensor = r.Text("heading_sensor", a.heading_sensor);
  CheckName(r, "heading_sensor", a.heading_sensor, {"compass", "gps"}, "heading sensor");
  a.rate_sensor = r.Text("rate_sensor", a.rate_sensor);
  CheckName(r, "rate_sensor", a.rate_sensor, {"imu", "compass"}, "yaw-rate sensor");
  std::vector<std::string> thruster_names;
  for (const auto& t : vessel.thrusters) thruster_names.push_back(t.name);
  a.thrusters = r.TextList("thrusters");
  for (const auto& name : a.thrusters) CheckName(r, "thrusters", name, thruster_names, "thruster of the vessel");
  if (vessel.thrusters.empty()) r.Error("mode", "a vessel with thrusters (vessel.thrusters) to drive", "none");
  if (auto h = r.Map("heading")) {
    const Range gain = Range::Between(-1e6, 1e6);
    a.kp = h->OptionalNumber("kp", gain);
    a.ki = h->OptionalNumber("ki", gain);
    a.kd = h->OptionalNumber("kd", gain);
    if (a.kp || a.ki || a.kd) {
      a.kp = a.kp.value_or(0), a.ki = a.ki.value_or(0), a.kd = a.kd.value_or(0);
    }
    a.wn = h->Number("wn_rad_s", Range::Positive(100), a.wn);
    a.zeta = h->Number("zeta", Range::Positive(10), a.zeta);
    a.derivative_filter = h->Number("derivative_filter_s", Range::NonNegative(10), a.derivative_filter);
    h->Finish();
  }
  if (!a.kp && !(vessel.nomoto.K && vessel.nomoto.T)) {
    r.Error("heading", "gains kp, ki, kd, or a vessel with a Nomoto model (vessel.nomoto K, T) to design them on",
            "neither", "identify one with `vesselsim manoeuvre step SCENARIO`");
  }
  a.cruise_surge = r.Number("cruise_surge_N", Range::NonNegative(1e5), a.cruise_surge);
  if (auto g = r.Map("guidance")) {
    a.lookahead = g->Number("lookahead_m", Range::Positive(1e4), a.lookahead);
    a.slow_radius = g->Number("slow_radius_m", Range::Positive(1e4), a.slow_radius);
    a.hold_gain = g->Number("hold_gain_N_m", Range::NonNegative(1e5), a.hold_gain);
    a.hold_damping = g->Number("hold_damping_Ns_m", Range::NonNegative(1e5), a.hold_damping);
    g->Finish();
  }
  for (auto& step : r.MapList("heading_steps")) {
    AutopilotSpec::Step st;
    st.t = step.Number("t_s", Range::NonNegative(1e7));
    st.heading = step.Number("heading_deg", Range::Between(-360, 360)) * kDegToRad;
    step.Finish();
    a.heading_steps.push_back(st);
  }
  if (auto m = r.Map("mission")) {
    ReadMission(*m, origin, a);
  } else if (a.mode == "mission") {
    r.Error("mission", "a mission with waypoints for mode: mission", "no value");
  }
  if (auto m = r.Map("manoeuvre")) {
    a.manoeuvre = m->Choice("type", {"step", "zigzag", "turn"}, a.manoeuvre);
    a.manoeuvre_start = m->Number("start_s", Range::NonNegative(1e6), a.manoeuvre_start);
    a.delta = m->Number("delta_deg", {0, 35, true, false}, a.delta / kDegToRad) * kDegToRad;
    a.switch_heading = m->Number("switch_heading_deg", {0, 180, true, true}, a.switch_heading / kDegToRad) * kDegToRad;
    m->Finish();
  }
  ReadFirmware(r, a);
  r.Finish();
  return a;
}

// A set of water-quality parameters; `absolute` values get their physical ranges (pH 0-14,
// concentrations >= 0), gradients and rates any sign.
void ReadWaterSample(YamlReader& r, hydro::WaterSample& s, bool absolute, double scale = 1.0) {
  const auto& names = hydro::WaterParameterNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    Range range{};
    if (absolute) {
      range = names[i] == "ph" ? Range::Between(0, 14)
              : names[i] == "temperature_c" ? Range::Between(-5, 60)
              : names[i] == "do_mg_l" ? Range::Between(0, 25)
                                      : Range::NonNegative(1e6);
    }
    hydro::Parameter(s, i) = r.Number(names[i], range, hydro::Parameter(s, i) * scale) / scale;
  }
  r.Finish();
}

std::vector<double> ReadPerParameter(YamlReader& r, double scale) {
  hydro::WaterSample zero;
  for (std::size_t i = 0; i < hydro::WaterParameterNames().size(); ++i) hydro::Parameter(zero, i) = 0;
  ReadWaterSample(r, zero, false, scale);
  std::vector<double> out;
  for (std::size_t i = 0; i < hydro::WaterParameterNames().size(); ++i) out.push_back(hydro::Parameter(zero, i));
  return out;
}

// A position given as north_m/east_m or latitude_deg/longitude_deg (through the origin).
Eigen::Vector2d ReadPlace(YamlReader& r, const OriginSpec& origin) {
  if (r.Has("latitude_deg") || r.Has("longitude_deg")) {
    const double lat = r.Number("latitude_deg", Range::Between(-90, 90)), lon = r.Number("longitude_deg", Range::Between(-180, 180));
    const GeographicLib::LocalCartesian plane(origin.latitude_rad / kDegToRad, origin.longitude_rad / kDegToRad, origin.height_m);
    double e = 0, n = 0, u = 0;
    plane.Forward(lat, lon, origin.height_m, e, n, u);
    return {n, e};
  }
  return {r.Number("north_m", Range::Between(-1e5, 1e5), 0.0), r.Number("east_m", Range::Between(-1e5, 1e5), 0.0)};
}

WaterQualityEnvSpec ReadWaterQuality(YamlReader& w, const OriginSpec& origin) {
  WaterQualityEnvSpec q;
  q.enabled = true;
  hydro::WaterQualitySpec& f = q.field;
  if (auto b = w.Map("background")) ReadWaterSample(*b, f.background, true);
  if (auto g = w.Map("gradient_north_per_m")) f.gradient_north = ReadPerParameter(*g, 1.0);
  if (auto g = w.Map("gradient_east_per_m")) f.gradient_east = ReadPerParameter(*g, 1.0);
  if (auto g = w.Map("rate_per_hour")) {
    f.rate = ReadPerParameter(*g, 1.0);
    for (double& x : f.rate) x /= 3600.0;
  }
  f.mixing_depth = w.Number("mixing_depth_m", Range::Positive(100), f.mixing_depth);
  f.transverse_diffusion = w.Number("transverse_diffusion_m2_s", Range::Positive(100), f.transverse_diffusion);
  q.lab_temperature = w.Number("lab_temperature_c", Range::Between(0, 50), q.lab_temperature);
  for (auto& o : w.MapList("outfalls")) {
    hydro::Outfall out;
    out.name = o.Text("name", "outfall_" + std::to_string(f.outfalls.size() + 1));
    out.position_N = ReadPlace(o, origin);
    out.discharge = o.Number("discharge_m3_s", Range::Positive(1000));
    out.effluent = f.background;
    if (auto e = o.Map("effluent")) ReadWaterSample(*e, out.effluent, true);
    o.Finish();
    f.outfalls.push_back(out);
  }
  w.Finish();
  return q;
}

ProbeSpec ReadProbe(YamlReader& r) {
  ProbeSpec p;
  p.mark = r.Mark();
  p.name = r.Text("name", "");
  if (p.name.empty()) r.Error("name", "a name for the probe", "no value");
  p.kind = r.Choice("kind", {"ph", "ec", "temperature", "do", "turbidity", "depth"}, "");
  if (p.kind.empty()) r.Error("kind", "one of ph, ec, temperature, do, turbidity, depth", "no value");
  if (!r.Has("position_m")) r.Error("position_m", "a list of 3 numbers [x, y, z] in the vessel frame", "no value");
  p.position_V = r.Vector3("position_m", Range::Between(-100, 100), Vec3::Zero());
  p.rate = ReadRate(r, p.rate, p.rate_mark);
  p.time_constant = r.Number("time_constant_s", Range::NonNegative(3600), p.time_constant);
  p.noise = r.Number("noise", Range::NonNegative(1e6), 0.0);
  p.resolution = r.Number("resolution", Range::NonNegative(1e6), 0.0);
  p.offset = r.Number("offset", Range::Between(-1e6, 1e6), 0.0);
  p.drift_per_hour = r.Number("drift_per_hour", Range::Between(-1e6, 1e6), 0.0);
  r.Finish();
  return p;
}

// vessel.damping: ratios and time constants the compiler turns into coefficients, explicit
// coefficients that override them, and the drag model.
void ReadDamping(YamlReader& d, DampingSpec& ds) {
  if (auto r = d.Map("ratio")) {
    ds.ratio[0] = r->Number("heave", Range::Between(0, 2), ds.ratio[0]);
    ds.ratio[1] = r->Number("roll", Range::Between(0, 2), ds.ratio[1]);
    ds.ratio[2] = r->Number("pitch", Range::Between(0, 2), ds.ratio[2]);
    r->Finish();
  }
  if (auto t = d.Map("time_constant_s")) {
    ds.time_constant[0] = t->Number("surge", Range::Positive(1e6), ds.time_constant[0]);
    ds.time_constant[1] = t->Number("sway", Range::Positive(1e6), ds.time_constant[1]);
    ds.time_constant[2] = t->Number("yaw", Range::Positive(1e6), ds.time_constant[2]);
    t->Finish();
  }
  if (auto l = d.Map("linear")) {
    ds.linear = ReadPerDof(*l, {"surge_Ns_m", "sway_Ns_m", "heave_Ns_m", "roll_Nms_rad", "pitch_Nms_rad",
                                "yaw_Nms_rad"}, Range::NonNegative(1e9));
  }
  if (auto q = d.Map("quadratic")) {
    ds.quadratic = ReadPerDof(*q, {"surge_Ns2_m2", "sway_Ns2_m2", "heave_Ns2_m2", "roll_Nms2_rad2",
                                   "pitch_Nms2_rad2", "yaw_Nms2_rad2"}, Range::NonNegative(1e9));
  }
  if (auto c = d.Map("drag")) {
    ds.drag_model = c->Choice("model", {"strips", "panels", "paper"}, ds.drag_model);
    ds.drag.normal = c->Number("cd_normal", Range::NonNegative(10), ds.drag.normal);
    ds.drag.axial_end = c->Number("cd_axial_end", Range::NonNegative(10), ds.drag.axial_end);
    ds.drag.skin_friction = c->Number("skin_friction", Range::NonNegative(1), ds.drag.skin_friction);
    c->Finish();
  }
  d.Finish();
}

NamedPoint ReadNamedPoint(YamlReader& point) {
  NamedPoint p;
  p.name = point.Text("name", "");
  if (p.name.empty()) point.Error("name", "a name for the point", "no value");
  if (!point.Has("position_m")) point.Error("position_m", "a list of 3 numbers [x, y, z] in the vessel frame", "no value");
  p.position_V = point.Vector3("position_m", Range{}, Vec3::Zero());
  point.Finish();
  return p;
}

VesselSpec ReadVessel(YamlReader& v) {
  VesselSpec spec;
  spec.mark = v.Mark();
  spec.name = v.Text("name", "vessel");
  if (auto hull = v.Map("hull")) {
    spec.hull = ReadHull(*hull);
  } else {
    v.Error("hull", "a mapping with the hull's type and dimensions", "no value");
  }
  if (auto m = v.Map("materials")) {
    spec.pvc_density = m->Number("pvc_density_kg_m3", Range::Positive(20000), spec.pvc_density);
    spec.deck_density = m->Number("deck_density_kg_m3", Range::Positive(20000), spec.deck_density);
    m->Finish();
  }
  for (auto& item : v.MapList("masses")) spec.masses.push_back(ReadMassItem(item, true));
  for (auto& t : v.MapList("thrusters")) {
    spec.thrusters.push_back(ReadThruster(t));
    for (std::size_t i = 0; i + 1 < spec.thrusters.size(); ++i) {
      if (spec.thrusters[i].name == spec.thrusters.back().name) t.Error("name", "a name no other thruster has", "'" + spec.thrusters.back().name + "' again");
    }
  }
  if (auto sensors = v.Map("sensors")) spec.sensors = ReadSensors(*sensors);
  for (auto& p : v.MapList("probes")) {
    spec.probes.push_back(ReadProbe(p));
    for (std::size_t i = 0; i + 1 < spec.probes.size(); ++i) {
      if (spec.probes[i].name == spec.probes.back().name) p.Error("name", "a name no other probe has", "'" + spec.probes.back().name + "' again");
    }
  }
  if (auto n = v.Map("nomoto")) {
    spec.nomoto.mark = n->Mark();
    spec.nomoto.K = n->Number("K_rad_s_per_Nm", Range::Between(-1e3, 1e3));
    spec.nomoto.T = n->Number("T_s", Range::Positive(1e4));
    n->Finish();
  }
  for (auto& point : v.MapList("points")) spec.points.push_back(ReadNamedPoint(point));
  spec.payload_mark = v.MarkOf("payload");
  if (auto p = v.Map("payload")) {
    spec.payload_mark = p->MarkOf("mass_kg");
    spec.payload = ReadMassItem(*p, false);
    spec.payload.name = "payload";
  }
  if (auto mp = v.Map("mass_properties")) {
    spec.mass_override.mass = mp->OptionalNumber("mass_kg", Range::Positive(1e7));
    if (mp->Has("cg_m")) spec.mass_override.cg_V = mp->Vector3("cg_m", Range{}, Vec3::Zero());
    if (mp->Has("inertia_kgm2")) {
      spec.mass_override.inertia = mp->Vector3("inertia_kgm2", Range::Positive(1e9), Vec3::Ones());
    }
    mp->Finish();
  }
  if (auto am = v.Map("added_mass")) {
    spec.added_mass = ReadPerDof(*am, {"surge_kg", "sway_kg", "heave_kg", "roll_kgm2", "pitch_kgm2", "yaw_kgm2"},
                                 Range::NonNegative(1e9));
  }
  if (auto d = v.Map("damping")) ReadDamping(*d, spec.damping);
  spec.hydrodynamics = ReadHydrodynamicsSpec(v);
  v.Finish();
  return spec;
}

// The vessel files named by `vessel.from`, each layer under the one that names it: a vessel file may
// itself start `from:` another (a variant of a base boat), followed until a file names none. A file
// met twice is a cycle, reported at the `from:` that closes it. Absent layers where `from:` is not a
// path or a file is not a mapping (both reported).
std::vector<YamlReader::Layer> VesselFileLayers(const YAML::Node& vessel, const std::string& file, Diagnostics& diag) {
  std::vector<YamlReader::Layer> layers;
  std::set<std::string> visited{CanonicalName(file)};
  YAML::Node naming;
  naming.reset(vessel);
  std::string naming_file = file;
  while (naming["from"]) {
    const SourceMark at = YamlReader({{naming, naming_file}}, "vessel", diag).MarkOf("from");
    if (!naming["from"].IsScalar()) {
      diag.Add({at, "the path of a vessel file", DescribeNode(naming["from"]), {}});
      break;
    }
    const std::string base_path = Resolve(naming["from"].Scalar(), naming_file);
    if (!visited.insert(CanonicalName(base_path)).second) {
      diag.Add({at, "a chain of vessel files that ends", "'" + base_path + "' named again (a cycle)", {}});
      break;
    }
    const YAML::Node base = ParseYaml(ReadFile(base_path, at), base_path);
    if (!base.IsMap()) {
      diag.Add({{base_path, 1, 1, ""}, "a mapping describing a vessel", DescribeNode(base), {}});
      break;
    }
    ReportDuplicateKeys(base, base_path, diag);
    layers.push_back({base, base_path});
    naming.reset(base);  // rebinds the handle; `naming = base` would overwrite the node it refers to
    naming_file = base_path;
  }
  return layers;
}

// The reader of `vessel`: the scenario's mapping over the vessel file it names with `from:`, with the
// overrides of vessel keys set into whichever layer owns their section.
YamlReader VesselReader(YamlReader& top, const YAML::Node& root, const std::string& file, OverrideSet& overrides,
                        Diagnostics& diag) {
  std::vector<YamlReader::Layer> layers;
  const YAML::Node vessel = root["vessel"];
  if (vessel && vessel.IsMap()) {
    layers.push_back({vessel, file});
    for (auto& base : VesselFileLayers(vessel, file, diag)) layers.push_back(std::move(base));
    std::vector<YAML::Node> nodes;
    for (const auto& layer : layers) nodes.push_back(layer.node);
    for (const Override& o : overrides.list) {
      if (OverrideIsUnder(o, "vessel") && o.key != "vessel.from") ApplyOverride(nodes, "vessel", o, overrides.marks, overrides.problems);
    }
  } else {
    top.Error("vessel", "a mapping describing the vessel (or naming one with 'from:')", DescribeNode(vessel));
    layers.push_back({YAML::Node(YAML::NodeType::Map), file});
  }
  YamlReader reader(std::move(layers), "vessel", diag);
  reader.Known("from");  // consumed above, in every layer
  return reader;
}

// environment.bathymetry: the river's bed, across a channel through a centre line.
void ReadBathymetry(YamlReader& b, const OriginSpec& origin, WaterQualityEnvSpec& q) {
  hydro::Bathymetry& bed = q.bathymetry;
  q.has_bathymetry = true;
  bed.centre_N = ReadPlace(b, origin);
  bed.direction = b.Number("direction_deg", Range::Between(-360, 360), 0.0) * kDegToRad;
  bed.half_width = b.Number("half_width_m", Range::Positive(1e5), bed.half_width);
  bed.max_depth = b.Number("max_depth_m", Range::NonNegative(1e4), bed.max_depth);
  bed.bank_depth = b.Number("bank_depth_m", Range::NonNegative(1e4), bed.bank_depth);
  bed.minimum = b.Number("minimum_m", Range::NonNegative(1e4), bed.minimum);
  b.Finish();
}

WindSpec ReadWind(YamlReader& wind) {
  WindSpec ws;
  ws.speed = wind.Number("speed_m_s", Range::NonNegative(60));
  ws.from = wind.Number("from_deg", Range::Between(-360, 360), 0.0) * kDegToRad;
  ws.gusts = wind.Choice("gusts", {"harris", "none"}, "harris") == "harris";
  ws.gust_components = wind.Integer("gust_components", 1, 1024, ws.gust_components);
  ws.air_density = wind.Number("air_density_kg_m3", {0.5, 2.0, false, false}, ws.air_density);
  ws.cd = wind.Number("cd", Range::NonNegative(5), ws.cd);
  wind.Finish();
  return ws;
}

// The environment section. The origin is read first: the water-quality field, the bed and the
// radio's shore station may be placed by latitude and longitude through it.
EnvironmentSpec ReadEnvironment(YamlReader& e) {
  EnvironmentSpec env;
  env.water_density = e.Number("water_density_kg_m3", Range::Between(500, 2000), env.water_density);
  env.gravity = e.Number("gravity_m_s2", Range::Positive(100), env.gravity);
  env.depth = e.Number("depth_m", Range::Positive(12000), env.depth);
  if (auto o = e.Map("origin")) {
    env.origin.latitude_rad = o->Number("latitude_deg", Range::Between(-89, 89)) * kDegToRad;
    env.origin.longitude_rad = o->Number("longitude_deg", Range::Between(-180, 180)) * kDegToRad;
    env.origin.height_m = o->Number("height_m", Range::Between(-500, 9000), env.origin.height_m);
    o->Finish();
  }
  if (auto w = e.Map("waves")) env.waves = ReadWaves(*w);
  if (auto q = e.Map("water_quality")) {
    // The bed is a sibling section (environment.bathymetry) kept in the same struct.
    const bool bathymetry = env.water_quality.has_bathymetry;
    const hydro::Bathymetry bed = env.water_quality.bathymetry;
    env.water_quality = ReadWaterQuality(*q, env.origin);
    env.water_quality.has_bathymetry = bathymetry;
    env.water_quality.bathymetry = bed;
  }
  if (auto b = e.Map("bathymetry")) ReadBathymetry(*b, env.origin, env.water_quality);
  if (auto wind = e.Map("wind")) env.wind = ReadWind(*wind);
  if (auto c = e.Map("current")) {
    env.current.speed = c->Number("speed_m_s", Range::NonNegative(10));
    env.current.direction = c->Number("direction_deg", Range::Between(-360, 360), 0.0) * kDegToRad;
    c->Finish();
  }
  e.Finish();
  return env;
}

InitialSpec ReadInitial(YamlReader& i) {
  InitialSpec initial;
  initial.heave = i.Number("heave_m", Range::Between(-100, 100), 0.0);
  initial.roll = i.Number("roll_deg", {-90, 90, true, true}, 0.0) * kDegToRad;
  initial.pitch = i.Number("pitch_deg", {-90, 90, true, true}, 0.0) * kDegToRad;
  initial.heading = i.Number("heading_deg", Range::Between(-360, 360), 0.0) * kDegToRad;
  i.Finish();
  return initial;
}

// The step's mark is kept for the sensor-rate checks in Compile.
SimulationSpec ReadSimulation(YamlReader& sim, SourceMark& dt_mark, SourceMark& stop_mark) {
  SimulationSpec spec;
  dt_mark = sim.MarkOf("dt_s");
  stop_mark = sim.MarkOf("stop");
  spec.stop_when_mission_done = sim.Choice("stop", {"duration", "mission_done"}, "duration") == "mission_done";
  spec.dt = sim.Number("dt_s", {0, 0.1, true, false}, spec.dt);
  spec.duration = sim.Number("duration_s", Range::Positive(1e7), spec.duration);
  // Up to 2^53, where doubles still hold every whole number; a fraction would be cut silently.
  const double seed = sim.Number("seed", Range::Between(0, 9.007199254740992e15), 1);
  if (seed != std::floor(seed)) {
    sim.Error("seed", "a whole number in [0, 9.0072e+15]", FormatNumber(seed));
  }
  spec.seed = static_cast<std::uint64_t>(seed);
  sim.Finish();
  return spec;
}

OutputSpec ReadOutputs(YamlReader& o, SourceMark& log_rate_mark) {
  OutputSpec spec;
  log_rate_mark = o.MarkOf("log_rate_hz");
  spec.log_rate = o.Number("log_rate_hz", Range::Positive(1e6), spec.log_rate);
  o.Finish();
  return spec;
}

AnalysisSpec ReadAnalysis(YamlReader& a) {
  AnalysisSpec spec;
  spec.decay = a.Choice("decay", {"auto", "heave", "roll", "pitch", "none"}, spec.decay);
  spec.skip_cycles = a.Integer("skip_cycles", 0, 100, 0);
  spec.transient = a.Number("transient_s", Range::NonNegative(1e6), -1.0);
  a.Finish();
  return spec;
}

// The radio section; the shore station may be placed through the environment's origin.
RadioSpec ReadRadio(YamlReader& r, const OriginSpec& origin) {
  RadioSpec radio;
  radio.enabled = r.Boolean("enabled", true);
  radio.baud = r.Number("baud", Range::Between(300, 1e7), radio.baud);
  radio.sample_bytes = r.Integer("sample_bytes", 8, 100000, radio.sample_bytes);
  radio.telemetry_bytes = r.Integer("telemetry_bytes", 8, 100000, radio.telemetry_bytes);
  radio.telemetry_rate = r.Number("telemetry_hz", Range::NonNegative(1000), radio.telemetry_rate);
  radio.range = r.Number("range_m", Range::Positive(1e6), radio.range);
  radio.range_width = r.Number("range_width_m", Range::Positive(1e6), radio.range_width);
  radio.latency = r.Number("latency_s", Range::NonNegative(60), radio.latency);
  radio.retry = r.Number("retry_s", Range::Positive(3600), radio.retry);
  for (auto& o : r.MapList("outages")) {
    radio.outages.push_back({o.Number("start_s", Range::NonNegative(1e7)), o.Number("duration_s", Range::Positive(1e7))});
    o.Finish();
  }
  if (auto sh = r.Map("shore")) {
    const Eigen::Vector2d p = ReadPlace(*sh, origin);
    radio.shore_N = Vec3(p.x(), p.y(), 0);
    sh->Finish();
  }
  r.Finish();
  return radio;
}

NmeaSpec ReadNmea(YamlReader& n) {
  NmeaSpec nmea;
  nmea.enabled = n.Boolean("enabled", true);
  nmea.start_utc = n.Text("start_utc", nmea.start_utc);
  n.Finish();
  return nmea;
}

RenderSpec ReadRender(YamlReader& r) {
  RenderSpec render;
  render.frames = r.Boolean("frames", true);
  render.camera_mark = r.MarkOf("camera");
  render.camera = r.Text("camera", render.camera);
  render.width = r.Integer("width_px", 16, 8192, render.width);
  render.height = r.Integer("height_px", 16, 8192, render.height);
  render.fps = r.Number("fps", {0, 120, true, false}, render.fps);
  render.video = r.Boolean("video", true);
  r.Finish();
  return render;
}

// The document itself, which must be a mapping: nothing else can be read from it.
YAML::Node ParseScenarioRoot(const std::string& text, const std::string& path) {
  YAML::Node root = ParseYaml(text, path);
  if (!root.IsMap()) {
    throw InputError({{{path, 1, 1, ""}, "a scenario mapping (name, vessel, simulation, ...)", DescribeNode(root), {}}});
  }
  return root;
}

// The name is the default run folder, runs/<name>: one plain folder name, never a path out of runs/.
void CheckRunName(YamlReader& top, const std::string& name) {
  const bool plain = !name.empty() && name != "." && name != ".." && name.find_first_of("/\\") == std::string::npos &&
                     name.front() != '.' && name.size() <= 200;
  if (!plain) top.Error("name", "a plain folder name for runs/<name> (no '/', not empty, not starting with '.')", "'" + name + "'");
}

// The overrides set into the root, all but the vessel's own keys: those go into the vessel's layers
// once `from:` (which an override may change) has named its file.
void ApplyRootOverrides(YAML::Node& root, OverrideSet& overrides) {
  std::vector<YAML::Node> layers{root};
  for (const Override& o : overrides.list) {
    if (!OverrideIsUnder(o, "vessel") || o.key == "vessel.from") ApplyOverride(layers, "", o, overrides.marks, overrides.problems);
  }
}

}  // namespace

// The stages in the order they report: the overrides, the vessel (over its `from:` file), then each
// top-level section by its own reader, every problem collected and thrown together at the end. Checks
// that span sections run inside the reader of the later section, against what the earlier ones read:
// the autopilot against the vessel's thrusters and Nomoto model, positions by latitude and longitude
// against the environment's origin.
Scenario LoadScenarioFromString(const std::string& text, const std::string& path, const std::vector<Override>& overrides) {
  YAML::Node root = ParseScenarioRoot(text, path);
  OverrideSet set{overrides, {}, {}};
  ApplyRootOverrides(root, set);
  Diagnostics diag;
  Scenario s;
  s.path = path;
  YamlReader top({{root, path}}, "", diag);
  ReportDuplicateKeys(root, path, diag);
  s.name = top.Text("name", fs::path(path).stem().string());
  CheckRunName(top, s.name);
  s.description = top.Text("description", "");
  top.Known("vessel");  // its content is read through `vessel` below
  YamlReader vessel = VesselReader(top, root, path, set, diag);
  s.vessel = ReadVessel(vessel);
  if (auto e = top.Map("environment")) s.environment = ReadEnvironment(*e);
  if (auto i = top.Map("initial")) s.initial = ReadInitial(*i);
  if (auto sim = top.Map("simulation")) s.simulation = ReadSimulation(*sim, s.dt_mark, s.stop_mark);
  if (auto o = top.Map("outputs")) s.output = ReadOutputs(*o, s.log_rate_mark);
  if (auto a = top.Map("analysis")) s.analysis = ReadAnalysis(*a);
  if (auto a = top.Map("autopilot")) s.autopilot = ReadAutopilot(*a, s.vessel, s.environment.origin);
  if (s.simulation.stop_when_mission_done && !(s.autopilot.enabled && s.autopilot.mode == "mission")) {
    diag.Add({s.stop_mark, "stop: mission_done only with an autopilot in mode: mission (or stop: duration)",
              s.autopilot.enabled ? "autopilot.mode: " + s.autopilot.mode : "no autopilot", {}});
  }
  if (auto r = top.Map("radio")) s.radio = ReadRadio(*r, s.environment.origin);
  if (auto n = top.Map("nmea")) s.nmea = ReadNmea(*n);
  if (auto r = top.Map("render")) s.render = ReadRender(*r);
  top.Finish();
  set.ThrowIfAny(diag);
  return s;
}

Scenario LoadScenario(const std::string& path, const std::vector<Override>& overrides) {
  return LoadScenarioFromString(ReadFile(path, {path, 0, 0, ""}), path, overrides);
}

}  // namespace vesselsim::scenario
