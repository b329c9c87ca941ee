// The dense style of random scenarios (generate.hpp's dense_ranges): more lanes and
// vehicles than IV.B.1's, HDVs in four roles, cut-ins as recorded tracks.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "dvp/record/generate.hpp"
#include "generate_draw.hpp"
#include "toml_write.hpp"

namespace dvp::record {
namespace {

namespace dr = dense_ranges;
namespace gr = generate_ranges;
using namespace generate_draw;

// An HDV's change into the lane of the MEV it was drawn against.
struct CutIn {
  double start_s = 0.0;
  double takes_s = 0.0;
  double to_y = 0.0;
  double crossing_s() const { return start_s + takes_s / 2; }  // when it is in its new lane
};

struct Vehicle {
  Drawn d;
  std::optional<CutIn> cut;
};

// Where v is at time t for the safe-start rule: its speed held, and in its new lane once a
// cut-in has crossed over.
Drawn at(const Vehicle& v, double t_s) {
  Drawn o = v.d;
  o.x = v.d.x + v.d.speed * t_s;
  if (v.cut && t_s >= v.cut->crossing_s()) o.y = v.cut->to_y;
  return o;
}

// An HDV behind an MEV in its lane: it does not react (II.F), so it runs into the MEV as
// soon as the MEV brakes for anything, which no planner of the MEV can prevent.
bool hdv_behind_mev(const Drawn& a, const Drawn& b) {
  if (a.mev == b.mev || std::abs(a.y - b.y) >= gr::kWidthM + gr::kSideClearanceM) return false;
  const Drawn& hdv = a.mev ? b : a;
  const Drawn& mev = a.mev ? a : b;
  return hdv.x < mev.x;
}

// Two vehicles as they are at time t_s may share the road for the rest of the run.
bool compatible(const Drawn& a, const Drawn& b, double t_s) {
  return !boxes_overlap(box_of(a), box_of(b)) && safe_start(a, b, dr::kDurationS - t_s) &&
         !hdv_behind_mev(a, b);
}

// A cut-in's lateral position and speed a fraction f of the way through its change of
// lane (the cosine profile).
struct Lateral {
  double y = 0.0, vy = 0.0;
};
Lateral lateral_at(const Vehicle& v, double f) {
  const CutIn& c = *v.cut;
  const double dy = c.to_y - v.d.y;
  return {v.d.y + dy * (1 - std::cos(std::numbers::pi * f)) / 2,
          dy * std::numbers::pi / (2 * c.takes_s) * std::sin(std::numbers::pi * f)};
}

// Its lateral position and heading at time t.
double lateral_m(const Vehicle& v, double t_s, double& heading) {
  heading = 0.0;
  if (!v.cut || t_s <= v.cut->start_s) return v.d.y;
  const CutIn& c = *v.cut;
  if (t_s >= c.start_s + c.takes_s) return c.to_y;
  const Lateral l = lateral_at(v, (t_s - c.start_s) / c.takes_s);
  heading = std::atan2(l.vy, v.d.speed);
  return l.y;
}

// Two HDVs hold their paths whatever happens (II.F), so they must never meet: checked
// every kPathStepS over the run, each box grown by the side clearance.
bool paths_meet(const Vehicle& a, const Vehicle& b) {
  constexpr double kPathStepS = 0.05;
  const double grow = gr::kSideClearanceM / 2;
  for (double t = 0.0; t <= dr::kDurationS; t += kPathStepS) {
    double ha, hb;
    const double ya = lateral_m(a, t, ha), yb = lateral_m(b, t, hb);
    const OrientedBox ba{
        {a.d.x + a.d.speed * t, ya}, ha, gr::kLengthM / 2 + grow, gr::kWidthM / 2 + grow};
    const OrientedBox bb{
        {b.d.x + b.d.speed * t, yb}, hb, gr::kLengthM / 2 + grow, gr::kWidthM / 2 + grow};
    if (boxes_overlap(ba, bb)) return true;
  }
  return false;
}

// generate.hpp's safe start, and no HDV behind an MEV, at t = 0 and at each cut-in's
// crossing; two HDVs' paths never meet.
bool free_of(const Vehicle& v, const std::vector<Vehicle>& others) {
  for (const auto& o : others) {
    if (!compatible(v.d, o.d, 0.0)) return false;
    if (!v.d.mev && !o.d.mev && (v.cut || o.cut) && paths_meet(v, o)) return false;
    for (const Vehicle* c : {&v, &o}) {
      if (!c->cut) continue;
      const double t = c->cut->crossing_s();
      if (!compatible(at(v, t), at(o, t), t)) return false;
    }
  }
  return true;
}

Vehicle draw_mev(Rng& rng, const Road& road) {
  Vehicle v;
  v.d.lane = rng.integer(0, road.lanes - 1);
  v.d.x = centi(rng.uniform(dr::kMevXM));
  v.d.speed = centi(rng.uniform(dr::kMevSpeedMps));
  place_laterally(v.d, road, rng);
  return v;
}

Vehicle draw_hdv(Rng& rng, const Road& road, const Drawn& mev) {
  Vehicle v;
  v.d.mev = false;
  v.d.lane = rng.integer(0, road.lanes - 1);
  const double role = rng.unit();
  if (role < dr::kObstacleChance) {
    v.d.x = centi(mev.x + rng.uniform(dr::kObstacleAheadM));
  } else if (role < dr::kObstacleChance + dr::kSlowChance) {
    v.d.x = centi(mev.x + rng.uniform(dr::kSlowAheadM));
    v.d.speed = centi(rng.uniform(dr::kSlowSpeedMps));
  } else if (role < dr::kObstacleChance + dr::kSlowChance + dr::kBesideChance) {
    v.d.x = centi(mev.x + rng.uniform(dr::kBesideM));
    v.d.speed = centi(rng.uniform(dr::kBesideSpeedMps));
  } else {
    const bool up = mev.lane == 0 || (mev.lane + 1 < road.lanes && rng.chance(0.5));
    v.d.lane = mev.lane + (up ? 1 : -1);
    v.d.x = centi(mev.x + rng.uniform(dr::kCutInAheadM));
    v.d.speed =
        centi(std::max(dr::kCutInMinSpeedMps, mev.speed - rng.uniform(0.0, dr::kCutInSlowerMps)));
    v.d.y = road.lane_centre_m(v.d.lane);
    v.cut = CutIn{centi(rng.uniform(dr::kCutInStartS)), centi(rng.uniform(dr::kCutInTakesS)),
                  road.lane_centre_m(mev.lane)};
    return v;
  }
  place_laterally(v.d, road, rng);
  return v;
}

struct DenseLayout {
  Road road;
  std::vector<Vehicle> vehicles;  // MEVs first
};

bool draw_dense(Rng& rng, DenseLayout& out) {
  out = {};
  out.road.lanes = rng.integer(dr::kMinLanes, dr::kMaxLanes);
  out.road.lane_width_m = centi(rng.uniform(gr::kLaneWidthM));
  const int mevs = rng.integer(dr::kMinMevs, dr::kMaxMevs);
  const int hdvs = rng.integer(dr::kMinHdvs, dr::kMaxVehicles - mevs);
  for (int i = 0; i < mevs + hdvs; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < gr::kPlacementTries && !placed; ++attempt) {
      const Vehicle v =
          i < mevs ? draw_mev(rng, out.road)
                   : draw_hdv(rng, out.road,
                              out.vehicles[static_cast<std::size_t>(rng.integer(0, mevs - 1))].d);
      if (free_of(v, out.vehicles)) {
        out.vehicles.push_back(v);
        placed = true;
      }
    }
    if (!placed) return false;
  }
  return true;
}

double milli(double v) { return std::round(v * 1000.0) / 1000.0 + 0.0; }

// A cut-in's track: straight on at its speed, then a cosine-shaped change of lane, then
// straight on again to the end of the run.
RecordedTrack cut_in_track(const Vehicle& v) {
  const CutIn& c = *v.cut;
  std::vector<TrackSample> s;
  s.push_back({0.0, v.d.x, v.d.y, 0.0, v.d.speed});
  for (int k = 0; k < dr::kCutInSamples; ++k) {
    const double f = static_cast<double>(k) / (dr::kCutInSamples - 1);
    const double t = milli(c.start_s + f * c.takes_s);
    const Lateral l = lateral_at(v, f);
    s.push_back({t, milli(v.d.x + v.d.speed * t), milli(l.y),
                 std::round(std::atan2(l.vy, v.d.speed) * 1e4) / 1e4 + 0.0,
                 milli(std::hypot(v.d.speed, l.vy))});
  }
  s.push_back({dr::kDurationS, milli(v.d.x + v.d.speed * dr::kDurationS), c.to_y, 0.0, v.d.speed});
  return {s};
}

std::string to_toml(const DenseLayout& layout, std::uint64_t seed, std::uint64_t index,
                    std::uint64_t file_seed) {
  int mevs = 0, cut_ins = 0;
  for (const auto& v : layout.vehicles) mevs += v.d.mev, cut_ins += v.cut.has_value();
  const int hdvs = static_cast<int>(layout.vehicles.size()) - mevs;
  std::string t;
  t += fmt::format("# A dense random scenario, written by {}.\n", kDenseGeneratorVersion);
  t += fmt::format("# --seed {}, candidate {}, candidate seed {} (the `seed` key below).\n", seed,
                   index, file_seed);
  t += "# Ranges: record/include/dvp/record/generate.hpp (dense_ranges). Weights: the defaults "
       "(scenarios/weights.toml).\n";
  t += fmt::format("name = \"{}\"\n", generated_name(seed, index, GeneratorStyle::kDense));
  t +=
      fmt::format("title = \"Dense random scenario: {} lanes, {} MEVs, {} HDVs ({} cutting in)\"\n",
                  layout.road.lanes, mevs, hdvs, cut_ins);
  t += fmt::format("duration_s = {}\n", toml_float(dr::kDurationS));
  t += fmt::format("seed = {}\n", file_seed);
  t += fmt::format("\n[road]\nlanes = {}\nlane_width_m = {}\n", layout.road.lanes,
                   toml_float(layout.road.lane_width_m));
  int m = 0, h = 0;
  for (const auto& v : layout.vehicles) {
    t += "\n[[vehicles]]\n";
    t += fmt::format("id = \"{}{}\"\n", v.d.mev ? 'M' : 'H', v.d.mev ? ++m : ++h);
    t += fmt::format("kind = \"{}\"\n", v.d.mev ? "mev" : "hdv");
    if (v.cut)
      t += size_toml() + detail::track_toml(cut_in_track(v));
    else
      t += drawn_toml(v.d, layout.road);
  }
  return t;
}

}  // namespace

std::string dense_toml(std::uint64_t seed, std::uint64_t index, std::uint64_t file_seed) {
  Rng rng(file_seed);
  DenseLayout layout;
  constexpr int kLayoutTries = 1000;
  for (int tries = 0; !draw_dense(rng, layout);) {
    if (++tries == kLayoutTries) throw std::logic_error("generate_scenario: no dense layout");
  }
  return to_toml(layout, seed, index, file_seed);
}

}  // namespace dvp::record
