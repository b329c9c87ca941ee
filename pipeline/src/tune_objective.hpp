#pragma once
// The objective of `dvp tune` (IV.B.2; pipeline/tune.hpp), the one implementation that
// both the tuners (`dvp tune`) and outside drivers (`dvp tune --evaluate`) score weight
// sets with: a spec's training or validation scenarios, simulated a batch at a time
// through run_batch (threads, MPI ranks), each run reduced to a RunScore, cached by
// scenario and weight values.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dvp/pipeline/tune.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/reports/tune_page.hpp"
#include "dvp/tune/search.hpp"

namespace dvp::pipeline::tune_objective {

struct Case {
  std::string name;
  std::string where;  // the file, for errors
  std::string text;
};

// What one run contributes to the objective (IV.B.2).
struct RunScore {
  double collision_cost = 0.0;  // eq. (2) at the spec's scoring weights, summed over MEVs
  double halting_cost = 0.0;    // eq. (7)
  int mevs_collided = 0;
  int checks_passed = 0;
  int checks_total = 0;
};

// A run's score as it travels between ranks and sits in cache.json, and back.
std::string encode(const RunScore& r);
RunScore decode(const std::string& s);
// The same, or nothing for text encode() cannot have written (a malformed or out-of-range
// cache entry).
std::optional<RunScore> parse_score(const std::string& s);

// The objective value of one run: collision cost + collision_penalty per MEV that
// collided + halting cost, plus the paper-check penalty or kInfeasible.
double objective_of(const TuneSpec& spec, const RunScore& r);
// The mean over runs (0 for none).
double mean_objective(const TuneSpec& spec, const std::vector<RunScore>& runs);
// The validation-table row of a weight set scored on a set's runs.
reports::TuneScore score_row(const TuneSpec& spec, const std::string& label,
                             const std::vector<RunScore>& runs);

// A tuned weight's value at unit coordinate u (clamped into [0, 1]), and back.
double value_at(const TunedWeight& w, double u);
double unit_of(const TunedWeight& w, double v);
// The tunable parameter called `name` (parameter_registry.hpp: a weight, or a [planner]
// setting such as stickiness; std::logic_error for any other).
double& tuned_ref(record::Parameters& p, const std::string& name);
double tuned_value(const record::Parameters& p, const std::string& name);
// `start` with the spec's tuned weights at the unit point u.
record::Parameters parameters_at(const TuneSpec& spec, const record::Parameters& start,
                                 const tune::Point& u);

struct ObjectiveOptions {
  std::filesystem::path out_dir;  // generated scenarios go to out_dir/scenarios/<set>/
  int jobs = 0;
  record::LoadOptions load;                           // --weights (base), --max-work, --set
  std::function<void(const TuneProgress&)> progress;  // generation progress, optional
};

// The spec's scenario sets, loaded (and generated, IV.B.1 trivial ones skipped) on first
// use and checked with their overrides, and every (weight set, scenario) run scored once.
class Objective {
 public:
  Objective(const TuneSpec& spec, ObjectiveOptions options);

  const std::vector<Case>& cases(bool validation);
  // Scores every (parameters, case index) pair of the training or validation set, from
  // the cache or by simulating (all at once, in parallel).
  std::vector<RunScore> score(const std::vector<std::pair<record::Parameters, std::size_t>>& items,
                              bool validation);
  // Every case of a set with one weight set.
  std::vector<RunScore> on_set(const record::Parameters& p, bool validation);

  // "t|case|weights" or "v|case|weights" -> encoded RunScore (cache.json's entries).
  std::map<std::string, std::string>& cache() { return cache_; }
  std::size_t training_cache_hits() const { return training_cache_hits_; }

 private:
  std::vector<Case> load_set(const ScenarioSet& set, const std::string& label);
  std::string key_of(const record::Parameters& p) const;

  const TuneSpec& spec_;
  ObjectiveOptions options_;
  std::optional<std::vector<Case>> training_, validation_;
  std::map<std::string, std::string> cache_;
  std::size_t training_cache_hits_ = 0;
  std::size_t batches_run_ = 0;
};

}  // namespace dvp::pipeline::tune_objective
