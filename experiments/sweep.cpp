#include "vesselsim/experiments/sweep.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "vesselsim/sim/model.hpp"

namespace vesselsim::experiments {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// FNV-1a, 32 bits: a short, stable fingerprint of a run's values for its id (not a checksum).
std::uint32_t Fnv1a(const std::string& text) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : text) h = (h ^ c) * 16777619u;
  return h;
}

std::string RunId(std::size_t index, const std::vector<std::pair<std::string, std::string>>& values) {
  std::string all;
  for (const auto& [key, value] : values) all.append(key).append(1, '=').append(value).append(1, '\n');
  char id[32];
  std::snprintf(id, sizeof id, "%04zu-%08x", index, Fnv1a(all));
  return id;
}

// The value index of every axis for run `index`: a grid counts in mixed radix, last axis fastest; a
// zip moves the varied axes together and counts the seeds (last) faster.
std::vector<std::size_t> ValueIndices(const scenario::SweepSpec& spec, std::size_t index) {
  const std::size_t n = spec.axes.size();
  std::vector<std::size_t> at(n, 0);
  if (spec.zip) {
    const std::size_t seeds = spec.has_seeds ? spec.axes.back().values.size() : 1;
    const std::size_t varied = n - (spec.has_seeds ? 1 : 0);
    for (std::size_t a = 0; a < varied; ++a) at[a] = index / seeds;
    if (spec.has_seeds) at[n - 1] = index % seeds;
    return at;
  }
  for (std::size_t a = n; a-- > 0;) {
    const std::size_t size = spec.axes[a].values.size();
    at[a] = index % size;
    index /= size;
  }
  return at;
}

std::size_t RunCount(const scenario::SweepSpec& spec) {
  if (spec.axes.empty()) return 0;
  if (spec.zip) return spec.axes.front().values.size() * (spec.has_seeds ? spec.axes.back().values.size() : 1);
  std::size_t count = 1;
  for (const auto& a : spec.axes) count *= a.values.size();
  return count;
}

// A summary field by its dotted path, list items by index ("autopilot.heading_steps[0].measured.
// overshoot_pct"), as CSV text; empty where it is missing.
std::string Field(const json& summary, const std::string& path) {
  const json* at = &summary;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') ++i;
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || !at->is_array()) return "";
      const std::size_t k = std::strtoul(path.c_str() + i + 1, nullptr, 10);
      if (k >= at->size()) return "";
      at = &(*at)[k];
      i = close + 1;
      continue;
    }
    const std::size_t end = std::min(path.find_first_of(".[", i), path.size());
    const std::string key = path.substr(i, end - i);
    if (!at->is_object() || !at->contains(key)) return "";
    at = &(*at)[key];
    i = end;
  }
  if (at->is_string()) return at->get<std::string>();
  if (at->is_null()) return "";
  return at->dump();
}

json ReadJsonFile(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return json();
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return json();
  }
}

// A run's values as sweep.json and sweep_run.json hold them: {axis key: YAML text}.
json ValuesJson(const SweepRun& run) {
  json values = json::object();
  for (const auto& [k, v] : run.values) values[k] = v;
  return values;
}

std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

}  // namespace

std::vector<SweepRun> ExpandSweep(const scenario::SweepSpec& spec) {
  std::vector<SweepRun> runs(RunCount(spec));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SweepRun& r = runs[i];
    r.index = i;
    r.overrides = spec.common;
    const std::vector<std::size_t> at = ValueIndices(spec, i);
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      const auto& axis = spec.axes[a];
      r.values.emplace_back(axis.key, axis.values[at[a]]);
      r.overrides.push_back({axis.key, axis.values[at[a]], axis.mark});
    }
    r.id = RunId(i, r.values);
  }
  return runs;
}

void CheckSweep(const scenario::SweepSpec& spec, const std::vector<SweepRun>& runs) {
  for (const SweepRun& r : runs) sim::Compile(scenario::LoadScenario(spec.scenario, r.overrides));
}

