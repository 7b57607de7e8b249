# app: the vesselsim command line (DESIGN.md, the rooms). Nothing links or includes it.
# One file per command (cli.cpp says how to add one); the rest is what several commands share.
add_executable(vesselsim main.cpp cli.cpp
  run_command.cpp render_command.cpp validate_command.cpp hydrostatics_command.cpp decay_command.cpp
  rao_command.cpp calibrate_command.cpp autopilot_command.cpp manoeuvre_command.cpp wqi_command.cpp
  command_errors.cpp frames.cpp number_list.cpp run_folder.cpp bem_command.cpp jobs_option.cpp
  sweep_command.cpp child_process.cpp firmware_command.cpp staged_folder.cpp stop_on_signals.cpp progress_line.cpp)
target_link_libraries(vesselsim PRIVATE vesselsim_experiments vesselsim_pictures vesselsim_board CLI11::CLI11 vesselsim_warnings)
