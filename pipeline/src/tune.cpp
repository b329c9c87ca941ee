// `dvp tune` (pipeline/tune.hpp): the objective of IV.B.2 over a training set, one of
// the tuners of tune/ driving it a batch at a time through run_batch (threads, MPI
// ranks), a resume cache, and DIR/weights.toml, progress.csv and index.html.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/batch.hpp"
#include "dvp/pipeline/generate.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/pipeline/tune.hpp"
#include "dvp/reports/tune_page.hpp"
#include "dvp/sim/behaviour.hpp"
#include "dvp/sim/simulator.hpp"
#include "dvp/tune/cmaes.hpp"
#include "dvp/tune/genetic.hpp"
#include "dvp/tune/random_search.hpp"
#include "dvp/tune/twiddle.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

namespace {

constexpr const char* kCacheSchema = "dvpsim.tune-cache/1";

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

std::string encode(const RunScore& r) {
  return fmt::format("{} {} {} {} {}", r.collision_cost, r.halting_cost, r.mevs_collided, r.checks_passed, r.checks_total);
}
RunScore decode(const std::string& s) {
  RunScore r;
  std::istringstream in(s);
  in >> r.collision_cost >> r.halting_cost >> r.mevs_collided >> r.checks_passed >> r.checks_total;
  if (!in) throw std::runtime_error("tune: a run's result did not decode: " + s);
  return r;
}

double objective_of(const TuneSpec& spec, const RunScore& r) {
  double v = r.collision_cost + spec.collision_penalty * r.mevs_collided + r.halting_cost;
  const int failed = r.checks_total - r.checks_passed;
  if (spec.checks == ChecksMode::kPenalty) v += spec.check_penalty * failed;
  if (spec.checks == ChecksMode::kConstraint && failed > 0) v += kInfeasible;
  return v;
}

// IV.B.2 on one record, priced with the spec's scoring weights: the collision cost of
// each MEV's first collision (as sim::score sums it), its severity recovered from the
// cost the run recorded under the candidate's weight; a pair the run weighted at 0 has
// no recorded severity and counts through collision_penalty only.
RunScore score_run(const TuneSpec& spec, const sim::RunRecord& run) {
  RunScore r;
  if (run.steps.empty()) return r;
  std::map<std::string, bool> is_mev;
  for (const auto& v : run.steps.front().vehicles) is_mev[v.spec.id] = v.spec.kind == sim::VehicleKind::kMev;
  std::map<std::string, bool> scored;
  for (const auto& c : run.collisions) {
    const bool mev_pair = is_mev[c.a] && is_mev[c.b];
    const double used = mev_pair ? run.scenario.weights.collision_mev : run.scenario.weights.collision_hdv;
    const double price = mev_pair ? spec.collision_mev : spec.collision_hdv;
    for (const auto* id : {&c.a, &c.b}) {
      if (!is_mev[*id] || scored[*id]) continue;
      scored[*id] = true;
      ++r.mevs_collided;
      if (used > 0.0) r.collision_cost += price * (c.cost / used);
    }
  }
  const auto& first = run.steps.front().vehicles;
  const auto& last = run.steps.back().vehicles;
  double sum = 0.0;
  for (std::size_t i = 0; i < first.size() && i < last.size(); ++i) {
    if (first[i].spec.kind != sim::VehicleKind::kMev) continue;
    const double dv = last[i].state.speed - first[i].state.speed;
    sum += dv * dv;
  }
  r.halting_cost = spec.halting * sum;
  for (const auto& c : sim::paper_checks(run)) {
    ++r.checks_total;
    if (c.pass) ++r.checks_passed;
  }
  return r;
}

// A tuned weight's value at unit coordinate u, and back.
double value_at(const TunedWeight& w, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (w.log) return std::exp(std::log(w.min) + u * (std::log(w.max) - std::log(w.min)));
  return w.min + u * (w.max - w.min);
}
double unit_of(const TunedWeight& w, double v) {
  v = std::clamp(v, w.min, w.max);
  if (w.log) return (std::log(v) - std::log(w.min)) / (std::log(w.max) - std::log(w.min));
  return (v - w.min) / (w.max - w.min);
}

double& weight_ref(sim::Weights& w, const std::string& name) {
  double* out = nullptr;
  for_each_weight(w, [&](const char* key, double& v) {
    if (name == key) out = &v;
  });
  if (!out) throw std::logic_error("tune: no weight " + name);
  return *out;
}

double weight_of(const sim::Weights& w, const std::string& name) {
  sim::Weights copy = w;
  return weight_ref(copy, name);
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void make_dir(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw InputError(dir.string(), "exists and is not a folder");
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), fmt::format("cannot create the folder: {}", ec.message()));
}

