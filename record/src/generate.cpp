// IV.B.1 random scenarios (generate.hpp holds every range): sampled with splitmix64,
// written as scenario TOML, parsed back by the loader.
#include "dvp/record/generate.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "dvp/record/geometry.hpp"
#include "generate_draw.hpp"

namespace dvp::record {
namespace {

namespace gr = generate_ranges;
using namespace generate_draw;

// One full draw; false if some vehicle found no free place in kPlacementTries draws.
bool draw_layout(Rng& rng, Layout& out) {
  out = {};
  out.lanes = rng.integer(gr::kMinLanes, gr::kMaxLanes);
  out.lane_width_m = centi(rng.uniform(gr::kLaneWidthM));
  const Road road{out.lanes, out.lane_width_m};
  const int mevs = rng.integer(gr::kMinMevs, gr::kMaxMevs);
  const int hdvs = rng.integer(0, gr::kMaxVehicles - mevs);
  const auto free = [&out](const Drawn& d) {
    for (const auto& other : out.vehicles) {
      if (boxes_overlap(box_of(d), box_of(other)) || !safe_start(d, other, gr::kDurationS))
        return false;
    }
    return true;
  };
  for (int i = 0; i < mevs + hdvs; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < gr::kPlacementTries && !placed; ++attempt) {
      Drawn d;
      d.mev = i < mevs;
      if (d.mev) {
        d.lane = rng.integer(0, out.lanes - 1);
        d.x = centi(rng.uniform(gr::kMevXM));
        d.speed = centi(rng.uniform(gr::kMevSpeedMps));
      } else {
        const Drawn& ahead_of = out.vehicles[static_cast<std::size_t>(rng.integer(0, mevs - 1))];
        d.lane = rng.integer(0, out.lanes - 1);
        d.x = centi(ahead_of.x + centi(rng.uniform(gr::kHdvAheadM)));
        d.speed = rng.chance(gr::kHdvStationaryChance) ? 0.0 : centi(rng.uniform(gr::kHdvSpeedMps));
      }
      place_laterally(d, road, rng);
      if (free(d)) {
        out.vehicles.push_back(d);
        placed = true;
      }
    }
    if (!placed) return false;
  }
  return true;
}

std::string to_toml(const Layout& layout, std::uint64_t seed, std::uint64_t index,
                    std::uint64_t file_seed) {
  int mevs = 0;
  for (const auto& v : layout.vehicles) mevs += v.mev ? 1 : 0;
  const int hdvs = static_cast<int>(layout.vehicles.size()) - mevs;
  std::string t;
  t += fmt::format("# A random scenario (paper IV.B.1), written by {}.\n", kGeneratorVersion);
  t += fmt::format("# --seed {}, candidate {}, candidate seed {} (the `seed` key below).\n", seed,
                   index, file_seed);
  t += "# Ranges: record/include/dvp/record/generate.hpp. Weights: the defaults "
       "(scenarios/weights.toml).\n";
  t += fmt::format("name = \"{}\"\n", generated_name(seed, index));
  t += fmt::format("title = \"Random scenario: {} lanes, {} MEV{}, {} HDV{}\"\n", layout.lanes,
                   mevs, mevs == 1 ? "" : "s", hdvs, hdvs == 1 ? "" : "s");
  t += fmt::format("duration_s = {}\n", toml_float(gr::kDurationS));
  t += fmt::format("seed = {}\n", file_seed);
  t += fmt::format("\n[road]\nlanes = {}\nlane_width_m = {}\n", layout.lanes,
                   toml_float(layout.lane_width_m));
  int m = 0, h = 0;
  for (const auto& v : layout.vehicles) {
    t += "\n[[vehicles]]\n";
    t += fmt::format("id = \"{}{}\"\n", v.mev ? 'M' : 'H', v.mev ? ++m : ++h);
    t += fmt::format("kind = \"{}\"\n", v.mev ? "mev" : "hdv");
    t += drawn_toml(v, Road{layout.lanes, layout.lane_width_m});
  }
  return t;
}

}  // namespace

std::uint64_t candidate_seed(std::uint64_t seed, std::uint64_t index) {
  return mix64(mix64(seed + kGolden) ^ (index * kGolden + 0x632be59bd9b4e019ULL)) >> 1;
}

std::string_view to_string(GeneratorStyle s) {
  return s == GeneratorStyle::kDense ? "dense" : "default";
}

std::optional<GeneratorStyle> generator_style_named(std::string_view name) {
  if (name == "default") return GeneratorStyle::kDefault;
  if (name == "dense") return GeneratorStyle::kDense;
  return std::nullopt;
}

std::string generated_name(std::uint64_t seed, std::uint64_t index, GeneratorStyle style) {
  return fmt::format("{}_{}_{:05}", style == GeneratorStyle::kDense ? "dense" : "gen", seed, index);
}

GeneratedScenario generate_scenario(std::uint64_t seed, std::uint64_t index, GeneratorStyle style) {
  GeneratedScenario g;
  g.seed = seed;
  g.index = index;
  g.style = style;
  g.candidate_seed = candidate_seed(seed, index);
  // A free place is found at the first draw almost always; a crowded draw starts over.
  constexpr int kLayoutTries = 1000;
  if (style == GeneratorStyle::kDense) {
    g.toml_text = dense_toml(seed, index, g.candidate_seed);
  } else {
    Rng rng(g.candidate_seed);
    Layout layout;
    int tries = 0;
    while (!draw_layout(rng, layout)) {
      if (++tries == kLayoutTries)
        throw std::logic_error("generate_scenario: no layout without overlaps");
    }
    g.toml_text = to_toml(layout, seed, index, g.candidate_seed);
  }
  g.scenario = parse_scenario_text(g.toml_text, generated_name(seed, index, style) + ".toml");
  return g;
}

Scenario generated_under(const GeneratedScenario& g, Profile p) {
  LoadOptions options;
  options.overrides = {"profile=" + std::string(to_string(p))};
  return parse_scenario_text(g.toml_text, generated_name(g.seed, g.index, g.style) + ".toml",
                             options);
}

}  // namespace dvp::record
