#pragma once
// The page of `dvp tune` (IV.B meta-optimisation): convergence plots (SVG, one series
// per method run into the folder) and a table of the tuned weights against the shipped
// ones on the validation set. Values in, HTML text out; it never simulates.
#include <string>
#include <vector>

#include "dvp/reports/sweep.hpp"

namespace dvp::reports {

// One row of progress.csv: after a batch of evaluations.
struct TuneProgressRow {
  std::size_t batch = 0;
  std::size_t evaluations = 0;  // weight sets scored so far
  std::size_t runs = 0;         // training simulations so far (the budget's unit)
  std::size_t sample = 0;       // 0: the whole training set; Twiddle's pass + 1 otherwise
  double batch_best = 0.0;      // training objective, this batch
  double batch_mean = 0.0;
  double best = 0.0;        // the method's current best (Twiddle: its current point)
  double validation = 0.0;  // validation objective of the current best
  double wall_s = 0.0;
};

// The validation-set numbers of one weight set.
struct TuneScore {
  std::string label;       // "tuned (cmaes)", "shipped"
  double objective = 0.0;  // mean IV.B.2 score (+ penalties) per run
  std::size_t runs = 0;
  std::size_t collided = 0;        // runs in which an MEV collided
  double halting_cost_mean = 0.0;  // eq. (7)
  std::size_t checks_passed = 0;   // paper checks, over the use-cases in the set
  std::size_t checks_total = 0;
};

struct TuneMethodTrace {
  std::string method;
  std::vector<TuneProgressRow> rows;
};

struct TunePage {
  std::string title;
  std::string spec;     // the spec file, as given
  std::string summary;  // one paragraph: method, seed, budget
  std::vector<TuneMethodTrace> traces;
  std::vector<TuneScore> scores;  // tuned first, then the shipped weights
  std::vector<std::pair<std::string, std::pair<double, double>>> weights;  // name, (tuned, shipped)
};

std::string tune_progress_csv(const std::vector<TuneProgressRow>& rows);
// Reads what tune_progress_csv wrote (for the other methods' traces in one folder);
// InputError naming `where` for anything else.
std::vector<TuneProgressRow> parse_tune_progress_csv(const std::string& text,
                                                     const std::string& where);
std::string tune_index_html(const TunePage& page);

}  // namespace dvp::reports
