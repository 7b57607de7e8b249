# The paper's field day, reproduced: the boat samples three points up a reach of Sungai Pasu (IIUM
# Gombak) on a hot day, river at about 31 C, pH about 6.8-7.14 along the reach, EC 13-14 mS/cm at the
# river's temperature; the bottles go to the lab at 21 C, where the same water reads some 2.5 mS/cm
# lower (summary.json water_quality.samples[].lab.ec_at_lab_temperature_uS_cm): the paper's
# "disparity of about 1-2 mS/cm" is temperature, not the probe. A drain between the second and third
# points discharges 50 L/s of poorer water (a storm drain after rain) that the 0.15 m/s current
# carries 10 m down to the second point.
# The radio drops out for a minute as the second sample is taken; store-and-forward delivers it after.
# The chemistry and the bed are plausible, not surveyed.
name: swath_sungai_pasu_field_day
description: three-point water-quality sampling mission on Sungai Pasu with a radio outage, the paper's field day.
vessel:
  from: ../assets/vessels/paper_swath.yaml
  payload: {mass_kg: 2.5, position_m: [0.0, 0.0, -0.517], size_m: [0.25, 0.25, 0.10]}
environment:
  origin: {latitude_deg: 3.2513, longitude_deg: 101.7363, height_m: 60}
  current: {speed_m_s: 0.15, direction_deg: 220}    # down the reach, towards the south-west
  water_quality:
    background: {temperature_c: 31.0, ph: 6.85, ec25_uS_cm: 11700, do_mg_l: 5.2, tss_mg_l: 45, turbidity_ntu: 30,
                 bod_mg_l: 3.5, cod_mg_l: 28, an_mg_l: 0.5}
    gradient_north_per_m: {ph: 0.004, ec25_uS_cm: 6.0, temperature_c: -0.005}
    rate_per_hour: {temperature_c: 0.6}
    lab_temperature_c: 21
    mixing_depth_m: 1.0
    transverse_diffusion_m2_s: 0.05
    outfalls:
      - {name: campus_drain, latitude_deg: 3.251767, longitude_deg: 101.736654, discharge_m3_s: 0.05,
         effluent: {temperature_c: 30, ph: 6.4, ec25_uS_cm: 18000, do_mg_l: 2.0, tss_mg_l: 150, turbidity_ntu: 120,
                    bod_mg_l: 35, cod_mg_l: 90, an_mg_l: 4.0}}
  bathymetry: {north_m: 0, east_m: 0, direction_deg: 40, half_width_m: 18, max_depth_m: 1.5, bank_depth_m: 0.3}
simulation: {dt_s: 0.005, duration_s: 480, seed: 1}
outputs: {log_rate_hz: 10}
autopilot:
  rate_hz: 10
  mode: mission
  heading: {wn_rad_s: 2.0, zeta: 1.0, derivative_filter_s: 0.05}
  cruise_surge_N: 20
  mission:
    acceptance_radius_m: 3
    leg_timeout_s: 150
    return_home: true
    sample_average_s: 10
    waypoints:
      - {name: pasu_1, latitude_deg: 3.25150, longitude_deg: 101.73640, hold_s: 75}
      - {name: pasu_2, latitude_deg: 3.25170, longitude_deg: 101.73660, hold_s: 75}
      - {name: pasu_3, latitude_deg: 3.25185, longitude_deg: 101.73690, hold_s: 75}
radio:
  baud: 9600
  range_m: 120
  outages: [{start_s: 190, duration_s: 60}]
nmea: {start_utc: "2021-06-15T02:00:00Z"}
render:
  frames: false
  camera: top
  width_px: 1280
  height_px: 720
  fps: 2
