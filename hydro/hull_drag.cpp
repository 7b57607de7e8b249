#include "vesselsim/hydro/hull_drag.hpp"

#include <algorithm>
#include <cmath>

#include "vesselsim/hydro/free_surface_clip.hpp"

namespace vesselsim::hydro {

PanelDrag::PanelDrag(const TriangleMesh& mesh_B, double cd, double cf) : cd_(cd), cf_(cf) {
  for (const auto& t : mesh_B.triangles) {
    const Vec3 &a = mesh_B.vertices[t[0]], &b = mesh_B.vertices[t[1]], &c = mesh_B.vertices[t[2]];
    const Vec3 S = 0.5 * (b - a).cross(c - a);
    const double area = S.norm();
    if (area > 0) panels_.push_back({(a + b + c) / 3.0, S / area, area});
  }
}

Wrench PanelDrag::Force(const Pose& pose, const Vec6& nu_r, double rho, double surface_z) const {
  const Vec3 v = nu_r.head<3>(), w = nu_r.tail<3>();
  const Eigen::RowVector3d down = pose.R_NB.row(2);
  Wrench sum;
  for (const Panel& p : panels_) {
    if (down.dot(p.centroid) + pose.p_NB_N.z() - surface_z <= 0) continue;  // dry
    const Vec3 vp = v + w.cross(p.centroid);
    const double vn = vp.dot(p.normal);
    Vec3 f = Vec3::Zero();
    if (vn > 0) f -= 0.5 * rho * cd_ * p.area * vn * vn * p.normal;
    const Vec3 vt = vp - vn * p.normal;
    f -= 0.5 * rho * cf_ * p.area * vt.norm() * vt;
    sum.force_B += f;
    sum.torque_B += p.centroid.cross(f);
  }
  return sum;
}

Wrench PaperDrag::Force(const Vec6& nu_r, double rho) const {
  Wrench sum;
  const double u = nu_r[0], v = nu_r[1], r = nu_r[5];
  sum.force_B.x() = -cf * rho * wetted_area * u * std::abs(u);
  constexpr int kStrips = 32;  // midpoint rule over the hull length
  const double dx = (x_fore - x_aft) / kStrips;
  for (int k = 0; k < kStrips; ++k) {
    const double x = x_aft + (k + 0.5) * dx;
    const double vx = v + x * r;
    const double dy = -0.5 * cd * lateral_draft * rho * vx * std::abs(vx) * dx;
    sum.force_B.y() += dy;
    sum.torque_B.z() += x * dy;
  }
  return sum;
}

UnderwaterProfile Underwater(const TriangleMesh& mesh_B, const Pose& pose) {
  UnderwaterProfile u;
  u.x_aft = 1e300;
  u.x_fore = -1e300;
  for (const auto& t : mesh_B.triangles) {
    std::array<Vec3, 3> r;
    std::array<double, 3> d;
    for (int k = 0; k < 3; ++k) {
      r[k] = mesh_B.vertices[t[k]];
      d[k] = pose.R_NB.row(2).dot(r[k]) + pose.p_NB_N.z();
    }
    std::array<WetTriangle, 2> wet;
    const int n = ClipBelowSurface(r, d, wet);
    for (int i = 0; i < n; ++i) {
      const Vec3 S = 0.5 * (wet[i].r[1] - wet[i].r[0]).cross(wet[i].r[2] - wet[i].r[0]);
      u.wetted_area += S.norm();
      u.lateral_area += 0.5 * std::abs(S.y());  // a closed surface projects twice
      for (const auto& p : wet[i].r) {
        u.x_aft = std::min(u.x_aft, p.x());
        u.x_fore = std::max(u.x_fore, p.x());
      }
    }
  }
  if (u.x_fore < u.x_aft) u.x_aft = u.x_fore = 0;
  return u;
}

}  // namespace vesselsim::hydro
