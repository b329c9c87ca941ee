// The comparator (golden/src/compare.cpp): pixelmatch 7.x semantics, budget, diff image.
#include "dvp/golden/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace dvp::golden {
namespace {

using image::Image;

Image flat(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      auto* p = img.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = a;
    }
  }
  return img;
}

void set(Image& img, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b,
         std::uint8_t a = 255) {
  auto* p = img.pixel(x, y);
  p[0] = r;
  p[1] = g;
  p[2] = b;
  p[3] = a;
}

// A vertical black|white edge with one anti-aliased grey column at `edge_x`.
Image edge(int w, int h, int edge_x) {
  Image img = flat(w, h, 255, 255, 255);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < edge_x; ++x) set(img, x, y, 0, 0, 0);
    set(img, edge_x, y, 128, 128, 128);
  }
  return img;
}

// ---- A plain, unoptimised transcription of pixelmatch 7.x's index.js, pixel by pixel,
// used as the reference the blocked scan in compare.cpp must agree with. -------------

double ref_color_delta(const Image& i1, const Image& i2, std::size_t k, std::size_t m,
                       bool y_only) {
  const double r1 = i1.rgba[k], g1 = i1.rgba[k + 1], b1 = i1.rgba[k + 2], a1 = i1.rgba[k + 3];
  const double r2 = i2.rgba[m], g2 = i2.rgba[m + 1], b2 = i2.rgba[m + 2], a2 = i2.rgba[m + 3];
  double dr = r1 - r2, dg = g1 - g2, db = b1 - b2;
  const double da = a1 - a2;
  if (dr == 0 && dg == 0 && db == 0 && da == 0) return 0;
  if (a1 < 255 || a2 < 255) {
    const double rb = 48 + 159 * static_cast<double>(k % 2);
    const double gb =
        48 + 159 * static_cast<double>(
                       static_cast<long>(static_cast<double>(k) / 1.618033988749895) % 2);
    const double bb =
        48 + 159 * static_cast<double>(
                       static_cast<long>(static_cast<double>(k) / 2.618033988749895) % 2);
    dr = (r1 * a1 - r2 * a2 - rb * da) / 255;
    dg = (g1 * a1 - g2 * a2 - gb * da) / 255;
    db = (b1 * a1 - b2 * a2 - bb * da) / 255;
  }
  const double y = dr * 0.29889531 + dg * 0.58662247 + db * 0.11448223;
  if (y_only) return y;
  const double i = dr * 0.59597799 - dg * 0.27417610 - db * 0.32180189;
  const double q = dr * 0.21147017 - dg * 0.52261711 + db * 0.31114694;
  const double delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
  return y > 0 ? -delta : delta;
}

bool ref_many_siblings(const Image& img, int x1, int y1) {
  const int w = img.width, h = img.height;
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, w - 1), y2 = std::min(y1 + 1, h - 1);
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  for (int x = x0; x <= x2; ++x) {
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      if (std::memcmp(img.pixel(x, y), img.pixel(x1, y1), 4) == 0) ++zeroes;
      if (zeroes > 2) return true;
    }
  }
  return false;
}

bool ref_antialiased(const Image& img, int x1, int y1, const Image& a, const Image& b) {
  const int w = img.width, h = img.height;
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, w - 1), y2 = std::min(y1 + 1, h - 1);
  const std::size_t pos = (static_cast<std::size_t>(y1) * w + x1) * 4;
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  double min = 0, max = 0;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  for (int x = x0; x <= x2; ++x) {
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      const double delta =
          ref_color_delta(img, img, pos, (static_cast<std::size_t>(y) * w + x) * 4, true);
      if (delta == 0) {
        if (++zeroes > 2) return false;
      } else if (delta < min) {
        min = delta, min_x = x, min_y = y;
      } else if (delta > max) {
        max = delta, max_x = x, max_y = y;
      }
    }
  }
  if (min == 0 || max == 0) return false;
  return (ref_many_siblings(a, min_x, min_y) && ref_many_siblings(b, min_x, min_y)) ||
         (ref_many_siblings(a, max_x, max_y) && ref_many_siblings(b, max_x, max_y));
}

