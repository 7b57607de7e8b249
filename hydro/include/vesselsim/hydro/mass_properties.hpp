#pragma once
// Rigid-body mass properties and how parts add up (parallel-axis theorem).
#include <vector>

#include "vesselsim/hydro/triangle_mesh.hpp"

namespace vesselsim::hydro {

// Mass, centre of gravity and inertia tensor about the centre of gravity, in one frame. Copyable.
struct MassProperties {
  double mass = 0;                   // [kg]
  Vec3 cg = Vec3::Zero();            // [m]
  Mat3 inertia_cg = Mat3::Zero();    // [kg m^2] about cg, axes of the frame

  // Inertia about another point p of the same frame: I_p = I_cg + m (|d|^2 I - d d^T), d = cg - p.
  Mat3 InertiaAbout(const Vec3& p) const;
};

MassProperties Combine(const std::vector<MassProperties>& parts);
MassProperties PointMass(double mass, const Vec3& position);
// Uniform solid box with edges along the frame axes.
MassProperties SolidBox(double mass, const Vec3& center, const Vec3& size);
// Uniform solid filling a closed mesh.
MassProperties SolidMesh(const TriangleMesh& mesh, double density);
// Thin uniform shell on a closed or open surface: mass = density * thickness * area. A pipe wall is
// taken on its outer surface; the error in inertia is of order wall / diameter.
MassProperties ThinShell(const TriangleMesh& mesh, double density, double thickness);

}  // namespace vesselsim::hydro
