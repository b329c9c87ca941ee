#pragma once
// An RGBA8 raster: the value every backend produces and golden/ and reports/ consume.
#include <cstdint>
#include <vector>

#include "dvp/image/pixel_allocator.hpp"

namespace dvp::image {

struct Image {
  int width = 0;
  int height = 0;
  // Row-major, top row first, 4 bytes per pixel (R, G, B, A), straight (not
  // premultiplied) alpha. Size is width * height * 4. Large buffers sit on huge pages
  // (pixel_allocator.hpp).
  std::vector<std::uint8_t, PixelAllocator<std::uint8_t>> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  std::uint8_t* pixel(int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  friend bool operator==(const Image&, const Image&) = default;
};

}  // namespace dvp::image
