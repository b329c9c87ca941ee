#pragma once
// Tracks sorted into cells along the road, so that a candidate trajectory looks
// only at the tracks near it. Either built for one optimisation over its opponents, or
// once per step over the actors and shared by every MEV's optimisations, each actor's
// entry standing for its opponents (cost::CostContext::first).
#include <cstdint>
#include <span>
#include <vector>

#include "trajectory.hpp"

namespace dvp::sim::cost {

struct Cells {
  double x0 = 0.0, per_cell = 1.0;
  std::vector<int> start, items;  // cell k's entries: items[start[k]..start[k+1]), ascending
  std::vector<int> everywhere;    // entries without finite bounds, ascending
  std::size_t entries = 0;
  // The largest half sizes of the entries' rectangles: with them, a reach that bounds
  // every entry's (III.B's bounding circles).
  double widest_half_length_m = 0.0, widest_half_width_m = 0.0;
  std::vector<int> cursor;  // sort_into_cells' scratch
};

// Sorts entries 0..boxes.size()-1 into `out` by their boxes' extent along x.
void sort_into_cells(std::span<const Bounds> boxes, Cells& out);

// Calls f(entry) once for every entry whose box may come within `reach` of [x_lo, x_hi]
// along x (and for every entry without finite bounds), in ascending order. `marks` is
// scratch, left all zero.
template <typename F>
void for_each_near(const Cells& cells, double x_lo, double x_hi, double reach,
                   std::vector<std::uint64_t>& marks, F&& f);

}  // namespace dvp::sim::cost

#include "cells.inl"