struct RefResult {
  std::int64_t mismatched = 0, aa = 0;
};

RefResult ref_pixelmatch(const Image& img1, const Image& img2, double threshold, bool include_aa) {
  RefResult r;
  const double max_delta = 35215 * threshold * threshold;
  for (int y = 0; y < img1.height; ++y) {
    for (int x = 0; x < img1.width; ++x) {
      const std::size_t pos = (static_cast<std::size_t>(y) * img1.width + x) * 4;
      const double delta = ref_color_delta(img1, img2, pos, pos, false);
      if (std::abs(delta) > max_delta) {
        if (!include_aa &&
            (ref_antialiased(img1, x, y, img1, img2) || ref_antialiased(img2, x, y, img2, img1))) {
          ++r.aa;
        } else {
          ++r.mismatched;
        }
      }
    }
  }
  return r;
}

// Blobs of a few colours with soft edges, some transparency: many AA candidates.
Image random_picture(int w, int h, std::mt19937& rng) {
  Image img = flat(w, h, 255, 255, 255);
  std::uniform_int_distribution<int> coord_x(0, w - 1), coord_y(0, h - 1), radius(1, 6),
      colour(0, 4);
  const std::uint8_t palette[5][4] = {{0, 0, 0, 255},
                                      {200, 30, 30, 255},
                                      {30, 90, 220, 255},
                                      {128, 128, 128, 255},
                                      {10, 200, 40, 120}};
  for (int blob = 0; blob < w * h / 40; ++blob) {
    const int cx = coord_x(rng), cy = coord_y(rng), rad = radius(rng);
    const auto* c = palette[colour(rng)];
    for (int y = std::max(0, cy - rad - 1); y <= std::min(h - 1, cy + rad + 1); ++y) {
      for (int x = std::max(0, cx - rad - 1); x <= std::min(w - 1, cx + rad + 1); ++x) {
        const double d = std::hypot(x - cx, y - cy) - rad;
        if (d > 1) continue;
        const double cover = d < 0 ? 1.0 : 1.0 - d;
        auto* p = img.pixel(x, y);
        for (int ch = 0; ch < 3; ++ch)
          p[ch] = static_cast<std::uint8_t>(std::lround(p[ch] * (1 - cover) + c[ch] * cover));
        p[3] = cover >= 1.0 ? c[3] : p[3];
      }
    }
  }
  return img;
}

// ---- The tests ---------------------------------------------------------------------

TEST(Compare, IdenticalImagesGiveZero) {
  std::mt19937 rng(1);
  const Image a = random_picture(50, 30, rng);
  const Diff d = compare(a, a);
  EXPECT_TRUE(d.identical);
  EXPECT_EQ(d.mismatched, 0);
  EXPECT_EQ(d.anti_aliased, 0);
  EXPECT_EQ(d.max_delta, 0.0);
  EXPECT_TRUE(d.within_budget);
  EXPECT_FALSE(d.diff_image.has_value());
  EXPECT_FALSE(d.mismatch_bounds.has_value());
}

TEST(Compare, OnePixelChangedGivesOne) {
  const Image base = flat(20, 10, 40, 40, 40);
  Image actual = base;
  set(actual, 13, 7, 250, 240, 10);
  const Diff d = compare(actual, base);
  EXPECT_FALSE(d.identical);
  EXPECT_EQ(d.mismatched, 1);
  EXPECT_EQ(d.anti_aliased, 0);
  EXPECT_FALSE(d.within_budget);
  ASSERT_TRUE(d.mismatch_bounds.has_value());
  EXPECT_EQ(*d.mismatch_bounds, (Region{13, 7, 13, 7}));
  EXPECT_GT(d.max_delta, 0.0);
}

TEST(Compare, EveryPixelPositionIsSeen) {
  // The scan works on 8-pixel blocks: a change anywhere, including a row's ragged tail
  // and the image corners, must be found. 13 is not a multiple of 8.
  const Image base = flat(13, 5, 0, 0, 0);
  for (int y = 0; y < base.height; ++y) {
    for (int x = 0; x < base.width; ++x) {
      Image actual = base;
      set(actual, x, y, 255, 255, 255);
      const Diff d = compare(actual, base);
      ASSERT_EQ(d.mismatched, 1) << "pixel " << x << "," << y;
      ASSERT_EQ(*d.mismatch_bounds, (Region{x, y, x, y}));
    }
  }
}

