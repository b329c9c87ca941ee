#pragma once
// Random scenarios (IV.B.1, "Scenario selection"): "a random scenario populated by up to
// 6 vehicles, with between 1 and 6 MEVs". The paper gives no other ranges; the ones
// below (all of them, in one place) are the project's, chosen to resemble its use-cases
// (Fig. 1-5: 2.5 m lanes, MEVs at 8-15 m/s, an obstruction about 20 m ahead).
//
// A candidate is a pure function of (seed, candidate index): the same numbers on any
// machine and compiler. The generator uses splitmix64 written out below and maps the
// 64-bit words to doubles itself ((u >> 11) * 2^-53); no std:: distribution is used,
// since their output is implementation-defined. Sampled lengths and speeds are rounded
// to 0.01 (m, m/s) so files stay readable and print exactly.
//
// Skipping trivial candidates needs a simulation, so it lives in pipeline/generate.hpp.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "dvp/record/limits.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::record {

// Written in each file's header; bump it when any range or the sampling order changes
// (the same seed then gives different files).
inline constexpr const char* kGeneratorVersion = "dvpsim.generate/2";

namespace generate_ranges {
// Road.
inline constexpr int kMinLanes = 2;
inline constexpr int kMaxLanes = 4;
inline constexpr limits::Range kLaneWidthM{2.5, 3.5};
// Vehicles (IV.B.1): 1..6 MEVs, then 0..(6 - MEVs) HDVs, at most 6 in all.
inline constexpr int kMaxVehicles = 6;
inline constexpr int kMinMevs = 1;
inline constexpr int kMaxMevs = 6;
inline constexpr double kLengthM = 4.0;
inline constexpr double kWidthM = 1.8;
// MEVs: x in a band around 0, at 8..15 m/s (Fig. 4 drives at 8, Fig. 1-3 and 5 at 15).
inline constexpr limits::Range kMevXM{-10.0, 10.0};
inline constexpr limits::Range kMevSpeedMps{8.0, 15.0};
// HDVs: each in a uniformly chosen lane, 18..40 m ahead (centre to centre) of a
// uniformly chosen MEV; half of them stationary obstacles (speed 0), half slower
// traffic at 2..8 m/s.
inline constexpr limits::Range kHdvAheadM{18.0, 40.0};
inline constexpr limits::Range kHdvSpeedMps{2.0, 8.0};
inline constexpr double kHdvStationaryChance = 0.5;
// Lateral: every vehicle is at its lane centre, or (with this chance) offset from it by
// up to kLateralOffsetM either way (a 1.8 m car in a 2.5 m lane stays on the road).
inline constexpr double kLateralOffsetChance = 0.5;
inline constexpr double kLateralOffsetM = 0.3;
// A safe start (generator version 2): two vehicles whose sides are less than
// kSideClearanceM apart share a lane, and the one behind must be able to come down to the
// speed of the one ahead, braking straight at kSafeStartDecelMps2, and still be kMinGapM
// short of it (the one ahead holding its speed). Starts such as a car 0.4 m behind a
// slower one, which no driver or planner could resolve, are not drawn: a collision rate
// measured on them says little about the planner
// (docs/results/safety.md#what-version-1-of-the-generator-showed). And since HDVs hold their speed
// (they do not react, II.F), an HDV is never drawn where it would run into another HDV
// within the run: the one behind would need to brake, and a crash ahead of an MEV
// (a car stopping dead) is beyond what the paper's HDV model lets any planner foresee.
inline constexpr double kSideClearanceM = 0.3;
inline constexpr double kSafeStartDecelMps2 = 6.0;
inline constexpr double kMinGapM = 1.0;
// Heading, acceleration and yaw rate are 0; weights and [prediction] are the defaults.
inline constexpr double kDurationS = 6.0;
// Draws per vehicle before the whole layout is drawn again (no overlap at t = 0).
inline constexpr int kPlacementTries = 100;
}  // namespace generate_ranges

