#include "starts.hpp"

#include <algorithm>
#include <cmath>

namespace dvp::sim {
namespace {

// The yaw acceleration shape of a lane change under braking, per control block (II.D):
// turn out, straighten, turn back, settle. A plan made late in a control period has a
// short first block, which then only starts the turn out.
constexpr std::array<double, 4> kSwerveShape = {1.0, -1.0, -1.0, 1.0};
constexpr std::array<double, 5> kLateSwerveShape = {1.0, 1.0, -1.0, -1.0, 1.0};
// The swerve's largest yaw acceleration (rad/s^2): a lane change at walking pace turns
// hard, but stays well inside III.I's 5 rad/s yaw rate over a control block.
constexpr double kMostYawAccel = 4.0;

void shaped(const cost::CostContext& context, std::vector<Controls>& blocks, double a) {
  const Prediction& p = context.prediction;
  const bool late = p.block_of(context.phase_s, p.decimation / 2) > 0;
  const std::span<const double> shape =
      late ? std::span<const double>(kLateSwerveShape) : kSwerveShape;
  for (std::size_t b = 0; b < blocks.size() && b < shape.size(); ++b)
    blocks[b].yaw_accel += a * shape[b];
}

}  // namespace

void brake_straight(const cost::CostContext& context, double decel, std::vector<Controls>& out) {
  const Prediction& p = context.prediction;
  out.assign(static_cast<std::size_t>(p.blocks_touched(context.phase_s)), Controls{});
  int in_first = 0;
  while (in_first < p.points && p.block_of(context.phase_s, in_first) == 0) ++in_first;
  const double t = in_first * p.dt_s;
  out[0] = {(-decel - context.start.accel) / t, -context.start.yaw_rate / t};
}

void brake_and_swerve(const cost::CostContext& context, double decel, double target_y,
                      double most_yaw_accel, std::vector<TrajectoryPoint>& points,
                      std::vector<Controls>& out) {
  auto end_y = [&](double a) {
    brake_straight(context, decel, out);
    shaped(context, out, a);
    predict(context.start, out, context.prediction, context.phase_s, points);
    return points.back().state.y;
  };
  // Secant steps on the end point's y; the response is close to linear in `a`.
  double a0 = 0.0, a1 = 1.0, y0 = end_y(a0), y1 = end_y(a1);
  for (int k = 0; k < 2 && std::abs(y1 - y0) > 1e-9; ++k) {
    const double a =
        std::clamp(a1 + (target_y - y1) * (a1 - a0) / (y1 - y0), -most_yaw_accel, most_yaw_accel);
    a0 = a1, y0 = y1;
    a1 = a, y1 = end_y(a);
  }
  const double a = a1;
  brake_straight(context, decel, out);
  shaped(context, out, a);
}

void manoeuvre_starts(const cost::CostContext& context, std::vector<TrajectoryPoint>& points,
                      Starts& out) {
  const double full = context.weights.max_braking_decel;
  const Road& road = context.road;
  const int lane = road.lane_at(context.start.y);
  out.size = 0;
  auto next = [&](double steer) -> std::vector<Controls>& {
    if (out.blocks.size() == out.size) out.blocks.emplace_back();
    out.steer.resize(out.blocks.size());
    out.steer[out.size] = steer;
    return out.blocks[out.size++];
  };
  brake_straight(context, full / 2, next(+1.0));
  brake_straight(context, full, next(+1.0));
  for (const int target : {lane + 1, lane - 1}) {
    if (target < 0 || target >= road.lanes) continue;
    const double steer = target > lane ? +1.0 : -1.0;
    brake_and_swerve(context, full / 2, road.lane_centre_m(target), kMostYawAccel, points,
                     next(steer));
  }
}

}  // namespace dvp::sim
