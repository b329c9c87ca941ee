#pragma once
// A recorded trajectory (CommonRoad's dynamic obstacles, any log of real traffic):
// time-stamped positions, headings and speeds an HDV follows instead of the paper's
// constant-velocity model (II.F). The planners never read it: an MEV still perceives the
// vehicle from its state sensed one step earlier (II.F), as any HDV.
#include <string>
#include <vector>

#include "dvp/record/vehicle.hpp"

namespace dvp::record {

struct TrackSample {
  double t_s = 0.0;
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  double speed = 0.0;
  friend bool operator==(const TrackSample&, const TrackSample&) = default;
};

// Samples in increasing time, the first at t = 0.
struct RecordedTrack {
  std::vector<TrackSample> samples;
  friend bool operator==(const RecordedTrack&, const RecordedTrack&) = default;
};

// Where the vehicle is at time t: a sample's own values at its time, linear
// interpolation between samples (heading the short way round), and after the last
// sample that sample's speed and heading held (constant velocity, as II.F's model).
// Acceleration and yaw rate are those of the segment the vehicle is on, what a sensor
// would measure; zero after the end.
VehicleState state_on_track(const RecordedTrack& track, double t_s);

// What is wrong with `track` (times not increasing, the first not at 0, a value that is
// not finite or outside limits.hpp, too many samples), or the empty string. `sample`
// is set to the index of the offending sample.
std::string track_problem(const RecordedTrack& track, std::size_t& sample);

// A track as CSV (header t_s,x,y,heading,speed in any order; blank lines and '#' lines
// skipped). Throws InputError "FILE:LINE: problem" naming `where`.
RecordedTrack parse_track_csv(const std::string& csv_text, const std::string& where);

}  // namespace dvp::record
