#pragma once
// RGBA -> yuv420p, BT.601 limited range (what the stream's colour tags say), in 16-bit
// fixed point: the same bytes on every machine (no CPU-dependent SIMD path to choose)
// and faster than swscale's accurate-rounding bicubic path
// (docs/benchmarks.md#figures-the-code-relies-on). Chroma is the mean of each 2x2 block (MPEG-2
// siting); a frame of odd size is padded by repeating its last column and row, as the encoder needs
// even sizes.
#include <cstdint>

namespace dvp::reports {

struct Yuv420Planes {
  std::uint8_t* y;
  std::uint8_t* u;
  std::uint8_t* v;
  int y_stride, u_stride, v_stride;
};

// `rgba` holds width x height pixels (4 bytes each, rows packed); the planes hold
// (width + width % 2) x (height + height % 2) luma samples and a quarter of that chroma.
void rgba_to_yuv420(const std::uint8_t* rgba, int width, int height, const Yuv420Planes& out);

}  // namespace dvp::reports
