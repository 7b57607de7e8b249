# bad input (vessel_not_a_map); the error must name: vessel
name: swath_roll_decay
description: roll free decay of the default SWATH, 2.5 kg payload, initial roll 10 deg.
vessel: [1, 2]
environment:
  water_density_kg_m3: 1000
  gravity_m_s2: 9.81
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