std::string parameters_toml(const sim::Parameters& p) {
  std::string out;
  for_each_weight(p.weights, [&](const char* key, const double& v) { out += fmt::format("{} = {}\n", key, v); });
  out += "\n[planner]\n";
  for_each_planner_setting(p.planner, [&](const char* key, const auto& v) { out += fmt::format("{} = {}\n", key, v); });
  return out;
}

class Tuner {
 public:
  Tuner(const TuneSpec& spec, const TuneOptions& options, const std::function<void(const TuneProgress&)>& progress)
      : spec_(spec), options_(options), progress_(progress), method_(options.method.value_or(spec.method)),
        seed_(options.seed.value_or(spec.seed)), budget_(options.budget.value_or(spec.budget)),
        start_(options.load.base) {}

  TuneOutcome run();

 private:
  std::vector<Case> cases_of(const ScenarioSet& set, const std::string& label);
  sim::Parameters parameters_at(const tune::Point& u) const {
    sim::Parameters p = start_;
    for (std::size_t i = 0; i < spec_.weights.size(); ++i) {
      weight_ref(p.weights, spec_.weights[i].name) = value_at(spec_.weights[i], u[static_cast<Eigen::Index>(i)]);
    }
    return p;
  }
  std::string key_of(const sim::Parameters& p) const {
    std::string k;
    for (const auto& w : spec_.weights) k += fmt::format("{},", weight_of(p.weights, w.name));
    return k;
  }
  // Scores every (parameters, case) pair, from the cache or by simulating (in parallel).
  std::vector<RunScore> score(const std::vector<std::pair<sim::Parameters, std::size_t>>& items, bool validation);
  double mean_objective(const std::vector<RunScore>& runs) const {
    double s = 0.0;
    for (const auto& r : runs) s += objective_of(spec_, r);
    return runs.empty() ? 0.0 : s / static_cast<double>(runs.size());
  }
  std::vector<RunScore> on_set(const sim::Parameters& p, bool validation) {
    std::vector<std::pair<sim::Parameters, std::size_t>> items;
    for (std::size_t c = 0; c < (validation ? validation_ : training_).size(); ++c) items.emplace_back(p, c);
    return score(items, validation);
  }
  void save_cache();
  reports::TuneScore score_row(const std::string& label, const std::vector<RunScore>& runs) const;

  const TuneSpec& spec_;
  const TuneOptions& options_;
  const std::function<void(const TuneProgress&)>& progress_;
  TuneMethod method_;
  std::uint64_t seed_;
  std::size_t budget_;
  sim::Parameters start_;
  std::vector<Case> training_, validation_;
  std::map<std::string, std::string> cache_;  // "t|case|weights" or "v|case|weights" -> RunScore text
  std::size_t cached_hits_ = 0;
  std::size_t batches_run_ = 0;
  std::string spec_hash_;
};

std::vector<Case> Tuner::cases_of(const ScenarioSet& set, const std::string& label) {
  std::vector<Case> out;
  for (const auto& f : set.files) {
    out.push_back({f.stem().string(), f.string(), read_whole_file(f, "scenario")});
  }
  if (set.generate_count) {
    if (progress_) progress_({"generate", 0, *set.generate_count, label});
    GenerateOptions g;
    g.count = *set.generate_count;
    g.seed = set.generate_seed;
    g.jobs = options_.jobs;
    g.out_dir = options_.out_dir / "scenarios" / label;
    // IV.B.1 trivial-scenario skipping, as `dvp generate` does it (with the default
    // weights and the scenario's full duration).
    std::uint64_t done = 0;
    generate_scenarios(g, [&](const GeneratedFile& f) {
      out.push_back({f.file.stem().string(), f.file.string(), f.toml_text});
      if (progress_) progress_({"generate", ++done, *set.generate_count, label});
    });
  }
  // Validate every scenario with the set's overrides before any tuning run.
  for (const auto& c : out) {
    sim::LoadOptions lo = options_.load;
    lo.base = start_;
    for (const auto& o : set.overrides) lo.overrides.push_back(o);
    (void)sim::parse_scenario_text(c.text, c.where, lo);
  }
  return out;
}

