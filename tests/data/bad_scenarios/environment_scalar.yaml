# bad input (environment_scalar); the error must name: environment
name: swath_roll_decay
description: roll free decay of the default SWATH, 2.5 kg payload, initial roll 10 deg.
vessel:
  from: ../../../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
environment: 5
initial:
  roll_deg: 10
simulation:
  dt_s: 0.002
  duration_s: 60
  seed: 1
outputs:
  log_rate_hz: 100
analysis:
  decay: roll
render:
  frames: false
  camera: bow
  width_px: 1280
  height_px: 720
  fps: 10
