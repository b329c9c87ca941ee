// The tuning spec of `dvp tune` (docs/tuning.md; pipeline/tune.hpp): which weights, on
// which scenarios (IV.B.1), scored how (IV.B.2), by which method (IV.B.3) and budget.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dvp/base/error.hpp"
#include "dvp/base/toml_text.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/tune.hpp"
#include "dvp/record/limits.hpp"
#include "dvp/record/parameter_registry.hpp"
#include "spec_files.hpp"
#include "tune_objective.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

namespace {

void only_keys(const fs::path& file, const toml::table& t, const std::set<std::string>& allowed,
               const std::string& in) {
  for (const auto& [key, node] : t) {
    if (!allowed.count(std::string(key.str())))
      fail_at(file, key, fmt::format("unknown key '{}' in {}", key.str(), in));
  }
}

double number_at(const fs::path& file, const toml::node& node, const std::string& key, double lo,
                 double hi) {
  std::optional<double> v = node.value<double>();
  if (!v || node.is_boolean() || node.is_string())
    fail_at(file, node, fmt::format("'{}': expected a number", key));
  if (!std::isfinite(*v) || *v < lo || *v > hi) {
    fail_at(file, node,
            fmt::format("'{}': expected a finite number in {}..{}, got {}", key, lo, hi, *v));
  }
  return *v;
}

std::uint64_t whole_at(const fs::path& file, const toml::node& node, const std::string& key,
                       std::int64_t lo, std::int64_t hi) {
  const auto v = node.value_exact<std::int64_t>();
  if (!v || *v < lo || *v > hi)
    fail_at(file, node, fmt::format("'{}': expected a whole number in {}..{}", key, lo, hi));
  return static_cast<std::uint64_t>(*v);
}

bool bool_at(const fs::path& file, const toml::node& node, const std::string& key) {
  const auto v = node.value_exact<bool>();
  if (!v) fail_at(file, node, fmt::format("'{}': expected true or false", key));
  return *v;
}

std::string string_at(const fs::path& file, const toml::node& node, const std::string& key) {
  const auto v = node.value_exact<std::string>();
  if (!v) fail_at(file, node, fmt::format("'{}': expected a string", key));
  return *v;
}

ScenarioSet parse_set(const fs::path& file, const toml::table& t, const std::string& name) {
  only_keys(file, t, {"scenarios", "generate", "overrides"}, "[" + name + "]");
  ScenarioSet set;
  if (const auto* node = t.get("scenarios")) {
    const auto* arr = node->as_array();
    if (!arr) fail_at(file, *node, "'scenarios': expected an array of file names or globs");
    for (const auto& e : *arr) {
      for (auto& p : resolve_scenario_entry(file, e, string_at(file, e, "scenarios")))
        set.files.push_back(p);
    }
  }
  std::sort(set.files.begin(), set.files.end());
  set.files.erase(std::unique(set.files.begin(), set.files.end()), set.files.end());
  if (const auto* node = t.get("generate")) {
    const auto* g = node->as_table();
    if (!g) fail_at(file, *node, "'generate': expected a table (count, seed)");
    only_keys(file, *g, {"count", "seed", "style"}, "[" + name + ".generate]");
    const auto* count = g->get("count");
    if (!count) fail_at(file, *node, "'generate': needs a count");
    set.generate_count = whole_at(file, *count, "count", 1, 10000);
    if (const auto* s = g->get("seed"))
      set.generate_seed = whole_at(file, *s, "seed", 0, INT64_MAX);
    if (const auto* s = g->get("style")) {
      const auto style = record::generator_style_named(string_at(file, *s, "style"));
      if (!style) fail_at(file, *s, "'style': expected \"default\" or \"dense\"");
      set.generate_style = *style;
    }
  }
  if (const auto* node = t.get("overrides")) {
    const auto* arr = node->as_array();
    if (!arr) fail_at(file, *node, "'overrides': expected an array of \"PATH=VALUE\" strings");
    for (const auto& e : *arr) {
      const std::string o = string_at(file, e, "overrides");
      if (o.find('=') == std::string::npos)
        fail_at(file, e, fmt::format("'{}': expected PATH=VALUE", o));
      set.overrides.push_back(o);
    }
  }
  if (set.files.empty() && !set.generate_count)
    fail_at(file, t, fmt::format("[{}]: no scenarios", name));
  return set;
}

// The default tuned set: every tunable parameter (parameter_registry.hpp) with a positive
// shipped value, on a log scale from a tenth to ten times it (within its range): the
// III.A-III.H weights; a setting at 0 is off and cannot be scaled.
std::vector<TunedWeight> default_tuned(const record::Parameters& shipped) {
  std::vector<TunedWeight> out;
  for (const auto& p : record::parameter_registry()) {
    if (!p.tunable) continue;
    const double v = tune_objective::tuned_value(shipped, std::string(p.key));
    if (v <= 0.0) continue;
    out.push_back({std::string(p.key), std::max(v / 10.0, std::max(p.range.min, 1e-9)),
                   std::min(v * 10.0, p.range.max), true});
  }
  return out;
}

TunedWeight parse_weight(const fs::path& file, const toml::key& key, const toml::node& node) {
  const std::string k(key.str());
  const record::ParameterInfo* info = record::find_tunable(k);
  if (!info)
    fail_at(file, key, fmt::format("'{}' is not a tunable weight (docs/parameters.md)", k));
  const auto* b = node.as_table();
  if (!b)
    fail_at(file, node,
            fmt::format("'{}': expected {{ min = ..., max = ..., scale = \"log\" }}", k));
  only_keys(file, *b, {"min", "max", "scale"}, "weight '" + k + "'");
  const auto range = info->range;
  TunedWeight tw{k, 0.0, 0.0, true};
  if (!b->get("min") || !b->get("max"))
    fail_at(file, node, fmt::format("'{}': needs min and max", k));
  tw.min = number_at(file, *b->get("min"), k + ".min", range.min, range.max);
  tw.max = number_at(file, *b->get("max"), k + ".max", range.min, range.max);
  if (const auto* sc = b->get("scale")) {
    const std::string scale = string_at(file, *sc, k + ".scale");
    if (scale != "log" && scale != "linear")
      fail_at(file, *sc, fmt::format("'{}.scale': log or linear", k));
    tw.log = scale == "log";
  }
  if (!(tw.max > tw.min)) fail_at(file, node, fmt::format("'{}': max must be above min", k));
  if (tw.log && tw.min <= 0.0)
    fail_at(file, node, fmt::format("'{}': a log scale needs min > 0", k));
  return tw;
}
// [weights.NAME] = { min, max, scale }, in weights.toml order whatever the spec's.
std::vector<TunedWeight> parse_weights(const fs::path& file, const toml::node& n) {
  const auto* w = n.as_table();
  if (!w) fail_at(file, n, "'weights': expected a table of weight = { min, max, scale }");
  std::vector<std::string> order;  // the registry's, which is weights.toml's
  for (const auto& p : record::parameter_registry()) order.emplace_back(p.key);
  std::vector<TunedWeight> weights;
  for (const auto& [key, node] : *w) weights.push_back(parse_weight(file, key, node));
  std::sort(weights.begin(), weights.end(), [&](const TunedWeight& a, const TunedWeight& b) {
    return std::find(order.begin(), order.end(), a.name) <
           std::find(order.begin(), order.end(), b.name);
  });
  if (weights.empty()) fail_at(file, n, "'weights': no weight to tune");
  return weights;
}

ScenarioSet parse_required_set(const fs::path& file, const toml::table& t, const char* name) {
  const auto* n = t.get(name);
  if (!n || !n->as_table())
    throw InputError(file.string(), fmt::format("needs a [{}] table (scenarios, generate)", name));
  return parse_set(file, *n->as_table(), name);
}

ChecksMode parse_checks(const fs::path& file, const toml::node& v) {
  const std::string c = string_at(file, v, "checks");
  if (c == "off") return ChecksMode::kOff;
  if (c == "penalty") return ChecksMode::kPenalty;
  if (c == "constraint") return ChecksMode::kConstraint;
  fail_at(file, v, fmt::format("'checks': off, penalty or constraint, got '{}'", c));
}

// [objective]: the IV.B.2 scoring weights and the checks.
void parse_objective(const fs::path& file, const toml::node& n, TuneSpec& s) {
  const auto* o = n.as_table();
  if (!o) fail_at(file, n, "'objective': expected a table");
  only_keys(
      file, *o,
      {"collision_hdv", "collision_mev", "collision_penalty", "halting", "checks", "check_penalty"},
      "[objective]");
  for (auto [key, value] :
       {std::pair{"collision_hdv", &s.collision_hdv}, std::pair{"collision_mev", &s.collision_mev},
        std::pair{"collision_penalty", &s.collision_penalty}, std::pair{"halting", &s.halting},
        std::pair{"check_penalty", &s.check_penalty}}) {
    if (const auto* v = o->get(key)) *value = number_at(file, *v, key, 0, 1e9);
  }
  if (const auto* v = o->get("checks")) s.checks = parse_checks(file, *v);
}

// The table `name` of `t` with only `keys`, or null when there is none.
const toml::table* optional_table(const fs::path& file, const toml::table& t, const char* name,
                                  const std::set<std::string>& keys) {
  const auto* n = t.get(name);
  if (!n) return nullptr;
  const auto* tt = n->as_table();
  if (!tt) fail_at(file, *n, fmt::format("'{}': expected a table", name));
  only_keys(file, *tt, keys, fmt::format("[{}]", name));
  return tt;
}

// [twiddle], [ga], [cmaes] and [random]: each method's settings.
void parse_method_settings(const fs::path& file, const toml::table& t, TuneSpec& s) {
  if (const auto* tw = optional_table(file, t, "twiddle",
                                      {"initial_step", "stochastic", "scenarios_per_pass"})) {
    if (const auto* v = tw->get("initial_step"))
      s.twiddle_step = number_at(file, *v, "initial_step", 1e-6, 1);
    if (const auto* v = tw->get("stochastic"))
      s.twiddle_stochastic = bool_at(file, *v, "stochastic");
    if (const auto* v = tw->get("scenarios_per_pass"))
      s.twiddle_scenarios_per_pass = whole_at(file, *v, "scenarios_per_pass", 1, 10000);
  }
  if (const auto* g = optional_table(file, t, "ga",
                                     {"population", "niche_radius", "niches", "mutation_sigma"})) {
    if (const auto* v = g->get("population"))
      s.ga_population = whole_at(file, *v, "population", 2, 100000);
    if (const auto* v = g->get("niche_radius"))
      s.ga_niche_radius = number_at(file, *v, "niche_radius", 1e-6, 1);
    if (const auto* v = g->get("niches")) s.ga_niches = whole_at(file, *v, "niches", 1, 100000);
    if (const auto* v = g->get("mutation_sigma"))
      s.ga_mutation_sigma = number_at(file, *v, "mutation_sigma", 0, 1);
  }
  if (const auto* c = optional_table(file, t, "cmaes", {"population", "sigma"})) {
    if (const auto* v = c->get("population"))
      s.cmaes_population = whole_at(file, *v, "population", 2, 100000);
    if (const auto* v = c->get("sigma")) s.cmaes_sigma = number_at(file, *v, "sigma", 1e-6, 1);
  }
  if (const auto* r = optional_table(file, t, "random", {"batch"})) {
    if (const auto* v = r->get("batch")) s.random_batch = whole_at(file, *v, "batch", 1, 100000);
  }
}

}  // namespace

