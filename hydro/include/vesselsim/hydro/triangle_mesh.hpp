#pragma once
// Closed triangle meshes and their exact surface and volume integrals.
#include <array>
#include <cstddef>
#include <vector>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::hydro {

// A triangle soup with shared vertices; triangles wind counter-clockwise seen from outside, so
// (b - a) x (c - a) points out of the body. Copyable value.
struct TriangleMesh {
  std::vector<Vec3> vertices;                 // [m]
  std::vector<std::array<int, 3>> triangles;  // indices into vertices

  void Append(const TriangleMesh& other);
  // p <- R p + t for every vertex.
  void Transform(const Mat3& R, const Vec3& t);
  std::size_t TriangleCount() const { return triangles.size(); }
};

// Every triangle split into four at its edges' midpoints, `times` times over: the same surface (each
// new facet lies in its parent's plane, shared edges are split once), every edge halved each time. A
// field interpolated linearly between the vertices (the pressure head, hull_pressure.hpp) converges on
// it as the edge squared.
TriangleMesh Subdivided(const TriangleMesh& mesh, int times = 1);
// Watertightness: every edge must be used exactly twice, once in each direction.
struct MeshClosure {
  std::size_t boundary_edges = 0;     // used once
  std::size_t nonmanifold_edges = 0;  // used more than twice or twice in the same direction
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
};
MeshClosure CheckClosure(const TriangleMesh& mesh);

// Integrals over the enclosed volume by the divergence theorem, summing signed tetrahedra from the
// origin: volume, int r dV, int r r^T dV (Tonon 2004, "Explicit exact formulas for the 3-D tetrahedron
// inertia tensor"; the tetrahedron covariance is V/20 (sum v v^T + (sum v)(sum v)^T)).
struct VolumeIntegrals {
  double volume = 0;              // [m^3]
  Vec3 first = Vec3::Zero();      // [m^4]
  Mat3 second = Mat3::Zero();     // [m^5]
};
VolumeIntegrals IntegrateVolume(const TriangleMesh& mesh);

// Integrals over the surface: area, int r dA, int r r^T dA (triangle: A/12 (sum v v^T + (sum v)(sum v)^T)).
struct SurfaceIntegrals {
  double area = 0;             // [m^2]
  Vec3 first = Vec3::Zero();   // [m^3]
  Mat3 second = Mat3::Zero();  // [m^4]
};
SurfaceIntegrals IntegrateSurface(const TriangleMesh& mesh);

// Second-moment integral of one triangle, int r r^T dA, exact for the flat triangle.
Mat3 TriangleSecondMoment(const Vec3& a, const Vec3& b, const Vec3& c, double area);

// Lowest and highest points along world down for a pose: (min z, max z) in N.
std::array<double, 2> VerticalExtent(const TriangleMesh& mesh_B, const Pose& pose);

}  // namespace vesselsim::hydro
