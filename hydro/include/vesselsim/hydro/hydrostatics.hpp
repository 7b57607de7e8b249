#pragma once
// Calm-water hydrostatics of a closed hull mesh: submerged volume and its centre, the waterplane,
// the equilibrium floating position, and the metacentric heights and stiffnesses that follow.
//
// With X, Y world axes through the centre of gravity and Z the depth below the calm surface, the
// divergence theorem turns volume integrals over the submerged part into integrals over the wetted
// hull alone, because the fields below vanish on the waterplane cap Z = 0:
//   V = oint Z n_Z dA,  int X dV = oint X Z n_Z dA,  int Y dV = oint Y Z n_Z dA,
//   int Z dV = oint Z^2/2 n_Z dA.
// The waterplane is the polygon closed by the triangles' waterline segments; its area and second
// moments follow from Green's theorem edge by edge. GM = KB + BM - KG with BM = I / V (REFERENCES.md).
#include <string>

#include "vesselsim/hydro/mass_properties.hpp"
#include "vesselsim/hydro/triangle_mesh.hpp"

namespace vesselsim::hydro {

struct Waterplane {
  double area = 0;               // [m^2]
  Eigen::Vector2d centroid{0, 0};  // [m] (X, Y) relative to the centre of gravity
  double inertia_x = 0;          // [m^4] int (Y - Yc)^2 dA: about the longitudinal axis (roll)
  double inertia_y = 0;          // [m^4] int (X - Xc)^2 dA: about the transverse axis (pitch)
};

struct SubmergedGeometry {
  double volume = 0;                       // [m^3]
  Vec3 centre_of_buoyancy = Vec3::Zero();  // [m] relative to the CG, world axes (z down)
  double depth_moment = 0;                 // [m^4] int Z dV: rho g times it is the buoyancy potential
  double wetted_area = 0;                  // [m^2]
  Waterplane waterplane;
};

// Calm water, surface Z = 0.
SubmergedGeometry AnalyseSubmerged(const TriangleMesh& mesh_B, const Pose& pose);

struct Equilibrium {
  bool floats = false;     // false: the whole hull displaces less than the vessel's mass
  Pose pose;               // yaw 0, CG above the origin
  double roll = 0, pitch = 0;   // [rad]
  double hull_volume = 0;  // [m^3] everything that can be submerged
};
// Finds the floating position (depth of the CG, heel and trim) at which weight and buoyancy balance
// and the centre of buoyancy is below the centre of gravity. mesh_B is relative to the CG.
Equilibrium FindEquilibrium(const TriangleMesh& mesh_B, double mass, double rho);

struct HydrostaticReport {
  double displacement_m3 = 0;
  double displacement_kg = 0;
  double draft_m = 0;             // depth of the lowest hull point
  double freeboard_m = 0;         // height of the highest hull point above the water
  double waterplane_area_m2 = 0;
  double waterplane_inertia_transverse_m4 = 0;
  double waterplane_inertia_longitudinal_m4 = 0;
  double kb_m = 0, kg_m = 0;      // above the lowest hull point
  double bm_transverse_m = 0, bm_longitudinal_m = 0;
  double gm_transverse_m = 0, gm_longitudinal_m = 0;
  double heave_stiffness_N_m = 0;         // C33 = rho g A_wp
  double roll_stiffness_Nm_rad = 0;       // C44 = rho g V GM_T
  double pitch_stiffness_Nm_rad = 0;      // C55 = rho g V GM_L
  double reserve_buoyancy_kg = 0;         // rho (V_hull - V)
  double heel_deg = 0, trim_deg = 0;      // at equilibrium
};
HydrostaticReport AnalyseHydrostatics(const TriangleMesh& mesh_B, const Equilibrium& eq, double rho, double g);

}  // namespace vesselsim::hydro
