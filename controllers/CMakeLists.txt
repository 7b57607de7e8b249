# controllers: the embedded autopilot and its analysis. Eigen only (DESIGN.md, the rooms).
add_library(vesselsim_controllers
  transfer_function.cpp
  heading_pid.cpp
  heading_loop.cpp
  pid.cpp
  thrust_allocation.cpp
  local_tangent_plane.cpp
  los_guidance.cpp
  mission.cpp
  autopilot.cpp
  nomoto_identification.cpp)
target_include_directories(vesselsim_controllers PUBLIC include)
add_library(vesselsim::controllers ALIAS vesselsim_controllers)
target_link_libraries(vesselsim_controllers PUBLIC vesselsim_base Eigen3::Eigen PRIVATE vesselsim_warnings)
