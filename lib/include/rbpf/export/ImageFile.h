#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace rbpf::exporter {

/// Writes an 8-bit image as a PNG (zlib only, no OpenCV): `height` rows of `width` pixels, row r
/// at pixels + r * row_bytes (row_bytes >= width * channels; bytes past a row's pixels are
/// ignored). channels 1 is grey (PNG colour type 0); channels 3 is colour given in B,G,R order,
/// as OpenCV holds it, and written as PNG RGB (colour type 2), so the file shows the colours
/// cv::imwrite's would. Every row is Up-filtered and deflated at zlib level 1 with Z_RLE: as
/// fast as cv::imwrite's defaults (Sub, level 1, Z_RLE), and smaller files for maps, whose rows
/// mostly repeat the row above. Writes `path` directly (created or truncated). Throws
/// RuntimeError when width or height is not positive, channels is not 1 or 3, pixels is null
/// or row_bytes is less than width * channels (nothing is written then); IoError naming `path`
/// when the file cannot be opened or written.
void writePng(const std::string& path, int width, int height, int channels,
              const std::uint8_t* pixels, std::size_t row_bytes);

/// Writes an 8-bit grey image as a binary PGM (P5, maxval 255), byte for byte the file
/// cv::imwrite writes for it: the header "P5\n<width> <height>\n255\n", then the rows. The
/// pixels are laid out as for writePng with one channel. Throws RuntimeError for a bad size,
/// null pixels or row_bytes < width; IoError naming `path` when it cannot be written.
void writePgm(const std::string& path, int width, int height, const std::uint8_t* pixels,
              std::size_t row_bytes);

}  // namespace rbpf::exporter
