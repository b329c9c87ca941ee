#pragma once
// A use-case as loaded from scenarios/*.toml: road, prediction settings, weights and
// vehicles at t = 0. A value type; the run record embeds it fully resolved.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/criterion.hpp"
#include "dvp/record/limits.hpp"
#include "dvp/record/planner_settings.hpp"
#include "dvp/record/profile.hpp"
#include "dvp/record/recorded_track.hpp"
#include "dvp/record/vehicle.hpp"
#include "dvp/record/weights.hpp"

namespace dvp::record {

struct Road {
  int lanes = 3;
  double lane_width_m = 2.5;
  double y_min_m() const { return 0.0; }
  double y_max_m() const { return lanes * lane_width_m; }
  // Lane 0 is the lowest y.
  double lane_centre_m(int lane) const { return (lane + 0.5) * lane_width_m; }
  // The lane holding lateral position y; positions off the road clamp to the outermost
  // lane (lane keeping III.G measures them to its centre, lane changes count them in it).
  int lane_at(double y_m) const {
    return static_cast<int>(
        std::clamp(std::floor((y_m - y_min_m()) / lane_width_m), 0.0, lanes - 1.0));
  }
  friend bool operator==(const Road&, const Road&) = default;
};

// II.B/II.D: `points` predicted positions `dt_s` apart (the first at t + dt_s), control
// changes held for `decimation` points.
struct Prediction {
  int points = 23;
  double dt_s = 0.07;
  int decimation = 8;
  double block_s() const { return decimation * dt_s; }
  // II.D decimation, anchored to the clock: control changes are held over fixed periods
  // of block_s() (0.56 s by default) counted from t = 0, so a plan made now and the
  // plans made at the next steps share the same blocks. This is how many blocks a
  // horizon starting `phase_s` into the current period touches.
  int blocks_touched(double phase_s) const { return block_of(phase_s, points - 1) + 1; }
  // The block (0 = the current period) that holds the control over interval i, which
  // starts i * dt_s after a plan made `phase_s` into the current period.
  // Never below 0: a phase rounded a hair below zero is still the current period (and a
  // negative index would read before the controls).
  int block_of(double phase_s, int i) const {
    return std::max(0, static_cast<int>(std::floor((phase_s + i * dt_s) / block_s() + 1e-9)));
  }
  // Period index of time t (for shifting plans when a boundary passes).
  long period_of(double t_s) const { return static_cast<long>(std::floor(t_s / block_s() + 1e-9)); }
  friend bool operator==(const Prediction&, const Prediction&) = default;
};

// Optional fixed view for figures and videos, in road metres. Renderers fit the whole
// run when absent.
struct View {
  double x_min_m = 0.0;
  double x_max_m = 0.0;
  double y_min_m = 0.0;
  double y_max_m = 0.0;
  friend bool operator==(const View&, const View&) = default;
};

// The V2V link and its faults (I.B, II.E). The paper's link delivers every broadcast
// exactly one step later. Here a broadcast made at step k reaches a receiver at step
// k + latency_steps, unless it is lost (probability `loss`, drawn per sender, receiver and
// step from the scenario's seed). A receiver uses the newest message it has, aged and
// resampled to its own prediction times; once that is older than `timeout_steps` (or
// before any arrives) it perceives the sender as it does an HDV (II.F: the forecast from
// its state sensed one step earlier).
struct V2v {
  int latency_steps = 1;
  double loss = 0.0;
  int timeout_steps = 10;
  friend bool operator==(const V2v&, const V2v&) = default;
};

// A vehicle at t = 0. With a recorded track, its initial state is the track's first
// sample; an HDV then follows the track (recorded_track.hpp) instead of II.F's constant
// velocity, and an MEV plans from that start, its track kept only as the recording.
struct VehicleSetup {
  VehicleSpec spec;
  VehicleState initial;
  std::optional<RecordedTrack> track{};  // initialised, so {spec, initial} still builds one
  bool follows_track() const { return track.has_value() && spec.kind == VehicleKind::kHdv; }
  friend bool operator==(const VehicleSetup&, const VehicleSetup&) = default;
};

// The defaults: scenarios/weights.toml (its flat keys and its [planner] table) as it was
// at build time. The one source of every default a run's result depends on.
Weights default_weights();
PlannerSettings default_planner();

// The work budget a scenario was loaded with (`--max-work`, limits.hpp): simulate() stops
// a run whose planner passes it. Not part of what the scenario is: any two compare equal,
// and run records do not hold it (one read back has the default).
struct WorkBudget {
  double units = limits::kDefaultMaxWork;
  friend bool operator==(const WorkBudget&, const WorkBudget&) { return true; }
};

struct Scenario {
  std::string name;
  std::string title;
  std::string figure;  // the paper's figure it reproduces ("Fig. 1"), or empty
  double duration_s = 6.0;
  double dt_s = 0.04;
  std::uint64_t seed = 0;
  Road road;
  Prediction prediction;
  // The behaviour profile (profile.hpp) the weights and planner settings below were
  // resolved with: a scenario file that names none gets kDefaultProfile; one built in
  // code is the paper's planner unless it says otherwise.
  Profile profile = Profile::kPaper;
  Weights weights = default_weights();
  PlannerSettings planner = default_planner();
  V2v v2v;
  std::optional<View> view;
  std::vector<VehicleSetup> vehicles;
  std::vector<std::string> overrides;  // the `--set PATH=VALUE`s applied, in order
  // The acceptance criteria its [[expect]] tables declare, in file order (criteria.hpp
  // measures them on a run).
  std::vector<Criterion> expect;
  WorkBudget max_work;
  int steps() const;  // number of planning updates: round(duration_s / dt_s)
  friend bool operator==(const Scenario&, const Scenario&) = default;
};

// The problem with criterion `c` in scenario `sc` (an unknown kind or key, a field of
// the wrong type, a vehicle or lane the scenario does not have, a missing field or
// bound), or the empty string when it can be measured on the scenario's runs.
std::string criterion_problem(const Criterion& c, const Scenario& sc);

// What a weight file holds (scenarios/weights.toml, `--weights FILE`): the cost weights
// and the optimiser's settings.
struct Parameters {
  Weights weights = default_weights();
  PlannerSettings planner = default_planner();
  friend bool operator==(const Parameters&, const Parameters&) = default;
};

// Parses weights.toml-style text (the Weights keys, and an optional [planner] table)
// over `base`. Throws InputError naming `where` on any problem, including a file that
// sets nothing.
Parameters parse_parameters(const std::string& toml_text, const std::string& where,
                            const Parameters& base);

// Loads and validates a scenario file over `base_weights`. Throws InputError
// ("FILE:LINE:COL: problem") for syntax errors, unknown keys, wrong types, NaN/inf,
// non-positive sizes, zero lanes, vehicles off the road or overlapping at t=0,
// duplicate ids and missing files.
// How a scenario file is read.
struct LoadOptions {
  Parameters base;                            // weights and [planner] under the file's own tables
  double max_work = limits::kDefaultMaxWork;  // the work budget (`--max-work`)
  // `--set PATH=VALUE`, applied to the file's TOML before it is validated, so an override
  // is checked exactly as the file is: `weights.overlap_planned=500`, `planner.tolerance=0.1`,
  // `vehicles.M1.speed=12`, `vehicles.*.mode=non_cooperative`, `road.lanes=4`,
  // `duration_s=6`. VALUE is a TOML value (a bare word is taken as a string). An error in
  // one names it ("--set PATH=VALUE: ..."). Recorded in Scenario::overrides.
  std::vector<std::string> overrides;
};

// Every number is checked against limits.hpp, and the run against the work budget.
Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options = {});
// The same from a scenario file's text; `where` names it in errors.
Scenario parse_scenario_text(const std::string& toml_text, const std::string& where,
                             const LoadOptions& options = {});

}  // namespace dvp::record
