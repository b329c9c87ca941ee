#pragma once
// Perceptual image comparison with the semantics of pixelmatch 7.x
// (https://github.com/mapbox/pixelmatch), so a count reported here is the count
// `pixelmatch baseline.png actual.png` reports for the same files and options.
//
// For each pixel, delta is the squared YIQ distance of Kotsarenko & Ramos,
//   delta = 0.5053 dY^2 + 0.299 dI^2 + 0.1957 dQ^2,   0 <= delta <= 35215,
// where a pixel that is not fully opaque is first composited over pixelmatch's fixed
// background pattern. A pixel differs when delta > 35215 * threshold^2. A differing
// pixel is "anti-aliased" (counted in Diff::anti_aliased, not in Diff::mismatched,
// unless include_aa) when, in either image, its 8 neighbours hold both a darker and a
// brighter pixel, no more than two neighbours share its brightness, and the darkest or
// the brightest neighbour has at least three identical neighbours in both images
// (Vysniauskas 2009, as pixelmatch's antialiased()/hasManySiblings()).
//
// Byte-identical buffers return before any per-pixel work; otherwise only pixels whose
// 32-bit RGBA words differ are converted to YIQ.
#include <array>
#include <cstdint>
#include <optional>

#include "dvp/base/error.hpp"
#include "dvp/image/image.hpp"

namespace dvp::golden {

using Rgb = std::array<std::uint8_t, 3>;

// The largest possible delta (black against white).
inline constexpr double kMaxYiqDelta = 35215.0;

struct CompareOptions {
  // 0..1; smaller is stricter. A pixel differs when delta > kMaxYiqDelta * threshold^2.
  double threshold = 0.1;
  // Count anti-aliased pixels as mismatches (pixelmatch's includeAA).
  bool include_aa = false;
  // Mismatch budget. Both may be set (both must hold); when neither is set nothing may
  // mismatch.
  std::optional<std::int64_t> max_mismatched_pixels;
  std::optional<double> max_mismatched_fraction;  // of width * height, 0..1

  // Diff image (only produced when requested).
  bool want_diff_image = false;
  double alpha = 0.1;  // opacity of the baseline, faded to grey over white
  Rgb aa_color{255, 255, 0};
  Rgb diff_color{255, 0, 0};
  std::optional<Rgb> diff_color_alt;  // for pixels where `actual` is darker; default diff_color
  bool diff_mask = false;             // transparent background instead of the faded baseline
};

struct Region {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive pixel bounds
  friend bool operator==(const Region&, const Region&) = default;
};

struct Diff {
  int width = 0;
  int height = 0;
  std::int64_t mismatched = 0;             // differing pixels that count against the budget
  std::int64_t anti_aliased = 0;           // differing pixels excused as anti-aliasing
  double max_delta = 0.0;                  // largest delta over all pixels, 0..kMaxYiqDelta
  bool identical = false;                  // byte-identical RGBA buffers
  std::int64_t budget = 0;                 // largest allowed `mismatched` (mismatch_budget())
  bool within_budget = true;               // mismatched <= budget
  std::optional<Region> mismatch_bounds;   // bounding box of the counted mismatches
  std::optional<image::Image> diff_image;  // when CompareOptions::want_diff_image

  std::int64_t pixel_count() const { return std::int64_t{width} * height; }
};

// Thrown when the images do not have the same size; the message names both sizes.
class SizeMismatch : public InputError {
 public:
  SizeMismatch(int actual_width, int actual_height, int baseline_width, int baseline_height);
  int actual_width, actual_height, baseline_width, baseline_height;
};

// `baseline` plays pixelmatch's img1 (it is the picture faded into the diff image) and
// `actual` its img2. The count does not depend on the order.
// Throws SizeMismatch, InputError for options out of range (threshold or alpha outside
// 0..1, a negative budget), std::invalid_argument for an Image whose buffer does not hold
// width * height * 4 bytes.
Diff compare(const image::Image& actual, const image::Image& baseline,
             const CompareOptions& options = {});

// The same, overwriting `result` and reusing its diff image's buffer when the size
// matches (a fresh 35 MB buffer per 4K comparison costs more than the comparison).
void compare(const image::Image& actual, const image::Image& baseline,
             const CompareOptions& options, Diff& result);

// The largest allowed mismatched count for an image of `pixel_count` pixels:
// the minimum of max_mismatched_pixels and floor(max_mismatched_fraction * pixel_count),
// or 0 when neither is set.
std::int64_t mismatch_budget(const CompareOptions& options, std::int64_t pixel_count);

// The smallest threshold under which a pixel with this delta still differs:
// sqrt(delta / kMaxYiqDelta). Diff::max_delta through this reads like a threshold.
double threshold_of_delta(double delta);

// Checks the ranges documented on CompareOptions; throws InputError("compare options", ...).
void validate(const CompareOptions& options);

}  // namespace dvp::golden