json SweepPlanJson(const scenario::SweepSpec& spec, const std::vector<SweepRun>& runs) {
  json axes = json::array(), list = json::array(), plots = json::array();
  for (const auto& a : spec.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  for (const auto& r : runs) list.push_back({{"index", r.index}, {"id", r.id}, {"values", ValuesJson(r)}});
  for (const auto& p : spec.plots) plots.push_back({{"x", p.x}, {"y", p.y}});
  return {{"sweep", spec.path}, {"name", spec.name}, {"scenario", spec.scenario}, {"axes", axes},
          {"collect", spec.collect}, {"plots", plots}, {"runs", list}};
}

std::string SweepStatusOfExitCode(int code) {
  switch (code) {
    case 0: return "ok";
    case 2: return "bad_input";
    case 3: return "ended_early";
    case 4: return "pictures_failed";
    case 1: return "failed";
    case 130: case 143: return "interrupted";  // SIGINT, SIGTERM: the run wrote what it measured (128 + the signal)
    default: return code > 128 ? "crashed" : "failed";
  }
}

json SweepOutcomeJson(const SweepRun& run, const SweepOutcome& o) {
  return {{"id", run.id}, {"index", run.index}, {"values", ValuesJson(run)}, {"status", o.status}, {"exit_code", o.exit_code},
          {"message", o.message}};
}

std::optional<SweepOutcome> ReadSweepOutcome(const std::string& run_dir, const SweepRun& run) {
  const json j = ReadJsonFile(fs::path(run_dir) / "sweep_run.json");
  if (!j.is_object() || j.value("id", "") != run.id || !j.contains("status") || !j["status"].is_string()) return std::nullopt;
  if (j.value("values", json()) != ValuesJson(run)) return std::nullopt;
  return SweepOutcome{j["status"].get<std::string>(), j.value("exit_code", 0), j.value("message", "")};
}

SweepTable CollectSweep(const std::string& dir) {
  const fs::path plan_path = fs::path(dir) / "sweep.json";
  const json plan = ReadJsonFile(plan_path);
  if (!plan.is_object() || !plan.contains("runs")) {
    throw scenario::InputError({{{plan_path.string(), 0, 0, ""}, "a sweep folder's plan (vesselsim sweep writes it first)",
                                 fs::exists(plan_path) ? "an unreadable file" : "no such file", {}}});
  }
  SweepTable t;
  for (const auto& a : plan["axes"]) t.axis_columns.push_back(a["key"].get<std::string>());
  for (const auto& c : plan["collect"]) t.collect_columns.push_back(c.get<std::string>());
  for (const auto& p : plan["plots"]) t.plots.push_back({p["x"].get<std::string>(), p["y"].get<std::string>()});
  t.columns = {"id"};
  t.columns.insert(t.columns.end(), t.axis_columns.begin(), t.axis_columns.end());
  t.columns.push_back("status");
  t.columns.insert(t.columns.end(), t.collect_columns.begin(), t.collect_columns.end());
  for (const auto& r : plan["runs"]) {
    const fs::path run_dir = fs::path(dir) / "runs" / r["id"].get<std::string>();
    const json outcome = ReadJsonFile(run_dir / "sweep_run.json");
    const json summary = ReadJsonFile(run_dir / "summary.json");
    std::vector<std::string> row{r["id"].get<std::string>()};
    for (const auto& key : t.axis_columns) row.push_back(r["values"].value(key, ""));
    row.push_back(outcome.is_object() ? outcome.value("status", "unknown") : "not_run");
    for (const auto& c : t.collect_columns) row.push_back(Field(summary, c));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string SweepTable::ToCsv() const {
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i) out.push_back(',');
      out.append(CsvCell(cells[i]));
    }
    out.push_back('\n');
  };
  line(columns);
  for (const auto& r : rows) line(r);
  return out;
}

}  // namespace vesselsim::experiments