TEST(Compare, DefaultThresholdBoundaryForGreyChange) {
  // A grey step of d has delta ~ 0.5053 d^2; the default threshold 0.1 allows 352.15:
  // d = 26 (341.6) passes, d = 27 (368.4) does not.
  const Image base = flat(9, 9, 100, 100, 100);
  Image a26 = base, a27 = base;
  set(a26, 4, 4, 126, 126, 126);
  set(a27, 4, 4, 127, 127, 127);
  EXPECT_EQ(compare(a26, base).mismatched, 0);
  EXPECT_EQ(compare(a27, base).mismatched, 1);
  EXPECT_NEAR(compare(a26, base).max_delta, 0.5053 * 26 * 26, 0.01);
}

TEST(Compare, ThresholdJustAboveAndBelowTheDelta) {
  const Image base = flat(5, 5, 10, 20, 30);
  Image actual = base;
  set(actual, 2, 2, 90, 40, 200);
  const double delta =
      std::abs(ref_color_delta(base, actual, (2 * 5 + 2) * 4, (2 * 5 + 2) * 4, false));
  const double t = std::sqrt(delta / kMaxYiqDelta);
  CompareOptions opts;
  opts.threshold = t * 1.0001;
  EXPECT_EQ(compare(actual, base, opts).mismatched, 0);
  opts.threshold = t * 0.9999;
  EXPECT_EQ(compare(actual, base, opts).mismatched, 1);
  EXPECT_NEAR(threshold_of_delta(compare(actual, base, opts).max_delta), t, 1e-12);
}

TEST(Compare, ThresholdZeroAndOne) {
  const Image base = flat(4, 4, 0, 0, 0);
  Image tiny = base;
  set(tiny, 1, 1, 1, 0, 0);
  CompareOptions strict;
  strict.threshold = 0.0;
  EXPECT_EQ(compare(tiny, base, strict).mismatched, 1);
  EXPECT_EQ(compare(tiny, base).mismatched, 0);
  // Black against white is delta 32857 < 35215: threshold 1 accepts everything.
  CompareOptions loose;
  loose.threshold = 1.0;
  EXPECT_EQ(compare(flat(4, 4, 255, 255, 255), base, loose).mismatched, 0);
  EXPECT_EQ(compare(flat(4, 4, 255, 255, 255), base).mismatched, 16);
}

TEST(Compare, OnePixelShiftOfAntialiasedEdgeIsAntialiasingNotMismatch) {
  const int w = 20, h = 12;
  const Image base = edge(w, h, 10);
  const Image shifted = edge(w, h, 11);
  const Diff d = compare(shifted, base);
  EXPECT_EQ(d.mismatched, 0);
  EXPECT_EQ(d.anti_aliased, 2 * h);  // the old and the new grey column
  CompareOptions with_aa;
  with_aa.include_aa = true;
  EXPECT_EQ(compare(shifted, base, with_aa).mismatched, 2 * h);
}

TEST(Compare, HardEdgeShiftIsAMismatch) {
  // Without the grey column the moved edge has no intermediate pixel: a real change.
  Image base = flat(20, 12, 255, 255, 255), shifted = base;
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 10; ++x) set(base, x, y, 0, 0, 0);
    for (int x = 0; x < 11; ++x) set(shifted, x, y, 0, 0, 0);
  }
  const Diff d = compare(shifted, base);
  EXPECT_EQ(d.mismatched, 12);
  EXPECT_EQ(d.anti_aliased, 0);
}

TEST(Compare, FullyTransparentPixelsDoNotDifferByColour) {
  const Image base = flat(6, 6, 10, 20, 30, 0);
  const Image actual = flat(6, 6, 200, 100, 0, 0);
  const Diff d = compare(actual, base);
  EXPECT_FALSE(d.identical);
  EXPECT_EQ(d.mismatched, 0);
  EXPECT_EQ(d.max_delta, 0.0);
}