std::string method_name(TuneMethod m) {
  switch (m) {
    case TuneMethod::kTwiddle:
      return "twiddle";
    case TuneMethod::kGenetic:
      return "ga";
    case TuneMethod::kCmaes:
      return "cmaes";
    case TuneMethod::kRandom:
      return "random";
  }
  return "?";
}

TuneMethod parse_method(const std::string& text, const std::string& where) {
  for (auto m :
       {TuneMethod::kTwiddle, TuneMethod::kGenetic, TuneMethod::kCmaes, TuneMethod::kRandom}) {
    if (text == method_name(m)) return m;
  }
  throw InputError(where, fmt::format("unknown method '{}' (twiddle, ga, cmaes or random)", text));
}

TuneSpec parse_tune_spec(const std::string& text, const fs::path& file) {
  const toml::table t = parse_toml(text, file.string());
  only_keys(file, t,
            {"name", "method", "seed", "budget", "validation_every", "weights", "training",
             "validation", "objective", "twiddle", "ga", "cmaes", "random"},
            "the spec");
  TuneSpec s;
  s.file = file;
  s.text = text;
  s.name = file.stem().string();
  const record::Parameters shipped;
  s.collision_hdv = shipped.weights.collision_hdv;
  s.collision_mev = shipped.weights.collision_mev;
  s.halting = shipped.weights.halting;
  if (const auto* n = t.get("name")) s.name = string_at(file, *n, "name");
  if (has_control_character(s.name)) fail_at(file, *t.get("name"), "'name': control characters");
  if (const auto* n = t.get("method")) {
    try {
      s.method = parse_method(string_at(file, *n, "method"), file.string());
    } catch (const InputError& e) {
      fail_at(file, *n,
              fmt::format("unknown method '{}' (twiddle, ga, cmaes or random)",
                          string_at(file, *n, "method")));
    }
  }
  if (const auto* n = t.get("seed")) s.seed = whole_at(file, *n, "seed", 0, INT64_MAX);
  if (const auto* n = t.get("budget")) s.budget = whole_at(file, *n, "budget", 1, 10000000);
  if (const auto* n = t.get("validation_every"))
    s.validation_every = whole_at(file, *n, "validation_every", 1, 10000000);
  const auto* w = t.get("weights");
  s.weights = w ? parse_weights(file, *w) : default_tuned(shipped);
  s.training = parse_required_set(file, t, "training");
  s.validation = parse_required_set(file, t, "validation");
  if (const auto* n = t.get("objective")) parse_objective(file, *n, s);
  parse_method_settings(file, t, s);
  return s;
}

TuneSpec load_tune_spec(const fs::path& file) {
  return parse_tune_spec(read_whole_file(file, "tuning spec", kMaxTomlFileBytes), file);
}

}  // namespace dvp::pipeline
