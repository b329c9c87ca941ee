// `dvp tune` (pipeline/tune.hpp): one of the tuners of tune/ driving the IV.B.2
// objective (tune_objective.hpp) a batch at a time, a resume cache, and DIR/weights.toml,
// progress.csv and index.html.
#include "dvp/pipeline/tune.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/digest.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/reports/tune_page.hpp"
#include "dvp/tune/cmaes.hpp"
#include "dvp/tune/genetic.hpp"
#include "dvp/tune/random_search.hpp"
#include "dvp/tune/twiddle.hpp"
#include "make_dir.hpp"
#include "run_inputs.hpp"
#include "side_json.hpp"
#include "tune_objective.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

namespace {

using tune_objective::Objective;
using tune_objective::RunScore;
using tune_objective::tuned_value;
using tune_objective::unit_of;

// Version 3: with a digest of the entries (version 2: without; version 1: runs keyed by
// the tuned weights' values only).
constexpr const char* kCacheSchema = "dvpsim.tune-cache/3";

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
  void save_cache();
  // Everything before the first run: the folder, the resume cache, the scenario sets.
  void prepare(bool primary);
  // Of the spec hash and every entry, so a result edited by hand is refused on resume.
  std::string entries_digest() {
    return digest_hex(spec_hash_ + "\n" + nlohmann::json(objective_.cache()).dump());
  }

  const TuneSpec& spec_;
  const TuneOptions& options_;
  const std::function<void(const TuneProgress&)>& progress_;
  TuneMethod method_;
  std::uint64_t seed_;
  std::size_t budget_;
  record::Parameters start_;
  Objective objective_;
  std::string spec_hash_;
};

void Tuner::save_cache() {
  if (is_secondary_rank()) return;
  nlohmann::json j;
  j["schema"] = kCacheSchema;
  j["spec_hash"] = spec_hash_;
  j["entries"] = objective_.cache();
  j["digest"] = entries_digest();
  write_file_atomically(options_.out_dir / "cache.json", j.dump(1) + "\n");
}

