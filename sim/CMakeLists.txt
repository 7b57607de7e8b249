# sim: scenario files -> model -> state -> step (DESIGN.md, the rooms).
add_library(vesselsim_sim
  input_error.cpp
  yaml_reader.cpp
  scenario_loader.cpp
  mesh_file.cpp
  model_compiler.cpp
  propulsion_compiler.cpp
  sensors.cpp
  autopilot_report.cpp
  manoeuvre.cpp
  probe_compiler.cpp
  probes.cpp
  radio_link.cpp
  nmea.cpp
  sampling_mission.cpp
  bullet_body.cpp
  simulator.cpp
  csv_table.cpp
  atomic_file.cpp
  decay_analysis.cpp
  response_analysis.cpp
  rao_sweep.cpp
  damping_calibration.cpp
  run.cpp)
target_include_directories(vesselsim_sim PUBLIC include)
target_link_libraries(vesselsim_sim
  PUBLIC vesselsim_hydro vesselsim_controllers nlohmann_json::nlohmann_json yaml-cpp PkgConfig::GEOGRAPHICLIB
  PRIVATE PkgConfig::BULLET assimp::assimp Threads::Threads vesselsim_warnings)
