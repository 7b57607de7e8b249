# A kayak-like monohull of the same displacement as the default SWATH with 2.5 kg payload (21.5 kg):
# a Wigley hull 2.0 m long, 0.45 m beam, 0.054 m design draft. Mass and inertia are the SWATH's, the
# CG 0.12 m above the keel as in a kayak loaded low. See README.md, "Hull comparison".
name: compare_monohull
hull:
  type: wigley
  length_m: 2.0
  beam_m: 0.45
  draft_m: 0.054
  depth_m: 0.30
  along: 60
  down: 16
mass_properties: {mass_kg: 21.51, cg_m: [0.0, 0.0, -0.12], inertia_kgm2: [3.44, 2.73, 3.86]}
points:
  - {name: bow, position_m: [1.0, 0.0, -0.30]}
  - {name: stern, position_m: [-1.0, 0.0, -0.30]}
  - {name: sensor_mount, position_m: [0.40, 0.0, 0.0]}
damping:
  ratio: {heave: 0.05, roll: 0.02, pitch: 0.03}
