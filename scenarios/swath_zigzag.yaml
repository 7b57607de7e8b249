# Zig-zag and turning-circle tests of the default SWATH: run with
#   vesselsim manoeuvre zigzag scenarios/swath_zigzag.yaml   (10/10 and 20/20)
#   vesselsim manoeuvre turn scenarios/swath_zigzag.yaml     (hard over: the largest yaw moment)
# The approach holds the start heading with the autopilot's gains; `vesselsim run` on this file flies
# the 20/20 zig-zag given below.
name: swath_zigzag
description: 20/20 zig-zag of the default SWATH at 20 N cruise thrust (manoeuvre approach 20 s).
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
simulation: {dt_s: 0.005, duration_s: 80, seed: 1}
outputs: {log_rate_hz: 20}
autopilot:
  rate_hz: 10
  mode: manoeuvre
  cruise_surge_N: 20
  manoeuvre: {type: zigzag, start_s: 20, delta_deg: 20, switch_heading_deg: 20}
render:              # `vesselsim run scenarios/swath_zigzag.yaml --frames` draws it; `vesselsim render DIR --camera ...` again
  frames: false
  camera: top
  width_px: 1280
  height_px: 720
  fps: 5
