// The objective of `dvp tune` (IV.B.2; tune_objective.hpp): scenario sets, one run's
// score, the mean over a set, and the cache of every run scored.
#include "tune_objective.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/batch.hpp"
#include "dvp/pipeline/generate.hpp"
#include "dvp/record/criteria.hpp"
#include "dvp/record/parameter_registry.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline::tune_objective {

std::string encode(const RunScore& r) {
  return fmt::format("{} {} {} {} {}", r.collision_cost, r.halting_cost, r.mevs_collided,
                     r.checks_passed, r.checks_total);
}

std::optional<RunScore> parse_score(const std::string& s) {
  RunScore r;
  std::istringstream in(s);
  in >> r.collision_cost >> r.halting_cost >> r.mevs_collided >> r.checks_passed >> r.checks_total;
  if (!in || !(in >> std::ws).eof()) return std::nullopt;
  // What encode() can write: finite costs that are sums of non-negative terms, counts.
  const bool cost_ok = std::isfinite(r.collision_cost) && r.collision_cost >= 0.0 &&
                       std::isfinite(r.halting_cost) && r.halting_cost >= 0.0;
  const bool counts_ok =
      r.mevs_collided >= 0 && r.checks_passed >= 0 && r.checks_passed <= r.checks_total;
  if (!cost_ok || !counts_ok) return std::nullopt;
  return r;
}

RunScore decode(const std::string& s) {
  const auto r = parse_score(s);
  if (!r) throw std::runtime_error("tune: a run's result did not decode: " + s);
  return *r;
}

double objective_of(const TuneSpec& spec, const RunScore& r) {
  double v = r.collision_cost + spec.collision_penalty * r.mevs_collided + r.halting_cost;
  const int failed = r.checks_total - r.checks_passed;
  if (spec.checks == ChecksMode::kPenalty) v += spec.check_penalty * failed;
  if (spec.checks == ChecksMode::kConstraint && failed > 0) v += kInfeasible;
  return v;
}

double mean_objective(const TuneSpec& spec, const std::vector<RunScore>& runs) {
  double s = 0.0;
  for (const auto& r : runs) s += objective_of(spec, r);
  return runs.empty() ? 0.0 : s / static_cast<double>(runs.size());
}

