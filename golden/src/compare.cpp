// The comparator: pixelmatch 7.x semantics (see compare.hpp), restructured for speed.
//
// pixelmatch visits every pixel. Here rows are scanned sixteen pixels (64 bytes, one
// cache line) at a time, with SSE2 where the target has it and 32-bit words otherwise;
// only a block that holds a differing pixel is looked at pixel by pixel,
// and only a pixel whose RGBA word differs is converted to YIQ. Floating-point
// expressions keep pixelmatch's operand order (and the build uses -ffp-contract=off), so
// a delta sitting exactly on the threshold falls on the same side as in JavaScript.
#include "dvp/golden/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dvp::golden {
namespace {

// YIQ coefficients (Kotsarenko & Ramos), as pixelmatch.
constexpr double kYr = 0.29889531, kYg = 0.58662247, kYb = 0.11448223;
constexpr double kIr = 0.59597799, kIg = 0.27417610, kIb = 0.32180189;
constexpr double kQr = 0.21147017, kQg = 0.52261711, kQb = 0.31114694;
constexpr double kWy = 0.5053, kWi = 0.299, kWq = 0.1957;

constexpr int kBlockPixels = 16;  // one scan step: 64 bytes, one cache line

inline void prefetch([[maybe_unused]] const std::uint8_t* p) {
#if defined(__GNUC__)
  __builtin_prefetch(p);
#endif
}

inline std::uint32_t load32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Bit j set when pixel j of the 16-pixel block differs between a and b. SSE2 is part of
// every x86-64 CPU (no -march needed); elsewhere a plain loop the compiler vectorises.
inline unsigned differing_pixels(const std::uint8_t* a, const std::uint8_t* b) {
#if defined(__SSE2__)
  unsigned equal = 0;
  for (int i = 0; i < 4; ++i) {
    const __m128i va = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + 16 * i));
    const __m128i vb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + 16 * i));
    const int lanes = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(va, vb)));
    equal |= static_cast<unsigned>(lanes) << (4 * i);
  }
  return ~equal & 0xffffu;
#else
  unsigned differing = 0;
  for (int j = 0; j < kBlockPixels; ++j)
    differing |= (load32(a + 4 * j) != load32(b + 4 * j) ? 1u : 0u) << j;
  return differing;
#endif
}

// True when the 16 pixels starting at p are all the same RGBA word.
inline bool block_uniform(const std::uint8_t* p) {
#if defined(__SSE2__)
  const __m128i v = _mm_set1_epi32(static_cast<int>(load32(p)));
  __m128i all = _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), v);
  for (int i = 1; i < 4; ++i) {
    all = _mm_and_si128(
        all, _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * i)), v));
  }
  return _mm_movemask_epi8(all) == 0xffff;
#else
  const std::uint32_t v = load32(p);
  std::uint32_t differing = 0;
  for (int j = 1; j < kBlockPixels; ++j) differing |= load32(p + 4 * j) ^ v;
  return differing == 0;
#endif
}

// Colour channel differences of two pixels. Pixels that are not fully opaque are
// composited over pixelmatch's background pattern, which depends on the byte offset `k`
// of the pixel (JavaScript's `k / phi | 0` is a truncation; k < 2^31 here).
struct Deltas {
  double r, g, b;
};

inline Deltas channel_deltas(int r1, int g1, int b1, int a1, const std::uint8_t* p2,
                             std::size_t k) {
  const int r2 = p2[0], g2 = p2[1], b2 = p2[2], a2 = p2[3];
  if (a1 < 255 || a2 < 255) {
    const double kd = static_cast<double>(k);
    const int rb = 48 + 159 * static_cast<int>(k % 2);
    const int gb =
        48 + 159 * static_cast<int>(static_cast<std::int64_t>(kd / 1.618033988749895) % 2);
    const int bb =
        48 + 159 * static_cast<int>(static_cast<std::int64_t>(kd / 2.618033988749895) % 2);
    const int da = a1 - a2;
    return {static_cast<double>(r1 * a1 - r2 * a2 - rb * da) / 255,
            static_cast<double>(g1 * a1 - g2 * a2 - gb * da) / 255,
            static_cast<double>(b1 * a1 - b2 * a2 - bb * da) / 255};
  }
  return {static_cast<double>(r1 - r2), static_cast<double>(g1 - g2), static_cast<double>(b1 - b2)};
}