TEST(Compare, AlphaChangeIsSeenOverTheBackgroundPattern) {
  const Image base = flat(6, 6, 255, 0, 0, 255);
  Image actual = base;
  set(actual, 3, 3, 255, 0, 0, 40);
  EXPECT_EQ(compare(actual, base).mismatched, 1);
}

TEST(Compare, SizeMismatchNamesBothSizes) {
  try {
    (void)compare(flat(12, 10, 0, 0, 0), flat(10, 10, 0, 0, 0));
    FAIL() << "no error";
  } catch (const SizeMismatch& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("12x10"), std::string::npos) << what;
    EXPECT_NE(what.find("10x10"), std::string::npos) << what;
    EXPECT_EQ(e.actual_width, 12);
    EXPECT_EQ(e.baseline_width, 10);
  }
}

TEST(Compare, RejectsBadOptionsAndBuffers) {
  const Image a = flat(3, 3, 0, 0, 0);
  CompareOptions opts;
  opts.threshold = 1.5;
  EXPECT_THROW((void)compare(a, a, opts), InputError);
  opts = {};
  opts.threshold = std::nan("");
  EXPECT_THROW((void)compare(a, a, opts), InputError);
  opts = {};
  opts.max_mismatched_pixels = -1;
  EXPECT_THROW((void)compare(a, a, opts), InputError);
  opts = {};
  opts.max_mismatched_fraction = 2.0;
  EXPECT_THROW((void)compare(a, a, opts), InputError);
  Image broken = a;
  broken.rgba.pop_back();
  EXPECT_THROW((void)compare(broken, a), std::invalid_argument);
}

TEST(Compare, MismatchBudgetByCountAndFraction) {
  const Image base = flat(10, 10, 0, 0, 0);
  Image two = base;
  set(two, 1, 1, 255, 255, 255);
  set(two, 8, 8, 255, 255, 255);
  CompareOptions opts;
  opts.max_mismatched_pixels = 1;
  Diff d = compare(two, base, opts);
  EXPECT_EQ(d.mismatched, 2);
  EXPECT_EQ(d.budget, 1);
  EXPECT_FALSE(d.within_budget);
  opts.max_mismatched_pixels = 2;
  EXPECT_TRUE(compare(two, base, opts).within_budget);

  opts = {};
  opts.max_mismatched_fraction = 0.02;  // 2 of 100
  EXPECT_TRUE(compare(two, base, opts).within_budget);
  opts.max_mismatched_fraction = 0.019;  // floor(1.9) = 1
  EXPECT_FALSE(compare(two, base, opts).within_budget);
  opts.max_mismatched_fraction = 0.5;
  opts.max_mismatched_pixels = 1;  // both must hold
  EXPECT_FALSE(compare(two, base, opts).within_budget);
  EXPECT_EQ(mismatch_budget(CompareOptions{}, 100), 0);
}

TEST(Compare, DiffImageFadesBaselineAndPaintsRedAndYellow) {
  const int w = 20, h = 12;
  Image base = edge(w, h, 10);
  Image actual = edge(w, h, 11);
  set(base, 2, 2, 255, 0, 0);  // a red dot in the baseline, black in actual
  CompareOptions opts;
  opts.want_diff_image = true;
  const Diff d = compare(actual, base, opts);
  ASSERT_TRUE(d.diff_image.has_value());
  const Image& out = *d.diff_image;
  ASSERT_EQ(out.width, w);
  EXPECT_EQ(d.mismatched, 1);
  // The mismatch: red.
  EXPECT_EQ(std::vector<std::uint8_t>(out.pixel(2, 2), out.pixel(2, 2) + 4),
            (std::vector<std::uint8_t>{255, 0, 0, 255}));
  // The moved anti-aliased columns: yellow.
  for (int y = 0; y < h; ++y) {
    EXPECT_EQ(std::vector<std::uint8_t>(out.pixel(10, y), out.pixel(10, y) + 4),
              (std::vector<std::uint8_t>{255, 255, 0, 255}));
    EXPECT_EQ(std::vector<std::uint8_t>(out.pixel(11, y), out.pixel(11, y) + 4),
              (std::vector<std::uint8_t>{255, 255, 0, 255}));
  }
  // Unchanged black: 255 + (0 - 255) * 0.1 = 229.5, stored by truncation as 229.
  EXPECT_EQ(out.pixel(0, 0)[0], 229);
  EXPECT_EQ(out.pixel(0, 0)[3], 255);
  // Unchanged white stays white.
  EXPECT_EQ(out.pixel(19, 0)[0], 255);
}

