# The paper's PVC SWATH water-quality boat, reconstructed. Vessel frame: x forward, y starboard,
# z down, origin midships on the centreline at the keel (the bottom of the pontoons); points above
# the keel have negative z. Every number is argued in assets/vessels/paper_swath.md.
name: paper_swath
hull:
  type: swath
  pontoons:            # 4-inch SDR 35 PVC drain pipe (ASTM D3034): OD 107.1 mm, wall 3.06 mm
    diameter_m: 0.1071
    wall_m: 0.00306
    length_m: 1.00
    spacing_m: 0.80    # centre to centre
  struts:              # 4-inch SDR 35 PVC like the pontoons, two per pontoon
    diameter_m: 0.1071
    wall_m: 0.00306
    height_m: 0.35     # from the pontoon top to the deck's underside
    x_m: [-0.42, 0.42]
  deck:                # 9 mm marine plywood
    length_m: 0.60
    width_m: 0.90
    thickness_m: 0.009
  mesh:
    around: 32
    max_edge_m: 0.05
materials:
  pvc_density_kg_m3: 1400
  deck_density_kg_m3: 600
masses:
  - {name: ballast_port, mass_kg: 2.15, position_m: [0.0, -0.40, -0.02], size_m: [0.60, 0.06, 0.03]}
  - {name: ballast_starboard, mass_kg: 2.15, position_m: [0.0, 0.40, -0.02], size_m: [0.60, 0.06, 0.03]}
  - {name: thruster_port_fore, mass_kg: 0.73, position_m: [0.45, -0.40, 0.03]}
  - {name: thruster_port_aft, mass_kg: 0.73, position_m: [-0.45, -0.40, 0.03]}
  - {name: thruster_starboard_fore, mass_kg: 0.73, position_m: [0.45, 0.40, 0.03]}
  - {name: thruster_starboard_aft, mass_kg: 0.73, position_m: [-0.45, 0.40, 0.03]}
  - {name: battery, mass_kg: 2.2, position_m: [0.0, 0.0, -0.514], size_m: [0.15, 0.065, 0.095]}
  - {name: electronics_box, mass_kg: 1.0, position_m: [0.0, 0.0, -0.527], size_m: [0.30, 0.20, 0.12]}
  - {name: ph_probe_casing, mass_kg: 0.15, position_m: [0.40, -0.40, -0.12], size_m: [0.04, 0.04, 0.20]}
  - {name: ec_probe_casing, mass_kg: 0.15, position_m: [-0.40, 0.40, -0.12], size_m: [0.04, 0.04, 0.20]}
thrusters:           # four Seabotix BTD150 under the pontoon ends, straight ahead: differential steering
  - {name: port_fore, model: btd150, position_m: [0.45, -0.40, 0.03], spin: 1}
  - {name: starboard_fore, model: btd150, position_m: [0.45, 0.40, 0.03], spin: -1}
  - {name: port_aft, model: btd150, position_m: [-0.45, -0.40, 0.03], spin: -1}
  - {name: starboard_aft, model: btd150, position_m: [-0.45, 0.40, 0.03], spin: 1}
sensors:             # u-blox NEO-6M class GPS, HMC5883L class compass, MPU-6050 class gyro
  gps: {rate_hz: 5, noise_m: 1.0, correlation_time_s: 20, antenna_m: [0.0, 0.0, -0.65]}
  compass: {rate_hz: 10, noise_deg: 1.0, bias_deg: 0.0}
  imu: {rate_hz: 50, gyro_noise_deg_s: 0.3}
probes:              # tips in the pipe casings beside the thrusters (the paper's pH and EC sensors), a
                     # thermistor in the EC cell, and a depth sounder between the pontoons at keel level
  - {name: ph, kind: ph, position_m: [0.40, -0.40, -0.03], rate_hz: 1, time_constant_s: 12, noise: 0.01, resolution: 0.01}
  - {name: ec, kind: ec, position_m: [-0.40, 0.40, -0.03], rate_hz: 1, time_constant_s: 4, noise: 10, resolution: 1}
  - {name: temperature, kind: temperature, position_m: [-0.40, 0.40, -0.03], rate_hz: 1, time_constant_s: 15, noise: 0.05, resolution: 0.1}
  - {name: depth, kind: depth, position_m: [0.0, 0.0, 0.0], rate_hz: 2, time_constant_s: 0.2, noise: 0.02, resolution: 0.01}
points:              # where the paper measured bow and stern responses, and the pH probe's casing
  - {name: bow, position_m: [0.45, 0.0, -0.466]}
  - {name: stern, position_m: [-0.45, 0.0, -0.466]}
  - {name: sensor_mount, position_m: [0.40, -0.40, -0.02]}
payload:
  mass_kg: 0.0
  position_m: [0.0, 0.0, -0.517]
  size_m: [0.25, 0.25, 0.10]
damping:
  ratio: {heave: 0.05, roll: 0.02, pitch: 0.03}
  time_constant_s: {surge: 5.0, sway: 5.0, yaw: 5.0}
nomoto:              # first-order yaw model, yaw moment in, from `vesselsim manoeuvre zigzag` (10/10)
  K_rad_s_per_Nm: 0.22
  T_s: 1.96
