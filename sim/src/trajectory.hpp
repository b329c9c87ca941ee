#pragma once
// Predicted trajectories (II.B, II.D) and other actors' trajectories resampled onto a
// planner's time grid (II.E, II.F).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "dvp/record/scenario.hpp"
#include "dvp/record/vehicle.hpp"
#include "record_names.hpp"

namespace dvp::sim {

// One prediction point: the state reached at t0 + (i+1) dt under the held controls,
// with the controls that acted over that interval and the direction cosines the cost
// terms need.
struct TrajectoryPoint {
  VehicleState state;
  Controls controls;
  double cos_h = 1.0;
  double sin_h = 0.0;
  // The heading this point held before, with its cosines (predict_from): a step of
  // Twiddle's that fails is undone (II.B), and the heading it returns to is this one.
  double previous_heading = 0.0, previous_cos = 1.0, previous_sin = 0.0;
};

// Rolls the kinematic model forward `prediction.points` steps of `prediction.dt_s`,
// holding control block prediction.block_of(phase_s, i) over interval i (II.D; blocks
// past the end of `blocks` hold its last). `out` is resized, so a reused vector does
// not allocate after the first call.
void predict(const VehicleState& start, std::span<const Controls> blocks,
             const Prediction& prediction, double phase_s, std::vector<TrajectoryPoint>& out);
// The same from point `from` on, keeping out[0..from) (the points of a candidate whose
// blocks differ only from there), with point i's block given (point_block[i],
// block_of's, which the planner works out once per optimisation, not per candidate).
// A point whose new heading is bit for bit the one it held keeps its cosines instead of
// computing them again: Twiddle's jerk steps (II.B) leave the headings as they were;
// one equal to the heading it held before that takes that one's (an undone yaw step).
void predict_from(const VehicleState& start, std::span<const Controls> blocks,
                  std::span<const int> point_block, double dt_s, std::size_t from,
                  std::vector<TrajectoryPoint>& out);

// Another actor as seen by a planner: positions, velocities and orientation at the
// planner's own prediction times t_k + (i+1) dt.
struct TrackPoint {
  double x = 0.0, y = 0.0;
  double vx = 0.0, vy = 0.0;
  double speed = 0.0;
  double cos_h = 1.0, sin_h = 0.0;
};

// The smallest axis-aligned box holding some centres; infinite (nothing can be culled
// against it) when unknown or when a centre is not finite.
struct Bounds {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double x_min = -kInf, x_max = kInf, y_min = -kInf, y_max = kInf;
};

// The horizon cut into this many runs of consecutive points, each with its own bounds:
// two trajectories whose runs are apart at the same times are apart at every time, even
// where their whole boxes are not (a neighbour in the next lane a row ahead,
// while the candidate swerves behind it). Run k is points [run_begin(n, k), run_begin(n, k + 1)).
inline constexpr std::size_t kRuns = 3;
constexpr std::size_t run_begin(std::size_t n, std::size_t k) { return n * k / kRuns; }
using RunBounds = std::array<Bounds, kRuns>;

struct Track {
  std::vector<TrackPoint> points;
  double half_length_m = 0.0;
  double half_width_m = 0.0;
  Bounds bounds;         // of `points`, set by predict_hdv and resample_broadcast
  RunBounds run_bounds;  // of each run of `points` (kRuns), set with `bounds`
  // The largest |sin| and |cos| of the headings over `points`, set with `bounds` (1 when
  // unknown): the rectangle reaches at most half_length * max_abs_sin + half_width *
  // max_abs_cos from its centre across the road, which culls a neighbour in the next
  // lane from III.B.
  double max_abs_sin = 1.0, max_abs_cos = 1.0;
};

// The bounds of the centres of `n` points, read by `x_of(i)`, `y_of(i)`.
template <typename X, typename Y>
Bounds bounds_of(std::size_t n, X&& x_of, Y&& y_of) {
  Bounds b{Bounds::kInf, -Bounds::kInf, Bounds::kInf, -Bounds::kInf};
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = x_of(i), y = y_of(i);
    finite = finite && std::isfinite(x) && std::isfinite(y);
    b.x_min = std::min(b.x_min, x);
    b.x_max = std::max(b.x_max, x);
    b.y_min = std::min(b.y_min, y);
    b.y_max = std::max(b.y_max, y);
  }
  return finite && n > 0 ? b : Bounds{};
}

// bounds_of for each run of the `n` points (kRuns), and their union, which is bounds_of
// all `n`, bit for bit (min and max round nothing), when every run holds a point.
template <typename X, typename Y>
Bounds run_bounds_of(std::size_t n, X&& x_of, Y&& y_of, RunBounds& runs) {
  for (std::size_t k = 0; k < kRuns; ++k) {
    const std::size_t a = run_begin(n, k);
    runs[k] = bounds_of(
        run_begin(n, k + 1) - a, [&](std::size_t i) { return x_of(a + i); },
        [&](std::size_t i) { return y_of(a + i); });
  }
  if (n < kRuns) return bounds_of(n, x_of, y_of);
  Bounds b = runs[0];
  for (std::size_t k = 1; k < kRuns; ++k) {
    b.x_min = std::min(b.x_min, runs[k].x_min);
    b.x_max = std::max(b.x_max, runs[k].x_max);
    b.y_min = std::min(b.y_min, runs[k].y_min);
    b.y_max = std::max(b.y_max, runs[k].y_max);
  }
  return b;
}

// The largest |sin| and |cos| of `n` headings, read by `sin_of(i)`, `cos_of(i)`: what a
// rectangle's extent across the road is bounded by (Track::max_abs_sin). 1 and 1 (any
// heading) when unknown or not finite.
struct HeadingMaxima {
  double abs_sin = 1.0, abs_cos = 1.0;
};
template <typename S, typename C>
HeadingMaxima heading_maxima(std::size_t n, S&& sin_of, C&& cos_of) {
  HeadingMaxima h{0.0, 0.0};
  bool finite = n > 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double sn = sin_of(i), cs = cos_of(i);
    finite = finite && std::isfinite(sn) && std::isfinite(cs);
    h.abs_sin = std::max(h.abs_sin, std::abs(sn));
    h.abs_cos = std::max(h.abs_cos, std::abs(cs));
  }
  return finite ? h : HeadingMaxima{};
}

TrackPoint track_point(const VehicleState& s);

// Sets `bounds`, `run_bounds`, `max_abs_sin` and `max_abs_cos` from the track's points.
void bound_track(Track& t);

// II.F: an HDV keeps its speed, heading, acceleration and yaw rate. Predicted from its
// state sensed `age_s` ago to the planner's times now + (i+1) dt.
void predict_hdv(const VehicleState& sensed, double age_s, const Prediction& prediction,
                 Track& out);

// II.E: a trajectory broadcast `age_s` ago (its states at t_b + j dt, j = 0..n, j = 0
// being the sender's state when it planned) resampled by linear interpolation at
// now + (i+1) dt; times past its end continue at its last velocity.
void resample_broadcast(std::span<const VehicleState> broadcast, double age_s,
                        const Prediction& prediction, Track& out);

}  // namespace dvp::sim
