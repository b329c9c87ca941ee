#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

#include "trajectory.hpp"

namespace dvp::sim {

void bound_track(Track& t) {
  const auto& p = t.points;
  t.bounds = run_bounds_of(
      p.size(), [&](std::size_t i) { return p[i].x; }, [&](std::size_t i) { return p[i].y; },
      t.run_bounds);
  const HeadingMaxima h = heading_maxima(
      p.size(), [&](std::size_t i) { return p[i].sin_h; },
      [&](std::size_t i) { return p[i].cos_h; });
  t.max_abs_sin = h.abs_sin;
  t.max_abs_cos = h.abs_cos;
}

namespace {

// predict_from's loop, with point i's block as block_of(i) gives it.
template <typename BlockOf>
void roll(const VehicleState& start, std::span<const Controls> blocks, int points, double dt_s,
          std::size_t from, BlockOf&& block_of, std::vector<TrajectoryPoint>& out) {
  out.resize(static_cast<std::size_t>(points));
  VehicleState s = from == 0 ? start : out[from - 1].state;
  const int last = static_cast<int>(blocks.size()) - 1;
  for (int i = static_cast<int>(from); i < points; ++i) {
    const Controls c = blocks[static_cast<std::size_t>(std::min(block_of(i), last))];
    s = advance_heading(s, c, dt_s);
    auto& p = out[static_cast<std::size_t>(i)];
    // Every point holds the cosines of its own heading and of the one before, so equal
    // bits give equal cosines.
    const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
    if (bits(s.heading) != bits(p.state.heading)) {
      std::swap(p.previous_cos, p.cos_h);
      std::swap(p.previous_sin, p.sin_h);
      const bool undone = bits(s.heading) == bits(p.previous_heading);
      p.previous_heading = p.state.heading;
      if (!undone) {
        p.cos_h = std::cos(s.heading);
        p.sin_h = std::sin(s.heading);
      }
    }
    advance_position(s, p.cos_h, p.sin_h, dt_s);
    p.state = s;
    p.controls = c;
  }
}

}  // namespace

void predict_from(const VehicleState& start, std::span<const Controls> blocks,
                  std::span<const int> point_block, double dt_s, std::size_t from,
                  std::vector<TrajectoryPoint>& out) {
  roll(
      start, blocks, static_cast<int>(point_block.size()), dt_s, from,
      [&](int i) { return point_block[static_cast<std::size_t>(i)]; }, out);
}

void predict(const VehicleState& start, std::span<const Controls> blocks,
             const Prediction& prediction, double phase_s, std::vector<TrajectoryPoint>& out) {
  roll(
      start, blocks, prediction.points, prediction.dt_s, 0,
      [&](int i) { return prediction.block_of(phase_s, i); }, out);
}

TrackPoint track_point(const VehicleState& s) {
  const double c = std::cos(s.heading), sn = std::sin(s.heading);
  return {s.x, s.y, s.speed * c, s.speed * sn, std::abs(s.speed), c, sn};
}

void predict_hdv(const VehicleState& sensed, double age_s, const Prediction& prediction,
                 Track& out) {
  out.points.resize(static_cast<std::size_t>(prediction.points));
  VehicleState s = advance(sensed, {}, age_s);
  for (int i = 0; i < prediction.points; ++i) {
    s = advance(s, {}, prediction.dt_s);
    out.points[static_cast<std::size_t>(i)] = track_point(s);
  }
  bound_track(out);
}

void resample_broadcast(std::span<const VehicleState> broadcast, double age_s,
                        const Prediction& prediction, Track& out) {
  out.points.resize(static_cast<std::size_t>(prediction.points));
  const int last = static_cast<int>(broadcast.size()) - 1;
  const double dt = prediction.dt_s;
  for (int i = 0; i < prediction.points; ++i) {
    // Time since the broadcast, in units of its point spacing.
    const double u = (age_s + (i + 1) * dt) / dt;
    const int j = std::clamp(static_cast<int>(std::floor(u)), 0, std::max(last - 1, 0));
    const double f = last > 0 ? u - j : 0.0;  // > 1 past the end: linear extrapolation
    const VehicleState& a = broadcast[static_cast<std::size_t>(j)];
    const VehicleState& b = broadcast[static_cast<std::size_t>(std::min(j + 1, last))];
    VehicleState s = a;
    s.x = a.x + f * (b.x - a.x);
    s.y = a.y + f * (b.y - a.y);
    s.heading = a.heading + std::min(f, 1.0) * (b.heading - a.heading);
    s.speed = a.speed + std::min(f, 1.0) * (b.speed - a.speed);
    out.points[static_cast<std::size_t>(i)] = track_point(s);
  }
  bound_track(out);
}

}  // namespace dvp::sim
