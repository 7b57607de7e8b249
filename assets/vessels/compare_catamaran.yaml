# A catamaran of the same displacement as the default SWATH with 2.5 kg payload (21.5 kg): two Wigley
# demihulls 1.2 m long, 0.2 m beam, 0.1 m design draft, 0.8 m apart (the SWATH's pontoon spacing),
# under the SWATH's deck. Mass, inertia and CG height are the SWATH's, so that only the hull form
# differs. See README.md, "Hull comparison".
name: compare_catamaran
hull:
  type: catamaran
  demihull: {length_m: 1.2, beam_m: 0.2, draft_m: 0.10, depth_m: 0.35, along: 40, down: 16}
  spacing_m: 0.8
  deck: {length_m: 0.6, width_m: 0.9, thickness_m: 0.009}
mass_properties: {mass_kg: 21.51, cg_m: [0.0, 0.0, -0.24], inertia_kgm2: [3.44, 2.73, 3.86]}
points:
  - {name: bow, position_m: [0.45, 0.0, -0.359]}
  - {name: stern, position_m: [-0.45, 0.0, -0.359]}
  - {name: sensor_mount, position_m: [0.40, -0.40, -0.02]}
damping:
  ratio: {heave: 0.05, roll: 0.02, pitch: 0.03}
