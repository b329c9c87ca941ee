#pragma once
// The heads-up display of review videos: a band under the plot with one
// cell per MEV (speed, acceleration, importance K, whether its plan equals its desire),
// and the rule the readable marks and the report's step table share for "equal".
#include "dvp/record/record.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::render {

struct Style;

// Planned and desired points closer than this are drawn as one mark (a circle) and
// count as "plan = desire": a few centimetres, well under a pixel in a whole-road view
// and under a marker's radius in the follow view.
inline constexpr double kSameMarkM = 0.05;

// Whether a desired and a planned point are drawn as one mark.
inline bool same_mark(const record::Point& a, const record::Point& b) {
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) <= kSameMarkM * kSameMarkM;
}

// True when `v` broadcast both trajectories and every desired point is within
// kSameMarkM of the planned point of the same index (a non-cooperative MEV: true).
bool plan_equals_desire(const record::VehicleRecord& v);

// The band's height for `run` under `style` (0 when style.hud is off): rows of cells,
// as many cells a row as fit the frame width.
double hud_height_px(const record::RunRecord& run, const Style& style);

// Appends the band for `step` inside `band` (the frame's bottom hud_height_px()).
void compose_hud(Scene& scene, const record::StepRecord& step, const RectPx& band,
                 const Style& style);

}  // namespace dvp::render
