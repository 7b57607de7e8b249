#pragma once
// The one place where the physics' NED world meets OpenGL's axes (DESIGN.md, frames).
// GL world: x east, y up, z south (right-handed, y up, as OpenGL's conventions expect):
//   p_GL = (p_N.y, -p_N.z, -p_N.x),  R_GL = C R_N C^T with C the matrix below.
#include <Eigen/Core>

namespace vesselsim::render {

inline Eigen::Matrix3d NedToGlMatrix() {
  Eigen::Matrix3d c;
  c << 0, 1, 0,    // east
      0, 0, -1,    // up
      -1, 0, 0;    // south
  return c;
}

inline Eigen::Vector3d NedToGl(const Eigen::Vector3d& p_N) { return NedToGlMatrix() * p_N; }

}  // namespace vesselsim::render
