#pragma once
// `dvp tune SPEC.toml -o DIR` as a library call: meta-optimisation of the cost weights
// (IV.B) by Twiddle, a genetic algorithm with dynamic niche sharing, CMA-ES or random
// search (tune/), every batch of candidate weight sets simulated on worker threads and,
// under mpirun, over the ranks (batch.hpp), so every rank runs the same optimiser in
// lockstep and rank 0 writes DIR/weights.toml, progress.csv and index.html.
//
// The objective (IV.B.2), per run: the collision cost summed over the MEVs (each MEV's
// first collision, eq. 2, priced with the spec's fixed scoring weights, not the
// candidate's, so a tuner cannot lower the score by cheapening collisions), plus
// `collision_penalty` for each MEV that collided, plus the halting cost of eq. (7);
// averaged over the scenarios. Optionally the acceptance criteria the set's scenarios
// declare ([[expect]], `dvp check`) add a penalty per failed criterion, or, as a
// constraint, `kInfeasible`.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/generate.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::pipeline {

enum class TuneMethod { kTwiddle, kGenetic, kCmaes, kRandom };
// "twiddle", "ga", "cmaes", "random"
std::string method_name(TuneMethod m);
// InputError naming `where` for anything else.
TuneMethod parse_method(const std::string& text, const std::string& where);

struct TunedWeight {
  std::string name;  // a weights.toml key
  double min = 0.0;
  double max = 0.0;
  bool log = true;  // log scale (min > 0) or linear
};

struct ScenarioSet {
  std::vector<std::filesystem::path> files;  // resolved, sorted
  std::optional<std::uint64_t> generate_count;
  std::uint64_t generate_seed = 0;
  record::GeneratorStyle generate_style = record::GeneratorStyle::kDefault;  // [generate] style
  std::vector<std::string> overrides;  // PATH=VALUE for every scenario of the set
};

enum class ChecksMode { kOff, kPenalty, kConstraint };

inline constexpr double kInfeasible = 1e6;  // added per run for a failed check under "constraint"

struct TuneSpec {
  std::filesystem::path file;
  std::string text;  // the spec's bytes (its hash keys the resume cache)
  std::string name;
  TuneMethod method = TuneMethod::kCmaes;
  std::uint64_t seed = 1;
  std::size_t budget = 100;  // training simulations (runs), the same for every method
  // progress.csv scores the current best on the validation set when it changed and at
  // least this many training runs were made since the last time (and at the end); rows
  // in between repeat the last value. 1: at every batch (Twiddle: every weight set).
  std::size_t validation_every = 1;
  std::vector<TunedWeight> weights;
  ScenarioSet training;
  ScenarioSet validation;
  // [objective]
  double collision_hdv = 0.0;  // scoring weights for eq. (2); default: the shipped ones
  double collision_mev = 0.0;
  double collision_penalty = 0.0;  // per MEV that collided
  double halting = 0.0;            // eq. (7); default: the shipped one
  ChecksMode checks = ChecksMode::kOff;
  double check_penalty = 100.0;  // per failed check and run
  // [twiddle]
  double twiddle_step = 0.1;
  bool twiddle_stochastic = true;
  std::size_t twiddle_scenarios_per_pass = 1;
  // [ga]
  std::size_t ga_population = 16;
  double ga_niche_radius = 0.15;
  std::size_t ga_niches = 4;
  double ga_mutation_sigma = 0.1;
  // [cmaes]
  std::size_t cmaes_population = 0;
  double cmaes_sigma = 0.2;
  // [random]
  std::size_t random_batch = 8;
};

// Reads and validates a spec (docs/tuning.md): InputError "SPEC:LINE:COL: problem" for
// bad TOML, unknown keys or methods, a weight that is not a weights.toml key or whose
// bounds leave its limits (limits.hpp), a log scale with min <= 0, no scenarios.
TuneSpec load_tune_spec(const std::filesystem::path& file);
TuneSpec parse_tune_spec(const std::string& toml_text, const std::filesystem::path& file);

struct TuneOptions {
  std::filesystem::path out_dir;
  int jobs = 0;
  bool resume = false;
  std::optional<TuneMethod> method;   // --method: overrides the spec's
  std::optional<std::size_t> budget;  // --budget
  std::optional<std::uint64_t> seed;  // --seed
  record::LoadOptions
      load;  // --weights (the start point and the "shipped" column), --max-work, --set
};

struct TuneProgress {
  std::string stage;  // "generate", "train"
  std::size_t done = 0;
  std::size_t total = 0;
  std::string item;
};

struct TuneOutcome {
  TuneMethod method = TuneMethod::kCmaes;
  std::size_t evaluations = 0;
  std::size_t runs = 0;     // training simulations
  std::size_t resumed = 0;  // training runs taken from DIR's cache
  double train_best = 0.0;
  double train_start = 0.0;  // the start weights' training objective (sample 0), if scored
  double validation_best = 0.0;
  double validation_start = 0.0;
  std::size_t validation_runs = 0;
  std::size_t validation_collided_best = 0, validation_collided_start = 0;
  std::size_t checks_passed_best = 0, checks_passed_start = 0, checks_total = 0;
  bool converged = false;
  double wall_s = 0.0;
  record::Parameters best;
};

TuneOutcome run_tune(const TuneSpec& spec, const TuneOptions& options,
                     const std::function<void(const TuneProgress&)>& progress = {});
// `dvp tune SPEC.toml`: load_tune_spec(spec_file), then run_tune.
TuneOutcome run_tune_file(const std::filesystem::path& spec_file, const TuneOptions& options,
                          const std::function<void(const TuneProgress&)>& progress = {});

}  // namespace dvp::pipeline