// Squared YIQ distance, negative when p2 is darker than p1. The caller knows the pixels
// differ as 32-bit words.
inline double color_delta(const std::uint8_t* p1, const std::uint8_t* p2, std::size_t k) {
  const Deltas d = channel_deltas(p1[0], p1[1], p1[2], p1[3], p2, k);
  const double y = d.r * kYr + d.g * kYg + d.b * kYb;
  const double i = d.r * kIr - d.g * kIg - d.b * kIb;
  const double q = d.r * kQr - d.g * kQg + d.b * kQb;
  const double delta = kWy * y * y + kWi * i * i + kWq * q * q;
  return y > 0 ? -delta : delta;
}

// Brightness difference between the centre pixel (c*, at byte offset k) and a neighbour.
inline double brightness_delta(int cr, int cg, int cb, int ca, const std::uint8_t* neighbour,
                               std::size_t k) {
  if (cr == neighbour[0] && cg == neighbour[1] && cb == neighbour[2] && ca == neighbour[3])
    return 0.0;
  const Deltas d = channel_deltas(cr, cg, cb, ca, neighbour, k);
  return d.r * kYr + d.g * kYg + d.b * kYb;
}

class Comparer {
 public:
  Comparer(const image::Image& actual, const image::Image& baseline, const CompareOptions& options)
      : img1_(baseline.rgba.data()),
        img2_(actual.rgba.data()),
        width_(baseline.width),
        height_(baseline.height),
        options_(options),
        max_allowed_delta_(kMaxYiqDelta * options.threshold * options.threshold) {}