std::vector<RunScore> Tuner::score(const std::vector<std::pair<sim::Parameters, std::size_t>>& items, bool validation) {
  const auto& cases = validation ? validation_ : training_;
  const auto& set = validation ? spec_.validation : spec_.training;
  std::vector<RunScore> out(items.size());
  std::vector<std::size_t> todo;
  std::vector<std::string> keys(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    keys[i] = fmt::format("{}|{}|{}", validation ? 'v' : 't', cases[items[i].second].name, key_of(items[i].first));
    const auto hit = cache_.find(keys[i]);
    if (hit != cache_.end()) {
      out[i] = decode(hit->second);
      if (!validation) ++cached_hits_;
    } else {
      todo.push_back(i);
    }
  }
  if (todo.empty()) return out;
  BatchOptions b;
  b.jobs = options_.jobs;
  b.first = batches_run_;
  ++batches_run_;
  const auto results = run_batch(todo.size(), b, [&](std::size_t k) {
    const auto& [params, c] = items[todo[k]];
    sim::LoadOptions lo = options_.load;
    lo.base = params;
    for (const auto& o : set.overrides) lo.overrides.push_back(o);
    const sim::Scenario sc = sim::parse_scenario_text(cases[c].text, cases[c].where, lo);
    return encode(score_run(spec_, sim::simulate(sc, {1})));
  });
  for (std::size_t k = 0; k < todo.size(); ++k) {
    out[todo[k]] = decode(results[k]);
    cache_[keys[todo[k]]] = results[k];
  }
  return out;
}

void Tuner::save_cache() {
  if (is_secondary_rank()) return;
  nlohmann::json j;
  j["schema"] = kCacheSchema;
  j["spec_hash"] = spec_hash_;
  j["entries"] = cache_;
  write_file_atomically(options_.out_dir / "cache.json", j.dump(1) + "\n");
}

reports::TuneScore Tuner::score_row(const std::string& label, const std::vector<RunScore>& runs) const {
  reports::TuneScore s;
  s.label = label;
  s.objective = mean_objective(runs);
  s.runs = runs.size();
  double halting = 0.0;
  for (const auto& r : runs) {
    if (r.mevs_collided > 0) ++s.collided;
    halting += r.halting_cost;
    s.checks_passed += static_cast<std::size_t>(r.checks_passed);
    s.checks_total += static_cast<std::size_t>(r.checks_total);
  }
  s.halting_cost_mean = runs.empty() ? 0.0 : halting / static_cast<double>(runs.size());
  return s;
}

