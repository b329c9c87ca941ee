// dvp tune SPEC.toml -o DIR [--jobs N] [--method M] [--budget N] [--seed S] [--resume]
// mpirun -np K dvp tune SPEC.toml -o DIR   (rank 0 writes and prints)
// dvp tune SPEC.toml --evaluate POINTS.csv|- [--unit] [--on training|validation] [-o DIR]
// Meta-optimisation of the cost weights (IV.B; pipeline/tune.hpp, docs/tuning.md), and
// its objective for weight sets given from outside (pipeline/tune_evaluate.hpp).
#include "dvp/pipeline/tune.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/pipeline/tune_evaluate.hpp"
#include "dvp/reports/sweep.hpp"
#include "option_checks.hpp"
#include "progress_bar.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {

namespace {

struct TuneArgs {
  std::string spec;
  std::string out;
  int jobs = 0;
  bool resume = false;
  std::string method;
  std::optional<std::size_t> budget;
  std::optional<std::uint64_t> seed;
  ScenarioArgs scenario;
  std::string evaluate;
  bool unit = false;
  std::string on = "training";
};

void add_output_options(CLI::App* cmd, TuneArgs& args) {
  cmd->add_option("spec", args.spec, "Tuning spec (TOML; docs/tuning.md)");
  cmd->add_option("-o,--output", args.out,
                  "Folder for weights.toml, progress.csv, index.html and cache.json");
  cmd->add_option("--jobs", args.jobs, "Runs at once, each on one thread (0: all cores)")
      ->check(whole_number(0, 4096))
      ->capture_default_str();
}

void add_search_options(CLI::App* cmd, TuneArgs& args) {
  cmd->add_option("--method", args.method, "twiddle, ga, cmaes or random (overrides the spec's)");
  cmd->add_option("--budget", args.budget,
                  "Training runs (simulations) at most (overrides the spec's)")
      ->check(whole_number(1, 10000000));
  cmd->add_option("--seed", args.seed, "Seed (overrides the spec's)")
      ->check(whole_number(0, INT64_MAX));
  cmd->add_flag("--resume", args.resume,
                "Reuse the runs already scored in the output folder (cache.json)");
}

void add_evaluate_options(CLI::App* cmd, TuneArgs& args) {
  cmd->add_option("--evaluate", args.evaluate,
                  "Score the weight sets of a CSV file (or - for standard input: batches end at a "
                  "blank line) with "
                  "the spec's objective, print one CSV row each, and tune nothing");
  cmd->add_flag("--unit", args.unit,
                "With --evaluate: values are [0,1] coordinates of the spec's tuned weights");
  cmd->add_option("--on", args.on, "With --evaluate: the training or the validation set")
      ->check(CLI::IsMember({"training", "validation"}))
      ->capture_default_str();
}

void evaluate_command(const TuneArgs& args) {
  if (args.resume || !args.method.empty() || args.budget || args.seed) {
    throw InputError("--evaluate",
                     "tunes nothing: --method, --budget, --seed and --resume do not apply");
  }
  pipeline::TuneEvaluateOptions options;
  options.out_dir = args.out;
  options.jobs = args.jobs;
  options.load = args.scenario.load_options();
  options.unit = args.unit;
  options.validation = args.on == "validation";
  pipeline::evaluate_points(args.spec, options, args.evaluate, std::cin,
                            [](const std::string& rows) {
                              fmt::print("{}", rows);
                              std::fflush(stdout);
                            });
}

void print_outcome(const pipeline::TuneOutcome& r, const std::string& out) {
  const auto rate = [&](std::size_t k) {
    const auto ci = reports::wilson_interval(k, r.validation_runs);
    return fmt::format("{}/{} [{:.3f}, {:.3f}]", k, r.validation_runs, ci.low, ci.high);
  };
  fmt::print(
      "tune {}: {} weight sets, {} training runs ({} from the cache), {:.1f} s, {:.2f} "
      "runs/s{}\n",
      pipeline::method_name(r.method), r.evaluations, r.runs, r.resumed, r.wall_s,
      r.wall_s > 0 ? static_cast<double>(r.runs - std::min(r.runs, r.resumed)) / r.wall_s : 0.0,
      r.method == pipeline::TuneMethod::kTwiddle ? (r.converged ? ", converged" : ", not converged")
                                                 : "");
  fmt::print("training objective: start {:.6g}, tuned {:.6g}\n", r.train_start, r.train_best);
  fmt::print(
      "validation objective: start {:.6g}, tuned {:.6g}; MEV collision rate start {}, tuned {}\n",
      r.validation_start, r.validation_best, rate(r.validation_collided_start),
      rate(r.validation_collided_best));
  if (r.checks_total > 0) {
    fmt::print("paper checks on validation use-cases: start {} / {}, tuned {} / {}\n",
               r.checks_passed_start, r.checks_total, r.checks_passed_best, r.checks_total);
  }
  // The tuned set is the training set's best; on the validation set it may be worse,
  // which a user choosing weights must be told (IV.B.3: the weights did not converge).
  const std::string verdict =
      r.validation_best > r.validation_start   ? "worse than the start on validation"
      : r.validation_best < r.validation_start ? "better than the start on validation"
                                               : "no better than the start on validation";
  fmt::print("tuned weights ({}) in {}\n", verdict,
             escape_control((std::filesystem::path(out) / "weights.toml").string()));
}

void tune_command(const TuneArgs& args) {
  if (args.spec.empty()) throw InputError("tune", "no spec given (dvp tune SPEC.toml -o DIR)");
  if (args.evaluate.empty() && (args.unit || args.on != "training")) {
    throw InputError(args.unit ? "--unit" : "--on", "only with --evaluate");
  }
  if (!args.evaluate.empty()) {
    evaluate_command(args);
    return;
  }
  if (args.out.empty())
    throw InputError("-o", "required: the output folder (dvp tune SPEC.toml -o DIR)");
  pipeline::TuneOptions options;
  options.out_dir = args.out;
  options.jobs = args.jobs;
  options.resume = args.resume;
  if (!args.method.empty()) options.method = pipeline::parse_method(args.method, "--method");
  options.budget = args.budget;
  options.seed = args.seed;
  options.load = args.scenario.load_options();
  ProgressBar bar("tune");
  const auto r = pipeline::run_tune_file(args.spec, options, [&](const pipeline::TuneProgress& p) {
    bar.update(p.stage, p.done, p.total, p.item);
  });
  if (pipeline::is_secondary_rank()) return;
  print_outcome(r, args.out);
}

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp tune experiments/tune_quick.toml -o out/tune",
                     "dvp tune experiments/tune_quick.toml -o out/tune --resume"});
  auto args = std::make_shared<TuneArgs>();
  add_output_options(cmd, *args);
  add_search_options(cmd, *args);
  add_evaluate_options(cmd, *args);
  add_scenario_options(*cmd, args->scenario);
  cmd->callback([args] { tune_command(*args); });
}

}  // namespace

const Command kTuneCommand{"tune",
                           "Tune the cost weights (IV.B) with twiddle, ga, cmaes or random search; "
                           "weights.toml, progress.csv, index.html",
                           add_options};

}  // namespace dvp::cli