  // Every pixel, when `out` is null only the differing ones.
  void run(Diff& diff, std::uint8_t* out) {
    out_ = out;
    draw_background_ = out != nullptr && !options_.diff_mask;
    const std::size_t row_bytes = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * row_bytes;
      if (!draw_background_ && std::memcmp(img1_ + row, img2_ + row, row_bytes) == 0) continue;
      // The anti-aliasing test of a pixel reads the next row, which the scan has not
      // reached yet. Ask for the row after it, so that by the time the scan is one row
      // further down, the rows its tests read are already in the cache.
      const bool prefetch_rows = y + 2 < height_;
      int x = 0;
      for (; x + kBlockPixels <= width_; x += kBlockPixels) {
        const std::size_t k = row + static_cast<std::size_t>(x) * 4;
        if (prefetch_rows) {
          prefetch(img1_ + k + 2 * row_bytes);
          prefetch(img2_ + k + 2 * row_bytes);
        }
        const unsigned differing = differing_pixels(img1_ + k, img2_ + k);
        if (draw_background_) {
          if (differing == 0 && block_uniform(img1_ + k)) {
            draw_gray_block(k);  // flat areas: one grey for 16 pixels
          } else {
            for (int j = 0; j < kBlockPixels; ++j) {
              if ((differing >> j & 1u) == 0) draw_gray(k + static_cast<std::size_t>(j) * 4);
            }
          }
        }
        for (unsigned bits = differing; bits != 0; bits &= bits - 1) {
          const int j = std::countr_zero(bits);
          visit_differing(diff, x + j, y, k + static_cast<std::size_t>(j) * 4);
        }
      }
      for (; x < width_; ++x) visit(diff, x, y, row + static_cast<std::size_t>(x) * 4);
    }
  }

  // The identical fast path with a diff image: the faded baseline only.
  void draw_all_gray(std::uint8_t* out) {
    out_ = out;
    const std::size_t bytes =
        static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4;
    constexpr std::size_t kBlockBytes = kBlockPixels * 4;
    std::size_t k = 0;
    for (; k + kBlockBytes <= bytes; k += kBlockBytes) {
      if (block_uniform(img1_ + k)) {
        draw_gray_block(k);
      } else {
        for (std::size_t j = 0; j < kBlockBytes; j += 4) draw_gray(k + j);
      }
    }
    for (; k < bytes; k += 4) draw_gray(k);
  }

 private:
  void visit(Diff& diff, int x, int y, std::size_t k) {
    if (load32(img1_ + k) == load32(img2_ + k)) {
      if (draw_background_) draw_gray(k);
      return;
    }
    visit_differing(diff, x, y, k);
  }

  // A pixel whose RGBA words differ.
  void visit_differing(Diff& diff, int x, int y, std::size_t k) {
    const double delta = color_delta(img1_ + k, img2_ + k, k);
    const double magnitude = std::abs(delta);
    diff.max_delta = std::max(diff.max_delta, magnitude);
    if (!(magnitude > max_allowed_delta_)) {
      if (draw_background_) draw_gray(k);
      return;
    }
    if (!options_.include_aa && (antialiased(img1_, x, y) || antialiased(img2_, x, y))) {
      ++diff.anti_aliased;
      if (draw_background_) draw(k, options_.aa_color);
      return;
    }
    ++diff.mismatched;
    if (!diff.mismatch_bounds) {
      diff.mismatch_bounds = Region{x, y, x, y};
    } else {
      Region& r = *diff.mismatch_bounds;
      r.x0 = std::min(r.x0, x);
      r.x1 = std::max(r.x1, x);
      r.y1 = y;  // rows are visited in order
    }
    if (out_ != nullptr)
      draw(k,
           delta < 0 ? options_.diff_color_alt.value_or(options_.diff_color) : options_.diff_color);
  }

  // pixelmatch's antialiased(): is the pixel (x1, y1) of `img` likely part of an
  // anti-aliased edge? Neighbours are visited column by column (x outer, y inner) as in
  // pixelmatch, which decides which of several equally dark neighbours is "the darkest".
  bool antialiased(const std::uint8_t* img, int x1, int y1) const {
    // Shortcut, exact: when all 8 neighbours are the same colour they have the same
    // brightness delta, so either three or more are "equal" or none is darker (or none
    // brighter) than the centre; pixelmatch answers false in both cases. This is the
    // usual case for an isolated changed pixel and costs 8 loads instead of 8 deltas.
    if (x1 > 0 && y1 > 0 && x1 + 1 < width_ && y1 + 1 < height_ && neighbours_uniform(img, x1, y1))
      return false;
    const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
    const int x2 = std::min(x1 + 1, width_ - 1), y2 = std::min(y1 + 1, height_ - 1);
    const std::size_t k = offset(x1, y1);
    const int cr = img[k], cg = img[k + 1], cb = img[k + 2], ca = img[k + 3];
    int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    double min = 0.0, max = 0.0;
    int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
    std::uint32_t last_word = load32(img + k);  // the centre itself: delta 0
    double last_delta = 0.0;
    for (int x = x0; x <= x2; ++x) {
      for (int y = y0; y <= y2; ++y) {
        if (x == x1 && y == y1) continue;
        // Equal neighbours give equal deltas (the background depends on the centre's
        // offset only): remember the last one, flat surroundings cost one evaluation.
        const std::uint8_t* neighbour = img + offset(x, y);
        const std::uint32_t word = load32(neighbour);
        if (word != last_word) {
          last_word = word;
          last_delta = brightness_delta(cr, cg, cb, ca, neighbour, k);
        }
        const double delta = last_delta;
        if (delta == 0.0) {
          if (++zeroes > 2) return false;  // a flat area, not an edge
        } else if (delta < min) {
          min = delta;
          min_x = x;
          min_y = y;
        } else if (delta > max) {
          max = delta;
          max_x = x;
          max_y = y;
        }
      }
    }
    if (min == 0.0 || max == 0.0) return false;  // needs both a darker and a brighter neighbour
    return (has_many_siblings(img1_, min_x, min_y) && has_many_siblings(img2_, min_x, min_y)) ||
           (has_many_siblings(img1_, max_x, max_y) && has_many_siblings(img2_, max_x, max_y));
  }

  bool neighbours_uniform(const std::uint8_t* img, int x1, int y1) const {
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    const std::uint8_t* above = img + offset(x1 - 1, y1 - 1);
    const std::uint8_t* here = above + row;
    const std::uint8_t* below = here + row;
    const std::uint32_t v = load32(above);
    const std::uint32_t differing = (load32(above + 4) ^ v) | (load32(above + 8) ^ v) |
                                    (load32(here) ^ v) | (load32(here + 8) ^ v) |
                                    (load32(below) ^ v) | (load32(below + 4) ^ v) |
                                    (load32(below + 8) ^ v);
    return differing == 0;
  }

  // pixelmatch's hasManySiblings(): three or more of the 8 neighbours (the image border
  // counting as one) have exactly the same RGBA.
  bool has_many_siblings(const std::uint8_t* img, int x1, int y1) const {
    const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
    const int x2 = std::min(x1 + 1, width_ - 1), y2 = std::min(y1 + 1, height_ - 1);
    const std::uint32_t value = load32(img + offset(x1, y1));
    int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    for (int x = x0; x <= x2; ++x) {
      for (int y = y0; y <= y2; ++y) {
        if (x == x1 && y == y1) continue;
        zeroes += load32(img + offset(x, y)) == value ? 1 : 0;
        if (zeroes > 2) return true;
      }
    }
    return false;
  }

  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
            static_cast<std::size_t>(x)) *
           4;
  }

  void draw(std::size_t k, const Rgb& colour) {
    out_[k] = colour[0];
    out_[k + 1] = colour[1];
    out_[k + 2] = colour[2];
    out_[k + 3] = 255;
  }

  // The baseline's luma blended with white by alpha * pixel alpha; stored by truncation
  // as pixelmatch's Uint8Array store does.
  void draw_gray(std::size_t k) {
    const std::uint8_t* p = img1_ + k;
    const std::uint32_t word = load32(p);
    if (word != gray_word_ || !gray_valid_) {  // runs of one colour are common
      gray_word_ = word;
      gray_valid_ = true;
      gray_ = grey_of(p);
    }
    out_[k] = gray_;
    out_[k + 1] = gray_;
    out_[k + 2] = gray_;
    out_[k + 3] = 255;
  }

  // Sixteen pixels of one colour, starting at byte k.
  void draw_gray_block(std::size_t k) {
    draw_gray(k);
    std::uint8_t quad[4];
    std::memcpy(quad, out_ + k, 4);
    for (int j = 1; j < kBlockPixels; ++j)
      std::memcpy(out_ + k + static_cast<std::size_t>(j) * 4, quad, 4);
  }

  std::uint8_t grey_of(const std::uint8_t* p) const {
    const double luma = p[0] * kYr + p[1] * kYg + p[2] * kYb;
    const double value = 255 + (luma - 255) * options_.alpha * p[3] / 255;
    return static_cast<std::uint8_t>(static_cast<int>(value));
  }

  const std::uint8_t* img1_;  // baseline
  const std::uint8_t* img2_;  // actual
  int width_;
  int height_;
  const CompareOptions& options_;
  double max_allowed_delta_;
  std::uint8_t* out_ = nullptr;
  bool draw_background_ = false;
  std::uint32_t gray_word_ = 0;
  bool gray_valid_ = false;
  std::uint8_t gray_ = 0;
};

