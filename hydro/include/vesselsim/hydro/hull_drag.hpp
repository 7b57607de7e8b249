#pragma once
// Drag of the wetted hull on the velocity relative to the water (current plus orbital velocity), in
// three selectable models (the per-DOF strip model is hydro/added_mass.hpp's CrossFlowQuadraticDamping):
//
// PanelDrag, per wetted triangle of area A and outward normal n at centroid c, body velocity
// v_p = v + w x c relative to the water, v_n = v_p . n:
//   pressure drag on faces moving into the water (v_n > 0): f = -1/2 rho C_D A v_n^2 n,
//   skin friction on the tangential part v_t = v_p - v_n n: f = -1/2 rho C_F A |v_t| v_t
//   (Stonefish's per-face drag, Cieslak 2019; C_F from ITTC-57). Good for odd hull shapes and
//   large angles of attack; the most expensive (every triangle every step).
// PaperDrag, the seed paper's manoeuvring model (its eqs. 12 and 13): hull friction
//   X = -C_f rho A_h u |u| over the wetted area A_h, and cross-flow drag
//   Y = -int 1/2 C_D T rho v(x) |v(x)| dx, N = -int 1/2 C_D T rho v(x) |v(x)| x dx, v(x) = v + x r,
//   over the hull length with T the lateral draft. In-plane only (surge, sway, yaw): heave, roll and
//   pitch keep their per-DOF damping. Good for manoeuvring at speed, as the paper used it.
// Both are dissipative: the power f . v_p is never positive.
#include <vector>

#include "vesselsim/hydro/triangle_mesh.hpp"

namespace vesselsim::hydro {

class PanelDrag {
 public:
  PanelDrag(const TriangleMesh& mesh_B, double cd, double cf);
  // nu_r: body velocity relative to the water [u v w p q r]; surface_z: NED height of the free surface
  // near the boat (the surface is taken flat over the hull for wetting the panels: -zeta at the CG).
  Wrench Force(const Pose& pose, const Vec6& nu_r, double rho, double surface_z) const;

 private:
  struct Panel {
    Vec3 centroid, normal;
    double area;
  };
  std::vector<Panel> panels_;
  double cd_, cf_;
};

struct PaperDrag {
  double cf = 0.005;              // hull friction coefficient (eq. 12)
  double wetted_area = 0;         // A_h [m^2]
  double cd = 1.0;                // cross-flow drag coefficient (eq. 13)
  double lateral_draft = 0;       // T [m]: lateral underwater area / length
  double x_aft = 0, x_fore = 0;   // [m] hull extent along x, body frame

  Wrench Force(const Vec6& nu_r, double rho) const;
};

// Lateral (y-projected) underwater area, wetted area and length of the hull at a pose (calm water).
struct UnderwaterProfile {
  double wetted_area = 0, lateral_area = 0, x_aft = 0, x_fore = 0;
};
UnderwaterProfile Underwater(const TriangleMesh& mesh_B, const Pose& pose);

}  // namespace vesselsim::hydro
