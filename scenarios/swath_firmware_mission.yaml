# The paper's sampling mission on Sungai Pasu (swath_sungai_pasu_mission.yaml) flown by the boat's own
# Arduino Mega sketch (firmware/paper_autopilot) on the emulated ATmega2560: NMEA from the GPS on
# Serial1 at 9600 baud, the HMC5883L compass on I2C, the pH and EC probe boards on A0 / A1, four ESC
# pulses from Timer5 and Timer1, telemetry, events and samples to the shore over the XBee on Serial2.
# The sketch's waypoints, holds and gains are in firmware/paper_autopilot/autopilot_config.h; the ones
# below are what summary.json's mission section judges the track by, and must agree with them.
name: swath_firmware_mission
description: three-point sampling mission on Sungai Pasu flown by the boat's Arduino Mega sketch on the emulated board.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
environment:
  origin: {latitude_deg: 3.2513, longitude_deg: 101.7363, height_m: 60}
  current: {speed_m_s: 0.15, direction_deg: 225}
simulation: {dt_s: 0.005, duration_s: 400, seed: 1}
outputs: {log_rate_hz: 10}
autopilot:
  firmware: ../firmware/paper_autopilot
  rate_hz: 10
  mode: mission
  rate_sensor: compass
  heading: {kp: 35.636, ki: 7.127, kd: 31.091, derivative_filter_s: 0.05}
  cruise_surge_N: 20
  guidance: {lookahead_m: 5, slow_radius_m: 8, hold_gain_N_m: 2.0, hold_damping_Ns_m: 10}
  mission:
    acceptance_radius_m: 3
    leg_timeout_s: 150
    return_home: true
    sample_average_s: 10
    waypoints:
      - {name: pasu_1, latitude_deg: 3.25150, longitude_deg: 101.73640, hold_s: 30}
      - {name: pasu_2, latitude_deg: 3.25170, longitude_deg: 101.73660, hold_s: 30}
      - {name: pasu_3, latitude_deg: 3.25185, longitude_deg: 101.73690, hold_s: 30}
