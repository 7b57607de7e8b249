// Reads a sweep file (sweep_spec.hpp) with the scenario loader's reader, so its errors read the same.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>

#include "vesselsim/scenario/sweep_spec.hpp"
#include "yaml_reader.hpp"

namespace vesselsim::scenario {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxValuesPerAxis = 100000;
constexpr std::size_t kMaxRuns = 1000000;  // a sweep beyond this is a mistake, not a plan

// A value as YAML text, as an override carries it: scalars as written, collections in flow style.
std::string YamlText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

// The shortest text that reads back as the same double ("0.5", not "0.50000000000000000").
std::string ShortestText(double v) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

// splitmix64 (Steele, Lea and Flood 2014): the draws are the same on every machine and library,
// which std::uniform_real_distribution does not promise.
struct Draws {
  std::uint64_t state;
  double Uniform() {  // [0, 1)
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  double Normal() {  // Box-Muller
    const double u = 1.0 - Uniform(), v = Uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * 3.14159265358979323846 * v);
  }
};

// {from, to, count}: evenly spaced, both ends included.
std::vector<std::string> RangeValues(YamlReader& r) {
  const double from = r.Number("from", Range{});
  const double to = r.Number("to", Range{});
  const int count = r.Integer("count", 1, kMaxValuesPerAxis, 2);
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) {
    out.push_back(ShortestText(count == 1 ? from : from + (to - from) * i / (count - 1)));
  }
  return out;
}

// {random: uniform | log_uniform | normal, min, max | mean, std, count}: draws from the sweep's seed.
std::vector<std::string> RandomValues(YamlReader& r, Draws& draws) {
  const std::string kind = r.Choice("random", {"uniform", "log_uniform", "normal"}, "uniform");
  const int count = r.Integer("count", 1, kMaxValuesPerAxis, 1);
  double a = 0, b = 1;
  if (kind == "normal") {
    a = r.Number("mean", Range{});
    b = r.Number("std", Range::NonNegative());
  } else {
    const Range range = kind == "log_uniform" ? Range::Positive() : Range{};
    a = r.Number("min", range);
    b = r.Number("max", range);
    if (b < a) r.Error("max", "a number >= min (" + FormatNumber(a) + ")", FormatNumber(b));
  }
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) {
    const double u = draws.Uniform();
    double v = a + (b - a) * u;
    if (kind == "log_uniform") v = a * std::pow(b / a, u);
    if (kind == "normal") v = a + b * draws.Normal();
    out.push_back(ShortestText(v));
  }
  return out;
}

// One entry of `axes:`: a list of values, a range, or random draws.
SweepAxis ReadAxis(const YamlReader& axes, const std::string& key, const YAML::Node& value, Draws& draws) {
  const std::string path = "axes." + key;
  SweepAxis axis{key, {}, axes.MarkAt(value, path)};
  if (value.IsSequence()) {
    for (const YAML::Node& v : value) axis.values.push_back(YamlText(v));
  } else if (value.IsMap()) {
    YamlReader r({{value, axes.file()}}, path, axes.diagnostics());
    axis.values = value["random"] ? RandomValues(r, draws) : RangeValues(r);
    r.Finish();
  } else {
    axes.diagnostics().Add({axis.mark, "a list of values, {from, to, count} or {random, min, max, count}", DescribeNode(value), {}});
    return axis;
  }
  if (axis.values.empty()) axes.diagnostics().Add({axis.mark, "at least one value", "an empty axis", {}});
  if (axis.values.size() > static_cast<std::size_t>(kMaxValuesPerAxis)) {
    axes.diagnostics().Add({axis.mark, "at most " + std::to_string(kMaxValuesPerAxis) + " values", std::to_string(axis.values.size()), {}});
  }
  return axis;
}

void ReadAxes(YamlReader& top, SweepSpec& s, Draws& draws) {
  const auto node = top.RawNode("axes");
  if (!node || !node->IsMap() || node->size() == 0) {
    top.Error("axes", "a mapping of scenario keys to their values (at least one)", node ? DescribeNode(*node) : "no value");
    return;
  }
  for (const auto& entry : *node) {
    if (!entry.first.IsScalar() || entry.first.Scalar().empty()) {
      top.diagnostics().Add({top.MarkAt(entry.first, "axes"), "a scenario key such as vessel.payload.mass_kg", DescribeNode(entry.first), {}});
      continue;
    }
    s.axes.push_back(ReadAxis(top, entry.first.Scalar(), entry.second, draws));
  }
}