// The dense style (`dvp generate --style dense`): busier traffic than IV.B.1's "up to 6
// vehicles", for the safety studies (docs/results/safety.md). More lanes, up to 10
// vehicles, MEVs closer together and faster, and HDVs in four roles: parked obstacles
// and slower traffic ahead of an MEV, traffic beside and behind it, and cut-ins, an HDV
// in the next lane ahead of an MEV that changes into the MEV's lane (a recorded track,
// recorded_track.hpp) once the run is under way. The safe-start rule above holds at t = 0
// and, for a cut-in, in its new lane at the moment it arrives there (the others
// extrapolated at their speeds); two HDVs still never meet, and no HDV starts (or cuts in)
// behind an MEV in the MEV's lane, since an HDV does not react (II.F) and would run into
// it whenever it brakes.
inline constexpr const char* kDenseGeneratorVersion = "dvpsim.generate-dense/1";

namespace dense_ranges {
inline constexpr int kMinLanes = 3;
inline constexpr int kMaxLanes = 5;
inline constexpr int kMaxVehicles = 10;
inline constexpr int kMinMevs = 2;
inline constexpr int kMaxMevs = 6;
inline constexpr int kMinHdvs = 2;
inline constexpr limits::Range kMevXM{-20.0, 20.0};
inline constexpr limits::Range kMevSpeedMps{10.0, 18.0};
// The roles' chances (in this order; they add up to 1) and their ranges, x measured
// centre to centre from the MEV the HDV is drawn against.
inline constexpr double kObstacleChance = 0.2;
inline constexpr limits::Range kObstacleAheadM{20.0, 45.0};
inline constexpr double kSlowChance = 0.35;
inline constexpr limits::Range kSlowAheadM{12.0, 40.0};
inline constexpr limits::Range kSlowSpeedMps{2.0, 10.0};
inline constexpr double kBesideChance = 0.2;
inline constexpr limits::Range kBesideM{-20.0, 25.0};
inline constexpr limits::Range kBesideSpeedMps{8.0, 16.0};
// Cut-ins: the rest. Slower than the MEV by up to kCutInSlowerMps (never under
// kCutInMinSpeedMps), starting the change after kCutInStartS, taking kCutInTakesS, with
// a cosine lateral profile sampled at kCutInSamples points.
inline constexpr limits::Range kCutInAheadM{6.0, 16.0};
inline constexpr double kCutInSlowerMps = 4.0;
inline constexpr double kCutInMinSpeedMps = 4.0;
inline constexpr limits::Range kCutInStartS{0.3, 2.0};
inline constexpr limits::Range kCutInTakesS{2.0, 3.0};
inline constexpr int kCutInSamples = 9;
inline constexpr double kDurationS = 8.0;
}  // namespace dense_ranges

enum class GeneratorStyle { kDefault, kDense };
// "default", "dense"; and back (none for another name).
std::string_view to_string(GeneratorStyle s);
std::optional<GeneratorStyle> generator_style_named(std::string_view name);

// The seed of candidate `index` under `seed`: a splitmix64 mix of both, below 2^63 so a
// scenario file's `seed` key (a TOML integer, >= 0) holds it. Independent of how many
// candidates are drawn.
std::uint64_t candidate_seed(std::uint64_t seed, std::uint64_t index);

// "gen_<seed>_<index, 5 digits or more>" ("dense_..." for the dense style).
std::string generated_name(std::uint64_t seed, std::uint64_t index,
                           GeneratorStyle style = GeneratorStyle::kDefault);

struct GeneratedScenario {
  std::uint64_t seed = 0;   // the run's --seed
  std::uint64_t index = 0;  // candidate index under it
  GeneratorStyle style = GeneratorStyle::kDefault;
  std::uint64_t candidate_seed = 0;  // candidate_seed(seed, index): the file's `seed`
  std::string toml_text;             // the scenario file, as written
  Scenario scenario;                 // toml_text parsed by parse_scenario_text
};

// Draws candidate `index` under `seed` (the ranges above), writes it as scenario TOML
// and parses it back with parse_scenario_text, which refuses overlaps at t = 0 with the
// rule every scenario file is checked with. Same (seed, index) -> same bytes.
GeneratedScenario generate_scenario(std::uint64_t seed, std::uint64_t index,
                                    GeneratorStyle style = GeneratorStyle::kDefault);
// The dense style's scenario text, drawn from candidate seed `file_seed`
// (generate_dense.cpp).
std::string dense_toml(std::uint64_t seed, std::uint64_t index, std::uint64_t file_seed);

// The candidate parsed under profile `p` rather than the safe profile its file names.
// Triviality is judged with the paper's planner, so which candidates a seed keeps does
// not depend on the profile the files get.
Scenario generated_under(const GeneratedScenario& g, Profile p);

}  // namespace dvp::record
