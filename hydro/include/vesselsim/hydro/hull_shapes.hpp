#pragma once
// Closed triangle meshes of the primitive shapes hulls are built from.
#include "vesselsim/hydro/triangle_mesh.hpp"

namespace vesselsim::hydro {

// A right circular cylinder with flat end caps, from `start` to `end`. `around` facets round the
// circumference and `along` rings of facets along the axis (more rings give the free-surface clip
// more vertices along it). The polygon's corners sit at radius * sqrt(2 pi / (around sin(2 pi / around)))
// so that its area, and so the mesh's volume and waterplane area, equal the true cylinder's; an
// inscribed polygon would be 0.6 % short at 32 facets.
TriangleMesh MakeCylinder(const Vec3& start, const Vec3& end, double radius, int around, int along);

// An axis-aligned box centred on `center` with edge lengths `size`, each face split into
// `per_edge` x `per_edge` quads.
TriangleMesh MakeBox(const Vec3& center, const Vec3& size, int per_edge = 1);

}  // namespace vesselsim::hydro
