#include "yaml_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <cmath>
#include <sstream>

namespace vesselsim::scenario {
bool Range::Contains(double v) const {
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::Describe() const {
  const bool has_min = min > -1e299, has_max = max < 1e299;
  if (has_min && !has_max) {
    if (min == 0) return min_open ? "a number > 0" : "a number >= 0";
    return std::string("a number ") + (min_open ? "> " : ">= ") + FormatNumber(min, 6);
  }
  if (!has_min && has_max) return std::string("a number ") + (max_open ? "< " : "<= ") + FormatNumber(max, 6);
  if (has_min && has_max) {
    return "a number in " + std::string(min_open ? "(" : "[") + FormatNumber(min, 6) + ", " + FormatNumber(max, 6) +
           (max_open ? ")" : "]");
  }
  return "a finite number";
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string DescribeNode(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "'" + node.Scalar() + "'";
}

YamlReader::YamlReader(std::vector<Layer> layers, std::string path, Diagnostics& diagnostics)
    : layers_(std::move(layers)), path_(std::move(path)), diagnostics_(&diagnostics) {}

SourceMark YamlReader::MarkOfNode(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  SourceMark m{file, 0, 0, key_path};
  if (node.IsDefined()) {
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0) {
      m.line = mark.line + 1;
      m.column = mark.column + 1;
    }
  }
  return m;
}

SourceMark YamlReader::Mark() const { return MarkOfNode(layers_.front().node, layers_.front().file, path_); }

SourceMark YamlReader::MarkOf(const std::string& key) const {
  for (const auto& layer : layers_) {
    if (layer.node.IsMap() && layer.node[key]) return MarkOfNode(layer.node[key], layer.file, KeyPath(key));
  }
  SourceMark m = Mark();
  m.key_path = KeyPath(key);
  return m;
}

void YamlReader::Error(const std::string& key, std::string expected, std::string found, std::string hint) {
  diagnostics_->Add({MarkOf(key), std::move(expected), std::move(found), std::move(hint)});
}

std::optional<YamlReader::Found> YamlReader::Find(const std::string& key) {
  asked_.insert(key);
  for (const auto& layer : layers_) {
    if (!layer.node.IsMap()) continue;
    const YAML::Node value = layer.node[key];
    if (value) return Found{value, &layer};
  }
  return std::nullopt;
}

bool YamlReader::Has(const std::string& key) const {
  return std::any_of(layers_.begin(), layers_.end(),
                     [&](const Layer& l) { return l.node.IsMap() && l.node[key]; });
}

std::optional<double> YamlReader::ParseNumber(const Found& f, const std::string& key, const Range& range) {
  double v = 0;
  bool ok = f.node.IsScalar();
  if (ok) {
    try {
      v = f.node.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || !std::isfinite(v)) {
    diagnostics_->Add({MarkOfNode(f.node, f.layer->file, KeyPath(key)), range.Describe(), DescribeNode(f.node), {}});
    return std::nullopt;
  }
  if (!range.Contains(v)) {
    diagnostics_->Add({MarkOfNode(f.node, f.layer->file, KeyPath(key)), range.Describe(), f.node.Scalar(), {}});
    return std::nullopt;
  }
  return v;
}

double YamlReader::Number(const std::string& key, const Range& range) {
  const auto f = Find(key);
  if (!f) {
    Error(key, range.Describe(), "no value (the key is required)");
    return std::max(range.min, std::min(range.max, 1.0));
  }
  return ParseNumber(*f, key, range).value_or(std::max(range.min, std::min(range.max, 1.0)));
}

double YamlReader::Number(const std::string& key, const Range& range, double fallback) {
  const auto f = Find(key);
  if (!f) return fallback;
  return ParseNumber(*f, key, range).value_or(fallback);
}

std::optional<double> YamlReader::OptionalNumber(const std::string& key, const Range& range) {
  const auto f = Find(key);
  if (!f) return std::nullopt;
  return ParseNumber(*f, key, range);
}

int YamlReader::Integer(const std::string& key, int lo, int hi, int fallback) {
  const auto f = Find(key);
  if (!f) return fallback;
  const std::string expected = "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  long long v = 0;
  bool ok = f->node.IsScalar();
  if (ok) {
    try {
      v = f->node.as<long long>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || v < lo || v > hi) {
    diagnostics_->Add({MarkOfNode(f->node, f->layer->file, KeyPath(key)), expected, DescribeNode(f->node), {}});
    return fallback;
  }
  return static_cast<int>(v);
}

std::string YamlReader::Text(const std::string& key, const std::string& fallback) {
  const auto f = Find(key);
  if (!f) return fallback;
  if (!f->node.IsScalar()) {
    diagnostics_->Add({MarkOfNode(f->node, f->layer->file, KeyPath(key)), "text", DescribeNode(f->node), {}});
    return fallback;
  }
  return f->node.Scalar();
}

std::string YamlReader::Choice(const std::string& key, const std::vector<std::string>& options,
                               const std::string& fallback) {
  const auto f = Find(key);
  if (!f) return fallback;
  std::string names;
  for (const auto& o : options) names += (names.empty() ? "" : ", ") + o;
  const std::string value = f->node.IsScalar() ? f->node.Scalar() : std::string();
  if (std::find(options.begin(), options.end(), value) != options.end()) return value;
  std::string hint;
  std::size_t best = 3;
  for (const auto& o : options) {
    const std::size_t d = EditDistance(value, o);
    if (d < best) {
      best = d;
      hint = "did you mean '" + o + "'?";
    }
  }
  diagnostics_->Add({MarkOfNode(f->node, f->layer->file, KeyPath(key)), "one of " + names, DescribeNode(f->node), hint});
  return fallback;
}

std::vector<double> YamlReader::NumberList(const std::string& key, const Range& range,
                                           const std::vector<double>& fallback) {
  const auto f = Find(key);
  if (!f) return fallback;
  if (!f->node.IsSequence() || f->node.size() == 0) {
    diagnostics_->Add({MarkOfNode(f->node, f->layer->file, KeyPath(key)), "a list of numbers", DescribeNode(f->node), {}});
    return fallback;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < f->node.size(); ++i) {
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    const auto v = ParseNumber(Found{f->node[i], f->layer}, item_key, range);
    ok = ok && v.has_value();
    out.push_back(v.value_or(0.0));
  }
  return ok ? out : fallback;
}

std::vector<std::string> YamlReader::TextList(const std::string& key) {
  const auto f = Find(key);
  if (!f) return {};
  if (!f->node.IsSequence()) {
    diagnostics_->Add({MarkOfNode(f->node, f->layer->file, KeyPath(key)), "a list of names", DescribeNode(f->node), {}});
    return {};
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < f->node.size(); ++i) {
    if (!f->node[i].IsScalar()) {
      diagnostics_->Add({MarkOfNode(f->node[i], f->layer->file, KeyPath(key) + "[" + std::to_string(i) + "]"), "a name",
                         DescribeNode(f->node[i]), {}});
      continue;
    }
    out.push_back(f->node[i].Scalar());
  }
  return out;
}

bool YamlReader::Boolean(const std::string& key, bool fallback) {
  return Choice(key, {"true", "false"}, fallback ? "true" : "false") == "true";
}

Eigen::Vector3d YamlReader::Vector3(const std::string& key, const Range& range, const Eigen::Vector3d& fallback) {
  const bool present = Has(key);
  const auto list = NumberList(key, range, {fallback.x(), fallback.y(), fallback.z()});
  if (list.size() != 3) {
    if (present) Error(key, "a list of 3 numbers [x, y, z]", "a list of " + std::to_string(list.size()));
    return fallback;
  }
  return {list[0], list[1], list[2]};
}

std::optional<YamlReader> YamlReader::Map(const std::string& key) {
  asked_.insert(key);
  std::vector<Layer> layers;
  for (const auto& layer : layers_) {
    if (!layer.node.IsMap() || !layer.node[key]) continue;
    const YAML::Node value = layer.node[key];
    if (!value.IsMap()) {
      diagnostics_->Add({MarkOfNode(value, layer.file, KeyPath(key)), "a mapping of keys", DescribeNode(value), {}});
      return std::nullopt;
    }
    layers.push_back({value, layer.file});
    break;  // the first layer that has the mapping owns it whole: no deep merge
  }
  if (layers.empty()) return std::nullopt;
  return YamlReader(std::move(layers), KeyPath(key), *diagnostics_);
}

void ReportDuplicateKeys(const YAML::Node& node, const std::string& file, Diagnostics& diagnostics, const std::string& key_path) {
  const auto child_path = [&](const std::string& key) { return key_path.empty() ? key : key_path + "." + key; };
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      ReportDuplicateKeys(node[i], file, diagnostics, key_path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) continue;
    const std::string& key = entry.first.Scalar();
    const int line = entry.first.Mark().line + 1;
    const auto [it, added] = first_line.emplace(key, line);
    if (!added) {
      SourceMark at{file, line, entry.first.Mark().column + 1, child_path(key)};
      diagnostics.Add({at, "each key once in a mapping", "'" + key + "' again (first at line " + std::to_string(it->second) + ")", {}});
    }
    ReportDuplicateKeys(entry.second, file, diagnostics, child_path(key));
  }
}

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

std::string MissingFile(const std::string& path, const std::error_code& ec) {
  if (!ec || ec == std::errc::no_such_file_or_directory) return "'" + path + "' does not exist";
  return "'" + path + "' cannot be examined: " + ec.message();
}

std::string CanonicalName(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  return ec ? std::filesystem::path(path).lexically_normal().string() : canonical.string();
}

std::optional<YAML::Node> YamlReader::RawNode(const std::string& key) {
  const auto f = Find(key);
  if (!f) return std::nullopt;
  return f->node;
}

std::vector<YamlReader> YamlReader::MapList(const std::string& key) {
  const auto f = Find(key);
  std::vector<YamlReader> out;
  if (!f) return out;
  if (!f->node.IsSequence()) {
    diagnostics_->Add({MarkOfNode(f->node, f->layer->file, KeyPath(key)), "a list of mappings", DescribeNode(f->node), {}});
    return out;
  }
  for (std::size_t i = 0; i < f->node.size(); ++i) {
    const YAML::Node item = f->node[i];
    const std::string item_path = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) {
      diagnostics_->Add({MarkOfNode(item, f->layer->file, item_path), "a mapping of keys", DescribeNode(item), {}});
      continue;
    }
    out.emplace_back(std::vector<Layer>{{item, f->layer->file}}, item_path, *diagnostics_);
  }
  return out;
}

void YamlReader::Finish() {
  std::set<std::string> reported;
  for (const auto& layer : layers_) {
    if (!layer.node.IsMap()) continue;
    for (const auto& entry : layer.node) {
      const std::string key = entry.first.Scalar();
      if (asked_.count(key) || reported.count(key)) continue;
      reported.insert(key);
      std::string hint;
      std::size_t best = std::max<std::size_t>(3, key.size() / 3 + 1);
      for (const auto& known : asked_) {
        const std::size_t d = EditDistance(key, known);
        if (d < best) {
          best = d;
          hint = "did you mean '" + known + "'?";
        }
      }
      std::string known_list;
      for (const auto& k : asked_) known_list += (known_list.empty() ? "" : ", ") + k;
      diagnostics_->Add({MarkOfNode(entry.first, layer.file, KeyPath(key)), "one of the known keys (" + known_list + ")",
                         "unknown key '" + key + "'", hint});
    }
  }
}

}  // namespace vesselsim::scenario
