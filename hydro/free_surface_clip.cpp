#include "vesselsim/hydro/free_surface_clip.hpp"

namespace vesselsim::hydro {

int ClipBelowSurface(const std::array<Vec3, 3>& r, const std::array<double, 3>& depth,
                     std::array<WetTriangle, 2>& out, WaterlineSegment* segment) {
  int wet_count = 0;
  for (double d : depth) wet_count += d > 0.0 ? 1 : 0;
  if (wet_count == 0) return 0;
  if (wet_count == 3) {
    out[0] = {r, depth};
    return 1;
  }
  // Rotate the vertex order (keeping the winding) so that vertex 0 is the odd one out: the single
  // wet vertex when one is wet, the single dry vertex when two are wet.
  const bool lone_is_wet = wet_count == 1;
  int lone = 0;
  for (int i = 0; i < 3; ++i) {
    if ((depth[i] > 0.0) == lone_is_wet) lone = i;
  }
  const int i0 = lone, i1 = (lone + 1) % 3, i2 = (lone + 2) % 3;
  const auto cut = [&](int a, int b) {
    const double s = depth[a] / (depth[a] - depth[b]);  // depth changes sign between a and b
    return Vec3(r[a] + s * (r[b] - r[a]));
  };
  const Vec3 p01 = cut(i0, i1);  // on edge i0 -> i1
  const Vec3 p20 = cut(i2, i0);  // on edge i2 -> i0
  if (lone_is_wet) {
    out[0] = {{r[i0], p01, p20}, {depth[i0], 0.0, 0.0}};
    if (segment) *segment = {p01, p20};
    return 1;
  }
  // Two wet vertices i1, i2: the wet quadrilateral p01 -> i1 -> i2 -> p20.
  out[0] = {{p01, r[i1], r[i2]}, {0.0, depth[i1], depth[i2]}};
  out[1] = {{p01, r[i2], p20}, {0.0, depth[i2], 0.0}};
  if (segment) *segment = {p20, p01};
  return 2;
}

}  // namespace vesselsim::hydro
