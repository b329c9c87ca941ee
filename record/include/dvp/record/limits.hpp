#pragma once
// Every limit a scenario, weight file or run record is checked against, in one place
// (docs/scenarios.md#limits lists them). The ranges are physically plausible for road vehicles
// and wide enough for any experiment the paper describes; anything outside them is
// refused at load with one line naming the file and the key, so no later stage (the
// planner's control blocks, the renderer, the encoder) ever sees a value it cannot handle.
#include <cstdint>
#include <string_view>

namespace dvp::record::limits {

struct Range {
  double min;
  double max;
  bool contains(double v) const { return v >= min && v <= max; }
};

// Time (s). 40 ms is the paper's update (II), 0.07 s its prediction step (II.B).
inline constexpr Range kDurationS{0.001, 600.0};
inline constexpr Range kStepS{0.001, 1.0};         // dt_s and prediction.dt_s
inline constexpr Range kPredictionPoints{1, 200};  // the paper uses 23
inline constexpr Range kDecimation{1, 200};        // the paper uses 8 (II.D)
// Road.
inline constexpr Range kLanes{1, 16};
inline constexpr Range kLaneIndex{0, kLanes.max - 1};  // lane 0 is the lowest y
inline constexpr Range kLaneWidthM{1.0, 10.0};
// Vehicles.
inline constexpr Range kVehicles{1, 1024};
inline constexpr Range kLengthM{0.5, 30.0};
inline constexpr Range kWidthM{0.3, 5.0};
inline constexpr Range kPositionXM{-1e4, 1e4};
inline constexpr Range kSpeedMps{0.0, 100.0};   // 360 km/h
inline constexpr Range kHeadingRad{-3.2, 3.2};  // [-pi, pi] and a little rounding
inline constexpr Range kAccelMps2{-20.0, 20.0};
inline constexpr Range kYawRateRadps{-10.0, 10.0};
// Recorded tracks (recorded_track.hpp): samples per vehicle, and in one scenario (a
// US-101 recording of 57 cars over 8 s holds about 5000), with times inside a run's
// longest duration.
inline constexpr Range kTrackSamples{1, 100000};
inline constexpr double kTrackSamplesPerScenario = 2e6;
inline constexpr Range kTrackTimeS{0.0, kDurationS.max};
// Views (figures, videos): road metres, any window on the road and its surroundings.
inline constexpr Range kViewM{-1e5, 1e5};

// V2V faults ([v2v]): delays and ages in steps, loss a probability.
inline constexpr Range kLatencySteps{1, 100};
inline constexpr Range kTimeoutSteps{1, 1000};
inline constexpr Range kLoss{0.0, 1.0};

// Weights (III): finite and non-negative; the cost terms multiply them by squared speeds
// and reciprocal squared distances, so 1e9 keeps every total far from overflow.
inline constexpr Range kWeight{0.0, 1e9};
// Each weight's and optimiser setting's own range is in parameter_registry.hpp.

// The work budget. A unit is what one MEV's planning update costs per vehicle and per
// prediction point at kEvaluationsPerWorkUnit cost evaluations (each evaluation sums the
// cost terms over the points, for every vehicle and for the MEV's own trajectory, which
// costs about one vehicle more). It is checked twice: at load, as steps x MEVs x
// vehicles x points (Fig. 4 needs 1e5; the shipped scenarios' planners use 80 to 90 % of
// that), and as the run goes, as the cost evaluations the planner really made x
// (vehicles + 1) x points / kEvaluationsPerWorkUnit, so no planner setting
// (max_evaluations, tolerance, decimation, points) runs past it: a run that passes it
// stops with exit 2. A unit costs a few microseconds on one core
// (docs/benchmarks.md#figures-the-code-relies-on), so the default stops a run within
// minutes. Raised with `--max-work`. The record's size has a bound of its
// own (record_bytes_bound, record.hpp).
inline constexpr double kEvaluationsPerWorkUnit = 500.0;
inline constexpr double kDefaultMaxWork = 1e8;
inline constexpr Range kMaxWork{1.0, 1e15};  // what `--max-work` (and max_work in Python) may be

}  // namespace dvp::record::limits
