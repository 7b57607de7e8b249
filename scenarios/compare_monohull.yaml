# Hull comparison: the monohull of the set (compare_swath, compare_catamaran, compare_monohull),
# all of 21.5 kg, in one sea: a wind sea on an estuary, JONSWAP Hs 0.2 m, Tp 2.5 s,
# beam seas, cos-2s spreading s = 4, the same seed. Run each with `vesselsim run`; the table is in README.md.
name: compare_monohull
description: "Hull comparison in an estuary wind sea (JONSWAP Hs 0.2 m, Tp 2.5 s, beam seas, s = 4): monohull."
vessel:
  from: ../assets/vessels/compare_monohull.yaml
environment:
  water_density_kg_m3: 1000
  depth_m: 20
  waves:
    type: irregular
    spectrum: jonswap
    hs_m: 0.2
    tp_s: 2.5
    gamma: 3.3
    direction_deg: 90      # travelling east: beam seas for the boat heading north
    spreading_s: 4
    components: 64
    band: [0.5, 2.5]
    ramp_s: 10
simulation:
  dt_s: 0.002
  duration_s: 300
  seed: 7
outputs:
  log_rate_hz: 20
render:              # `vesselsim run scenarios/compare_monohull.yaml --frames` draws it; `vesselsim render DIR --camera ...` again
  frames: false
  camera: chase
  width_px: 1280
  height_px: 720
  fps: 10
