# One GoogleTest executable per module, discovered test by test (DESIGN.md, tests).
include(GoogleTest)

function(vesselsim_test_suite name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main vesselsim_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE VESSELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

vesselsim_test_suite(vesselsim_hydro_tests unit
  hydro/triangle_mesh_test.cpp
  hydro/mass_properties_test.cpp
  hydro/free_surface_clip_test.cpp
  hydro/hull_pressure_test.cpp
  hydro/hydrostatics_test.cpp
  hydro/added_mass_test.cpp
  hydro/linear_waves_test.cpp
  hydro/hull_drag_test.cpp
  hydro/thruster_test.cpp
  hydro/water_quality_test.cpp)
target_link_libraries(vesselsim_hydro_tests PRIVATE vesselsim_hydro)

vesselsim_test_suite(vesselsim_sim_tests unit
  sim/scenario_loader_test.cpp
  sim/model_compiler_test.cpp
  sim/simulator_test.cpp
  sim/decay_analysis_test.cpp
  sim/csv_table_test.cpp
  sim/atomic_file_test.cpp
  sim/sensors_test.cpp
  sim/autopilot_input_test.cpp
  sim/sampling_mission_test.cpp)
target_link_libraries(vesselsim_sim_tests PRIVATE vesselsim_sim)

vesselsim_test_suite(vesselsim_regression_tests regression
  sim/free_decay_regression_test.cpp
  sim/paper_tables_test.cpp
  sim/seakeeping_test.cpp
  sim/damping_calibration_test.cpp
  sim/autopilot_regression_test.cpp
  sim/field_day_regression_test.cpp)
target_link_libraries(vesselsim_regression_tests PRIVATE vesselsim_sim)

vesselsim_test_suite(vesselsim_cli_tests cli
  app/cli_test.cpp)
target_link_libraries(vesselsim_cli_tests PRIVATE vesselsim_cli)

vesselsim_test_suite(vesselsim_controllers_tests unit
  controllers/transfer_function_test.cpp
  controllers/pid_test.cpp
  controllers/thrust_allocation_test.cpp
  controllers/guidance_test.cpp
  controllers/nomoto_identification_test.cpp)
target_link_libraries(vesselsim_controllers_tests PRIVATE vesselsim_controllers)

vesselsim_test_suite(vesselsim_render_tests render
  render/renderer_test.cpp)
target_include_directories(vesselsim_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/app ${CMAKE_CURRENT_SOURCE_DIR}/sim)
target_link_libraries(vesselsim_render_tests PRIVATE vesselsim_cli)