// `seeds:` N (simulation.seed 1..N) or a list of seeds: an axis of its own, always last.
void ReadSeeds(YamlReader& top, SweepSpec& s) {
  const auto node = top.RawNode("seeds");
  if (!node) return;
  SweepAxis axis{"simulation.seed", {}, top.MarkOf("seeds")};
  if (node->IsSequence() && node->size() > 0) {
    for (const YAML::Node& v : *node) axis.values.push_back(YamlText(v));
  } else {
    const int n = top.Integer("seeds", 1, kMaxValuesPerAxis, 1);
    for (int i = 1; i <= n; ++i) axis.values.push_back(std::to_string(i));
  }
  s.axes.push_back(std::move(axis));
  s.has_seeds = true;
}

// `set:` {key: value}: overrides every run shares, reported at their own lines.
void ReadCommon(YamlReader& top, SweepSpec& s) {
  const auto node = top.RawNode("set");
  if (!node) return;
  if (!node->IsMap()) {
    top.Error("set", "a mapping of scenario keys to values", DescribeNode(*node));
    return;
  }
  for (const auto& entry : *node) {
    SourceMark at = top.MarkAt(entry.second, "set." + entry.first.Scalar());
    s.common.push_back({entry.first.Scalar(), YamlText(entry.second), at});
  }
}

void CheckCombination(YamlReader& top, const SweepSpec& s) {
  std::size_t runs = 1;
  const std::size_t varied = s.axes.size() - (s.has_seeds ? 1 : 0);
  for (std::size_t i = 0; i < s.axes.size(); ++i) {
    const std::size_t n = std::max<std::size_t>(1, s.axes[i].values.size());
    if (s.zip && i > 0 && i < varied && n != s.axes[0].values.size()) {
      top.diagnostics().Add({s.axes[i].mark, "as many values as the first axis (" + std::to_string(s.axes[0].values.size()) + ", combine: zip)",
                             std::to_string(n), {}});
    }
    if (!s.zip || i == 0 || i >= varied) runs *= n;
    if (runs > kMaxRuns) {
      top.Error("axes", "at most " + std::to_string(kMaxRuns) + " runs", "more");
      return;
    }
  }
}

// sweep.csv's columns are id, the axes' keys, status, then the collected fields: each name once.
void CheckCollect(YamlReader& top, const SweepSpec& s) {
  std::set<std::string> taken{"id", "status"};
  for (const auto& a : s.axes) taken.insert(a.key);
  for (const std::string& field : s.collect) {
    if (!taken.insert(field).second) {
      top.Error("collect", "summary.json fields, each once, other than id, status and the axes' keys", "'" + field + "' twice");
    }
  }
}

void ReadPlots(YamlReader& top, SweepSpec& s) {
  for (YamlReader& p : top.MapList("plots")) {
    SweepPlot plot{p.Text("x", ""), p.Text("y", "")};
    const bool x_known = plot.x == "seed" || std::any_of(s.axes.begin(), s.axes.end(), [&](const SweepAxis& a) { return a.key == plot.x; });
    if (!x_known) p.Error("x", "one of the axes' keys (or seed)", "'" + plot.x + "'");
    if (std::find(s.collect.begin(), s.collect.end(), plot.y) == s.collect.end()) p.Error("y", "one of the collected fields", "'" + plot.y + "'");
    p.Finish();
    s.plots.push_back(std::move(plot));
  }
}

YAML::Node ParseSweepRoot(const std::string& path) {
  const YAML::Node root = ParseYaml(ReadFile(path, {path, 0, 0, ""}), path);
  if (!root.IsMap()) throw InputError({{{path, 1, 1, ""}, "a sweep mapping (scenario, axes, ...)", DescribeNode(root), {}}});
  return root;
}

}  // namespace

SweepSpec LoadSweep(const std::string& path) {
  const YAML::Node root = ParseSweepRoot(path);
  Diagnostics diag;
  YamlReader top({{root, path}}, "", diag);
  ReportDuplicateKeys(root, path, diag);
  SweepSpec s;
  s.path = path;
  s.name = top.Text("name", fs::path(path).stem().string());
  s.description = top.Text("description", "");
  const std::string scenario = top.Text("scenario", "");
  s.scenario = fs::path(scenario).is_absolute() ? scenario : (fs::path(path).parent_path() / scenario).lexically_normal().string();
  if (scenario.empty()) top.Error("scenario", "the path of the base scenario", "no value");
  else if (std::error_code ec; !fs::is_regular_file(s.scenario, ec)) top.Error("scenario", "a scenario file", MissingFile(s.scenario, ec));
  ReadCommon(top, s);
  Draws draws{static_cast<std::uint64_t>(top.Integer("draw_seed", 0, 2147483647, 1))};
  ReadAxes(top, s, draws);
  s.zip = top.Choice("combine", {"grid", "zip"}, "grid") == "zip";
  ReadSeeds(top, s);
  CheckCombination(top, s);
  s.collect = top.TextList("collect");
  CheckCollect(top, s);
  ReadPlots(top, s);
  s.run_plots = top.Boolean("run_plots", false);
  top.Finish();
  diag.ThrowIfAny();
  return s;
}

}  // namespace vesselsim::scenario
