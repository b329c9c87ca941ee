// `dvp tune --evaluate` (pipeline/tune_evaluate.hpp): points files read, and scored by
// the objective of `dvp tune` itself (tune_objective.hpp).
#include "dvp/pipeline/tune_evaluate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "dvp/base/error.hpp"
#include "dvp/record/limits.hpp"
#include "dvp/record/parameter_registry.hpp"
#include "tune_objective.hpp"

namespace dvp::pipeline {

namespace {

std::string trimmed(std::string s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") + 1 - first);
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (true) {
    const auto comma = line.find(',', from);
    out.push_back(
        trimmed(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from)));
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

const TunedWeight* tuned(const TuneSpec& spec, const std::string& name) {
  for (const auto& w : spec.weights) {
    if (w.name == name) return &w;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> parse_points_header(const std::string& line, const std::string& where,
                                             const TuneSpec& spec, bool unit) {
  const auto fail = [&](const std::string& problem) { throw InputError(where + ":1", problem); };
  std::set<std::string> known;
  for (const auto& p : record::parameter_registry())
    if (p.tunable) known.insert(std::string(p.key));
  const std::vector<std::string> names = fields_of(line);
  if (trimmed(line).empty())
    fail("expected a header line of weight names, e.g. overlap_hdv,progress");
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (n.empty()) fail("an empty column name in the header");
    if (!known.count(n)) fail(fmt::format("'{}' is not a tunable weight (docs/parameters.md)", n));
    if (unit && !tuned(spec, n)) {
      fail(fmt::format("'{}' is not a tuned weight of {} (--unit takes the spec's weights)", n,
                       spec.file.string()));
    }
    if (!seen.insert(n).second) fail(fmt::format("'{}' is given twice", n));
  }
  if (unit) {
    for (const auto& w : spec.weights) {
      if (!seen.count(w.name))
        fail(fmt::format("--unit: no column for '{}', a tuned weight of {}", w.name,
                         spec.file.string()));
    }
  }
  return names;
}

std::vector<double> parse_points_row(const std::string& line, const std::string& where,
                                     std::size_t line_number, const std::vector<std::string>& names,
                                     bool unit) {
  const auto fail = [&](const std::string& problem) {
    throw InputError(fmt::format("{}:{}", where, line_number), problem);
  };
  const std::vector<std::string> fields = fields_of(line);
  if (fields.size() != names.size()) {
    fail(fmt::format("expected {} values (one per header column), got {}", names.size(),
                     fields.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    double v = 0.0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v)) {
      fail(fmt::format("'{}': expected a finite number, got '{}'", names[i], f));
    }
    const auto range =
        unit ? record::limits::Range{0.0, 1.0} : record::find_tunable(names[i])->range;
    if (!range.contains(v)) {
      fail(fmt::format("'{}' must be in {}..{}{}, got {}", names[i], range.min, range.max,
                       unit ? " (--unit)" : "", v));
    }
    out.push_back(v);
  }
  return out;
}

struct TuneEvaluator::Impl {
  Impl(const TuneSpec& s, TuneEvaluateOptions o)
      : spec(s),
        options(std::move(o)),
        objective(s, {options.out_dir, options.jobs, options.load, {}}) {}
  const TuneSpec& spec;
  TuneEvaluateOptions options;
  tune_objective::Objective objective;
};

TuneEvaluator::TuneEvaluator(const TuneSpec& spec, TuneEvaluateOptions options)
    : impl_(std::make_unique<Impl>(spec, std::move(options))) {}

TuneEvaluator::~TuneEvaluator() = default;

std::size_t TuneEvaluator::scenarios() {
  return impl_->objective.cases(impl_->options.validation).size();
}

std::vector<reports::TuneScore> TuneEvaluator::evaluate(
    const std::vector<std::string>& names, const std::vector<std::vector<double>>& rows) {
  const TuneSpec& spec = impl_->spec;
  const bool validation = impl_->options.validation;
  const std::size_t n = scenarios();
  std::vector<std::pair<record::Parameters, std::size_t>> items;
  for (const auto& row : rows) {
    record::Parameters p = impl_->options.load.base;
    for (std::size_t i = 0; i < names.size() && i < row.size(); ++i) {
      double& w = tune_objective::tuned_ref(p, names[i]);
      w = impl_->options.unit ? tune_objective::value_at(*tuned(spec, names[i]), row[i]) : row[i];
    }
    for (std::size_t c = 0; c < n; ++c) items.emplace_back(p, c);
  }
  const auto runs = impl_->objective.score(items, validation);
  std::vector<reports::TuneScore> out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::vector<tune_objective::RunScore> mine(
        runs.begin() + static_cast<std::ptrdiff_t>(r * n),
        runs.begin() + static_cast<std::ptrdiff_t>((r + 1) * n));
    out.push_back(tune_objective::score_row(spec, "", mine));
  }
  return out;
}

std::string evaluation_csv_header() {
  return "point,objective,runs,collided,halting_cost_mean,checks_passed,checks_total\n";
}

std::string evaluation_csv_row(std::size_t point, const reports::TuneScore& s) {
  return fmt::format("{},{},{},{},{},{},{}\n", point, s.objective, s.runs, s.collided,
                     s.halting_cost_mean, s.checks_passed, s.checks_total);
}

}  // namespace dvp::pipeline
