#pragma once
// The straight multi-lane section of a CommonRoad lanelet network that holds a start
// point, as dvpsim's road (scenario.hpp: lanes of one width along +x, lane 0 the lowest
// y, here the rightmost in the driving direction).
#include <string>
#include <vector>

#include "commonroad_model.hpp"

namespace dvp::record::commonroad {

struct Section {
  // Slices of side-by-side lanelets along the road, each from right to left.
  std::vector<std::vector<const Lanelet*>> slices;
  double heading = 0.0;     // the driving direction, rad from the file's +x
  double right_edge = 0.0;  // the right edge's lateral coordinate, rotated onto +x
  int lanes = 0;
  double lane_width_m = 0.0;
  double boundary_offset_m = 0.0;  // the largest offset of a boundary point from the straight road
  double length_m = 0.0;

  // A point of the file in road coordinates, before the shift along x (to_road().x of the
  // start is not 0).
  Vec2 to_road(Vec2 p) const;
};

// Throws InputError naming `where` when no lanelet holds `start`, or the section holding
// it cannot be represented: oncoming traffic beside it, merging lanes, a curve or uneven
// lanes (a boundary point farther than kCommonRoadMaxBoundaryOffsetM from the straight
// road), a section shorter than kCommonRoadMinSectionM, more lanes or wider ones than
// limits.hpp allows.
Section find_section(const File& file, Vec2 start, double start_heading, const std::string& where);

// An angle in (-pi, pi].
double wrapped(double angle);

}  // namespace dvp::record::commonroad
