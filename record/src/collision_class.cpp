#include "dvp/record/collision_class.hpp"

#include <cmath>
#include <limits>

#include "dvp/record/geometry.hpp"

namespace dvp::record {
namespace {

std::size_t index_of(const RunRecord& r, const std::string& id) {
  const auto& v = r.steps.front().vehicles;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].spec.id == id) return i;
  }
  return v.size();
}

// Whether `braking` stopping straight at `decel` from t = 0 stays clear of `other`, and
// of every third vehicle that starts ahead of it (braking into something else avoids
// nothing; one that comes from behind and runs into it is that one's doing).
bool clear(const RunRecord& r, std::size_t braking, std::size_t other, int collision_step,
           double decel) {
  const VehicleRecord& b0 = r.steps.front().vehicles[braking];
  const double c = std::cos(b0.state.heading), s = std::sin(b0.state.heading);
  const double v0 = b0.state.speed,
               stop_s = decel > 0.0 ? v0 / decel : std::numeric_limits<double>::infinity();
  VehicleState o = r.steps.front().vehicles[other].state;
  for (const StepRecord& step : r.steps) {
    // read_run refuses such records; one built in code is not indexed past its end.
    if (step.vehicles.size() != r.steps.front().vehicles.size()) continue;
    if (step.step < collision_step) {
      o = step.vehicles[other].state;
    } else {  // after the collision: on at the velocity it had just before
      o.x += o.speed * std::cos(o.heading) * r.scenario.dt_s;
      o.y += o.speed * std::sin(o.heading) * r.scenario.dt_s;
    }
    const double t = std::min(step.t_s, stop_s);
    const double d = v0 * t - 0.5 * decel * t * t;
    const double x = b0.state.x + c * d, y = b0.state.y + s * d;
    const OrientedBox mine = vehicle_box(b0.spec, x, y, b0.state.heading);
    if (boxes_overlap(mine, vehicle_box(step.vehicles[other].spec, o.x, o.y, o.heading)))
      return false;
    for (std::size_t j = 0; j < step.vehicles.size(); ++j) {
      const VehicleRecord& v = step.vehicles[j];
      const VehicleState& from = r.steps.front().vehicles[j].state;
      if (j == braking || j == other ||
          (from.x - b0.state.x) * c + (from.y - b0.state.y) * s <= 0.0)
        continue;
      if (boxes_overlap(mine, vehicle_box(v.spec, v.state))) return false;
    }
  }
  return true;
}

}  // namespace

std::string_view to_string(CollisionClass c) {
  switch (c) {
    case CollisionClass::kAvoidableByBraking:
      return "avoidable_by_braking";
    case CollisionClass::kMevMev:
      return "mev_mev";
    case CollisionClass::kOther:
      return "other";
  }
  return "other";
}

double braking_needed(const RunRecord& r, std::size_t braking, std::size_t other,
                      int collision_step) {
  // Scanned upwards, since harder braking is not always clearer (it can stop in the way
  // of a third vehicle that a gentler stop leaves room for), then refined in the step
  // where it first clears.
  constexpr double kScanMps2 = 0.1;
  if (clear(r, braking, other, collision_step, 0.0)) return 0.0;
  const int scans = static_cast<int>(std::round(kMaxBrakingSearchMps2 / kScanMps2));
  for (int k = 1; k <= scans; ++k) {
    double lo = (k - 1) * kScanMps2, hi = k * kScanMps2;
    if (!clear(r, braking, other, collision_step, hi)) continue;
    while (hi - lo > 1e-3) {  // to 1 mm/s^2: far finer than any threshold it is compared with
      const double mid = 0.5 * (lo + hi);
      (clear(r, braking, other, collision_step, mid) ? hi : lo) = mid;
    }
    return hi;
  }
  return std::numeric_limits<double>::infinity();
}

std::vector<ClassifiedCollision> classify_collisions(const RunRecord& r) {
  std::vector<ClassifiedCollision> out;
  if (r.steps.empty()) return out;
  const auto& vehicles = r.steps.front().vehicles;
  const double avoidable = kAvoidableDecelFraction * r.scenario.weights.max_braking_decel;
  for (const CollisionRecord& c : r.collisions) {
    const std::size_t a = index_of(r, c.a), b = index_of(r, c.b);
    if (a == vehicles.size() || b == vehicles.size()) continue;
    const bool a_mev = vehicles[a].spec.kind == VehicleKind::kMev,
               b_mev = vehicles[b].spec.kind == VehicleKind::kMev;
    if (!a_mev && !b_mev) continue;
    double needed = std::numeric_limits<double>::infinity();
    if (a_mev) needed = std::min(needed, braking_needed(r, a, b, c.step));
    if (b_mev) needed = std::min(needed, braking_needed(r, b, a, c.step));
    const CollisionClass kind = needed <= avoidable ? CollisionClass::kAvoidableByBraking
                                : a_mev && b_mev    ? CollisionClass::kMevMev
                                                    : CollisionClass::kOther;
    out.push_back({c, kind, needed});
  }
  return out;
}

}  // namespace dvp::record
