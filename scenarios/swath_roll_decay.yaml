# Roll free decay of the paper's SWATH with half its payload: released at rest heeled 10 degrees in
# calm fresh water, as in the paper's side-to-side tests (its Fig. 8-10, Tables 1-2).
name: swath_roll_decay
description: Roll free decay of the default SWATH, 2.5 kg payload, 10 deg initial heel.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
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
