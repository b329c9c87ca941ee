// Golden comparator throughput: Mpx/s of dvp::golden::compare on identical and
// on 1 %-different pairs at 1600x600 and 4096x2160.
//
//   dvp_bench_golden --generate DIR   write the pairs as PNG files (deterministic)
//   dvp_bench_golden DIR [--repeat N] time compare() on the pairs in DIR
//
// Each pair is DIR/<W>x<H>-base.png against DIR/<W>x<H>-same.png (a byte copy) and
// DIR/<W>x<H>-diff.png (1 % of the pixels, at seeded random positions, recoloured).
// bench/peers/compare_peers.sh runs this, pixelmatch (npm) and ImageMagick's
// `compare -metric AE` on the same files in one go. Output is one tab-separated line
// per measurement:  tool  pair  mode  median_ms  mpx_per_s  mismatched
//   mode "compare": the comparison alone, images already decoded (pixelmatch's match()
//                   is timed the same way);
//   mode "files":   read both PNGs and compare, what a command-line tool does.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "dvp/golden/compare.hpp"
#include "dvp/image/png.hpp"

namespace {

using dvp::image::Image;

struct Size {
  int width, height;
};
constexpr Size kSizes[] = {{1600, 600}, {4096, 2160}};

// Something like a rendered frame: white road, grey lane lines, many anti-aliased discs
// and boxes in a few colours.
Image frame_like(int w, int h, std::mt19937& rng) {
  Image img(w, h);
  std::fill(img.rgba.begin(), img.rgba.end(), std::uint8_t{255});
  for (int lane = 1; lane < 4; ++lane) {
    const int y = lane * h / 4;
    for (int x = 0; x < w; ++x) {
      for (int dy = 0; dy < 2; ++dy) {
        auto* p = img.pixel(x, y + dy);
        p[0] = p[1] = p[2] = 150;
      }
    }
  }
  std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1), radius(3, 40), colour(0, 4);
  const std::uint8_t palette[5][3] = {
      {20, 20, 20}, {200, 40, 40}, {40, 90, 220}, {120, 120, 120}, {30, 170, 60}};
  const int shapes = w * h / 4000;
  for (int s = 0; s < shapes; ++s) {
    const int cx = px(rng), cy = py(rng), r = radius(rng);
    const auto* c = palette[colour(rng)];
    const bool box = (s % 2) == 0;
    for (int y = std::max(0, cy - r - 1); y <= std::min(h - 1, cy + r + 1); ++y) {
      for (int x = std::max(0, cx - r - 1); x <= std::min(w - 1, cx + r + 1); ++x) {
        const double d = box ? std::max(std::abs(x - cx + 0.3), std::abs(y - cy - 0.4) * 2.0) - r
                             : std::hypot(x - cx + 0.3, y - cy - 0.4) - r;
        if (d > 1.0) continue;
        const double cover = d <= 0.0 ? 1.0 : 1.0 - d;
        auto* p = img.pixel(x, y);
        for (int ch = 0; ch < 3; ++ch) {
          p[ch] = static_cast<std::uint8_t>(std::lround(p[ch] * (1.0 - cover) + c[ch] * cover));
        }
      }
    }
  }
  return img;
}

// 1 % of the pixels, at distinct random positions, get their colour inverted.
Image one_percent_different(const Image& base, std::mt19937& rng) {
  Image out = base;
  const std::size_t n =
      static_cast<std::size_t>(base.width) * static_cast<std::size_t>(base.height);
  std::vector<std::uint32_t> index(n);
  for (std::size_t i = 0; i < n; ++i) index[i] = static_cast<std::uint32_t>(i);
  const std::size_t changed = n / 100;
  for (std::size_t i = 0; i < changed; ++i) {
    std::uniform_int_distribution<std::size_t> pick(i, n - 1);
    std::swap(index[i], index[pick(rng)]);
    std::uint8_t* p = out.rgba.data() + std::size_t{index[i]} * 4;
    p[0] = static_cast<std::uint8_t>(255 - p[0]);
    p[1] = static_cast<std::uint8_t>(255 - p[1]);
    p[2] = static_cast<std::uint8_t>(255 - p[2] / 2);
  }
  return out;
}

std::string pair_name(Size s) { return fmt::format("{}x{}", s.width, s.height); }

void generate(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::mt19937 rng(20261213);
  for (Size s : kSizes) {
    const Image base = frame_like(s.width, s.height, rng);
    const Image diff = one_percent_different(base, rng);
    const std::string name = pair_name(s);
    dvp::image::write_png(base, dir / (name + "-base.png"));
    dvp::image::write_png(base, dir / (name + "-same.png"));
    dvp::image::write_png(diff, dir / (name + "-diff.png"));
  }
}

template <class F>
double median_ms(int repeat, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

void report(const std::string& pair, const char* mode, double ms, std::int64_t pixels,
            std::int64_t mismatched) {
  fmt::print("dvp\t{}\t{}\t{:.3f}\t{:.1f}\t{}\n", pair, mode, ms,
             static_cast<double>(pixels) / ms / 1000.0, mismatched);
  std::fflush(stdout);
}

void run(const std::filesystem::path& dir, int repeat) {
  for (Size s : kSizes) {
    const std::string name = pair_name(s);
    const auto base_file = dir / (name + "-base.png");
    const Image base = dvp::image::read_png(base_file);
    for (const char* kind : {"same", "diff"}) {
      const auto other_file = dir / (name + "-" + kind + ".png");
      const Image other = dvp::image::read_png(other_file);
      const std::string pair = name + "-" + kind;
      const std::int64_t pixels = std::int64_t{s.width} * s.height;
      dvp::golden::CompareOptions options;  // pixelmatch defaults: threshold 0.1, AA detection on
      std::int64_t mismatched = -1;
      double ms = median_ms(
          repeat, [&] { mismatched = dvp::golden::compare(other, base, options).mismatched; });
      report(pair, "compare", ms, pixels, mismatched);

      // The diff image's buffer is reused between runs, as pixelmatch's output array is.
      options.want_diff_image = true;
      dvp::golden::Diff reused;
      ms = median_ms(repeat, [&] {
        dvp::golden::compare(other, base, options, reused);
        mismatched = reused.mismatched;
      });
      report(pair, "compare+diffimage", ms, pixels, mismatched);

      options.want_diff_image = false;
      ms = median_ms(std::max(3, repeat / 4), [&] {
        mismatched = dvp::golden::compare(dvp::image::read_png(other_file),
                                          dvp::image::read_png(base_file), options)
                         .mismatched;
      });
      report(pair, "files", ms, pixels, mismatched);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 3 && std::string(argv[1]) == "--generate") {
      generate(argv[2]);
      return 0;
    }
    if (argc == 2 || (argc == 4 && std::string(argv[2]) == "--repeat")) {
      const int repeat = argc == 4 ? std::max(1, std::atoi(argv[3])) : 21;
      fmt::print("tool\tpair\tmode\tmedian_ms\tmpx_per_s\tmismatched\n");
      run(argv[1], repeat);
      return 0;
    }
    fmt::print(stderr, "usage: {} --generate DIR | {} DIR [--repeat N]\n", argv[0], argv[0]);
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "dvp_bench_golden: {}\n", e.what());
    return 1;
  }
}
