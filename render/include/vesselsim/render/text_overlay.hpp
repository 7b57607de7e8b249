#pragma once
// Text on an image through FreeType with the DejaVu Sans Mono face (Debian fonts-dejavu-core): the
// overlay of time, heave, roll, pitch, heading and speed. Glyphs are alpha-blended onto a darkened
// panel so the text reads over sky and water alike.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vesselsim/render/image.hpp"

namespace vesselsim::render {

// Draws the lines from the top-left corner at `pixel_height` per line. Throws RenderError when the
// font cannot be loaded.
void DrawTextPanel(Image& image, const std::vector<std::string>& lines, int pixel_height);

// One line of text with its baseline's left end at (x, baseline) [px], alpha-blended in `rgb`; the
// width it took [px]. Throws RenderError when the font cannot be loaded.
int DrawText(Image& image, int x, int baseline, const std::string& text, int pixel_height, const std::array<std::uint8_t, 3>& rgb);
// The width [px] DrawText would take.
int TextWidth(const std::string& text, int pixel_height);

}  // namespace vesselsim::render