reports::TuneScore score_row(const TuneSpec& spec, const std::string& label,
                             const std::vector<RunScore>& runs) {
  reports::TuneScore s;
  s.label = label;
  s.objective = mean_objective(spec, runs);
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

namespace {

// IV.B.2 on one record, priced with the spec's scoring weights: the collision cost of
// each MEV's first collision (as sim::score sums it), its severity recovered from the
// cost the run recorded under the candidate's weight; a pair the run weighted at 0 has
// no recorded severity and counts through collision_penalty only.
RunScore score_run(const TuneSpec& spec, const record::RunRecord& run) {
  RunScore r;
  if (run.steps.empty()) return r;
  std::map<std::string, bool> is_mev;
  for (const auto& v : run.steps.front().vehicles)
    is_mev[v.spec.id] = v.spec.kind == record::VehicleKind::kMev;
  std::map<std::string, bool> scored;
  for (const auto& c : run.collisions) {
    const bool mev_pair = is_mev[c.a] && is_mev[c.b];
    const double used =
        mev_pair ? run.scenario.weights.collision_mev : run.scenario.weights.collision_hdv;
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
    if (first[i].spec.kind != record::VehicleKind::kMev) continue;
    const double dv = last[i].state.speed - first[i].state.speed;
    sum += dv * dv;
  }
  r.halting_cost = spec.halting * sum;
  // The scenario's own acceptance criteria ([[expect]]); generated scenarios have none.
  for (const auto& c : record::evaluate_criteria(run)) {
    ++r.checks_total;
    if (c.pass) ++r.checks_passed;
  }
  return r;
}

}  // namespace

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

double& tuned_ref(record::Parameters& p, const std::string& name) {
  if (const auto* info = record::find_tunable(name)) {
    if (const auto* w = std::get_if<double record::Weights::*>(&info->field)) return p.weights.**w;
    if (const auto* s = std::get_if<double record::PlannerSettings::*>(&info->field))
      return p.planner.**s;
  }
  throw std::logic_error("tune: no tunable parameter " + name);
}

double tuned_value(const record::Parameters& p, const std::string& name) {
  record::Parameters copy = p;
  return tuned_ref(copy, name);
}

record::Parameters parameters_at(const TuneSpec& spec, const record::Parameters& start,
                                 const tune::Point& u) {
  record::Parameters p = start;
  for (std::size_t i = 0; i < spec.weights.size(); ++i) {
    tuned_ref(p, spec.weights[i].name) = value_at(spec.weights[i], u[static_cast<Eigen::Index>(i)]);
  }
  return p;
}

Objective::Objective(const TuneSpec& spec, ObjectiveOptions options)
    : spec_(spec), options_(std::move(options)) {}

std::vector<Case> Objective::load_set(const ScenarioSet& set, const std::string& label) {
  std::vector<Case> out;
  for (const auto& f : set.files) {
    out.push_back(
        {f.stem().string(), f.string(), read_whole_file(f, "scenario", kMaxTomlFileBytes)});
  }
  if (set.generate_count) {
    if (options_.progress) options_.progress({"generate", 0, *set.generate_count, label});
    GenerateOptions g;
    g.count = *set.generate_count;
    g.seed = set.generate_seed;
    g.style = set.generate_style;
    g.jobs = options_.jobs;
    g.out_dir = options_.out_dir / "scenarios" / label;
    // IV.B.1 trivial-scenario skipping, as `dvp generate` does it (with the default
    // weights and the scenario's full duration).
    std::uint64_t done = 0;
    generate_scenarios(g, [&](const GeneratedFile& f) {
      out.push_back({f.file.stem().string(), f.file.string(), f.toml_text});
      if (options_.progress) options_.progress({"generate", ++done, *set.generate_count, label});
    });
  }
  // Validate every scenario with the set's overrides before any tuning run. One the
  // command line's --set alone does not refuse is the spec's: named by the spec and its
  // set, as a sweep names its variant.
  for (const auto& c : out) {
    record::LoadOptions lo = options_.load;
    (void)record::parse_scenario_text(c.text, c.where, lo);
    for (const auto& o : set.overrides) lo.overrides.push_back(o);
    try {
      (void)record::parse_scenario_text(c.text, c.where, lo);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{} [{}]", spec_.file.string(), label), e.what());
    }
  }
  return out;
}

const std::vector<Case>& Objective::cases(bool validation) {
  auto& set = validation ? validation_ : training_;
  if (!set)
    set = load_set(validation ? spec_.validation : spec_.training,
                   validation ? "validation" : "training");
  return *set;
}

// Every weight's value, shortest round-trip: two weight sets share a key only when
// they are the same.
std::string Objective::key_of(const record::Parameters& p) const {
  std::string k;
  for_each_weight(p.weights, [&](const char*, const double& v) { k += fmt::format("{},", v); });
  return k;
}

std::vector<RunScore> Objective::score(
    const std::vector<std::pair<record::Parameters, std::size_t>>& items, bool validation) {
  const auto& list = cases(validation);
  const auto& set = validation ? spec_.validation : spec_.training;
  std::vector<RunScore> out(items.size());
  std::vector<std::size_t> todo;
  std::vector<std::string> keys(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    keys[i] = fmt::format("{}|{}|{}", validation ? 'v' : 't', list[items[i].second].name,
                          key_of(items[i].first));
    const auto hit = cache_.find(keys[i]);
    if (hit != cache_.end()) {
      out[i] = decode(hit->second);
      if (!validation) ++training_cache_hits_;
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
    record::LoadOptions lo = options_.load;
    lo.base = params;
    for (const auto& o : set.overrides) lo.overrides.push_back(o);
    const record::Scenario sc = record::parse_scenario_text(list[c].text, list[c].where, lo);
    return encode(score_run(spec_, sim::simulate(sc, {1})));
  });
  for (std::size_t k = 0; k < todo.size(); ++k) {
    out[todo[k]] = decode(results[k]);
    cache_[keys[todo[k]]] = results[k];
  }
  return out;
}

std::vector<RunScore> Objective::on_set(const record::Parameters& p, bool validation) {
  std::vector<std::pair<record::Parameters, std::size_t>> items;
  for (std::size_t c = 0; c < cases(validation).size(); ++c) items.emplace_back(p, c);
  return score(items, validation);
}

}  // namespace dvp::pipeline::tune_objective
