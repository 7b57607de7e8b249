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

// A Wigley hull (Wigley 1934; the standard test hull of seakeeping codes): half-breadth
// y = (B / 2)(1 - (2x / L)^2)(1 - (zeta / T)^2) at depth zeta below the design waterline, wall-sided
// above it, closed by a flat deck at `depth` above the keel. Vessel frame: keel at z = 0, centred on
// `centre_y`. `along` and `down` facets along the length and the height.
TriangleMesh MakeWigleyHull(double length, double beam, double draft, double depth, double centre_y, int along,
                            int down);

}  // namespace vesselsim::hydro
