#include "ftsim/io/png.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "ftsim/core/error.hpp"

namespace ftsim::io {

namespace {
constexpr double kMaxPngPixels = 1e8;  // 10,000 x 10,000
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

std::string encode_png_bgr(const std::uint8_t* pixels, int width, int height, std::size_t stride) {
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

GreyImage read_png_grey(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!f) throw InputError({path, 0, ""}, "cannot open image");
  png_byte sig[8];
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    throw InputError({path, 0, ""}, "not a PNG image");
  png_structp p = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, fail, warn);
  if (!p) throw InputError({path, 0, ""}, "cannot read image: no memory");
  png_infop info = png_create_info_struct(p);
  GreyImage img;
  try {
    if (!info) throw SimulationError("no memory");
    png_init_io(p, f.get());
    png_set_sig_bytes(p, 8);
    png_read_info(p, info);
    const png_byte type = png_get_color_type(p, info);
    if (png_get_bit_depth(p, info) == 16) png_set_strip_16(p);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(p);
    if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(p, info) < 8)
      png_set_expand_gray_1_2_4_to_8(p);
    if (type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(p);
    if (type == PNG_COLOR_TYPE_RGB || type == PNG_COLOR_TYPE_RGB_ALPHA ||
        type == PNG_COLOR_TYPE_PALETTE)
      png_set_rgb_to_gray_fixed(p, 1, -1, -1);  // ITU-R 601 weights, as OpenCV's grey
    png_read_update_info(p, info);
    // The size is checked before the pixels are allocated: a header may claim 2^31 x 2^31.
    const double pixels = static_cast<double>(png_get_image_width(p, info)) *
                          static_cast<double>(png_get_image_height(p, info));
    if (pixels > kMaxPngPixels)
      throw InputError({path, 0, ""},
                       "image of " + std::to_string(png_get_image_width(p, info)) + " x " +
                           std::to_string(png_get_image_height(p, info)) +
                           " pixels is beyond what ftsim reads (at most 1e8 pixels)");
    img.width = static_cast<int>(png_get_image_width(p, info));
    img.height = static_cast<int>(png_get_image_height(p, info));
    const std::size_t stride = png_get_rowbytes(p, info);
    if (stride != static_cast<std::size_t>(img.width)) throw SimulationError("unexpected layout");
    img.pixels.resize(stride * static_cast<std::size_t>(img.height));
    std::vector<png_bytep> rows(static_cast<std::size_t>(img.height));
    for (int r = 0; r < img.height; ++r)
      rows[static_cast<std::size_t>(r)] = img.pixels.data() + static_cast<std::size_t>(r) * stride;
    png_read_image(p, rows.data());
    png_read_end(p, nullptr);
  } catch (const InputError&) {
    png_destroy_read_struct(&p, &info, nullptr);
    throw;
  } catch (const std::exception& e) {
    png_destroy_read_struct(&p, &info, nullptr);
    throw InputError({path, 0, ""}, std::string("cannot read PNG image: ") + e.what());
  }
  png_destroy_read_struct(&p, &info, nullptr);
  return img;
}

}  // namespace ftsim::io
