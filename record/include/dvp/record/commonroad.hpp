#pragma once
// `dvp import commonroad`: a CommonRoad scenario (XML, versions 2018b and 2020a) as a
// scenario file `dvp run` accepts. The straight multi-lane section holding the planning
// problem's initial state becomes the road (rotated onto +x, lane 0 the rightmost);
// static obstacles become stationary HDVs, dynamic obstacles HDVs replaying their
// recorded trajectories (recorded_track.hpp), the planning problem's vehicle an MEV.
// Geometry the road model cannot hold (a curve, merging or splitting lanes, oncoming
// traffic) is refused with one line naming the file and the reason. docs/commonroad.md
// says what is kept and what is lost.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/scenario.hpp"

namespace dvp::record {

// How far any lanelet boundary of the section may lie from the straight lane boundary
// the imported road puts there. It bounds curvature (over a 150 m section, a radius of
// 2.8 km or more) and uneven lane widths alike.
inline constexpr double kCommonRoadMaxBoundaryOffsetM = 1.0;

// The shortest straight section taken for a road: a shorter one is an intersection's
// approach or a stub between junctions, and a run would leave it at once.
inline constexpr double kCommonRoadMinSectionM = 50.0;

struct CommonRoadOptions {
  std::string name;         // the scenario's name (default: the file's benchmarkID)
  std::string mev = "ego";  // ego, all, none, or ego plus a comma-separated list of obstacle ids
  std::optional<double> duration_s;  // default: until the last recorded sample
};

struct CommonRoadSummary {
  std::string version;  // 2018b or 2020a
  double time_step_s = 0.0;
  int lanes = 0;
  double lane_width_m = 0.0;
  double boundary_offset_m = 0.0;  // the largest, against kCommonRoadMaxBoundaryOffsetM
  double section_length_m = 0.0;
  std::size_t mevs = 0, replayed = 0, stationary = 0;
  std::size_t off_section = 0;   // obstacles whose centre is off the section's lanes at t = 0
  std::size_t late = 0;          // obstacles that appear after t = 0
  std::size_t not_vehicles = 0;  // road boundaries, buildings and the like
  double duration_s = 0.0;
};

struct ImportedCommonRoad {
  std::string toml_text;  // the scenario file, as written
  Scenario scenario;      // toml_text parsed back by parse_scenario_text
  CommonRoadSummary summary;
};

// Throws InputError naming `where` (the XML file) for XML that is not well-formed, a
// version other than 2018b or 2020a, a missing or malformed element, and geometry that
// cannot be represented; `--mev` for an id no dynamic obstacle has.
ImportedCommonRoad import_commonroad(const std::string& xml_text, const std::string& where,
                                     const CommonRoadOptions& options);

}  // namespace dvp::record
