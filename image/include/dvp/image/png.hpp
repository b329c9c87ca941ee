#pragma once
// PNG files <-> Image (RGBA8, straight alpha).
//
// Reading accepts every PNG colour type and bit depth (grey, grey+alpha, palette with or
// without tRNS, RGB, RGBA; 1/2/4/8/16 bits; interlaced or not) and normalises it to
// RGBA8: 16-bit samples are scaled with rounding (v * 255 / 65535), missing alpha is
// 255, no gamma correction is applied (pixel values are compared as stored). A missing,
// truncated or corrupt file throws dvp::InputError naming the file; nothing is returned
// half-decoded.
//
// Writing is 8-bit RGBA, non-interlaced, no ancillary chunks, so the same Image always
// gives the same bytes with the same zlib level (the default, 1, is fast:
// docs/design.md#known-constraints).
#include <filesystem>
#include <string>
#include <string_view>

#include "dvp/image/image.hpp"

namespace dvp::image {

Image read_png(const std::filesystem::path& file);
// The file's bytes, not yet checked (read_png is decode_png of them); InputError as
// read_png for a missing or unreadable file.
std::string read_png_bytes(const std::filesystem::path& file);

// Decodes PNG bytes already in memory; `name` is used in error messages.
Image decode_png(std::string_view bytes, const std::string& name);

// zlib_level 0 (store) .. 9 (smallest); levels 0..3 also skip row filtering (fast, and
// no larger on rendered frames). Throws std::invalid_argument if the image's
// buffer does not hold width * height * 4 bytes or a size is not positive.
std::string encode_png(const Image& image, int zlib_level = 1);

// encode_png, then dvp::write_file_atomically (no truncated file is ever left under `file`).
void write_png(const Image& image, const std::filesystem::path& file, int zlib_level = 1);

}  // namespace dvp::image
