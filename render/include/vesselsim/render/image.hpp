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

// Mixes `rgb` into pixel (x, y) with weight alpha in [0, 1]; a pixel outside the image is skipped, so
// that what is drawn over a frame may run off its edges.
inline void Blend(Image& img, int x, int y, const unsigned char rgb[3], double alpha) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = img.At(x, y);
  for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(p[c] * (1 - alpha) + rgb[c] * alpha + 0.5);
}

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
