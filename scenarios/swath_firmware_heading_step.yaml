# The heading step of swath_heading_step.yaml flown by the boat's own Arduino Mega sketch
# (firmware/paper_autopilot) on the emulated ATmega2560: the board's mode switch is set to the
# heading test (mode: heading), in which the sketch holds its start heading and at t = 10 s comes to
# 030 (autopilot_config.h, kHeadingSteps). The sketch reads only its HMC5883L compass (no gyro), so
# its yaw rate is the differenced heading: the built-in autopilot compared with it
# (tests/regression/firmware_regression_test.cpp) uses rate_sensor: compass and the header's gains.
# The sketch folder is built with avr-gcc and cached on first use; `vesselsim firmware build` builds
# it by hand.
name: swath_firmware_heading_step
description: 30 degree heading step of the default SWATH flown by its Arduino Mega sketch on the emulated board.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
simulation: {dt_s: 0.005, duration_s: 40, seed: 1}
outputs: {log_rate_hz: 20}
autopilot:
  firmware: ../firmware/paper_autopilot
  rate_hz: 10
  mode: heading
  rate_sensor: compass
  heading: {kp: 35.636, ki: 7.127, kd: 31.091, derivative_filter_s: 0.05}
  cruise_surge_N: 20
  heading_steps: [{t_s: 10, heading_deg: 30}]
