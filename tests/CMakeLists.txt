# One GoogleTest executable per module, discovered test by test (DESIGN.md, tests). Each folder mirrors
# the room it tests; support/ holds the inline scenarios they share.
include(GoogleTest)

function(vesselsim_test_suite name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main vesselsim_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE VESSELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The panel method's cache (sim/panel_coefficients.hpp) in the build tree, never the user's.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT "VESSELSIM_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache"
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" DISCOVERY_TIMEOUT 60)
endfunction()

vesselsim_test_suite(vesselsim_base_tests unit
  base/work_pool_test.cpp)
target_link_libraries(vesselsim_base_tests PRIVATE vesselsim_base Threads::Threads)

# The board: a GTEST_SKIP (no AVR toolchain) is reported by ctest as skipped, never as passed.
vesselsim_test_suite(vesselsim_board_tests unit
  board/hmc5883l_test.cpp
  board/servo_pulse_decoder_test.cpp
  board/uart_schedule_test.cpp
  board/avr_board_test.cpp)
target_link_libraries(vesselsim_board_tests PRIVATE vesselsim_board)
target_compile_definitions(vesselsim_board_tests PRIVATE VESSELSIM_FIRMWARE_ELF="${VESSELSIM_FIRMWARE_ELF}")
if(TARGET vesselsim_firmware)
  add_dependencies(vesselsim_board_tests vesselsim_firmware)
endif()

vesselsim_test_suite(vesselsim_hydro_tests unit
  hydro/geometry_test.cpp
  hydro/triangle_mesh_test.cpp
  hydro/mass_properties_test.cpp
  hydro/free_surface_clip_test.cpp
  hydro/hull_pressure_test.cpp
  hydro/hydrostatics_test.cpp
  hydro/added_mass_test.cpp
  hydro/linear_waves_test.cpp
  hydro/wave_sums_test.cpp
  hydro/cluster_clip_test.cpp
  hydro/hull_drag_test.cpp
  hydro/thruster_test.cpp
  hydro/water_quality_test.cpp
  hydro/panel_mesh_test.cpp
  hydro/panel_method_test.cpp
  hydro/panel_method_cylinder_test.cpp
  hydro/finite_depth_green_function_test.cpp
  hydro/radiation_memory_test.cpp
  hydro/hydrostatic_stiffness_test.cpp
  hydro/frequency_domain_rao_test.cpp)
target_link_libraries(vesselsim_hydro_tests PRIVATE vesselsim_hydro)

vesselsim_test_suite(vesselsim_controllers_tests unit
  controllers/transfer_function_test.cpp
  controllers/pid_test.cpp
  controllers/heading_loop_test.cpp
  controllers/thrust_allocation_test.cpp
  controllers/guidance_test.cpp
  controllers/nomoto_identification_test.cpp)
target_link_libraries(vesselsim_controllers_tests PRIVATE vesselsim_controllers)

vesselsim_test_suite(vesselsim_scenario_tests unit
  scenario/scenario_loader_test.cpp
  scenario/scenario_overrides_test.cpp
  scenario/sweep_loader_test.cpp
  scenario/capytaine_netcdf_test.cpp
  scenario/wamit_output_test.cpp)
target_link_libraries(vesselsim_scenario_tests PRIVATE vesselsim_sim vesselsim_scenario PkgConfig::NETCDF)

vesselsim_test_suite(vesselsim_sim_tests unit
  sim/model_compiler_test.cpp
  sim/hydrodynamics_compiler_test.cpp
  sim/simulator_test.cpp
  sim/sensors_test.cpp
  sim/autopilot_input_test.cpp
  sim/onboard_logger_test.cpp
  sim/external_command_test.cpp)
target_link_libraries(vesselsim_sim_tests PRIVATE vesselsim_record PkgConfig::GEOGRAPHICLIB)

vesselsim_test_suite(vesselsim_analysis_tests unit
  analysis/decay_analysis_test.cpp
  analysis/nelder_mead_test.cpp)
target_link_libraries(vesselsim_analysis_tests PRIVATE vesselsim_analysis)

vesselsim_test_suite(vesselsim_record_tests unit
  record/csv_table_test.cpp
  record/atomic_file_test.cpp
  record/run_test.cpp)
target_link_libraries(vesselsim_record_tests PRIVATE vesselsim_record)

vesselsim_test_suite(vesselsim_regression_tests regression
  regression/free_decay_regression_test.cpp
  regression/paper_tables_test.cpp
  regression/autopilot_regression_test.cpp
  regression/field_day_regression_test.cpp
  regression/firmware_regression_test.cpp)
target_link_libraries(vesselsim_regression_tests PRIVATE vesselsim_experiments)

vesselsim_test_suite(vesselsim_experiments_tests regression
  experiments/seakeeping_test.cpp
  experiments/rao_sweep_test.cpp
  experiments/damping_calibration_test.cpp
  experiments/sweep_test.cpp)
target_link_libraries(vesselsim_experiments_tests PRIVATE vesselsim_experiments)

# The command line as users start it: the built binary, run in a child process.
vesselsim_test_suite(vesselsim_cli_tests cli
  app/cli_test.cpp
  app/bem_command_test.cpp
  app/sweep_command_test.cpp
  app/firmware_command_test.cpp
  app/run_command_test.cpp
  app/bad_input_corpus_test.cpp
  app/staged_folder_test.cpp
  app/render_command_test.cpp)
target_link_libraries(vesselsim_cli_tests PRIVATE vesselsim_sim vesselsim_record vesselsim_render nlohmann_json::nlohmann_json)
target_compile_definitions(vesselsim_cli_tests PRIVATE VESSELSIM_BINARY="$<TARGET_FILE:vesselsim>")
add_dependencies(vesselsim_cli_tests vesselsim)

vesselsim_test_suite(vesselsim_render_tests render
  render/renderer_test.cpp
  render/plot_test.cpp
  render/chart_overlay_test.cpp)
target_link_libraries(vesselsim_render_tests PRIVATE vesselsim_pictures)

# A sweep through a real one-machine Slurm cluster (tools/slurm_local.sh); skipped (exit 77) where
# Slurm cannot start, with the reason in the test's output.
add_test(NAME slurm_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:vesselsim>)
set_tests_properties(slurm_sweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 400 RUN_SERIAL TRUE)
