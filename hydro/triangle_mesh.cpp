#include "vesselsim/hydro/triangle_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

namespace vesselsim::hydro {

void TriangleMesh::Append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

void TriangleMesh::Transform(const Mat3& R, const Vec3& t) {
  for (auto& v : vertices) v = R * v + t;
}

TriangleMesh Subdivided(const TriangleMesh& mesh, int times) {
  TriangleMesh out = mesh;
  for (int pass = 0; pass < times; ++pass) {
    TriangleMesh finer;
    finer.vertices = out.vertices;
    std::unordered_map<std::uint64_t, int> midpoint;  // by the edge's sorted vertex pair
    const auto middle = [&](int a, int b) {
      const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
      const auto [it, fresh] = midpoint.try_emplace(lo << 32 | hi, static_cast<int>(finer.vertices.size()));
      if (fresh) finer.vertices.push_back(0.5 * (out.vertices[a] + out.vertices[b]));
      return it->second;
    };
    finer.triangles.reserve(4 * out.triangles.size());
    for (const auto& [a, b, c] : out.triangles) {
      const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
      finer.triangles.push_back({a, ab, ca});
      finer.triangles.push_back({ab, b, bc});
      finer.triangles.push_back({ca, bc, c});
      finer.triangles.push_back({ab, bc, ca});
    }
    out = std::move(finer);
  }
  return out;
}

MeshClosure CheckClosure(const TriangleMesh& mesh) {
  // Key an undirected edge by its sorted vertex pair; count each direction separately.
  std::unordered_map<std::uint64_t, std::array<int, 2>> uses;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const auto a = static_cast<std::uint64_t>(t[e]);
      const auto b = static_cast<std::uint64_t>(t[(e + 1) % 3]);
      const std::uint64_t key = a < b ? (a << 32 | b) : (b << 32 | a);
      uses[key][a < b ? 0 : 1] += 1;
    }
  }
  MeshClosure closure;
  for (const auto& [key, count] : uses) {
    if (count[0] == 1 && count[1] == 1) continue;
    if (count[0] + count[1] == 1) {
      ++closure.boundary_edges;
    } else {
      ++closure.nonmanifold_edges;
    }
  }
  return closure;
}

namespace {
// a a^T + b b^T + c c^T + (a + b + c)(a + b + c)^T: the second moment of a triangle is A/12 of it,
// and of the tetrahedron (0, a, b, c) V/20 of it.
Mat3 CornerMoments(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 sum = a + b + c;
  return a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose();
}
}  // namespace

VolumeIntegrals IntegrateVolume(const TriangleMesh& mesh) {
  VolumeIntegrals out;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron (0, a, b, c)
    out.volume += v;
    out.first += v * (a + b + c) / 4.0;  // the fourth vertex is the origin
    out.second += v / 20.0 * CornerMoments(a, b, c);
  }
  return out;
}

Mat3 TriangleSecondMoment(const Vec3& a, const Vec3& b, const Vec3& c, double area) {
  return area / 12.0 * CornerMoments(a, b, c);
}

SurfaceIntegrals IntegrateSurface(const TriangleMesh& mesh) {
  SurfaceIntegrals out;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    out.area += area;
    out.first += area * (a + b + c) / 3.0;
    out.second += TriangleSecondMoment(a, b, c, area);
  }
  return out;
}

std::array<double, 2> VerticalExtent(const TriangleMesh& mesh_B, const Pose& pose) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const Eigen::RowVector3d down = pose.R_NB.row(2);
  for (const auto& v : mesh_B.vertices) {
    const double z = down.dot(v) + pose.p_NB_N.z();
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  return {lo, hi};
}

}  // namespace vesselsim::hydro
