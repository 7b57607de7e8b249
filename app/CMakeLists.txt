# app: the vesselsim command line (DESIGN.md, the rooms).
add_library(vesselsim_cli cli.cpp vessel_visual.cpp run_frames.cpp run_plots.cpp wqi_command.cpp)
target_include_directories(vesselsim_cli PUBLIC .)
target_link_libraries(vesselsim_cli PUBLIC vesselsim_sim vesselsim_controllers vesselsim_render PRIVATE CLI11::CLI11 vesselsim_warnings)
add_executable(vesselsim main.cpp)
target_link_libraries(vesselsim PRIVATE vesselsim_cli vesselsim_warnings)
