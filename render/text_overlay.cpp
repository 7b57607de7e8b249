#include "vesselsim/render/text_overlay.hpp"

#include <algorithm>
#include <mutex>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace vesselsim::render {
namespace {

constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

// One FreeType library and face for the process, loaded on first use (FreeType faces are not
// thread-safe, hence the lock in DrawTextPanel).
struct Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  Font() {
    if (FT_Init_FreeType(&library) != 0) throw RenderError("FreeType failed to initialise");
    if (FT_New_Face(library, kFontPath, 0, &face) != 0) {
      throw RenderError(std::string("cannot load the overlay font ") + kFontPath + " (install fonts-dejavu-core)");
    }
  }
};

Font& TheFont() {
  static Font font;
  return font;
}
std::mutex font_mutex;

// The line drawn (or only measured, `image` null) with the font's size already set; the lock held.
int PenLine(Font& font, Image* image, int x, int baseline, const std::string& text, const unsigned char rgb[3]) {
  int pen_x = x;
  for (char ch : text) {
    if (FT_Load_Char(font.face, static_cast<unsigned char>(ch), image ? FT_LOAD_RENDER : FT_LOAD_DEFAULT) != 0) continue;
    const FT_GlyphSlot g = font.face->glyph;
    for (unsigned int row = 0; image && row < g->bitmap.rows; ++row) {
      for (unsigned int col = 0; col < g->bitmap.width; ++col) {
        const double a = g->bitmap.buffer[row * static_cast<unsigned int>(g->bitmap.pitch) + col] / 255.0;
        if (a > 0) Blend(*image, pen_x + g->bitmap_left + static_cast<int>(col), baseline - g->bitmap_top + static_cast<int>(row), rgb, a);
      }
    }
    pen_x += static_cast<int>(g->advance.x >> 6);
  }
  return pen_x - x;
}

}  // namespace

int DrawText(Image& image, int x, int baseline, const std::string& text, int pixel_height, const std::array<std::uint8_t, 3>& rgb) {
  std::lock_guard<std::mutex> lock(font_mutex);
  Font& font = TheFont();
  FT_Set_Pixel_Sizes(font.face, 0, static_cast<FT_UInt>(pixel_height));
  return PenLine(font, &image, x, baseline, text, rgb.data());
}

int TextWidth(const std::string& text, int pixel_height) {
  std::lock_guard<std::mutex> lock(font_mutex);
  Font& font = TheFont();
  FT_Set_Pixel_Sizes(font.face, 0, static_cast<FT_UInt>(pixel_height));
  const unsigned char none[3] = {0, 0, 0};
  return PenLine(font, nullptr, 0, 0, text, none);
}

void DrawTextPanel(Image& image, const std::vector<std::string>& lines, int pixel_height) {
  if (lines.empty()) return;
  std::lock_guard<std::mutex> lock(font_mutex);
  Font& font = TheFont();
  FT_Set_Pixel_Sizes(font.face, 0, static_cast<FT_UInt>(pixel_height));
  const int advance = static_cast<int>(font.face->size->metrics.max_advance >> 6);
  const int line_height = static_cast<int>(pixel_height * 1.3);
  std::size_t longest = 0;
  for (const auto& l : lines) longest = std::max(longest, l.size());
  const int pad = pixel_height / 2;
  const int panel_w = static_cast<int>(longest) * advance + 2 * pad, panel_h = static_cast<int>(lines.size()) * line_height + 2 * pad;
  const unsigned char dark[3] = {10, 20, 30}, white[3] = {255, 255, 255};
  for (int y = 0; y < panel_h; ++y) {
    for (int x = 0; x < panel_w; ++x) Blend(image, x, y, dark, 0.55);
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    PenLine(font, &image, pad, pad + static_cast<int>(i) * line_height + pixel_height, lines[i], white);
  }
}

}  // namespace vesselsim::render
