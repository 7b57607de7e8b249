# The default SWATH holding no course on a wide tropical river reach in the afternoon: a 6 m/s breeze
# with Harris gusts across the river, a 0.3 m/s current, and a wind sea with some fetch (JONSWAP
# Hs 0.1 m, Tp 2.5 s, following the wind). Nothing steers: the boat drifts with current and wind;
# summary.json reports the motion at the bow, the stern and the pH probe's mount.
name: swath_river_conditions
description: Default SWATH adrift in river conditions, wind 6 m/s with gusts, current 0.3 m/s, wind sea Hs 0.1 m.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
environment:
  water_density_kg_m3: 997      # fresh water at about 28 C
  depth_m: 4
  current: {speed_m_s: 0.3, direction_deg: 0}
  wind: {speed_m_s: 6, from_deg: 270, gusts: harris}
  waves:
    type: irregular
    spectrum: jonswap
    hs_m: 0.1
    tp_s: 2.5
    direction_deg: 90
    spreading_s: 6
    components: 64
    band: [0.6, 2.0]
    ramp_s: 10
simulation:
  dt_s: 0.002
  duration_s: 180
  seed: 3
outputs:
  log_rate_hz: 20
render:              # `vesselsim run scenarios/swath_river_conditions.yaml --frames` draws it; `vesselsim render DIR --camera ...` again
  frames: false
  camera: chase
  width_px: 1280
  height_px: 720
  fps: 10