TuneOutcome Tuner::run() {
  const auto t0 = std::chrono::steady_clock::now();
  const bool primary = ranks().primary();
  if (primary) make_dir(options_.out_dir);
  // The cache is valid for the same spec text, start weights and command-line loading.
  std::string load_text = parameters_toml(start_) + fmt::format("{}", options_.load.max_work);
  for (const auto& o : options_.load.overrides) load_text += "\n" + o;
  spec_hash_ = fmt::format("{:016x}", fnv1a(spec_.text + "\n--\n" + load_text));
  const fs::path cache_file = options_.out_dir / "cache.json";
  if (options_.resume) {
    std::error_code ec;
    if (fs::is_regular_file(cache_file, ec)) {
      try {
        const auto j = nlohmann::json::parse(read_whole_file(cache_file, "tune cache"));
        if (j.at("schema") != kCacheSchema) throw std::runtime_error("schema");
        if (j.at("spec_hash") != spec_hash_) {
          throw InputError(cache_file.string(), "tuned with another spec, --weights, --set or --max-work; use a "
                                                "fresh folder or drop --resume");
        }
        cache_ = j.at("entries").get<std::map<std::string, std::string>>();
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {
        throw InputError(cache_file.string(), fmt::format("not a dvp tune cache: {}", e.what()));
      }
    }
  }
  training_ = cases_of(spec_.training, "training");
  validation_ = cases_of(spec_.validation, "validation");

  const std::size_t n_train = training_.size();
  const bool stochastic = method_ == TuneMethod::kTwiddle && spec_.twiddle_stochastic;
  const std::size_t per_pass = std::min(spec_.twiddle_scenarios_per_pass, n_train);
  const std::size_t runs_per_eval = stochastic ? per_pass : n_train;
  tune::SearchOptions search;
  search.seed = seed_;
  search.budget = std::max<std::size_t>(1, budget_ / runs_per_eval);
  search.start = tune::Point(static_cast<Eigen::Index>(spec_.weights.size()));
  for (std::size_t i = 0; i < spec_.weights.size(); ++i) {
    search.start[static_cast<Eigen::Index>(i)] = unit_of(spec_.weights[i], weight_of(start_.weights, spec_.weights[i].name));
  }

  std::vector<reports::TuneProgressRow> rows;
  std::map<std::string, double> validation_of;  // weights key -> validation objective
  double train_start = NAN;
  tune::BatchObjective objective = [&](const std::vector<tune::Point>& points, std::size_t sample) {
    std::vector<std::pair<sim::Parameters, std::size_t>> items;
    std::vector<std::size_t> cases;
    if (sample == 0) {
      for (std::size_t c = 0; c < n_train; ++c) cases.push_back(c);
    } else {
      // IV.B.1: pass `sample - 1` is scored on the next scenarios of the training set.
      for (std::size_t k = 0; k < per_pass; ++k) cases.push_back(((sample - 1) * per_pass + k) % n_train);
    }
    for (const auto& p : points) {
      const auto params = parameters_at(p);
      for (auto c : cases) items.emplace_back(params, c);
    }
    const auto scores = score(items, false);
    std::vector<double> values;
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<RunScore> mine(scores.begin() + static_cast<std::ptrdiff_t>(i * cases.size()),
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
    const std::string key = key_of(params);
    if (!validation_of.count(key)) validation_of[key] = mean_objective(on_set(params, true));
    r.validation = validation_of[key];
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rows.push_back(r);
    if (primary) {
      save_cache();
      write_file_atomically(options_.out_dir / "progress.csv", reports::tune_progress_csv(rows));
    }
    if (progress_) progress_({"train", std::min(r.runs, budget_), budget_, fmt::format("best {:.5g}", r.best)});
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
  out.resumed = cached_hits_;
  out.converged = result.converged;
  out.best = parameters_at(result.best);
  // Twiddle's stochastic value is on one sample: score the end point on the whole set.
  out.train_best = stochastic ? mean_objective(on_set(out.best, false)) : result.best_value;
  out.train_start = std::isnan(train_start) ? mean_objective(on_set(start_, false)) : train_start;
  const auto val_best = on_set(out.best, true);
  const auto val_start = on_set(start_, true);
  const auto best_row = score_row(fmt::format("tuned ({})", method_name(method_)), val_best);
  const auto start_row = score_row("start (shipped or --weights)", val_start);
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
      "# Cost weights tuned by `dvp tune` (IV.B meta-optimisation; README \"Tuning\").\n"
      "# spec {} ({}), method {}, seed {}, budget {} training runs ({} weight sets scored on {} training and {} "
      "validation scenarios)\n"
      "# training objective (IV.B.2 score per run): start {:.6g}, tuned {:.6g}\n"
      "# validation objective: start {:.6g}, tuned {:.6g}; MEV collisions in {} / {} (start) and {} / {} (tuned) runs\n"
      "# paper checks on validation use-cases: start {} / {}, tuned {} / {}\n"
      "# tuned: {}\n\n",
      spec_.file.string(), spec_.name, method, seed_, budget_, out.evaluations, n_train, validation_.size(),
      out.train_start, out.train_best, out.validation_start, out.validation_best, out.validation_collided_start,
      out.validation_runs, out.validation_collided_best, out.validation_runs, out.checks_passed_start, out.checks_total,
      out.checks_passed_best, out.checks_total, [&] {
        std::string names;
        for (const auto& w : spec_.weights) names += (names.empty() ? "" : ", ") + w.name;
        return names;
      }());
  write_file_atomically(options_.out_dir / "weights.toml", header + parameters_toml(out.best));

  reports::TunePage page;
  page.title = fmt::format("dvp tune: {}", spec_.name);
  page.spec = spec_.file.string();
  page.summary = fmt::format("Last run: {}, seed {}, budget {} training runs ({} weight sets, {} training and {} "
                             "validation scenarios){}.",
                             method, seed_, budget_, out.evaluations, n_train, validation_.size(),
                             method_ == TuneMethod::kTwiddle ? (out.converged ? "; Twiddle converged" : "; Twiddle did not converge") : "");
  for (const char* m : {"twiddle", "ga", "cmaes", "random"}) {
    const fs::path f = options_.out_dir / fmt::format("progress_{}.csv", m);
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) continue;
    page.traces.push_back({m, reports::parse_tune_progress_csv(read_whole_file(f, "progress"), f.string())});
  }
  page.scores = {best_row, start_row};
  for (const auto& w : spec_.weights) {
    page.weights.push_back({w.name, {weight_of(out.best.weights, w.name), weight_of(start_.weights, w.name)}});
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
