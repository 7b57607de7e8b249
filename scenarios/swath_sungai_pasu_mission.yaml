# A water-quality sampling mission on a reach of Sungai Pasu (IIUM Gombak, Selangor, Malaysia), the
# river of the paper's field test. The reach is plausible, not surveyed: home on the bank at
# 3.2513 N 101.7363 E, three sampling points 25-95 m up the reach, 30 s station keeping at each
# while the probes settle, then home. A 0.15 m/s current runs down the reach (towards the south-west).
# summary.json "mission" judges each point on the true track: reached within the acceptance radius,
# when, and the closest approach.
name: swath_sungai_pasu_mission
description: three-point sampling mission on Sungai Pasu in calm water with a 0.15 m/s current.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
environment:
  origin: {latitude_deg: 3.2513, longitude_deg: 101.7363, height_m: 60}
  current: {speed_m_s: 0.15, direction_deg: 225}
simulation: {dt_s: 0.005, duration_s: 400, seed: 1}
outputs: {log_rate_hz: 10}
autopilot:
  rate_hz: 10
  mode: mission
  heading: {wn_rad_s: 2.0, zeta: 1.0, derivative_filter_s: 0.05}
  cruise_surge_N: 20
  guidance: {lookahead_m: 5, slow_radius_m: 8, hold_gain_N_m: 2.0, hold_damping_Ns_m: 10}
  mission:
    acceptance_radius_m: 3
    leg_timeout_s: 150
    return_home: true
    waypoints:
      - {name: pasu_1, latitude_deg: 3.25150, longitude_deg: 101.73640, hold_s: 30}
      - {name: pasu_2, latitude_deg: 3.25170, longitude_deg: 101.73660, hold_s: 30}
      - {name: pasu_3, latitude_deg: 3.25185, longitude_deg: 101.73690, hold_s: 30}
render:              # `vesselsim run scenarios/swath_sungai_pasu_mission.yaml --frames` draws it; `vesselsim render DIR --camera ...` again
  frames: false
  camera: top
  width_px: 1280
  height_px: 720
  fps: 2
