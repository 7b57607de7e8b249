#include "vesselsim/sim/mesh_file.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace vesselsim::sim {

hydro::TriangleMesh LoadMeshFile(const std::string& path, const SourceMark& mark) {
  Assimp::Importer importer;
  // Vertices are joined by position only: normals and texture seams must not split the surface.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TEXCOORDS |
                                                          aiComponent_COLORS | aiComponent_TANGENTS_AND_BITANGENTS);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene || !scene->HasMeshes()) {
    throw InputError({{mark, "a mesh file assimp can read", "'" + path + "': " + importer.GetErrorString(), {}}});
  }
  hydro::TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    hydro::TriangleMesh part;
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      part.vertices.emplace_back(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      part.triangles.push_back({static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                                static_cast<int>(face.mIndices[2])});
    }
    mesh.Append(part);
  }
  if (mesh.triangles.empty()) {
    throw InputError({{mark, "a mesh file with triangles", "'" + path + "' has none", {}}});
  }
  return mesh;
}

}  // namespace vesselsim::sim
