# roll free decay of the paper's SWATH with 0 kg payload (empty load): released at rest from
# roll 10 deg in calm fresh water, as in the paper's free-decay tests (its Tables 1-2, Fig. 8-10).
name: swath_roll_decay_empty
description: roll free decay of the default SWATH, 0 kg payload, initial roll 10 deg.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 0, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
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
render:              # `vesselsim run scenarios/swath_roll_decay_empty.yaml --frames` draws it; `vesselsim render DIR --camera ...` again
  frames: false
  camera: bow
  width_px: 1280
  height_px: 720
  fps: 10