void Tuner::prepare(bool primary) {
  if (primary) make_dir(options_.out_dir);
  // The cache is valid for the same spec text, scenario files, start weights,
  // command-line loading and dvp version (generated scenarios follow from the spec).
  std::string inputs = spec_.text + "\n--\n" + load_options_text(options_.load);
  for (const auto* set : {&spec_.training, &spec_.validation}) {
    for (const auto& f : set->files)
      inputs +=
          "\n--\n" + f.string() + "\n" + read_whole_file(f, "scenario file", kMaxTomlFileBytes);
  }
  spec_hash_ = digest_hex(inputs);
  const fs::path cache_file = options_.out_dir / "cache.json";
  if (options_.resume) {
    std::error_code ec;
    // Anything there but a regular file (a folder, a FIFO) is refused by read_whole_file.
    if (fs::exists(fs::symlink_status(cache_file, ec))) {
      try {
        const auto j = read_side_json(cache_file, "tune cache");
        if (j.at("schema") != kCacheSchema) {
          throw InputError(cache_file.string(),
                           fmt::format("schema {}, not {}: written by another dvp version; use a "
                                       "fresh folder or drop --resume",
                                       j.at("schema").dump(), kCacheSchema));
        }
        if (j.at("spec_hash") != spec_hash_) {
          throw InputError(cache_file.string(),
                           "tuned with another spec, scenario file, --weights, --set, --max-work "
                           "or dvp version; use a fresh folder or drop --resume");
        }
        objective_.cache() = j.at("entries").get<std::map<std::string, std::string>>();
        for (const auto& [key, value] : objective_.cache()) {
          if (!tune_objective::parse_score(value))
            throw InputError(cache_file.string(),
                             fmt::format("entry {}: not a run's result: {}",
                                         nlohmann::json(key).dump(), nlohmann::json(value).dump()));
        }
        // A well-formed result edited by hand (a lower score, fewer collisions).
        if (j.at("digest") != entries_digest()) {
          throw InputError(cache_file.string(),
                           "its entries do not match their digest (edited?); use a fresh folder "
                           "or drop --resume");
        }
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {
        throw InputError(cache_file.string(), fmt::format("not a dvp tune cache: {}", e.what()));
      }
    }
  }
  // Both sets loaded (and generated) and checked with their overrides.
  (void)objective_.cases(false);
  (void)objective_.cases(true);
}

TuneOutcome Tuner::run() {
  const auto t0 = std::chrono::steady_clock::now();
  const bool primary = ranks().primary();
  // Bad input found before tuning starts (a spec override a scenario refuses, a cache of
  // other inputs) leaves no folder this run made.
  std::error_code exists_ec;
  const bool existed = fs::exists(options_.out_dir, exists_ec);
  try {
    prepare(primary);
  } catch (const InputError&) {
    std::error_code ec;
    if (primary && !existed) fs::remove_all(options_.out_dir, ec);
    throw;
  }
  const std::size_t n_train = objective_.cases(false).size();
  const std::size_t n_validation = objective_.cases(true).size();
  const bool stochastic = method_ == TuneMethod::kTwiddle && spec_.twiddle_stochastic;
  const std::size_t per_pass = std::min(spec_.twiddle_scenarios_per_pass, n_train);
  const std::size_t runs_per_eval = stochastic ? per_pass : n_train;
  tune::SearchOptions search;
  search.seed = seed_;
  search.budget = std::max<std::size_t>(1, budget_ / runs_per_eval);
  search.start = tune::Point(static_cast<Eigen::Index>(spec_.weights.size()));
  for (std::size_t i = 0; i < spec_.weights.size(); ++i) {
    search.start[static_cast<Eigen::Index>(i)] =
        unit_of(spec_.weights[i], tuned_value(start_, spec_.weights[i].name));
  }

  std::vector<reports::TuneProgressRow> rows;
  std::map<std::string, double> validation_of;  // weights key -> validation objective
  double train_start = NAN;
  std::size_t validated_at = 0;  // training runs when the validation column was last scored
  tune::BatchObjective objective = [&](const std::vector<tune::Point>& points, std::size_t sample) {
    std::vector<std::pair<record::Parameters, std::size_t>> items;
    std::vector<std::size_t> cases;
    if (sample == 0) {
      for (std::size_t c = 0; c < n_train; ++c) cases.push_back(c);
    } else {
      // IV.B.1: pass `sample - 1` is scored on the next scenarios of the training set.
      for (std::size_t k = 0; k < per_pass; ++k)
        cases.push_back(((sample - 1) * per_pass + k) % n_train);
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
  };
  search.observer = [&](const tune::BatchReport& b) {
    reports::TuneProgressRow r;
    r.batch = b.batch;
    r.evaluations = b.evaluations;
    r.runs = b.evaluations * runs_per_eval;
    r.sample = b.sample;
    r.batch_best = *std::min_element(b.values.begin(), b.values.end());
    double s = 0.0;
    for (double v : b.values) s += v;
    r.batch_mean = s / static_cast<double>(b.values.size());
    r.best = b.best_value;
    if (b.batch == 0 && b.sample == 0) train_start = b.values.front();
    const auto params = parameters_at(b.best);
    std::string key;
    for (const auto& w : spec_.weights) key += fmt::format("{},", tuned_value(params, w.name));
    const bool due = rows.empty() || r.runs >= validated_at + spec_.validation_every;
    if (!validation_of.count(key) && due) {
      validation_of[key] = mean_objective(objective_.on_set(params, true));
      validated_at = r.runs;
    }
    r.validation = validation_of.count(key) ? validation_of[key] : rows.back().validation;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rows.push_back(r);
    if (primary) {
      save_cache();
      write_file_atomically(options_.out_dir / "progress.csv", reports::tune_progress_csv(rows));
    }
    if (progress_)
      progress_({"train", std::min(r.runs, budget_), budget_, fmt::format("best {:.5g}", r.best)});
  };

  tune::SearchResult result;
  switch (method_) {
    case TuneMethod::kTwiddle: {
      tune::TwiddleOptions o;
      o.initial_step = spec_.twiddle_step;
      o.stochastic = spec_.twiddle_stochastic;
      result = tune::twiddle(objective, search, o);
      break;
    }
    case TuneMethod::kGenetic: {
      tune::GeneticOptions o;
      o.population = spec_.ga_population;
      o.niche_radius = spec_.ga_niche_radius;
      o.niches = spec_.ga_niches;
      o.mutation_sigma = spec_.ga_mutation_sigma;
      result = tune::genetic(objective, search, o);
      break;
    }
    case TuneMethod::kCmaes: {
      tune::CmaesOptions o;
      o.population = spec_.cmaes_population;
      o.sigma = spec_.cmaes_sigma;
      result = tune::cmaes(objective, search, o);
      break;
    }
    case TuneMethod::kRandom: {
      tune::RandomSearchOptions o;
      o.batch = spec_.random_batch;
      result = tune::random_search(objective, search, o);
      break;
    }
  }

  TuneOutcome out;
  out.method = method_;
  out.evaluations = result.evaluations;
  out.runs = result.evaluations * runs_per_eval;
  out.resumed = objective_.training_cache_hits();
  out.converged = result.converged;
  out.best = parameters_at(result.best);
  // Twiddle's stochastic value is on one sample: score the end point on the whole set.
  out.train_best =
      stochastic ? mean_objective(objective_.on_set(out.best, false)) : result.best_value;
  out.train_start =
      std::isnan(train_start) ? mean_objective(objective_.on_set(start_, false)) : train_start;
  const auto val_best = objective_.on_set(out.best, true);
  const auto val_start = objective_.on_set(start_, true);
  if (!rows.empty())
    rows.back().validation = mean_objective(val_best);  // the end point, always scored
  const auto best_row =
      tune_objective::score_row(spec_, fmt::format("tuned ({})", method_name(method_)), val_best);
  const auto start_row =
      tune_objective::score_row(spec_, "start (shipped or --weights)", val_start);
  out.validation_best = best_row.objective;
  out.validation_start = start_row.objective;
  out.validation_runs = best_row.runs;
  out.validation_collided_best = best_row.collided;
  out.validation_collided_start = start_row.collided;
  out.checks_passed_best = best_row.checks_passed;
  out.checks_passed_start = start_row.checks_passed;
  out.checks_total = best_row.checks_total;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!primary) return out;
  save_cache();
  const std::string method = method_name(method_);
  const std::string progress_text = reports::tune_progress_csv(rows);
  write_file_atomically(options_.out_dir / "progress.csv", progress_text);
  write_file_atomically(options_.out_dir / fmt::format("progress_{}.csv", method), progress_text);

  std::string header = fmt::format(
      "# Cost weights tuned by `dvp tune` (IV.B meta-optimisation; docs/tuning.md).\n"
      "# spec {} ({}), method {}, seed {}, budget {} training runs ({} weight sets scored on {} "
      "training and {} "
      "validation scenarios)\n"
      "# training objective (IV.B.2 score per run): start {:.6g}, tuned {:.6g}\n"
      "# validation objective: start {:.6g}, tuned {:.6g}; MEV collisions in {} / {} (start) and "
      "{} / {} (tuned) runs\n"
      "# paper checks on validation use-cases: start {} / {}, tuned {} / {}\n"
      "# tuned: {}\n\n",
      spec_.file.string(), spec_.name, method, seed_, budget_, out.evaluations, n_train,
      n_validation, out.train_start, out.train_best, out.validation_start, out.validation_best,
      out.validation_collided_start, out.validation_runs, out.validation_collided_best,
      out.validation_runs, out.checks_passed_start, out.checks_total, out.checks_passed_best,
      out.checks_total, [&] {
        std::string names;
        for (const auto& w : spec_.weights) names += (names.empty() ? "" : ", ") + w.name;
        return names;
      }());
  write_file_atomically(options_.out_dir / "weights.toml", header + parameters_toml(out.best));

  reports::TunePage page;
  page.title = fmt::format("dvp tune: {}", spec_.name);
  page.spec = spec_.file.string();
  page.summary = fmt::format(
      "Last run: {}, seed {}, budget {} training runs ({} weight sets, {} training and {} "
      "validation scenarios){}.",
      method, seed_, budget_, out.evaluations, n_train, n_validation,
      method_ == TuneMethod::kTwiddle
          ? (out.converged ? "; Twiddle converged" : "; Twiddle did not converge")
          : "");
  for (const char* m : {"twiddle", "ga", "cmaes", "random"}) {
    const fs::path f = options_.out_dir / fmt::format("progress_{}.csv", m);
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) continue;
    page.traces.push_back(
        {m, reports::parse_tune_progress_csv(read_whole_file(f, "progress"), f.string())});
  }
  page.scores = {best_row, start_row};
  for (const auto& w : spec_.weights) {
    page.weights.push_back({w.name, {tuned_value(out.best, w.name), tuned_value(start_, w.name)}});
  }
  write_file_atomically(options_.out_dir / "index.html", reports::tune_index_html(page));
  return out;
}

}  // namespace

TuneOutcome run_tune(const TuneSpec& spec, const TuneOptions& options,
                     const std::function<void(const TuneProgress&)>& progress) {
  Tuner t(spec, options, progress);
  return t.run();
}

}  // namespace dvp::pipeline
