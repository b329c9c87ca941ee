#pragma once
// `dvp tune SPEC.toml --evaluate POINTS.csv|- [--unit] [--on training|validation]`: the
// objective of `dvp tune` (IV.B.2, the same code: pipeline/src/tune_objective.hpp) on
// weight sets given from outside, so another optimiser (bench/peers/tune_cmaes.py) can
// drive it an ask/tell batch at a time.
//
// A points file is CSV: a header line of weight names, then one weight set a line.
// Without `unit` the values are weights (any weights.toml weights, each within its
// limits; the weights not named keep their start values: the shipped ones or
// --weights). With `unit` the columns are exactly the spec's tuned weights, in any
// order, each a coordinate in [0, 1] of its bounds and scale, as the tuners of tune/
// search. A blank line ends a batch (read from a pipe, each batch is scored and
// answered before the next is read).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "dvp/pipeline/tune.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/reports/tune_page.hpp"

namespace dvp::pipeline {

// The header line; InputError "WHERE:1: problem" for an empty header, a name that is
// not a weight (or, with `unit`, not a tuned weight of the spec), a name given twice, or
// (with `unit`) a tuned weight missing.
std::vector<std::string> parse_points_header(const std::string& line, const std::string& where,
                                             const TuneSpec& spec, bool unit);
// One weight set, in the header's order; InputError "WHERE:LINE: problem" for a wrong
// number of fields, a field that is not a finite number, or a value out of range.
std::vector<double> parse_points_row(const std::string& line, const std::string& where,
                                     std::size_t line_number, const std::vector<std::string>& names,
                                     bool unit);

struct TuneEvaluateOptions {
  std::filesystem::path out_dir;  // generated scenarios go to out_dir/scenarios/<set>/
  int jobs = 0;
  record::LoadOptions load;  // --weights (the start values), --max-work, --set
  bool unit = false;         // --unit
  bool validation = false;   // --on validation
};

class TuneEvaluator {
 public:
  TuneEvaluator(const TuneSpec& spec, TuneEvaluateOptions options);
  ~TuneEvaluator();
  TuneEvaluator(const TuneEvaluator&) = delete;
  TuneEvaluator& operator=(const TuneEvaluator&) = delete;
  // The set's numbers for each weight set (all runs of all rows at once, in parallel):
  // objective (what `dvp tune` minimises), runs, runs with an MEV collision, mean
  // halting cost, paper checks.
  std::vector<reports::TuneScore> evaluate(const std::vector<std::string>& names,
                                           const std::vector<std::vector<double>>& rows);
  // Scenarios in the set (generating them on first use).
  std::size_t scenarios();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// "point,objective,runs,collided,halting_cost_mean,checks_passed,checks_total\n", and
// one row (`point` numbers the weight sets from 0 in the order given; numbers shortest
// round-trip).
std::string evaluation_csv_header();
std::string evaluation_csv_row(std::size_t point, const reports::TuneScore& score);

// `dvp tune SPEC.toml --evaluate POINTS`: scores each batch of `points` (a file, or "-"
// for `piped_input`) and hands `print` its CSV rows, the header before the first. From
// a file every line is read and checked before the first run; from a pipe each batch is
// answered before the next one is read. InputError under mpirun (one process scores).
void evaluate_points(const std::filesystem::path& spec_file, TuneEvaluateOptions options,
                     const std::string& points, std::istream& piped_input,
                     const std::function<void(const std::string&)>& print);

}  // namespace dvp::pipeline
