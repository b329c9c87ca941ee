#pragma once
// A per-pixel perceptual check until golden/ owns the comparator: the YIQ colour
// distance of Kotsarenko & Ramos (2010), as used by pixelmatch, normalised so 1 is the
// largest possible difference (black vs white is 1). A pixel "differs" above
// `threshold`.
#include <cstdint>

#include "dvp/render/image.hpp"

namespace dvp::render::testing {

inline double yiq_distance(const std::uint8_t* a, const std::uint8_t* b) {
  auto yiq = [](const std::uint8_t* p, double& y, double& i, double& q) {
    const double r = p[0], g = p[1], bl = p[2];
    y = r * 0.29889531 + g * 0.58662247 + bl * 0.11448223;
    i = r * 0.59597799 - g * 0.27417610 - bl * 0.32180189;
    q = r * 0.21147017 - g * 0.52261711 + bl * 0.31114694;
  };
  double ya, ia, qa, yb, ib, qb;
  yiq(a, ya, ia, qa);
  yiq(b, yb, ib, qb);
  const double dy = ya - yb, di = ia - ib, dq = qa - qb;
  constexpr double kMax = 35215.0;  // the distance of black from white
  return (0.5053 * dy * dy + 0.299 * di * di + 0.1957 * dq * dq) / kMax;
}

struct DiffCount {
  long differing = 0;
  long total = 0;
  double fraction() const { return total == 0 ? 0.0 : static_cast<double>(differing) / total; }
};

inline DiffCount count_differing(const Image& a, const Image& b, double threshold) {
  DiffCount d;
  if (a.width != b.width || a.height != b.height) {
    d.total = d.differing = static_cast<long>(a.width) * a.height;
    return d;
  }
  d.total = static_cast<long>(a.width) * a.height;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (yiq_distance(a.pixel(x, y), b.pixel(x, y)) > threshold) ++d.differing;
    }
  }
  return d;
}

}  // namespace dvp::render::testing
