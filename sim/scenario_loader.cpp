#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "vesselsim/sim/scenario.hpp"
#include "vesselsim/sim/yaml_reader.hpp"

namespace vesselsim::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

// Parses YAML text, turning a syntax error into a diagnostic at its line and column.
YAML::Node ParseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({{{file, e.mark.line + 1, e.mark.column + 1, ""}, "valid YAML", "a syntax error: " + e.msg, {}}});
  }
}

std::string ReadFile(const std::string& path, const SourceMark& named_at) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{named_at, "a readable file", "'" + path + "' cannot be opened", {}}});
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  m.position = r.Vector3("position_m", Range{}, Vec3::Zero());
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
    const std::string file = hull.Text("file", "");
    if (file.empty()) {
      hull.Error("file", "the path of a closed mesh file (OBJ, STL, glTF)", "no value");
    } else {
      m.path = Resolve(file, m.path_mark.file);
      if (!fs::is_regular_file(m.path)) {
        hull.Error("file", "an existing mesh file", "'" + m.path + "' does not exist");
      }
    }
    m.scale = hull.Number("scale", Range::Positive(1e6), 1.0);
    m.axes = hull.Choice("axes", {"FLU", "FRD"}, "FLU");
    m.offset = hull.Vector3("offset_m", Range{}, Vec3::Zero());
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
  spec.direction = w.Number("direction_deg", Range::Between(-360, 360), 0.0) * kDeg;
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
  for (auto& point : v.MapList("points")) {
    NamedPoint p;
    p.name = point.Text("name", "");
    if (p.name.empty()) point.Error("name", "a name for the point", "no value");
    if (!point.Has("position_m")) point.Error("position_m", "a list of 3 numbers [x, y, z] in the vessel frame", "no value");
    p.position = point.Vector3("position_m", Range{}, Vec3::Zero());
    point.Finish();
    spec.points.push_back(p);
  }
  spec.payload_mark = v.MarkOf("payload");
  if (auto p = v.Map("payload")) {
    spec.payload_mark = p->MarkOf("mass_kg");
    spec.payload = ReadMassItem(*p, false);
    spec.payload.name = "payload";
  }
  if (auto mp = v.Map("mass_properties")) {
    spec.mass_override.mass = mp->OptionalNumber("mass_kg", Range::Positive(1e7));
    if (mp->Has("cg_m")) spec.mass_override.cg = mp->Vector3("cg_m", Range{}, Vec3::Zero());
    if (mp->Has("inertia_kgm2")) {
      spec.mass_override.inertia = mp->Vector3("inertia_kgm2", Range::Positive(1e9), Vec3::Ones());
    }
    mp->Finish();
  }
  if (auto am = v.Map("added_mass")) {
    spec.added_mass = ReadPerDof(*am, {"surge_kg", "sway_kg", "heave_kg", "roll_kgm2", "pitch_kgm2", "yaw_kgm2"},
                                 Range::NonNegative(1e9));
  }
  if (auto d = v.Map("damping")) {
    DampingSpec& ds = spec.damping;
    if (auto r = d->Map("ratio")) {
      ds.ratio[0] = r->Number("heave", Range::Between(0, 2), ds.ratio[0]);
      ds.ratio[1] = r->Number("roll", Range::Between(0, 2), ds.ratio[1]);
      ds.ratio[2] = r->Number("pitch", Range::Between(0, 2), ds.ratio[2]);
      r->Finish();
    }
    if (auto t = d->Map("time_constant_s")) {
      ds.time_constant[0] = t->Number("surge", Range::Positive(1e6), ds.time_constant[0]);
      ds.time_constant[1] = t->Number("sway", Range::Positive(1e6), ds.time_constant[1]);
      ds.time_constant[2] = t->Number("yaw", Range::Positive(1e6), ds.time_constant[2]);
      t->Finish();
    }
    if (auto l = d->Map("linear")) {
      ds.linear = ReadPerDof(*l, {"surge_Ns_m", "sway_Ns_m", "heave_Ns_m", "roll_Nms_rad", "pitch_Nms_rad",
                                  "yaw_Nms_rad"}, Range::NonNegative(1e9));
    }
    if (auto q = d->Map("quadratic")) {
      ds.quadratic = ReadPerDof(*q, {"surge_Ns2_m2", "sway_Ns2_m2", "heave_Ns2_m2", "roll_Nms2_rad2",
                                     "pitch_Nms2_rad2", "yaw_Nms2_rad2"}, Range::NonNegative(1e9));
    }
    if (auto c = d->Map("drag")) {
      ds.drag_model = c->Choice("model", {"strips", "panels", "paper"}, ds.drag_model);
      ds.drag.normal = c->Number("cd_normal", Range::NonNegative(10), ds.drag.normal);
      ds.drag.axial_end = c->Number("cd_axial_end", Range::NonNegative(10), ds.drag.axial_end);
      ds.drag.skin_friction = c->Number("skin_friction", Range::NonNegative(1), ds.drag.skin_friction);
      c->Finish();
    }
    d->Finish();
  }
  v.Finish();
  return spec;
}

