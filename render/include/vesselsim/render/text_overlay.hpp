#pragma once
// Text on an image through FreeType with the DejaVu Sans Mono face (Debian fonts-dejavu-core): the
// overlay of time, heave, roll, pitch, heading and speed. Glyphs are alpha-blended onto a darkened
// panel so the text reads over sky and water alike.
#include <string>
#include <vector>

#include "vesselsim/render/image.hpp"

namespace vesselsim::render {

// Draws the lines from the top-left corner at `pixel_height` per line. Throws RenderError when the
// font cannot be loaded.
void DrawTextPanel(Image& image, const std::vector<std::string>& lines, int pixel_height);

}  // namespace vesselsim::render