void check_buffer(const image::Image& image, const char* which) {
  if (image.width < 0 || image.height < 0 ||
      image.rgba.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4) {
    throw std::invalid_argument(
        fmt::format("compare: {} image {}x{} has {} bytes of pixels, expected {}", which,
                    image.width, image.height, image.rgba.size(),
                    static_cast<std::size_t>(std::max(image.width, 0)) *
                        static_cast<std::size_t>(std::max(image.height, 0)) * 4));
  }
}

}  // namespace

SizeMismatch::SizeMismatch(int aw, int ah, int bw, int bh)
    : InputError("compare", fmt::format("image sizes differ: actual is {}x{}, baseline is {}x{}",
                                        aw, ah, bw, bh)),
      actual_width(aw),
      actual_height(ah),
      baseline_width(bw),
      baseline_height(bh) {}

void validate(const CompareOptions& options) {
  const auto in_unit = [](double v) { return is_finite(v) && v >= 0.0 && v <= 1.0; };
  if (!in_unit(options.threshold)) {
    throw InputError("compare options",
                     fmt::format("threshold {} is not in 0..1", options.threshold));
  }
  if (!in_unit(options.alpha))
    throw InputError("compare options", fmt::format("alpha {} is not in 0..1", options.alpha));
  if (options.max_mismatched_pixels && *options.max_mismatched_pixels < 0) {
    throw InputError("compare options", fmt::format("max_mismatched_pixels {} is negative",
                                                    *options.max_mismatched_pixels));
  }
  if (options.max_mismatched_fraction && !in_unit(*options.max_mismatched_fraction)) {
    throw InputError("compare options", fmt::format("max_mismatched_fraction {} is not in 0..1",
                                                    *options.max_mismatched_fraction));
  }
}

