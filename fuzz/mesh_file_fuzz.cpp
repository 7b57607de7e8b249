// libFuzzer: the hull mesh reader (assimp, then our closure and size checks) on any bytes. The first
// byte picks the file's extension, which is how assimp picks its importer; the rest is the file
// (tools/fuzz.sh prefixes the shipped meshes with their byte to seed it).
#include "fuzz_workspace.hpp"
#include "mesh_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kExtensions[] = {"obj", "stl", "ply", "off", "gltf"};
  if (size < 1) return 0;
  const std::string name = std::string("hull.") + kExtensions[data[0] % 5];
  const std::string path = vesselsim::fuzz::WriteInput(name, data + 1, size - 1);
  const vesselsim::scenario::SourceMark mark{"fuzz.yaml", 1, 1, "vessel.hull.file"};
  vesselsim::fuzz::ExpectOnlyInputErrors([&] { (void)vesselsim::scenario::LoadMeshFile(path, mark); });
  return 0;
}
