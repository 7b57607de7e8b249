#include "vesselsim/record/csv_table.hpp"

#include <csv.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <fstream>
#include <sstream>

#include "vesselsim/scenario/input_error.hpp"

namespace vesselsim::record {
namespace {

// The rows libcsv hands back, each with the line it ended on.
struct Rows {
  std::vector<std::vector<std::string>> cells;
  std::vector<int> lines;
  std::vector<std::string> current;
  int line = 0;
};

void OnField(void* field, std::size_t size, void* data) {
  auto& r = *static_cast<Rows*>(data);
  r.current.emplace_back(field ? static_cast<const char*>(field) : "", field ? size : 0);
}

void OnRow(int, void* data) {
  auto& r = *static_cast<Rows*>(data);
  const bool blank = r.current.size() == 1 && r.current[0].find_first_not_of(" \t") == std::string::npos;
  const bool comment = !r.current.empty() && !r.current[0].empty() && r.current[0][0] == '#';
  if (!r.current.empty() && !blank && !comment) {
    r.cells.push_back(std::move(r.current));
    r.lines.push_back(r.line);
  }
  r.current.clear();
}

// Every row of the text, fed to libcsv a physical line at a time so that each row knows its line.
Rows SplitRows(const std::string& text, const std::string& path) {
  csv_parser parser;
  if (csv_init(&parser, CSV_APPEND_NULL) != 0) throw std::runtime_error("libcsv: cannot initialise a parser");
  Rows rows;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size() - 1) + 1;
    ++rows.line;
    if (csv_parse(&parser, text.data() + at, end - at, OnField, OnRow, &rows) != end - at) {
      const std::string why = csv_strerror(csv_error(&parser));
      csv_free(&parser);
      throw scenario::InputError({{{path, rows.line, 1, ""}, "CSV (RFC 4180)", why, {}}});
    }
    at = end;
  }
  csv_fini(&parser, OnField, OnRow, &rows);
  csv_free(&parser);
  return rows;
}

std::string Trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// pandas writes its index as a first column with an empty name (or "Unnamed: 0" once re-read and
// written again); its row numbers must not be taken for the time.
bool IsPandasIndex(const std::string& first_header) {
  return first_header.empty() || first_header.rfind("Unnamed: 0", 0) == 0;
}

std::optional<double> Number(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  std::size_t used = 0;
  try {
    const double v = std::stod(cell, &used);
    if (used == cell.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

int CsvTable::Find(const std::string& name) const {
  int match = -1;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].rfind(name + "_", 0) == 0) {
      if (match >= 0) return -1;
      match = static_cast<int>(i);
    }
  }
  return match;
}

std::vector<double> CsvTable::Column(int index) const {
  const auto i = static_cast<std::size_t>(index);
  if (i < not_a_number.size() && not_a_number[i]) throw scenario::InputError(std::vector<scenario::Diagnostic>{*not_a_number[i]});
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[i]);
  return out;
}

void AppendCsvHeader(const std::vector<std::string>& columns, std::string& out) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) out += ',';
    out += columns[i];
  }
  out += '\n';
}

void AppendCsvRow(const std::vector<double>& row, std::string& out) {
  char buffer[32];
  for (std::size_t i = 0; i < row.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%.10g", row[i]);
    if (i) out += ',';
    out += buffer;
  }
  out += '\n';
}

std::string CsvTable::ToText() const {
  std::string out;
  AppendCsvHeader(columns, out);
  for (const auto& r : rows) AppendCsvRow(r, out);
  return out;
}

CsvTable ParseCsv(const std::string& text, const std::string& path) {
  Rows rows = SplitRows(text, path);
  CsvTable t;
  if (rows.cells.empty()) throw scenario::InputError({{{path, 1, 1, ""}, "a header row of column names", "an empty file", {}}});
  std::vector<std::string> header = rows.cells.front();
  for (auto& h : header) h = Trimmed(h);
  const std::size_t first = header.size() > 1 && IsPandasIndex(header.front()) ? 1 : 0;
  t.columns.assign(header.begin() + static_cast<long>(first), header.end());
  t.not_a_number.resize(t.columns.size());
  std::vector<scenario::Diagnostic> problems;
  for (std::size_t r = 1; r < rows.cells.size() && problems.size() < 20; ++r) {
    const auto& cells = rows.cells[r];
    if (cells.size() != header.size()) {
      problems.push_back({{path, rows.lines[r], 1, ""}, std::to_string(header.size()) + " cells like the header", std::to_string(cells.size()), {}});
      continue;
    }
    std::vector<double> row;
    for (std::size_t c = first; c < cells.size(); ++c) {
      const std::string cell = Trimmed(cells[c]);
      const auto v = Number(cell);
      auto& bad = t.not_a_number[c - first];
      if (!v && !bad) bad = scenario::Diagnostic{{path, rows.lines[r], static_cast<int>(c + 1), t.columns[c - first]}, "a number", "'" + cell + "'", {}};
      row.push_back(v.value_or(std::numeric_limits<double>::quiet_NaN()));
    }
    t.rows.push_back(std::move(row));
  }
  if (!problems.empty()) throw scenario::InputError(problems);
  return t;
}

CsvTable ReadCsvThinned(const std::string& path, std::size_t max_rows) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw scenario::InputError({{{path, 0, 0, ""}, "a readable CSV file", "it cannot be opened", {}}});
  std::size_t lines = 0;
  std::string line;
  while (std::getline(in, line)) ++lines;
  const std::size_t rows = lines > 0 ? lines - 1 : 0, every = std::max<std::size_t>(1, (rows + max_rows - 1) / std::max<std::size_t>(1, max_rows));
  in.clear();
  in.seekg(0);
  std::string kept;  // the header, every k-th row and the last, parsed as one CSV text
  std::getline(in, kept);
  kept += '\n';
  for (std::size_t i = 0; std::getline(in, line); ++i) {
    if (i % every == 0 || i + 1 == rows) kept += line + '\n';
  }
  return ParseCsv(kept, path);
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw scenario::InputError({{{path, 0, 0, ""}, "a readable CSV file", "it cannot be opened", {}}});
  std::ostringstream s;
  s << in.rdbuf();
  return ParseCsv(s.str(), path);
}

}  // namespace vesselsim::record
