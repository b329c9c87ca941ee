#include "commonroad_road.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include "dvp/base/error.hpp"
#include "dvp/record/commonroad.hpp"
#include "dvp/record/limits.hpp"

namespace dvp::record::commonroad {
namespace {

// Slices followed along the road before giving up (a lanelet ring would never end).
constexpr std::size_t kMaxSlices = 1000;

// The lanelet's outline (left bound, then the right bound backwards) holds p.
bool holds(const Lanelet& l, Vec2 p) {
  std::vector<Vec2> poly(l.left);
  poly.insert(poly.end(), l.right.rbegin(), l.right.rend());
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

// The direction of the lanelet's centre line from its first point to its last.
double direction_of(const Lanelet& l) {
  const double dx = (l.left.back().x + l.right.back().x - l.left.front().x - l.right.front().x) / 2;
  const double dy = (l.left.back().y + l.right.back().y - l.left.front().y - l.right.front().y) / 2;
  return std::atan2(dy, dx);
}

class Finder {
 public:
  Finder(const File& f, const std::string& where) : where_(where) {
    for (const auto& l : f.lanelets) by_id_[l.id] = &l;
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, what); }

  const Lanelet& lanelet(const std::string& id, const Lanelet& from, const char* link) const {
    const auto it = by_id_.find(id);
    if (it == by_id_.end())
      fail(fmt::format("lanelet {}: its {} names lanelet {}, which the file does not have", from.id,
                       link, id));
    return *it->second;
  }

  // The lanelets beside `start`, right to left; oncoming traffic beside them is refused.
  std::vector<const Lanelet*> side_by_side(const Lanelet& start) const {
    const Lanelet* right = &start;
    for (std::size_t i = 0; right->right_of; ++i) {
      oncoming(*right);
      if (i > limits::kLanes.max)
        fail(fmt::format("more than {} lanes side by side", limits::kLanes.max));
      right = &lanelet(right->right_of->id, *right, "adjacentRight");
    }
    std::vector<const Lanelet*> out{right};
    while (true) {
      oncoming(*out.back());
      if (!out.back()->left_of) break;
      if (static_cast<double>(out.size()) >= limits::kLanes.max)
        fail(fmt::format("more than {} lanes side by side (lanelet {})", limits::kLanes.max,
                         out.back()->id));
      const Lanelet& next = lanelet(out.back()->left_of->id, *out.back(), "adjacentLeft");
      if (std::find(out.begin(), out.end(), &next) != out.end())
        fail(fmt::format("lanelet {}: its adjacentLeft lanelet {} is already to its right",
                         out.back()->id, next.id));
      out.push_back(&next);
    }
    return out;
  }

  void oncoming(const Lanelet& l) const {
    for (const auto* n : {&l.left_of, &l.right_of}) {
      if (*n && !(*n)->same_direction)
        fail(
            fmt::format("oncoming traffic cannot be represented: lanelet {} is beside lanelet {}, "
                        "which is driven "
                        "the other way",
                        l.id, (*n)->id));
    }
  }

  // The slice after (forward) or before `slice`, when it continues the same lanes; nothing
  // where the road changes (a lane begins or ends, one splits, the lanes stop).
  std::optional<std::vector<const Lanelet*>> next(const std::vector<const Lanelet*>& slice,
                                                  bool forward,
                                                  const std::set<const Lanelet*>& seen) const {
    std::vector<const Lanelet*> h;
    for (const Lanelet* l : slice) {
      const auto& refs = forward ? l->successors : l->predecessors;
      if (refs.size() != 1 || !by_id_.count(refs[0])) return std::nullopt;
      const Lanelet* n = by_id_.at(refs[0]);
      if (seen.count(n) || std::find(h.begin(), h.end(), n) != h.end()) return std::nullopt;
      h.push_back(n);
    }
    for (const Lanelet* n : h) {
      for (const auto* a : {&n->left_of, &n->right_of})
        if (*a && !(*a)->same_direction) return std::nullopt;
    }
    if (h.front()->right_of || h.back()->left_of) return std::nullopt;  // a lane more
    for (std::size_t i = 0; i + 1 < h.size(); ++i) {
      if (!h[i]->left_of || h[i]->left_of->id != h[i + 1]->id) return std::nullopt;
    }
    // The same lanes go on: a lane joined from outside them merges, which the road model
    // cannot hold.
    for (std::size_t i = 0; i < h.size(); ++i) {
      const auto& back = forward ? h[i]->predecessors : h[i]->successors;
      for (const auto& id : back) {
        if (id != slice[i]->id)
          fail(
              fmt::format("merging lanes cannot be represented: lanelet {} is joined by lanelet {} "
                          "as well as by "
                          "lanelet {}",
                          h[i]->id, id, slice[i]->id));
      }
    }
    return h;
  }

 private:
  const std::string& where_;
  std::map<std::string, const Lanelet*> by_id_;
};

}  // namespace

double wrapped(double a) {
  double d = std::remainder(a, 2 * std::numbers::pi);
  if (d <= -std::numbers::pi) d += 2 * std::numbers::pi;
  return d;
}

Vec2 Section::to_road(Vec2 p) const {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * p.x + s * p.y, -s * p.x + c * p.y - right_edge};
}

