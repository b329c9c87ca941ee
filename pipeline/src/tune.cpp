// `dvp tune` (pipeline/tune.hpp): one of the tuners of tune/ driving the IV.B.2
// objective (tune_objective.hpp) a batch at a time, with the resume cache
// (tune_cache.hpp) and DIR/weights.toml, progress.csv and index.html (tune_outputs.hpp).
#include "dvp/pipeline/tune.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/reports/tune_page.hpp"
#include "dvp/tune/cmaes.hpp"
#include "dvp/tune/genetic.hpp"
#include "dvp/tune/random_search.hpp"
#include "dvp/tune/twiddle.hpp"
#include "make_dir.hpp"
#include "tune_cache.hpp"
#include "tune_objective.hpp"
#include "tune_outputs.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

namespace {

using tune_objective::Objective;
using tune_objective::RunScore;
using tune_objective::tuned_value;
using tune_objective::unit_of;

// The spec's tuner `method` with its settings.
tune::SearchResult run_method(TuneMethod method, const TuneSpec& spec,
                              const tune::BatchObjective& objective,
                              const tune::SearchOptions& search) {
  switch (method) {
    case TuneMethod::kTwiddle:
      return tune::twiddle(
          objective, search,
          {.initial_step = spec.twiddle_step, .stochastic = spec.twiddle_stochastic});
    case TuneMethod::kGenetic:
      return tune::genetic(objective, search,
                           {.population = spec.ga_population,
                            .mutation_sigma = spec.ga_mutation_sigma,
                            .niche_radius = spec.ga_niche_radius,
                            .niches = spec.ga_niches});
    case TuneMethod::kCmaes:
      return tune::cmaes(objective, search,
                         {.population = spec.cmaes_population, .sigma = spec.cmaes_sigma});
    case TuneMethod::kRandom:
      return tune::random_search(objective, search, {.batch = spec.random_batch});
  }
  return {};
}

class Tuner {
 public:
  Tuner(const TuneSpec& spec, const TuneOptions& options,
        const std::function<void(const TuneProgress&)>& progress)
      : spec_(spec),
        options_(options),
        progress_(progress),
        method_(options.method.value_or(spec.method)),
        seed_(options.seed.value_or(spec.seed)),
        budget_(options.budget.value_or(spec.budget)),
        start_(options.load.base),
        objective_(spec, {options.out_dir, options.jobs, options.load, progress}) {}

  TuneOutcome run();

 private:
  record::Parameters parameters_at(const tune::Point& u) const {
    return tune_objective::parameters_at(spec_, start_, u);
  }
  double mean_objective(const std::vector<RunScore>& runs) const {
    return tune_objective::mean_objective(spec_, runs);
  }
  void save_cache() {
    if (is_secondary_rank()) return;
    tune_cache::write_cache(options_.out_dir / "cache.json", spec_hash_, objective_.cache());
  }
  // Everything before the first run: the folder, the resume cache, the scenario sets.
  void prepare();
  // prepare(); bad input found there (a spec override a scenario refuses, a cache of
  // other inputs) leaves no folder this run made.
  void prepare_or_clean();
  tune::SearchOptions search_options() const;
  // The training objective of each point: sample 0 on the whole training set, sample
  // k > 0 on the scenarios of pass k - 1.
  std::vector<double> score_batch(const std::vector<tune::Point>& points, std::size_t sample);
  // A progress row for each batch, with the validation column, kept in progress.csv.
  void observe(const tune::BatchReport& b);
  TuneOutcome outcome(const tune::SearchResult& result, tune_outputs::ValidationRows& scores);

