#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <png.h>

#include "vesselsim/base/unique_name.hpp"
#include "vesselsim/render/image.hpp"

namespace vesselsim::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// The temporary file, removed unless it was renamed onto its target.
struct TemporaryFile {
  std::filesystem::path path;
  bool kept = false;
  ~TemporaryFile() {
    std::error_code ignored;
    if (!kept) std::filesystem::remove(path, ignored);
  }
};

}  // namespace

void WritePng(const std::string& path, const Image& image, int compression) {
  const std::filesystem::path target(path);
  std::string hidden = ".";  // built in steps: GCC 12 warns falsely (-Wrestrict) on "." + std::string
  hidden += target.filename().string();
  hidden += ".tmp" + base::UniqueSuffix();
  TemporaryFile temp{target.parent_path() / hidden};
  {
    File f(std::fopen(temp.path.c_str(), "wb"));
    if (!f) throw RenderError("cannot write '" + path + "': " + std::strerror(errno));
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) throw RenderError("libpng: out of memory");
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      throw RenderError("libpng failed writing '" + path + "'");
    }
    png_init_io(png, f.get());
    png_set_compression_level(png, compression);
    png_set_filter(png, 0, compression <= 1 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.At(0, y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    // stdio buffers: a full disk shows only at the flush or the close (issue #11: a PNG cut at 4,096 bytes).
    const bool written = std::fflush(f.get()) == 0 && !std::ferror(f.get());
    const int error = errno;
    if (std::fclose(f.release()) != 0 || !written) throw RenderError("cannot write '" + path + "': " + std::strerror(written ? errno : error));
  }
  std::error_code ec;
  std::filesystem::rename(temp.path, target, ec);
  if (ec) throw RenderError("cannot write '" + path + "': " + ec.message());
  temp.kept = true;
}

Image ReadPng(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw RenderError("cannot read '" + path + "'");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) throw RenderError("libpng: out of memory");
  Image image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw RenderError("'" + path + "' is not a PNG libpng can decode");
  }
  png_init_io(png, f.get());
  png_read_info(png, info);
  png_set_strip_16(png);
  png_set_palette_to_rgb(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
  for (int y = 0; y < image.height; ++y) png_read_row(png, image.At(0, y), nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace vesselsim::render
