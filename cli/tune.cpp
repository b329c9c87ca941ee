// dvp tune SPEC.toml -o DIR [--jobs N] [--method M] [--budget N] [--seed S] [--resume]
// mpirun -np K dvp tune SPEC.toml -o DIR   (rank 0 writes and prints)
// Meta-optimisation of the cost weights (IV.B; pipeline/tune.hpp, README "Tuning").
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/pipeline/tune.hpp"
#include "dvp/reports/sweep.hpp"
#include "option_checks.hpp"
#include "progress_bar.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {

void add_tune_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("tune", "Tune the cost weights (IV.B) with twiddle, ga, cmaes or random search; "
                                         "weights.toml, progress.csv, index.html");
  struct Args {
    std::string spec;
    std::string out;
    int jobs = 0;
    bool resume = false;
    std::string method;
    std::optional<std::size_t> budget;
    std::optional<std::uint64_t> seed;
    ScenarioArgs scenario;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("spec", args->spec, "Tuning spec (TOML; README \"Tuning\")");
  cmd->add_option("-o,--output", args->out, "Folder for weights.toml, progress.csv, index.html and cache.json");
  cmd->add_option("--jobs", args->jobs, "Runs at once, each on one thread (0: all cores)")
      ->check(whole_number(0, 4096))
      ->capture_default_str();
  cmd->add_option("--method", args->method, "twiddle, ga, cmaes or random (overrides the spec's)");
  cmd->add_option("--budget", args->budget, "Training runs (simulations) at most (overrides the spec's)")
      ->check(whole_number(1, 10000000));
  cmd->add_option("--seed", args->seed, "Seed (overrides the spec's)")->check(whole_number(0, INT64_MAX));
  cmd->add_flag("--resume", args->resume, "Reuse the runs already scored in the output folder (cache.json)");
  add_scenario_options(*cmd, args->scenario);
  cmd->callback([args] {
    if (args->spec.empty()) throw InputError("tune", "no spec given (dvp tune SPEC.toml -o DIR)");
    if (args->out.empty()) throw InputError("-o", "required: the output folder (dvp tune SPEC.toml -o DIR)");
    pipeline::TuneOptions options;
    options.out_dir = args->out;
    options.jobs = args->jobs;
    options.resume = args->resume;
    if (!args->method.empty()) options.method = pipeline::parse_method(args->method, "--method");
    options.budget = args->budget;
    options.seed = args->seed;
    options.load = args->scenario.load_options();
    const auto spec = pipeline::load_tune_spec(args->spec);
    ProgressBar bar("tune");
    const auto r = pipeline::run_tune(spec, options, [&](const pipeline::TuneProgress& p) {
      bar.update(p.stage, p.done, p.total, p.item);
    });
    if (pipeline::is_secondary_rank()) return;
    const auto rate = [&](std::size_t k) {
      const auto ci = reports::wilson_interval(k, r.validation_runs);
      return fmt::format("{}/{} [{:.3f}, {:.3f}]", k, r.validation_runs, ci.low, ci.high);
    };
    fmt::print("tune {}: {} weight sets, {} training runs ({} from the cache), {:.1f} s, {:.2f} runs/s{}\n",
               pipeline::method_name(r.method), r.evaluations, r.runs, r.resumed, r.wall_s,
               r.wall_s > 0 ? static_cast<double>(r.runs - std::min(r.runs, r.resumed)) / r.wall_s : 0.0,
               r.method == pipeline::TuneMethod::kTwiddle ? (r.converged ? ", converged" : ", not converged") : "");
    fmt::print("training objective: start {:.6g}, tuned {:.6g}\n", r.train_start, r.train_best);
    fmt::print("validation objective: start {:.6g}, tuned {:.6g}; MEV collision rate start {}, tuned {}\n",
               r.validation_start, r.validation_best, rate(r.validation_collided_start), rate(r.validation_collided_best));
    if (r.checks_total > 0) {
      fmt::print("paper checks on validation use-cases: start {} / {}, tuned {} / {}\n", r.checks_passed_start,
                 r.checks_total, r.checks_passed_best, r.checks_total);
    }
    fmt::print("weights in {}\n", escape_control((std::filesystem::path(args->out) / "weights.toml").string()));
  });
}

}  // namespace dvp::cli