  const TuneSpec& spec_;
  const TuneOptions& options_;
  const std::function<void(const TuneProgress&)>& progress_;
  TuneMethod method_;
  std::uint64_t seed_;
  std::size_t budget_;
  record::Parameters start_;
  Objective objective_;
  std::string spec_hash_;
  std::chrono::steady_clock::time_point t0_;
  bool primary_ = false;
  std::size_t n_train_ = 0;
  std::size_t n_validation_ = 0;
  bool stochastic_ = false;
  std::size_t per_pass_ = 0;
  std::size_t runs_per_eval_ = 0;
  std::vector<reports::TuneProgressRow> rows_;
  std::map<std::string, double> validation_of_;  // weights key -> validation objective
  double train_start_ = NAN;
  std::size_t validated_at_ = 0;  // training runs when the validation column was last scored
};

void Tuner::prepare() {
  if (primary_) make_dir(options_.out_dir);
  spec_hash_ = tune_cache::spec_hash(spec_, options_);
  const fs::path cache_file = options_.out_dir / "cache.json";
  if (options_.resume) {
    std::error_code ec;
    // Anything there but a regular file (a folder, a FIFO) is refused by read_whole_file.
    if (fs::exists(fs::symlink_status(cache_file, ec)))
      objective_.cache() = tune_cache::read_cache(cache_file, spec_hash_);
  }
  // Both sets loaded (and generated) and checked with their overrides.
  (void)objective_.cases(false);
  (void)objective_.cases(true);
}

void Tuner::prepare_or_clean() {
  std::error_code exists_ec;
  const bool existed = fs::exists(options_.out_dir, exists_ec);
  try {
    prepare();
  } catch (const InputError&) {
    std::error_code ec;
    if (primary_ && !existed) fs::remove_all(options_.out_dir, ec);
    throw;
  }
}

tune::SearchOptions Tuner::search_options() const {
  tune::SearchOptions search;
  search.seed = seed_;
  search.budget = std::max<std::size_t>(1, budget_ / runs_per_eval_);
  search.start = tune::Point(static_cast<Eigen::Index>(spec_.weights.size()));
  for (std::size_t i = 0; i < spec_.weights.size(); ++i) {
    search.start[static_cast<Eigen::Index>(i)] =
        unit_of(spec_.weights[i], tuned_value(start_, spec_.weights[i].name));
  }
  return search;
}

std::vector<double> Tuner::score_batch(const std::vector<tune::Point>& points, std::size_t sample) {
  std::vector<std::pair<record::Parameters, std::size_t>> items;
  std::vector<std::size_t> cases;
  if (sample == 0) {
    for (std::size_t c = 0; c < n_train_; ++c) cases.push_back(c);
  } else {
    // IV.B.1: pass `sample - 1` is scored on the next scenarios of the training set.
    for (std::size_t k = 0; k < per_pass_; ++k)
      cases.push_back(((sample - 1) * per_pass_ + k) % n_train_);
  }
  for (const auto& p : points) {
    const auto params = parameters_at(p);
    for (auto c : cases) items.emplace_back(params, c);
  }
  const auto scores = objective_.score(items, false);
  std::vector<double> values;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<RunScore> mine(
        scores.begin() + static_cast<std::ptrdiff_t>(i * cases.size()),
        scores.begin() + static_cast<std::ptrdiff_t>((i + 1) * cases.size()));
    values.push_back(mean_objective(mine));
  }
  return values;
}

void Tuner::observe(const tune::BatchReport& b) {
  reports::TuneProgressRow r;
  r.batch = b.batch;
  r.evaluations = b.evaluations;
  r.runs = b.evaluations * runs_per_eval_;
  r.sample = b.sample;
  r.batch_best = *std::min_element(b.values.begin(), b.values.end());
  double s = 0.0;
  for (double v : b.values) s += v;
  r.batch_mean = s / static_cast<double>(b.values.size());
  r.best = b.best_value;
  if (b.batch == 0 && b.sample == 0) train_start_ = b.values.front();
  const auto params = parameters_at(b.best);
  std::string key;
  for (const auto& w : spec_.weights) key += fmt::format("{},", tuned_value(params, w.name));
  const bool due = rows_.empty() || r.runs >= validated_at_ + spec_.validation_every;
  if (!validation_of_.count(key) && due) {
    validation_of_[key] = mean_objective(objective_.on_set(params, true));
    validated_at_ = r.runs;
  }
  r.validation = validation_of_.count(key) ? validation_of_[key] : rows_.back().validation;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  rows_.push_back(r);
  if (primary_) {
    save_cache();
    write_file_atomically(options_.out_dir / "progress.csv", reports::tune_progress_csv(rows_));
  }
  if (progress_)
    progress_({"train", std::min(r.runs, budget_), budget_, fmt::format("best {:.5g}", r.best)});
}

