#pragma once
// An 8-bit RGB image, rows top to bottom, and its PNG form (libpng).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vesselsim::render {

// Copyable value.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row 0 at the top

  std::uint8_t* At(int x, int y) { return rgb.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)); }
  const std::uint8_t* At(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  }
};

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes the image as PNG to a temporary name beside `path`, then renames it (a crashed writer never
// leaves a half PNG). compression 0-9 (zlib): 1 is fast and about 30 % larger than 9.
void WritePng(const std::string& path, const Image& image, int compression = 1);
// Decodes an 8-bit RGB or RGBA PNG (alpha dropped). Throws RenderError.
Image ReadPng(const std::string& path);

}  // namespace vesselsim::render
