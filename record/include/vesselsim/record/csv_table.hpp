#pragma once
// Numeric tables with a header row: the run log, the decay input, test data.
#include <optional>
#include <string>
#include <vector>

#include "vesselsim/scenario/input_error.hpp"

namespace vesselsim::record {

// Columns named with their unit (t_s, heave_m, roll_deg), rows of doubles. Copyable value.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Per column, its first cell that is not a number (NaN in `rows`), when it has one: a text column a
  // command does not use is no error; Column() of it is.
  std::vector<std::optional<scenario::Diagnostic>> not_a_number;

  // Index of a column: the exact name, else the one column named `name_<unit>`; -1 if none or ambiguous.
  int Find(const std::string& name) const;
  // The column's numbers; throws InputError at its first cell that is not one.
  std::vector<double> Column(int index) const;
  std::string ToText() const;  // %.10g, comma separated
};

// One row as CsvTable::ToText writes it (%.10g, comma separated, '\n'), appended to `out`: the streamed
// log is byte for byte the table's text.
void AppendCsvRow(const std::vector<double>& row, std::string& out);
void AppendCsvHeader(const std::vector<std::string>& columns, std::string& out);

// A log written by a run read back with at most about `max_rows` rows: every k-th row (k as small as
// keeps the count under max_rows) and the last, for plots of runs of any length. Throws InputError.
CsvTable ReadCsvThinned(const std::string& path, std::size_t max_rows);

// Reads a CSV file as people have it (RFC 4180 through libcsv): a header row, quoted fields, lines
// starting with '#' skipped, text columns kept (see not_a_number), and a pandas index column (an
// empty or "Unnamed: 0" first header, as DataFrame.to_csv writes it) dropped, so that the first real
// column stays the time. Throws InputError for rows of the wrong length or a file without a header.
CsvTable ReadCsv(const std::string& path);
CsvTable ParseCsv(const std::string& text, const std::string& path);

}  // namespace vesselsim::record
