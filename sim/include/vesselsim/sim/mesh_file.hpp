#pragma once
// Hull meshes from files (OBJ, STL, PLY, glTF, ...) read with assimp.
#include <string>

#include "vesselsim/hydro/triangle_mesh.hpp"
#include "vesselsim/sim/input_error.hpp"

namespace vesselsim::sim {

// All meshes of the file merged, with coincident vertices joined (STL stores none shared) so that
// closure can be checked. Throws InputError at `mark` when the file cannot be read.
hydro::TriangleMesh LoadMeshFile(const std::string& path, const SourceMark& mark);

}  // namespace vesselsim::sim
