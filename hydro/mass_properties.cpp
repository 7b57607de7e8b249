#include "vesselsim/hydro/mass_properties.hpp"

namespace vesselsim::hydro {
namespace {
// Inertia about the origin from the second moment S = int r r^T dm: I = tr(S) 1 - S.
Mat3 InertiaFromSecondMoment(const Mat3& second) { return second.trace() * Mat3::Identity() - second; }

MassProperties FromIntegrals(double mass, const Vec3& first, const Mat3& second) {
  MassProperties p;
  p.mass = mass;
  p.cg = first / mass;
  const Mat3 about_origin = InertiaFromSecondMoment(second);
  p.inertia_cg = about_origin - mass * (p.cg.squaredNorm() * Mat3::Identity() - p.cg * p.cg.transpose());
  return p;
}
}  // namespace

Mat3 MassProperties::InertiaAbout(const Vec3& p) const {
  const Vec3 d = cg - p;
  return inertia_cg + mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

MassProperties Combine(const std::vector<MassProperties>& parts) {
  MassProperties out;
  Vec3 moment = Vec3::Zero();
  for (const auto& p : parts) {
    out.mass += p.mass;
    moment += p.mass * p.cg;
  }
  if (out.mass <= 0) return out;
  out.cg = moment / out.mass;
  for (const auto& p : parts) out.inertia_cg += p.InertiaAbout(out.cg);
  return out;
}

MassProperties PointMass(double mass, const Vec3& position) { return {mass, position, Mat3::Zero()}; }

MassProperties SolidBox(double mass, const Vec3& center, const Vec3& size) {
  const Vec3 sq = size.cwiseProduct(size);
  MassProperties p{mass, center, Mat3::Zero()};
  p.inertia_cg.diagonal() << sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y();
  p.inertia_cg *= mass / 12.0;
  return p;
}

MassProperties SolidMesh(const TriangleMesh& mesh, double density) {
  const VolumeIntegrals v = IntegrateVolume(mesh);
  return FromIntegrals(density * v.volume, density * v.first, density * v.second);
}

MassProperties ThinShell(const TriangleMesh& mesh, double density, double thickness) {
  const SurfaceIntegrals s = IntegrateSurface(mesh);
  const double areal = density * thickness;
  return FromIntegrals(areal * s.area, areal * s.first, areal * s.second);
}

}  // namespace vesselsim::hydro
