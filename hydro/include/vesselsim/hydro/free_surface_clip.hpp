#pragma once
// Cutting a hull triangle at the free surface (the "water interaction model for boats in video games"
// method, Kerner 2015, REFERENCES.md): depths are linear along each edge, so the waterline crosses an
// edge where the depth changes sign, and the wet part of a triangle is a triangle or a quadrilateral.
#include <array>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::hydro {

struct WetTriangle {
  std::array<Vec3, 3> r;       // vertices [m], same frame as the input, same winding
  std::array<double, 3> depth;  // [m] below the surface, >= 0 (0 on the waterline)
};

// The cut points on the waterline, in the order they appear on the boundary of the submerged
// region walked with the triangle's winding: leaves the water at `exit`, re-enters at `enter`.
struct WaterlineSegment {
  Vec3 exit;
  Vec3 enter;
};

// Writes the submerged part of triangle (r, depth) as 0, 1 or 2 triangles into `out` and returns how
// many; when the triangle crosses the surface, `segment` (if given) receives its waterline segment.
int ClipBelowSurface(const std::array<Vec3, 3>& r, const std::array<double, 3>& depth,
                     std::array<WetTriangle, 2>& out, WaterlineSegment* segment = nullptr);

}  // namespace vesselsim::hydro