namespace {

// The lanelet holding the start whose direction is nearest its heading.
const Lanelet& starting_lanelet(const File& file, Vec2 start, double start_heading,
                                const std::string& where) {
  const Lanelet* first = nullptr;
  double best = 0.0;
  for (const auto& l : file.lanelets) {
    if (!holds(l, start)) continue;
    const double off = std::abs(wrapped(direction_of(l) - start_heading));
    if (!first || off < best) first = &l, best = off;
  }
  if (!first)
    throw InputError(
        where, fmt::format("no lanelet holds the planning problem's initial position ({}, {})",
                           start.x, start.y));
  return *first;
}

// The slices of side-by-side lanelets from behind the start's `slice` to ahead of it, in
// order.
std::vector<std::vector<const Lanelet*>> slices_around(const Finder& find,
                                                       const std::vector<const Lanelet*>& slice) {
  std::set<const Lanelet*> seen(slice.begin(), slice.end());
  std::vector<std::vector<const Lanelet*>> ahead, behind;
  for (const bool forward : {true, false}) {
    auto& out = forward ? ahead : behind;
    for (auto s = slice; ahead.size() + behind.size() < kMaxSlices;) {
      auto n = find.next(s, forward, seen);
      if (!n) break;
      seen.insert(n->begin(), n->end());
      out.push_back(*n);
      s = *n;
    }
  }
  std::vector<std::vector<const Lanelet*>> slices(behind.rbegin(), behind.rend());
  slices.push_back(slice);
  slices.insert(slices.end(), ahead.begin(), ahead.end());
  return slices;
}

// The mean direction of the section's lanelets, each weighted by its length.
double section_heading(const std::vector<std::vector<const Lanelet*>>& slices) {
  double dx = 0.0, dy = 0.0;
  for (const auto& s : slices) {
    for (const Lanelet* l : s) {
      const double d = direction_of(*l);
      const double len =
          std::hypot(l->left.back().x - l->left.front().x, l->left.back().y - l->left.front().y);
      dx += len * std::cos(d), dy += len * std::sin(d);
    }
  }
  return std::atan2(dy, dx);
}

// Fits straight lanes of one width to the section's lanelet boundaries (its right edge,
// lane width, length and the worst boundary's offset), refusing a section that is not
// such a road.
void fit_lanes(Section& sec, const std::string& where) {
  // Boundary k is the right edge of lane k (k = lanes: the left edge of the road).
  std::vector<std::vector<std::pair<Vec2, const Lanelet*>>> bounds(
      static_cast<std::size_t>(sec.lanes) + 1);
  for (const auto& s : sec.slices) {
    for (std::size_t k = 0; k < s.size(); ++k) {
      for (const Vec2 p : s[k]->right) bounds[k].push_back({sec.to_road(p), s[k]});
      for (const Vec2 p : s[k]->left) bounds[k + 1].push_back({sec.to_road(p), s[k]});
    }
  }
  std::vector<double> mean;
  double x_min = 1e300, x_max = -1e300;
  for (const auto& b : bounds) {
    double sum = 0.0;
    for (const auto& [p, l] : b)
      sum += p.y, x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
    mean.push_back(sum / static_cast<double>(b.size()));
  }
  sec.right_edge = mean.front();
  sec.lane_width_m = (mean.back() - mean.front()) / sec.lanes;
  sec.length_m = x_max - x_min;
  if (!limits::kLaneWidthM.contains(sec.lane_width_m))
    throw InputError(
        where, fmt::format("the section's lanes are {:.2f} m wide, outside {}..{} m",
                           sec.lane_width_m, limits::kLaneWidthM.min, limits::kLaneWidthM.max));
  if (sec.length_m < kCommonRoadMinSectionM)
    throw InputError(
        where, fmt::format("the straight section holding the planning problem is {:.0f} m long, "
                           "shorter than the {} m a road needs (an intersection's approach?)",
                           sec.length_m, kCommonRoadMinSectionM));
  const Lanelet* worst = nullptr;
  for (std::size_t k = 0; k < bounds.size(); ++k) {
    for (const auto& [p, l] : bounds[k]) {
      const double off = std::abs(p.y - mean.front() - static_cast<double>(k) * sec.lane_width_m);
      if (off > sec.boundary_offset_m) sec.boundary_offset_m = off, worst = l;
    }
  }
  if (sec.boundary_offset_m > kCommonRoadMaxBoundaryOffsetM)
    throw InputError(
        where,
        fmt::format("the section holding the planning problem is not a straight road of even "
                    "lanes: lanelet {} lies {:.2f} m from where {} straight lanes of {:.2f} m "
                    "put it (at most {} m; a curve, or a lane that merges or splits)",
                    worst->id, sec.boundary_offset_m, sec.lanes, sec.lane_width_m,
                    kCommonRoadMaxBoundaryOffsetM));
}

}  // namespace

Section find_section(const File& file, Vec2 start, double start_heading, const std::string& where) {
  const Finder find(file, where);
  const auto slice = find.side_by_side(starting_lanelet(file, start, start_heading, where));
  Section sec;
  sec.slices = slices_around(find, slice);
  sec.lanes = static_cast<int>(slice.size());
  sec.heading = section_heading(sec.slices);
  if (std::abs(wrapped(start_heading - sec.heading)) > std::numbers::pi / 2)
    throw InputError(
        where,
        "oncoming traffic cannot be represented: the planning problem's vehicle drives against "
        "the lanes that hold it");
  fit_lanes(sec, where);
  return sec;
}

}  // namespace dvp::record::commonroad
