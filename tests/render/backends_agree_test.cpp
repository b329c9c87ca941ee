// docs/design.md#determinism: a frame drawn by Cairo and by GL differs in at most 2 % of pixels
// under a perceptual per-pixel threshold.
#include <gtest/gtest.h>

#include <cstdio>

#include "dvp/golden/compare.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/gl_backend.hpp"
#include "test_runs.hpp"

namespace dvp::render {
namespace {

using testing::two_mev_run;

constexpr double kBudget = 0.02;

// The golden comparator at pixelmatch's default threshold (0.1), every pixel counted
// (anti-aliased ones too).
struct DiffCount {
  long differing = 0;
  long total = 0;
  double fraction() const { return total == 0 ? 0.0 : static_cast<double>(differing) / total; }
};

DiffCount count_differing(const image::Image& a, const image::Image& b, double threshold = 0.1) {
  golden::CompareOptions options;
  options.threshold = threshold;
  options.include_aa = true;
  const golden::Diff d = golden::compare(b, a, options);
  return {static_cast<long>(d.mismatched), static_cast<long>(d.pixel_count())};
}

TEST(BackendsAgree, CairoAndGlFramesDifferInAtMostTwoPercentOfPixels) {
  const auto run = two_mev_run(4, 23);
  for (int step : {0, 3}) {
    const Scene scene = compose(run, step);
    const DiffCount d = count_differing(draw_cairo(scene), draw_gl(scene));
    std::printf(
        "[ measured ] step %d, 1600x600: %ld of %ld pixels differ (%.3f %%, budget %.1f %%)\n",
        step, d.differing, d.total, 100.0 * d.fraction(), 100.0 * kBudget);
    EXPECT_LE(d.fraction(), kBudget);
  }
}

TEST(BackendsAgree, FigureWithCaptionAgreesToo) {
  const auto run = two_mev_run(4, 23);
  FigureSpec fig;
  for (int k = 0; k < 4; ++k) fig.panels.push_back({&run, k, "Step " + std::to_string(k)});
  fig.caption = "Figure 1. Desired and planned trajectories resulting in cooperation.";
  const Scene scene = compose_figure(fig);
  const DiffCount d = count_differing(draw_cairo(scene), draw_gl(scene));
  std::printf("[ measured ] 4-panel figure %dx%d: %.3f %% of pixels differ\n", scene.width_px,
              scene.height_px, 100.0 * d.fraction());
  EXPECT_LE(d.fraction(), kBudget);
}

TEST(BackendsAgree, TheCheckSeesARealDifference) {
  // The same comparison between two different steps must fail the budget, or the
  // agreement test above would prove nothing.
  const auto run = two_mev_run(4, 23);
  auto moved = run;
  for (auto& v : moved.steps[3].vehicles) v.state.y += 1.0;
  const DiffCount d = count_differing(draw_cairo(compose(run, 3)), draw_gl(compose(moved, 3)));
  std::printf("[ measured ] vehicles moved 1 m: %.3f %% of pixels differ\n", 100.0 * d.fraction());
  EXPECT_GT(d.fraction(), kBudget);
  EXPECT_EQ(
      count_differing(draw_cairo(compose(run, 3)), draw_cairo(compose(run, 3)), 0.0).differing, 0);
}

}  // namespace
}  // namespace dvp::render
