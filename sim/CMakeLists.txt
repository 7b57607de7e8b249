# sim: the compiled model, the state, the step and what samples inside it (DESIGN.md, the rooms).
# Bullet stays behind the private bullet_body.hpp; GeographicLib is the truth of the GPS fixes.
add_library(vesselsim_sim
  model_compiler.cpp
  hydrodynamics_compiler.cpp
  step_rates.cpp
  thruster_compiler.cpp
  sensor_compiler.cpp
  autopilot_compiler.cpp
  probe_compiler.cpp
  sensors.cpp
  probes.cpp
  radio_link.cpp
  onboard_logger.cpp
  external_command.cpp
  firmware_board.cpp
  nmea_sentences.cpp
  bullet_body.cpp
  simulator.cpp)
add_library(vesselsim::sim ALIAS vesselsim_sim)
target_include_directories(vesselsim_sim PUBLIC include)
target_link_libraries(vesselsim_sim
  PUBLIC vesselsim_scenario vesselsim_hydro vesselsim_controllers
  PRIVATE vesselsim_board PkgConfig::BULLET PkgConfig::GEOGRAPHICLIB vesselsim_warnings)
