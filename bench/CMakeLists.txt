# Google Benchmark programs: speed is measured here, never asserted in tests.
add_executable(vesselsim_bench_decay decay_run_bench.cpp)
target_link_libraries(vesselsim_bench_decay PRIVATE vesselsim_sim benchmark::benchmark vesselsim_warnings)
target_compile_definitions(vesselsim_bench_decay PRIVATE VESSELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(vesselsim_bench_waves wave_run_bench.cpp)
target_link_libraries(vesselsim_bench_waves PRIVATE vesselsim_sim benchmark::benchmark vesselsim_warnings)
target_compile_definitions(vesselsim_bench_waves PRIVATE VESSELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(vesselsim_bench_mission mission_run_bench.cpp)
target_link_libraries(vesselsim_bench_mission PRIVATE vesselsim_sim benchmark::benchmark vesselsim_warnings)
target_compile_definitions(vesselsim_bench_mission PRIVATE VESSELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(vesselsim_bench_render render_bench.cpp)
target_link_libraries(vesselsim_bench_render PRIVATE vesselsim_cli benchmark::benchmark vesselsim_warnings)
target_include_directories(vesselsim_bench_render PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_compile_definitions(vesselsim_bench_render PRIVATE VESSELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
