#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vesselsim/record/csv_table.hpp"
#include "vesselsim/scenario/input_error.hpp"

namespace vesselsim::record {
namespace {

TEST(CsvFile, RoundTripsAndFindsColumnsByPrefix) {
  record::CsvTable t;
  t.columns = {"t_s", "heave_m", "roll_deg"};
  t.rows = {{0, 0.1, 2}, {0.01, 0.09, 1.5}};
  const record::CsvTable back = record::ParseCsv(t.ToText(), "x.csv");
  EXPECT_EQ(back.columns, t.columns);
  EXPECT_EQ(back.rows, t.rows);
  EXPECT_EQ(back.Find("roll"), 2);
  EXPECT_EQ(back.Find("roll_deg"), 2);
  EXPECT_EQ(back.Find("yaw"), -1);
}

TEST(CsvFile, ABadCellIsNamedByLineAndColumnWhenItsColumnIsUsed) {
  const CsvTable t = ParseCsv("# comment\nt_s,x_m\n0,1\n0.1,abc\n", "d.csv");
  EXPECT_EQ(t.Column(0), (std::vector<double>{0, 0.1}));
  try {
    t.Column(1);
    FAIL() << "a text cell was read as a number";
  } catch (const scenario::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].where.line, 4);
    EXPECT_EQ(e.diagnostics()[0].where.column, 2);
    EXPECT_EQ(e.diagnostics()[0].where.key_path, "x_m");
    EXPECT_EQ(e.diagnostics()[0].found, "'abc'");
  }
}

TEST(CsvFile, ReadsQuotedFieldsAndTextColumnsItDoesNotUse) {
  // A logger's export: a quoted header, a text column with commas in quotes, CRLF line ends.
  const CsvTable t = ParseCsv("\"t_s\",\"note\",\"roll_deg\"\r\n0.0,\"start, calm\",10\r\n0.5,\"\"\"gust\"\"\",-8.2\r\n", "log.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"t_s", "note", "roll_deg"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.Column(2), (std::vector<double>{10, -8.2}));
  EXPECT_THROW(t.Column(1), scenario::InputError);
}

TEST(CsvFile, APandasIndexColumnIsNotTakenForTheTime) {
  // DataFrame.to_csv() writes the index first, under an empty name; re-read and written again, it is
  // "Unnamed: 0". Taken as the time it gave a "period" of 353.5 s.
  for (const std::string header : {",t_s,heave_m\n", "Unnamed: 0,t_s,heave_m\n"}) {
    const CsvTable t = ParseCsv(header + "0,0.00,0.02\n1,0.01,0.019\n2,0.02,0.017\n", "df.csv");
    EXPECT_EQ(t.columns, (std::vector<std::string>{"t_s", "heave_m"})) << header;
    EXPECT_EQ(t.Column(0), (std::vector<double>{0.0, 0.01, 0.02})) << header;
  }
}

TEST(CsvFile, RowsOfTheWrongLengthAndEmptyFilesAreErrors) {
  try {
    ParseCsv("t_s,x_m\n0,1\n\n0.1,2,3\n", "short.csv");
    FAIL();
  } catch (const scenario::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].where.line, 4);  // the blank line counted, not read
  }
  EXPECT_THROW(ParseCsv("", "empty.csv"), scenario::InputError);
  EXPECT_THROW(ParseCsv("# only a comment\n", "empty.csv"), scenario::InputError);
}


// A long log read back for plots: at most about max_rows rows, evenly every k-th, the first and the last.
TEST(CsvFile, AThinnedReadKeepsEveryKthRowAndTheLast) {
  CsvTable t;
  t.columns = {"t_s", "x_m"};
  for (int i = 0; i <= 1000; ++i) t.rows.push_back({0.01 * i, 2.0 * i});
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "vesselsim_thinned.csv").string();
  std::ofstream(path) << t.ToText();
  const CsvTable thin = ReadCsvThinned(path, 100);
  EXPECT_EQ(thin.columns, t.columns);
  ASSERT_EQ(thin.rows.size(), 92u);  // 1001 rows, every 11th (0, 11, ..., 990: 91) and the last, 1000
  EXPECT_EQ(thin.rows[1][1], 22.0);
  EXPECT_EQ(thin.rows.back()[0], 10.0);
  EXPECT_EQ(ReadCsvThinned(path, 5000).rows, ReadCsv(path).rows);
}

}  // namespace
}  // namespace vesselsim::record
