#pragma once
// PNG files through libpng (the only image format ftsim reads or writes): kept apart from
// OpenCV's imgcodecs, whose codec dependencies (~140 shared libraries) would otherwise load with
// every ftsim command (issue 9). Pixels are 8-bit, rows top to bottom.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ftsim::io {

/// The PNG file content of BGR pixels, rows `stride` bytes apart; SimulationError if libpng fails.
std::string encode_png_bgr(const std::uint8_t* pixels, int width, int height, std::size_t stride);

/// A PNG file as 8-bit grey levels (colour converted, alpha dropped, 16-bit reduced).
struct GreyImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first
};
/// InputError naming the file if it cannot be read or is not a PNG.
GreyImage read_png_grey(const std::string& path);

}  // namespace ftsim::io
