# record: the run driver and what it writes: log columns, CSV, atomic files, NMEA, the summary and its
# reports (DESIGN.md, the rooms).
add_library(vesselsim_record
  csv_table.cpp
  atomic_file.cpp
  stop_request.cpp
  run_manifest.cpp
  streamed_file.cpp
  nmea.cpp
  autopilot_report.cpp
  sampling_report.cpp
  tool_reports.cpp
  run.cpp)
add_library(vesselsim::record ALIAS vesselsim_record)
target_include_directories(vesselsim_record PUBLIC include)
target_link_libraries(vesselsim_record
  PUBLIC vesselsim_sim vesselsim_analysis nlohmann_json::nlohmann_json
  PRIVATE vesselsim_warnings)
# libcsv (Debian libcsv-dev, no pkg-config file): RFC 4180 reading of the CSVs people bring (csv_table.cpp).
find_path(LIBCSV_INCLUDE_DIR csv.h REQUIRED)
find_library(LIBCSV_LIBRARY csv REQUIRED)
target_include_directories(vesselsim_record PRIVATE ${LIBCSV_INCLUDE_DIR})
target_link_libraries(vesselsim_record PRIVATE ${LIBCSV_LIBRARY})
# OpenSSL's libcrypto (Debian libssl-dev): the SHA-256 of every file summary.json lists (run_manifest.cpp).
pkg_check_modules(LIBCRYPTO REQUIRED IMPORTED_TARGET libcrypto)
target_link_libraries(vesselsim_record PRIVATE PkgConfig::LIBCRYPTO)
