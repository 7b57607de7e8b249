#pragma once
// Hull meshes from files (OBJ, STL, PLY, glTF, ...) read with assimp.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vesselsim/hydro/triangle_mesh.hpp"
#include "vesselsim/sim/input_error.hpp"

namespace vesselsim::sim {

// A coloured part of a hull surface: its triangles run from first_triangle to the next part's.
struct SurfacePart {
  std::string name;
  std::size_t first_triangle = 0;
  Eigen::Vector3f color = Eigen::Vector3f(0.93f, 0.93f, 0.89f);  // linear RGB 0-1
};

// All meshes of the file merged, with coincident vertices joined across them (STL stores none
// shared; OBJ and glTF split a surface at every material change) so that closure can be checked.
// `parts`, if given, receives one part per mesh with its material's name and diffuse colour.
// Throws InputError at `mark` when the file cannot be read.
hydro::TriangleMesh LoadMeshFile(const std::string& path, const SourceMark& mark, std::vector<SurfacePart>* parts = nullptr);

}  // namespace vesselsim::sim
