#pragma once
// What every tuner shares (IV.B meta-optimisation): it searches the unit cube [0,1]^n
// (the pipeline maps each coordinate to a weight on a linear or log scale), asks for
// objective values a batch of points at a time (each batch can be evaluated in
// parallel, and the same seed asks for the same batches), minimises, and stops at a
// budget of evaluations. Options in, Result out (docs/design.md#conventions).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace dvp::tune {

using Point = Eigen::VectorXd;

// Objective values of `points`, in order. `sample` names the data they are scored on:
// always 0 for a full objective; Twiddle's stochastic mode (IV.B.1, "after each pass
// through the parameters, a new scenario was presented") passes its pass number, and
// the caller picks that pass's scenarios.
using BatchObjective =
    std::function<std::vector<double>(const std::vector<Point>& points, std::size_t sample)>;

// After every batch: how far the search is and where its best point is.
struct BatchReport {
  std::size_t batch = 0;        // 0, 1, 2, ...
  std::size_t evaluations = 0;  // in all, this batch included
  std::size_t sample = 0;       // what the batch was scored on (see BatchObjective)
  std::vector<double> values;   // this batch's
  Point best;                   // the tuner's current best point (Twiddle: its current point)
  double best_value = 0.0;      // its objective (Twiddle stochastic: on the latest sample)
};
using BatchObserver = std::function<void(const BatchReport&)>;

struct SearchOptions {
  std::uint64_t seed = 1;
  std::size_t budget = 100;  // objective evaluations at most
  Point start;               // where to start (the shipped weights); size n, in [0,1]
  BatchObserver observer;    // optional
};

struct SearchResult {
  Point best;
  double best_value = 0.0;
  std::size_t evaluations = 0;
  std::size_t batches = 0;
  bool converged = false;  // Twiddle only: its steps fell below the tolerance
};

// Keeps the best point of a run, reports batches and counts evaluations: the
// bookkeeping every tuner does the same way.
class History {
 public:
  History(const SearchOptions& options, const BatchObjective& objective)
      : options_(options), objective_(objective) {}
  // Evaluates a batch of clamped points (at most the budget left: points beyond it are
  // dropped) on `sample`, keeps the best (of sample 0 only) and, unless `report` is
  // false, tells the observer with that best. Returns the values of the points
  // evaluated.
  std::vector<double> evaluate(const std::vector<Point>& points, std::size_t sample = 0,
                               bool report = true);
  // Tells the observer about the last batch with `best` as the tuner's current point.
  void report(const Point& best, double best_value);
  std::size_t left() const { return options_.budget - result_.evaluations; }
  const SearchResult& result() const { return result_; }
  SearchResult& result() { return result_; }

 private:
  const SearchOptions& options_;
  const BatchObjective& objective_;
  SearchResult result_;
  bool have_best_ = false;
  BatchReport last_;
};

// Points are clamped into the cube before they are evaluated.
Point clamp_unit(Point p);

}  // namespace dvp::tune
