# Heading step in wind and waves: the default SWATH at cruise thrust (20 N) holds north, then at t = 10 s
# its autopilot is told to come to 030. Gains are designed on the vessel's Nomoto model
# (assets/vessels/paper_swath.yaml, nomoto) by pole placement at wn 2 rad/s, zeta 1; summary.json
# "autopilot.heading_steps" sets the measured response beside the linear prediction.
name: swath_heading_step_wind_waves
description: 30 degree heading step in a 5 m/s beam wind with gusts and 6 cm regular waves from the east.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
environment:
  wind: {speed_m_s: 5.0, from_deg: 90, gusts: harris}
  waves: {type: regular, height_m: 0.06, period_s: 2.5, direction_deg: 270, ramp_s: 5}
simulation: {dt_s: 0.005, duration_s: 40, seed: 1}
outputs: {log_rate_hz: 20}
autopilot:
  rate_hz: 10
  mode: heading
  heading: {wn_rad_s: 2.0, zeta: 1.0, derivative_filter_s: 0.05}
  cruise_surge_N: 20
  heading_steps: [{t_s: 10, heading_deg: 30}]
render:              # `vesselsim run scenarios/swath_heading_step_wind_waves.yaml --frames` draws it; `vesselsim render DIR --camera ...` again
  frames: false
  camera: chase
  width_px: 1280
  height_px: 720
  fps: 10
