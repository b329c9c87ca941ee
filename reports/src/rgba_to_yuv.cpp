#include "rgba_to_yuv.hpp"

#include <algorithm>
#include <cstddef>

namespace dvp::reports {
namespace {

// BT.601: Y = 16 + (65.481 R + 128.553 G + 24.966 B) / 255, Cb = 128 + (-37.797 R
// - 74.203 G + 112 B) / 255, Cr = 128 + (112 R - 93.786 G - 18.214 B) / 255, times
// 2^16, rounded; the chroma rows sum to 0 so grey stays exactly 128.
constexpr int kYr = 16829, kYg = 33039, kYb = 6416;
constexpr int kUr = -9714, kUg = -19070, kUb = 28784;
constexpr int kVr = 28784, kVg = -24103, kVb = -4681;

// One row of luma; plain loops over whole rows, which the compiler vectorises.
void luma_row(const std::uint8_t* rgba, int width, std::uint8_t* y) {
  for (int x = 0; x < width; ++x) {
    const std::uint8_t* p = rgba + static_cast<std::ptrdiff_t>(x) * 4;
    y[x] = static_cast<std::uint8_t>(16 + ((kYr * p[0] + kYg * p[1] + kYb * p[2] + 32768) >> 16));
  }
}

// One row of chroma from two rows of RGBA: the mean of each 2x2 block, `pairs` of them,
// all inside the frame.
void chroma_row(const std::uint8_t* r0, const std::uint8_t* r1, int pairs, std::uint8_t* u,
                std::uint8_t* v) {
  for (int i = 0; i < pairs; ++i) {
    const std::uint8_t* a = r0 + static_cast<std::ptrdiff_t>(i) * 8;
    const std::uint8_t* b = r1 + static_cast<std::ptrdiff_t>(i) * 8;
    const int sr = a[0] + a[4] + b[0] + b[4];
    const int sg = a[1] + a[5] + b[1] + b[5];
    const int sb = a[2] + a[6] + b[2] + b[6];
    // Sums of four: divide by 4 inside the 2^18 shift, round to nearest.
    u[i] = static_cast<std::uint8_t>(128 + ((kUr * sr + kUg * sg + kUb * sb + (1 << 17)) >> 18));
    v[i] = static_cast<std::uint8_t>(128 + ((kVr * sr + kVg * sg + kVb * sb + (1 << 17)) >> 18));
  }
}

}  // namespace

void rgba_to_yuv420(const std::uint8_t* rgba, int width, int height, const Yuv420Planes& out) {
  const int ow = width + (width & 1), oh = height + (height & 1);
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  // The last column again, for an odd width: a two-pixel copy of each row's end.
  std::uint8_t edge0[8], edge1[8];
  for (int y = 0; y < oh; y += 2) {
    const std::uint8_t* r0 = rgba + row * static_cast<std::size_t>(std::min(y, height - 1));
    const std::uint8_t* r1 = rgba + row * static_cast<std::size_t>(std::min(y + 1, height - 1));
    std::uint8_t* y0 = out.y + static_cast<std::ptrdiff_t>(y) * out.y_stride;
    std::uint8_t* y1 = y0 + out.y_stride;
    std::uint8_t* u = out.u + static_cast<std::ptrdiff_t>(y / 2) * out.u_stride;
    std::uint8_t* v = out.v + static_cast<std::ptrdiff_t>(y / 2) * out.v_stride;
    luma_row(r0, width, y0);
    luma_row(r1, width, y1);
    chroma_row(r0, r1, width / 2, u, v);
    if (ow != width) {
      y0[width] = y0[width - 1];
      y1[width] = y1[width - 1];
      for (int c = 0; c < 4; ++c) {
        edge0[c] = edge0[c + 4] = r0[row - 4 + static_cast<std::size_t>(c)];
        edge1[c] = edge1[c + 4] = r1[row - 4 + static_cast<std::size_t>(c)];
      }
      chroma_row(edge0, edge1, 1, u + width / 2, v + width / 2);
    }
  }
}

}  // namespace dvp::reports
