#pragma once
// What every libFuzzer harness here shares: a private folder laid out like the source tree's
// scenarios/ and assets/ (the latter a link to the real one), so that a shipped scenario used as a seed
// finds its `from:` vessel and its meshes, and a file the fuzzer writes there is read the way a user's
// is, by path. Only input errors are expected of bad input: any other exception escaping a reader is a
// finding, so it aborts (libFuzzer then saves the input that caused it).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>

#include "vesselsim/scenario/input_error.hpp"

namespace vesselsim::fuzz {

inline const std::filesystem::path& Workspace() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    std::string pattern = (fs::temp_directory_path() / "vesselsim-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    const fs::path root(pattern);
    fs::create_directories(root / "scenarios");
    fs::create_directories(root / "vessels");
    fs::create_symlink(fs::path(VESSELSIM_SOURCE_DIR) / "assets", root / "assets");
    fs::create_symlink(fs::path(VESSELSIM_SOURCE_DIR) / "assets" / "meshes", root / "meshes");
    std::atexit([] { std::error_code ignored; fs::remove_all(Workspace(), ignored); });
    return root;
  }();
  return dir;
}

// Writes the fuzzer's bytes to `relative` inside the workspace and returns its path.
inline std::string WriteInput(const std::string& relative, const uint8_t* data, size_t size) {
  const std::filesystem::path path = Workspace() / relative;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
  return path.string();
}

// Runs `read`; an input error is the reader doing its job, anything else is reported and aborts.
template <typename Read>
void ExpectOnlyInputErrors(Read&& read) {
  try {
    read();
  } catch (const scenario::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "finding: %s escaped the reader: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
}

}  // namespace vesselsim::fuzz