std::int64_t mismatch_budget(const CompareOptions& options, std::int64_t pixel_count) {
  if (!options.max_mismatched_pixels && !options.max_mismatched_fraction) return 0;
  std::int64_t budget = pixel_count;
  if (options.max_mismatched_pixels) budget = std::min(budget, *options.max_mismatched_pixels);
  if (options.max_mismatched_fraction) {
    budget =
        std::min(budget, static_cast<std::int64_t>(std::floor(*options.max_mismatched_fraction *
                                                              static_cast<double>(pixel_count))));
  }
  return budget;
}

double threshold_of_delta(double delta) { return std::sqrt(std::max(delta, 0.0) / kMaxYiqDelta); }

void compare(const image::Image& actual, const image::Image& baseline,
             const CompareOptions& options, Diff& diff) {
  validate(options);
  check_buffer(actual, "actual");
  check_buffer(baseline, "baseline");
  if (actual.width != baseline.width || actual.height != baseline.height) {
    throw SizeMismatch(actual.width, actual.height, baseline.width, baseline.height);
  }
  const bool reuse = options.want_diff_image && diff.diff_image &&
                     diff.diff_image->width == baseline.width &&
                     diff.diff_image->height == baseline.height &&
                     diff.diff_image->rgba.size() == baseline.rgba.size();
  if (!reuse) diff.diff_image.reset();
  diff.width = baseline.width;
  diff.height = baseline.height;
  diff.mismatched = 0;
  diff.anti_aliased = 0;
  diff.max_delta = 0.0;
  diff.identical = false;
  diff.budget = mismatch_budget(options, diff.pixel_count());
  diff.within_budget = true;
  diff.mismatch_bounds.reset();

  Comparer comparer(actual, baseline, options);
  std::uint8_t* out = nullptr;
  if (options.want_diff_image) {
    if (!reuse) {
      diff.diff_image.emplace(baseline.width, baseline.height);  // transparent black
    } else if (options.diff_mask) {
      // Every pixel is drawn unless the background stays transparent.
      std::fill(diff.diff_image->rgba.begin(), diff.diff_image->rgba.end(), std::uint8_t{0});
    }
    out = diff.diff_image->rgba.data();
  }
  // Fast path (docs/design.md#known-constraints): byte equality before any per-pixel work.
  if (actual.rgba.empty() ||
      std::memcmp(actual.rgba.data(), baseline.rgba.data(), actual.rgba.size()) == 0) {
    diff.identical = true;
    if (out != nullptr && !options.diff_mask) comparer.draw_all_gray(out);
    return;
  }
  comparer.run(diff, out);
  diff.within_budget = diff.mismatched <= diff.budget;
}

Diff compare(const image::Image& actual, const image::Image& baseline,
             const CompareOptions& options) {
  Diff diff;
  compare(actual, baseline, options, diff);
  return diff;
}

}  // namespace dvp::golden