TEST(Compare, DiffColourAltMarksDarkerActualPixels) {
  const Image base = flat(4, 4, 128, 128, 128);
  Image actual = base;
  set(actual, 0, 0, 0, 0, 0);        // darker
  set(actual, 3, 3, 255, 255, 255);  // lighter
  CompareOptions opts;
  opts.want_diff_image = true;
  opts.diff_color_alt = Rgb{0, 255, 0};
  const Diff d = compare(actual, base, opts);
  EXPECT_EQ(d.mismatched, 2);
  EXPECT_EQ(d.diff_image->pixel(0, 0)[1], 255);
  EXPECT_EQ(d.diff_image->pixel(0, 0)[0], 0);
  EXPECT_EQ(d.diff_image->pixel(3, 3)[0], 255);
  EXPECT_EQ(d.diff_image->pixel(3, 3)[1], 0);
}

TEST(Compare, DiffMaskLeavesMatchingPixelsTransparent) {
  const Image base = flat(4, 4, 128, 128, 128);
  Image actual = base;
  set(actual, 1, 2, 0, 0, 0);
  CompareOptions opts;
  opts.want_diff_image = true;
  opts.diff_mask = true;
  const Diff d = compare(actual, base, opts);
  EXPECT_EQ(d.diff_image->pixel(0, 0)[3], 0);
  EXPECT_EQ(d.diff_image->pixel(1, 2)[3], 255);
  EXPECT_EQ(compare(base, base, opts).diff_image->pixel(0, 0)[3], 0);
}

TEST(Compare, IdenticalWithDiffImageIsTheFadedBaseline) {
  std::mt19937 rng(5);
  const Image a = random_picture(33, 17, rng);
  CompareOptions opts;
  opts.want_diff_image = true;
  const Diff same = compare(a, a, opts);
  Image b = a;
  set(b, 32, 16, b.pixel(32, 16)[0] ^ 0x80, 0, 0);
  const Diff other = compare(b, a, opts);
  ASSERT_TRUE(same.identical);
  // Away from the changed pixel both diff images show the same faded baseline.
  for (int y = 0; y < 15; ++y) {
    for (int x = 0; x < 31; ++x) {
      ASSERT_EQ(std::memcmp(same.diff_image->pixel(x, y), other.diff_image->pixel(x, y), 4), 0)
          << x << "," << y;
    }
  }
}

TEST(Compare, AgreesWithPlainPixelmatchTranscriptionOnRandomPictures) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  int total_aa = 0, total_mismatched = 0;
  for (int round = 0; round < 12; ++round) {
    const int w = 17 + round * 5, h = 9 + round * 3;
    const Image base = random_picture(w, h, rng);
    Image actual = base;
    // Shift part of the picture by one pixel (creates AA-like changes) and add noise.
    for (int y = 0; y < h; ++y) {
      for (int x = w - 1; x > w / 2; --x) std::memcpy(actual.pixel(x, y), base.pixel(x - 1, y), 4);
    }
    for (int n = 0; n < w * h / 50; ++n) {
      auto* p = actual.pixel(byte(rng) % w, byte(rng) % h);
      for (int ch = 0; ch < 4; ++ch) p[ch] = static_cast<std::uint8_t>(p[ch] + byte(rng) / 8);
    }
    for (double threshold : {0.0, 0.05, 0.1, 0.3}) {
      for (bool include_aa : {false, true}) {
        CompareOptions opts;
        opts.threshold = threshold;
        opts.include_aa = include_aa;
        opts.want_diff_image = (round % 2) == 0;
        const Diff d = compare(actual, base, opts);
        const RefResult r = ref_pixelmatch(base, actual, threshold, include_aa);
        ASSERT_EQ(d.mismatched, r.mismatched)
            << "round " << round << " threshold " << threshold << " aa " << include_aa;
        ASSERT_EQ(d.anti_aliased, r.aa) << "round " << round << " threshold " << threshold;
        // The count does not depend on which image is the baseline.
        ASSERT_EQ(compare(base, actual, opts).mismatched, d.mismatched);
        total_aa += static_cast<int>(r.aa);
        total_mismatched += static_cast<int>(r.mismatched);
      }
    }
  }
  // The pictures exercise both branches.
  EXPECT_GT(total_aa, 100);
  EXPECT_GT(total_mismatched, 100);
}

}  // namespace
}  // namespace dvp::golden

