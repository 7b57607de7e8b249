// libFuzzer: the CSV reader (libcsv, then our header, index-column and number handling) on any bytes,
// and every column read as numbers, as decay and calibrate --peaks do (seeded with the shipped tables).
#include "fuzz_workspace.hpp"
#include "vesselsim/record/csv_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vesselsim::fuzz::ExpectOnlyInputErrors([&] {
    const vesselsim::record::CsvTable table = vesselsim::record::ParseCsv(text, "fuzz.csv");
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      (void)table.Find(table.columns[c]);
      try {
        (void)table.Column(static_cast<int>(c));
      } catch (const vesselsim::scenario::InputError&) {
      }
    }
  });
  return 0;
}