YamlReader VesselReader(YamlReader& top, const YAML::Node& root, const std::string& file, Diagnostics& diag) {
  std::vector<YamlReader::Layer> layers;
  const YAML::Node vessel = root["vessel"];
  if (vessel && vessel.IsMap()) {
    layers.push_back({vessel, file});
    if (vessel["from"]) {
      const SourceMark at = YamlReader({{vessel, file}}, "vessel", diag).MarkOf("from");
      if (!vessel["from"].IsScalar()) {
        diag.Add({at, "the path of a vessel file", DescribeNode(vessel["from"]), {}});
      } else {
        const std::string base_path = Resolve(vessel["from"].Scalar(), file);
        const YAML::Node base = ParseYaml(ReadFile(base_path, at), base_path);
        if (!base.IsMap()) {
          diag.Add({{base_path, 1, 1, ""}, "a mapping describing a vessel", DescribeNode(base), {}});
        } else {
          layers.push_back({base, base_path});
        }
      }
    }
  } else {
    top.Error("vessel", "a mapping describing the vessel (or naming one with 'from:')", DescribeNode(vessel));
    layers.push_back({YAML::Node(YAML::NodeType::Map), file});
  }
  YamlReader reader(std::move(layers), "vessel", diag);
  reader.Known("from");  // consumed above
  return reader;
}

}  // namespace

Scenario LoadScenarioFromString(const std::string& text, const std::string& path) {
  const YAML::Node root = ParseYaml(text, path);
  if (!root.IsMap()) {
    throw InputError({{{path, 1, 1, ""}, "a scenario mapping (name, vessel, simulation, ...)", DescribeNode(root), {}}});
  }
  Diagnostics diag;
  Scenario s;
  s.path = path;
  YamlReader top({{root, path}}, "", diag);
  s.name = top.Text("name", fs::path(path).stem().string());
  s.description = top.Text("description", "");
  top.Known("vessel");  // its content is read through `vessel` below
  YamlReader vessel = VesselReader(top, root, path, diag);
  s.vessel = ReadVessel(vessel);
  if (auto e = top.Map("environment")) {
    s.environment.water_density = e->Number("water_density_kg_m3", Range::Between(500, 2000), s.environment.water_density);
    s.environment.gravity = e->Number("gravity_m_s2", Range::Positive(100), s.environment.gravity);
    s.environment.depth = e->Number("depth_m", Range::Positive(12000), s.environment.depth);
    if (auto w = e->Map("waves")) s.environment.waves = ReadWaves(*w);
    if (auto wind = e->Map("wind")) {
      WindSpec& ws = s.environment.wind;
      ws.speed = wind->Number("speed_m_s", Range::NonNegative(60));
      ws.from = wind->Number("from_deg", Range::Between(-360, 360), 0.0) * kDeg;
      ws.gusts = wind->Choice("gusts", {"harris", "none"}, "harris") == "harris";
      ws.gust_components = wind->Integer("gust_components", 1, 1024, ws.gust_components);
      ws.air_density = wind->Number("air_density_kg_m3", {0.5, 2.0, false, false}, ws.air_density);
      ws.cd = wind->Number("cd", Range::NonNegative(5), ws.cd);
      wind->Finish();
    }
    if (auto c = e->Map("current")) {
      s.environment.current.speed = c->Number("speed_m_s", Range::NonNegative(10));
      s.environment.current.direction = c->Number("direction_deg", Range::Between(-360, 360), 0.0) * kDeg;
      c->Finish();
    }
    e->Finish();
  }
  if (auto i = top.Map("initial")) {
    s.initial.heave = i->Number("heave_m", Range::Between(-100, 100), 0.0);
    s.initial.roll = i->Number("roll_deg", {-90, 90, true, true}, 0.0) * kDeg;
    s.initial.pitch = i->Number("pitch_deg", {-90, 90, true, true}, 0.0) * kDeg;
    s.initial.heading = i->Number("heading_deg", Range::Between(-360, 360), 0.0) * kDeg;
    i->Finish();
  }
  if (auto sim = top.Map("simulation")) {
    s.dt_mark = sim->MarkOf("dt_s");
    s.simulation.dt = sim->Number("dt_s", {0, 0.1, true, false}, s.simulation.dt);
    s.simulation.duration = sim->Number("duration_s", Range::Positive(1e7), s.simulation.duration);
    s.simulation.seed = static_cast<std::uint64_t>(sim->Number("seed", Range::Between(0, 9.007199254740992e15), 1));
    sim->Finish();
  }
  if (auto o = top.Map("outputs")) {
    s.log_rate_mark = o->MarkOf("log_rate_hz");
    s.output.log_rate = o->Number("log_rate_hz", Range::Positive(1e6), s.output.log_rate);
    o->Finish();
  }
  if (auto a = top.Map("analysis")) {
    s.analysis.decay = a->Choice("decay", {"auto", "heave", "roll", "pitch", "none"}, s.analysis.decay);
    s.analysis.skip_cycles = a->Integer("skip_cycles", 0, 100, 0);
    s.analysis.transient = a->Number("transient_s", Range::NonNegative(1e6), -1.0);
    a->Finish();
  }
  top.Finish();
  diag.ThrowIfAny();
  return s;
}

Scenario LoadScenario(const std::string& path) {
  return LoadScenarioFromString(ReadFile(path, {path, 0, 0, ""}), path);
}

}  // namespace vesselsim::sim