TuneOutcome Tuner::outcome(const tune::SearchResult& result, tune_outputs::ValidationRows& scores) {
  TuneOutcome out;
  out.method = method_;
  out.evaluations = result.evaluations;
  out.runs = result.evaluations * runs_per_eval_;
  out.resumed = objective_.training_cache_hits();
  out.converged = result.converged;
  out.best = parameters_at(result.best);
  // Twiddle's stochastic value is on one sample: score the end point on the whole set.
  out.train_best =
      stochastic_ ? mean_objective(objective_.on_set(out.best, false)) : result.best_value;
  out.train_start =
      std::isnan(train_start_) ? mean_objective(objective_.on_set(start_, false)) : train_start_;
  const auto val_best = objective_.on_set(out.best, true);
  const auto val_start = objective_.on_set(start_, true);
  if (!rows_.empty())
    rows_.back().validation = mean_objective(val_best);  // the end point, always scored
  scores.best =
      tune_objective::score_row(spec_, fmt::format("tuned ({})", method_name(method_)), val_best);
  scores.start = tune_objective::score_row(spec_, "start (shipped or --weights)", val_start);
  out.validation_best = scores.best.objective;
  out.validation_start = scores.start.objective;
  out.validation_runs = scores.best.runs;
  out.validation_collided_best = scores.best.collided;
  out.validation_collided_start = scores.start.collided;
  out.checks_passed_best = scores.best.checks_passed;
  out.checks_passed_start = scores.start.checks_passed;
  out.checks_total = scores.best.checks_total;
  return out;
}

TuneOutcome Tuner::run() {
  t0_ = std::chrono::steady_clock::now();
  primary_ = ranks().primary();
  prepare_or_clean();
  n_train_ = objective_.cases(false).size();
  n_validation_ = objective_.cases(true).size();
  stochastic_ = method_ == TuneMethod::kTwiddle && spec_.twiddle_stochastic;
  per_pass_ = std::min(spec_.twiddle_scenarios_per_pass, n_train_);
  runs_per_eval_ = stochastic_ ? per_pass_ : n_train_;
  tune::SearchOptions search = search_options();
  search.observer = [this](const tune::BatchReport& b) { observe(b); };
  const tune::BatchObjective objective = [this](const std::vector<tune::Point>& points,
                                                std::size_t sample) {
    return score_batch(points, sample);
  };
  const tune::SearchResult result = run_method(method_, spec_, objective, search);
  tune_outputs::ValidationRows scores;
  TuneOutcome out = outcome(result, scores);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  if (!primary_) return out;
  save_cache();
  tune_outputs::write_tune_outputs(options_.out_dir, spec_,
                                   {seed_, budget_, n_train_, n_validation_, start_}, out, rows_,
                                   scores);
  return out;
}

}  // namespace

TuneOutcome run_tune(const TuneSpec& spec, const TuneOptions& options,
                     const std::function<void(const TuneProgress&)>& progress) {
  Tuner t(spec, options, progress);
  return t.run();
}

TuneOutcome run_tune_file(const fs::path& spec_file, const TuneOptions& options,
                          const std::function<void(const TuneProgress&)>& progress) {
  return run_tune(load_tune_spec(spec_file), options, progress);
}

}  // namespace dvp::pipeline
