#pragma once
// 16-bit grey PNG files for depth frames (libpng). Writing goes to a temporary
// file that is renamed into place, so a file under its final name is whole.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace headscan {

struct Gray16Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> pixels;  // row-major
};

/// @throws InputError naming the file when it is missing, not a PNG, truncated,
/// or not a one-channel 8/16-bit image.
Gray16Image readPng16(const std::filesystem::path& file);

/// Writes atomically (temporary file, fsync when `durable`, rename).
void writePng16(const std::filesystem::path& file, const Gray16Image& image, bool durable = true);

/// An 8-bit RGB PNG, for rendered previews in docs and reports.
void writePngRgb8(const std::filesystem::path& file, int width, int height,
                  const std::vector<std::uint8_t>& rgb);

}  // namespace headscan
