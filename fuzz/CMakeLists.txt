# libFuzzer harnesses for the readers of user files (DESIGN.md, tests): only with -DVESSELSIM_FUZZ=ON,
# which needs clang (libFuzzer is clang's); tools/fuzz.sh builds and runs them, .ci/run calls it.
function(vesselsim_fuzzer name)
  add_executable(vesselsim_fuzz_${name} ${name}_fuzz.cpp ${ARGN})
  target_link_libraries(vesselsim_fuzz_${name} PRIVATE vesselsim_scenario vesselsim_warnings)
  target_compile_definitions(vesselsim_fuzz_${name} PRIVATE VESSELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(vesselsim_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

vesselsim_fuzzer(scenario_loader)
vesselsim_fuzzer(vessel_file)
vesselsim_fuzzer(mesh_file)
target_include_directories(vesselsim_fuzz_mesh_file PRIVATE ${PROJECT_SOURCE_DIR}/scenario)  # mesh_file.hpp is private
# The CSV reader alone, not the whole record room (which would pull the simulator and Bullet into the
# instrumented build): its one source file and libcsv.
vesselsim_fuzzer(csv_reader ${PROJECT_SOURCE_DIR}/record/csv_table.cpp)
find_path(LIBCSV_INCLUDE_DIR csv.h REQUIRED)
find_library(LIBCSV_LIBRARY csv REQUIRED)
target_include_directories(vesselsim_fuzz_csv_reader PRIVATE ${PROJECT_SOURCE_DIR}/record/include ${LIBCSV_INCLUDE_DIR})
target_link_libraries(vesselsim_fuzz_csv_reader PRIVATE ${LIBCSV_LIBRARY})
