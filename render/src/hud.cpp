// The HUD band: MEVs in scenario order, each a colour swatch and two text lines.
#include "dvp/render/hud.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dvp/render/compose.hpp"

namespace dvp::render {
namespace {

constexpr double kCellMinPx = 230.0;  // two lines of ~22 characters at 12 px
constexpr Rgba kBand{248, 248, 248, 255};
constexpr Rgba kText{20, 20, 20, 255};
constexpr Rgba kDiffers{190, 40, 20, 255};

double line_px(const Style& style) { return std::round(style.font_px * 1.25); }

int mev_count(const std::vector<record::VehicleRecord>& vehicles) {
  return static_cast<int>(std::count_if(vehicles.begin(), vehicles.end(), [](const auto& v) {
    return v.spec.kind == record::VehicleKind::kMev;
  }));
}

int cells_per_row(int mevs, const Style& style) {
  return std::clamp(static_cast<int>(style.width_px / kCellMinPx), 1, std::max(1, mevs));
}

}  // namespace

bool plan_equals_desire(const record::VehicleRecord& v) {
  if (!v.spec.cooperating()) return true;
  if (!v.planned || !v.desired) return !v.planned && !v.desired;
  const auto& p = v.planned->points;
  const auto& d = v.desired->points;
  if (p.size() != d.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!same_mark(d[i], p[i])) return false;
  }
  return true;
}

double hud_height_px(const record::RunRecord& run, const Style& style) {
  if (!style.hud || run.steps.empty()) return 0.0;
  const int mevs = mev_count(run.steps.front().vehicles);
  if (mevs == 0) return 0.0;
  const int rows = (mevs + cells_per_row(mevs, style) - 1) / cells_per_row(mevs, style);
  return rows * 2.0 * line_px(style) + std::round(style.font_px * 0.8);
}

void compose_hud(Scene& scene, const record::StepRecord& step, const RectPx& band,
                 const Style& style) {
  const int mevs = mev_count(step.vehicles);
  if (mevs == 0 || band.h <= 0.0) return;
  const FilledRect background{band, kBand, Role::kHud};
  scene.items.emplace_back(background);
  const int per_row = cells_per_row(mevs, style);
  const double cell_w = band.w / per_row, lh = line_px(style), f = style.font_px * 0.9;
  const double pad = std::round(style.font_px * 0.4);
  int k = 0;
  for (const auto& v : step.vehicles) {
    if (v.spec.kind != record::VehicleKind::kMev) continue;
    const double x = band.x + (k % per_row) * cell_w + pad;
    const double y = band.y + pad + (k / per_row) * 2.0 * lh;
    const Rgba colour = mev_colour(k);
    ++k;
    const FilledRect swatch{{x, y + 2.0, f * 0.7, 2.0 * lh - 6.0}, colour, Role::kHud};
    scene.items.emplace_back(swatch);
    const double tx = x + f * 1.2;
    const std::string nc = v.spec.cooperating() ? "" : " nc";
    scene.items.push_back(Text{{tx, y + lh - 3.0},
                               fmt::format("{}{}  {:.2f} m/s  {:+.2f} m/s\u00b2", v.spec.id, nc,
                                           v.state.speed, v.state.accel),
                               f,
                               kText,
                               HAlign::kLeft,
                               VAlign::kBaseline,
                               Role::kHud});
    const bool same = plan_equals_desire(v);
    const std::string plan = !v.spec.cooperating() ? "non-cooperative"
                             : same                ? "plan = desire"
                                                   : "plan \u2260 desire";
    scene.items.push_back(Text{{tx, y + 2.0 * lh - 3.0},
                               fmt::format("K {:.2f}  {}", v.importance, plan),
                               f,
                               same ? kText : kDiffers,
                               HAlign::kLeft,
                               VAlign::kBaseline,
                               Role::kHud});
  }
}

}  // namespace dvp::render
