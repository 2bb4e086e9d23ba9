#include "png.hpp"

#include <png.h>

#include <vector>

#include "ftsim/core/error.hpp"

namespace ftsim::plot {

namespace {
void append(png_structp p, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(p));
  out->append(reinterpret_cast<const char*>(data), n);
}
void no_flush(png_structp) {}
[[noreturn]] void fail(png_structp, png_const_charp msg) {
  throw SimulationError(std::string("PNG encoding failed: ") + msg);
}
void warn(png_structp, png_const_charp) {}
}  // namespace

std::string encode_png_bgr(const std::uint8_t* pixels, int width, int height,
                           std::size_t stride) {
  std::string out;
  png_structp p = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, fail, warn);
  if (!p) throw SimulationError("PNG encoding failed: no memory");
  png_infop info = png_create_info_struct(p);
  if (!info) {
    png_destroy_write_struct(&p, nullptr);
    throw SimulationError("PNG encoding failed: no memory");
  }
  try {
    png_set_write_fn(p, &out, append, no_flush);
    png_set_IHDR(p, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(p, info);
    png_set_bgr(p);
    std::vector<png_bytep> rows(static_cast<std::size_t>(height));
    for (int r = 0; r < height; ++r)
      rows[static_cast<std::size_t>(r)] =
          const_cast<png_bytep>(pixels + static_cast<std::size_t>(r) * stride);
    png_write_image(p, rows.data());
    png_write_end(p, nullptr);
  } catch (...) {
    png_destroy_write_struct(&p, &info);
    throw;
  }
  png_destroy_write_struct(&p, &info);
  return out;
}

}  // namespace ftsim::plot
