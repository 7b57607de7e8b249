# heave free decay of the paper's SWATH with 5 kg payload (full load): released at rest from
# heave 0.02 m in calm fresh water, as in the paper's free-decay tests (its Tables 1-2, Fig. 8-10).
name: swath_heave_decay_full
description: heave free decay of the default SWATH, 5 kg payload, initial heave 0.02 m.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
environment:
  water_density_kg_m3: 1000
  gravity_m_s2: 9.81
initial:
  heave_m: 0.02
simulation:
  dt_s: 0.002
  duration_s: 60
  seed: 1
outputs:
  log_rate_hz: 100
analysis:
  decay: heave
render:              # `vesselsim run scenarios/swath_heave_decay_full.yaml --frames` draws it; `vesselsim render DIR --camera ...` again
  frames: false
  camera: side
  width_px: 1280
  height_px: 720
  fps: 10
