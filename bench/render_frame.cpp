// Frame drawing time: compose + draw one step of a run at 1600x600 with the
// Cairo and the GL (llvmpipe through EGL or OSMesa) backends, frame into an RGBA Image in memory
// (no file encoding). bench/peers/render_side_by_side.sh runs this and matplotlib (Agg) drawing the
// same frame from the same run.json in one go.
//
//   dvp_bench_render RUN.json [--step N] [--size WxH] [--repeat N]
//
// Default step: the second panel of Fig. 4 (paper_figure_spec), i.e. mid-manoeuvre.
// Output: "view x0,x1,y0,y1" (the fitted window, so peers can draw the same one), then
// one tab-separated line per measurement:  tool  what  median_ms  min_ms  repeats
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dvp/record/record.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/gl_backend.hpp"
#include "dvp/render/paper_figures.hpp"

namespace {

struct Timing {
  double median_ms, min_ms;
};

template <class F>
Timing time_it(int repeat, F&& f) {
  f();  // warm-up: caches, GL context, font faces
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  return {n % 2 == 1 ? ms[n / 2] : (ms[n / 2 - 1] + ms[n / 2]) / 2.0, ms.front()};
}

int usage() {
  std::fprintf(stderr, "usage: dvp_bench_render RUN.json [--step N] [--size WxH] [--repeat N]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string run_file = argv[1];
  int step = -1, repeat = 30, width = 1600, height = 600;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--step" && i + 1 < argc) {
      step = std::atoi(argv[++i]);
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0)
        return usage();
    } else {
      return usage();
    }
  }
  try {
    const dvp::record::RunRecord run = dvp::record::read_run(run_file);
    if (step < 0) {
      step = run.steps.size() >= 4 ? dvp::render::paper_figure_spec(4, run).panels.at(1).step : 0;
    }
    dvp::render::Style style;
    style.width_px = width;
    style.height_px = height;
    const dvp::record::View v = dvp::render::resolve_view(run, style);
    fmt::print("view {},{},{},{}\n", v.x_min_m, v.x_max_m, v.y_min_m, v.y_max_m);
    fmt::print("step {}\nsize {}x{}\n", step, width, height);
    const dvp::render::Scene scene = dvp::render::compose(run, step, style);
    fmt::print("primitives {}\n", scene.items.size());

    const Timing compose = time_it(repeat, [&] { (void)dvp::render::compose(run, step, style); });
    auto line = [&](const char* tool, const char* what, Timing t) {
      fmt::print("{}\t{}\t{:.3f}\t{:.3f}\t{}\n", tool, what, t.median_ms, t.min_ms, repeat);
    };
    line("dvp", "compose", compose);
    // Interleaved in each repeat, so load from other processes hits all alike. Beside
    // the default GL frame: the same frame hard-edged (what computing coverage costs)
    // and a frame with the background only (the fixed cost of a frame: clear, read
    // back), which say where the GL time goes.
    dvp::render::Scene empty = scene;
    empty.items.clear();
    const dvp::render::GlOptions hard{1, false};
    std::vector<double> cairo_ms, gl_ms, gl_hard_ms, gl_empty_ms, ratio;
    const auto ms_of = [](auto&& f) {
      const auto t0 = std::chrono::steady_clock::now();
      f();
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
          .count();
    };
    (void)dvp::render::draw_gl(scene);  // warm-up: context, framebuffer, font faces
    for (int i = 0; i < repeat; ++i) {
      cairo_ms.push_back(
          ms_of([&] { (void)dvp::render::draw_cairo(dvp::render::compose(run, step, style)); }));
      gl_ms.push_back(
          ms_of([&] { (void)dvp::render::draw_gl(dvp::render::compose(run, step, style)); }));
      gl_hard_ms.push_back(
          ms_of([&] { (void)dvp::render::draw_gl(dvp::render::compose(run, step, style), hard); }));
      gl_empty_ms.push_back(ms_of([&] { (void)dvp::render::draw_gl(empty); }));
      ratio.push_back(gl_ms.back() / cairo_ms.back());
    }
    const auto summary = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      return Timing{n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0, v.front()};
    };
    line("dvp-cairo", "compose+draw", summary(cairo_ms));
    line("dvp-gl", "compose+draw", summary(gl_ms));
    line("dvp-gl", "compose+draw, hard edges", summary(gl_hard_ms));
    line("dvp-gl", "background only (clear, read back)", summary(gl_empty_ms));
    line("dvp-gl/cairo", "ratio (target <= 2)", summary(ratio));
    fmt::print("gl provider\t{}\n", dvp::render::gl_provider_description());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dvp_bench_render: %s\n", e.what());
    return 2;
  }
  return 0;
}