namespace dvp::golden {
namespace {

TEST(Compare, ReusedDiffGivesTheSameResultAsAFreshOne) {
  std::mt19937 rng(9);
  const Image base = random_picture(40, 20, rng);
  Image actual = base;
  set(actual, 5, 5, 0, 255, 0);
  set(actual, 30, 12, 255, 0, 255);
  Diff reused;
  for (bool mask : {false, true, false}) {
    CompareOptions opts;
    opts.want_diff_image = true;
    opts.diff_mask = mask;
    compare(actual, base, opts, reused);
    const Diff fresh = compare(actual, base, opts);
    EXPECT_EQ(reused.mismatched, fresh.mismatched);
    EXPECT_EQ(reused.anti_aliased, fresh.anti_aliased);
    EXPECT_EQ(reused.mismatch_bounds, fresh.mismatch_bounds);
    ASSERT_TRUE(reused.diff_image.has_value());
    EXPECT_EQ(*reused.diff_image, *fresh.diff_image) << "mask " << mask;
  }
  // A different size or no diff image wanted: nothing stale survives.
  const Image small = flat(8, 8, 1, 2, 3);
  CompareOptions opts;
  compare(small, small, opts, reused);
  EXPECT_TRUE(reused.identical);
  EXPECT_EQ(reused.mismatched, 0);
  EXPECT_FALSE(reused.diff_image.has_value());
  EXPECT_FALSE(reused.mismatch_bounds.has_value());
}

}  // namespace
}  // namespace dvp::golden

namespace dvp::golden {
namespace {

// pixelmatch's drawGrayPixel, pixel by pixel.
std::uint8_t ref_grey(const std::uint8_t* p, double alpha) {
  const double value =
      255 + (p[0] * 0.29889531 + p[1] * 0.58662247 + p[2] * 0.11448223 - 255) * alpha * p[3] / 255;
  return static_cast<std::uint8_t>(static_cast<int>(value));
}

TEST(Compare, DiffImageGreyMatchesPixelmatchFormulaEverywhere) {
  // Wide flat runs (whole 16-pixel blocks of one colour) and busy areas, odd width.
  std::mt19937 rng(3);
  Image base = flat(150, 40, 30, 160, 90, 200);
  const Image busy = random_picture(60, 40, rng);
  for (int y = 0; y < 40; ++y) std::memcpy(base.pixel(70, y), busy.pixel(0, y), 60 * 4);
  Image actual = base;
  set(actual, 3, 3, 0, 0, 0);
  set(actual, 100, 20, 255, 255, 255);
  for (double alpha : {0.1, 0.5, 1.0}) {
    CompareOptions opts;
    opts.want_diff_image = true;
    opts.alpha = alpha;
    for (const Image* other : {&base, &actual}) {
      const Diff d = compare(*other, base, opts);
      ASSERT_EQ(d.identical, other == &base);
      for (int y = 0; y < base.height; ++y) {
        for (int x = 0; x < base.width; ++x) {
          if (std::memcmp(base.pixel(x, y), other->pixel(x, y), 4) != 0) continue;
          const std::uint8_t g = ref_grey(base.pixel(x, y), alpha);
          const auto* p = d.diff_image->pixel(x, y);
          ASSERT_TRUE(p[0] == g && p[1] == g && p[2] == g && p[3] == 255)
              << x << "," << y << " alpha " << alpha << ": " << int(p[0]) << " vs " << int(g);
        }
      }
    }
  }
}

}  // namespace
}  // namespace dvp::golden
