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

inline std::uint8_t luma(const std::uint8_t* p) {
  return static_cast<std::uint8_t>(16 + ((kYr * p[0] + kYg * p[1] + kYb * p[2] + 32768) >> 16));
}

}  // namespace

void rgba_to_yuv420(const std::uint8_t* rgba, int width, int height, const Yuv420Planes& out) {
  const int ow = width + (width & 1), oh = height + (height & 1);
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < oh; y += 2) {
    const std::uint8_t* r0 = rgba + row * static_cast<std::size_t>(std::min(y, height - 1));
    const std::uint8_t* r1 = rgba + row * static_cast<std::size_t>(std::min(y + 1, height - 1));
    std::uint8_t* y0 = out.y + static_cast<std::ptrdiff_t>(y) * out.y_stride;
    std::uint8_t* y1 = y0 + out.y_stride;
    std::uint8_t* u = out.u + static_cast<std::ptrdiff_t>(y / 2) * out.u_stride;
    std::uint8_t* v = out.v + static_cast<std::ptrdiff_t>(y / 2) * out.v_stride;
    for (int x = 0; x < ow; x += 2) {
      const std::size_t a = static_cast<std::size_t>(std::min(x, width - 1)) * 4;
      const std::size_t b = static_cast<std::size_t>(std::min(x + 1, width - 1)) * 4;
      y0[x] = luma(r0 + a);
      y0[x + 1] = luma(r0 + b);
      y1[x] = luma(r1 + a);
      y1[x + 1] = luma(r1 + b);
      const int sr = r0[a] + r0[b] + r1[a] + r1[b];
      const int sg = r0[a + 1] + r0[b + 1] + r1[a + 1] + r1[b + 1];
      const int sb = r0[a + 2] + r0[b + 2] + r1[a + 2] + r1[b + 2];
      // Sums of four: divide by 4 inside the 2^18 shift, round to nearest.
      u[x / 2] = static_cast<std::uint8_t>(128 + ((kUr * sr + kUg * sg + kUb * sb + (1 << 17)) >> 18));
      v[x / 2] = static_cast<std::uint8_t>(128 + ((kVr * sr + kVg * sg + kVb * sb + (1 << 17)) >> 18));
    }
  }
}

}  // namespace dvp::reports
