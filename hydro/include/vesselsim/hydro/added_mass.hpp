#pragma once
// Added mass and cross-flow drag of a hull made of slender circular cylinders, by strip theory.
//
// A strip of length dl at r with axis t moves through the water at v(r) = H(r) nu, H = [1, -S(r)],
// nu = [u v w p q r] about the origin. Its added mass per unit length is a = Ca rho pi R^2 in every
// direction normal to t (2-D circular cylinder, Ca = 1 deeply submerged: DNV-RP-H103 table A-1;
// near the free surface the true value depends on frequency and this is its high-depth limit), so
//   A = int H^T a (1 - t t^T) H dl + A_axial H(c)^T t t^T H(c),
// with A_axial the axial added mass of the prolate spheroid of the same length and diameter
// (Lamb 1932, Hydrodynamics, section 373: k1 = alpha0 / (2 - alpha0)). The integrand is quadratic along
// the strip, so two-point Gauss-Legendre integration is exact.
//
// Quadratic (cross-flow) drag per DOF j, for motion in that DOF alone (Fossen 2021, section 6.4):
//   D_q,j = 1/2 rho Cd D int |(1 - t t^T) H e_j|^3 dl + 1/2 rho Cx A_x |t . H(c) e_j|^3,
// so that the generalised force is -D_q,j |nu_j| nu_j. Cx A_x lumps the pressure drag of the ends
// and the skin friction along the cylinder.
#include <vector>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::hydro {

struct SlenderCylinder {
  Vec3 start = Vec3::Zero();  // [m] body frame, relative to the CG
  Vec3 end = Vec3::Zero();    // [m]
  double radius = 0;          // [m]
  bool axial_added_mass = true;  // false for a cylinder that pierces the surface (struts)
  // Fraction of the section under water: 1 for a submerged cylinder, 1/2 for a strip of a surface
  // hull taken as a half-immersed circle of its local beam (the infinite-frequency limit of a floating
  // semicircle, half the deeply submerged circle's added mass). Scales added mass and drag.
  double fraction = 1.0;
  bool clip_to_waterline = true;  // the part above the equilibrium waterline is dropped (struts)
};

// Lamb's longitudinal added-mass coefficient k1 of a prolate spheroid of length L and diameter D.
double ProlateSpheroidAxialCoefficient(double length, double diameter);

Mat6 StripTheoryAddedMass(const std::vector<SlenderCylinder>& cylinders, double rho, double ca = 1.0);

struct DragCoefficients {
  double normal = 1.0;        // Cd of a circular cylinder in cross flow (subcritical Re, Hoerner 1965)
  double axial_end = 0.8;     // Cd of a flat end cap facing the flow (Hoerner 1965, ch. 3)
  double skin_friction = 0.005;  // C_F on the wetted length (ITTC-57 at Rn of about 5e5)
};
Vec6 CrossFlowQuadraticDamping(const std::vector<SlenderCylinder>& cylinders, double rho,
                               const DragCoefficients& cd);

}  // namespace vesselsim::hydro
