#pragma once
// PNG encoding with libpng (the only image format ftsim writes): 8-bit BGR pixels, rows top to
// bottom, `stride` bytes apart. Kept apart from OpenCV's imgcodecs, whose codec dependencies
// (~140 shared libraries) would otherwise load with every ftsim command.
#include <cstdint>
#include <string>

namespace ftsim::plot {

/// The PNG file content; SimulationError if libpng fails.
std::string encode_png_bgr(const std::uint8_t* pixels, int width, int height, std::size_t stride);

}  // namespace ftsim::plot
