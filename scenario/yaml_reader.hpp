#pragma once
// Typed, validated access to a YAML mapping that remembers where every value came from.
//
// A reader collects every problem it meets into a shared Diagnostics list and goes on with a
// fallback value, so one `vesselsim validate` names all the errors of a file at once. Finish() reports
// the keys nobody asked for, with the closest known key as a suggestion.
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "vesselsim/scenario/input_error.hpp"

namespace vesselsim::scenario {

// The problems found, the first kMaxKept of them in full: a file of two million unknown keys must not
// print two million lines (it printed 463 MB once); the rest are counted in a last line.
class Diagnostics {
 public:
  static constexpr std::size_t kMaxKept = 100;
  void Add(Diagnostic d) {
    if (list_.size() < kMaxKept) {
      list_.push_back(std::move(d));
    } else {
      ++dropped_;
    }
  }
  bool empty() const { return list_.empty(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  // The kept problems, and a last line counting the others.
  std::vector<Diagnostic> All() const {
    std::vector<Diagnostic> all = list_;
    if (dropped_ > 0) {
      all.push_back({{list_.front().where.file, 0, 0, ""}, "at most " + std::to_string(kMaxKept) + " problems listed",
                     std::to_string(dropped_) + " more not shown (fix these first)", {}});
    }
    return all;
  }
  void ThrowIfAny() const {
    if (!list_.empty()) throw InputError(All());
  }

 private:
  std::vector<Diagnostic> list_;
  std::size_t dropped_ = 0;
};

// Closed or open bounds on a number; the text names them in errors.
struct Range {
  double min = -1e300, max = 1e300;
  bool min_open = false, max_open = false;
  static Range Positive(double max = 1e300) { return {0.0, max, true, false}; }
  static Range NonNegative(double max = 1e300) { return {0.0, max, false, false}; }
  static Range Between(double lo, double hi) { return {lo, hi, false, false}; }
  bool Contains(double v) const;
  std::string Describe() const;
};

// One mapping in the scenario. A reader may stack several layers of the same mapping (a vessel in the
// scenario over the vessel file it names with `from:`): a key is taken from the first layer that has it.
// Copyable; copies share the Diagnostics list.
class YamlReader {
 public:
  struct Layer {
    YAML::Node node;
    std::string file;
  };
  YamlReader(std::vector<Layer> layers, std::string path, Diagnostics& diagnostics);

  bool Has(const std::string& key) const;
  // Marks a key as known without reading it here (it is read by another reader).
  void Known(const std::string& key) { asked_.insert(key); }
  // Required values (a missing key is an error) and optional ones (a default).
  double Number(const std::string& key, const Range& range);
  double Number(const std::string& key, const Range& range, double fallback);
  std::optional<double> OptionalNumber(const std::string& key, const Range& range);
  int Integer(const std::string& key, int lo, int hi, int fallback);
  std::string Text(const std::string& key, const std::string& fallback);
  std::string Choice(const std::string& key, const std::vector<std::string>& options, const std::string& fallback);
  bool Boolean(const std::string& key, bool fallback);  // true or false
  std::vector<std::string> TextList(const std::string& key);      // absent -> empty
  Eigen::Vector3d Vector3(const std::string& key, const Range& range, const Eigen::Vector3d& fallback);
  std::vector<double> NumberList(const std::string& key, const Range& range, const std::vector<double>& fallback);
  std::optional<YamlReader> Map(const std::string& key);          // absent -> nullopt
  // The value as it stands, for mappings whose keys are data rather than a schema (a sweep's axes).
  std::optional<YAML::Node> RawNode(const std::string& key);      // absent -> nullopt
  SourceMark MarkAt(const YAML::Node& node, const std::string& key_path) const {
    return MarkOfNode(node, file(), key_path);
  }
  std::vector<YamlReader> MapList(const std::string& key);        // absent -> empty
  // Reports keys that were never read; call once the whole mapping has been read.
  void Finish();

  SourceMark MarkOf(const std::string& key) const;  // of the value, or of the mapping when absent
  SourceMark Mark() const;                           // of the mapping itself
  const std::string& path() const { return path_; }
  const std::string& file() const { return layers_.front().file; }
  Diagnostics& diagnostics() const { return *diagnostics_; }
  void Error(const std::string& key, std::string expected, std::string found, std::string hint = {});

 private:
  struct Found {
    YAML::Node node;
    const Layer* layer;
  };
  std::optional<Found> Find(const std::string& key);
  std::string KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  static SourceMark MarkOfNode(const YAML::Node& node, const std::string& file, const std::string& key_path);
  std::optional<double> ParseNumber(const Found& f, const std::string& key, const Range& range);

  std::vector<Layer> layers_;
  std::string path_;
  Diagnostics* diagnostics_;
  std::set<std::string> asked_;  // every key looked for, present or not
};

// A key written twice in one mapping (yaml-cpp keeps both and reads the first): one diagnostic each,
// naming both lines, through every mapping and list below `node`.
void ReportDuplicateKeys(const YAML::Node& node, const std::string& file, Diagnostics& diagnostics,
                         const std::string& key_path = "");

// YAML text parsed, a syntax error thrown as an InputError at its line and column.
YAML::Node ParseYaml(const std::string& text, const std::string& file);
// A file's whole text; InputError at `named_at` (where the file was named) when it cannot be read.
std::string ReadFile(const std::string& path, const SourceMark& named_at);
// The "found" of a file that is not there, from the error_code of the check that looked for it: "'p'
// does not exist", or the cause (a name too long, a folder that cannot be searched). The checks take
// an error_code because the throwing ones would escape as std::filesystem errors (tools/fuzz.sh).
std::string MissingFile(const std::string& path, const std::error_code& ec);
// A name for a file that is the same however the path is spelt (weakly canonical), or the path itself
// made lexically normal where it cannot be examined.
std::string CanonicalName(const std::string& path);

// How a scalar or a collection looks in an error message.
std::string DescribeNode(const YAML::Node& node);
// Levenshtein distance, for "did you mean".
std::size_t EditDistance(const std::string& a, const std::string& b);

}  // namespace vesselsim::scenario
