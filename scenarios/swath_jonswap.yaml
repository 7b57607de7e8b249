# The default SWATH (2.5 kg payload) drifting in a short-crested JONSWAP sea of Hs 0.3 m, Tp 3 s: the
# sea of the issue's benchmark, rougher than a river reach but what an estuary can raise. The summary
# reports the boat's heave, roll and pitch response and the sea measured at its position.
name: swath_jonswap
description: Default SWATH in a JONSWAP sea, Hs 0.3 m, Tp 3 s, 64 components, cos-2s spreading s = 4.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
environment:
  water_density_kg_m3: 1000
  depth_m: 20
  waves:
    type: irregular
    spectrum: jonswap
    hs_m: 0.3
    tp_s: 3.0
    gamma: 3.3
    direction_deg: 90      # travelling east: beam seas for the boat heading north
    spreading_s: 4
    components: 64
    ramp_s: 10
simulation:
  dt_s: 0.002
  duration_s: 300
  seed: 7
outputs:
  log_rate_hz: 20
render:              # `vesselsim run scenarios/swath_jonswap.yaml --frames` draws it; `vesselsim render DIR --camera ...` again
  frames: false
  camera: chase
  width_px: 1280
  height_px: 720
  fps: 10
