// dvp sweep SPEC.toml -o DIR [--jobs N] [--resume] [--shard i/n] [--worst N]
// mpirun -np K dvp sweep SPEC.toml -o DIR   (rank 0 writes and prints)
// dvp sweep merge DIR1 DIR2 ... -o DIR
// Every scenario x variant of a sweep spec (docs/sweeps.md; pipeline/sweep.hpp), with
// results.csv, summary.json and index.html in DIR.
#include "dvp/pipeline/sweep.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/reports/ci_summary.hpp"
#include "option_checks.hpp"
#include "progress_bar.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {

namespace {

struct SweepArgs {
  std::string spec;
  std::string out;
  int jobs = 0;
  bool resume = false;
  std::string shard = "1/1";
  std::size_t worst = 5;
  std::string summary_md;
  ScenarioArgs scenario;
  std::vector<std::string> merge_dirs;
  ScenarioArgs merge_scenario;
  std::string merge_out;
};

// The Markdown summary is written last: a folder or a missing folder there is refused
// before the sweep runs, not after.
void check_summary_target(const std::string& summary_md) {
  if (!summary_md.empty()) (void)resolve_output(summary_md);
}

void print_summary(const pipeline::SweepResult& result, const std::string& out,
                   const std::string& summary_md) {
  if (pipeline::is_secondary_rank()) return;
  if (!summary_md.empty())
    write_file_atomically(summary_md, reports::sweep_summary_markdown(result.summary));
  for (const auto& v : result.summary.variants) {
    fmt::print("{}: MEV collision rate {}, halting cost mean {:.4g} median {:.4g}\n",
               escape_control(v.variant), reports::format_rate(v), v.halting_cost_mean,
               v.halting_cost_median);
  }
  fmt::print("{} runs in {}\n", result.rows.size(), escape_control(out));
}

void add_sweep_options(CLI::App* cmd, SweepArgs& args) {
  cmd->add_option("spec", args.spec, "Sweep spec (TOML; docs/sweeps.md)");
  cmd->add_option("-o,--output", args.out,
                  "Folder for results.csv, summary.json, index.html and runs/");
  cmd->add_option("--jobs", args.jobs, "Runs at once, each on one thread (0: all cores)")
      ->check(whole_number(0, 4096))
      ->capture_default_str();
  cmd->add_flag("--resume", args.resume, "Keep the runs already finished in the output folder");
  cmd->add_option("--shard", args.shard,
                  "Run only shard i of n (1 <= i <= n: the runs whose index % n == i - 1); combine "
                  "with sweep merge")
      ->capture_default_str();
  cmd->add_option("--worst", args.worst,
                  "Runs shown as use-case pages with video, highest score first (0: none)")
      ->check(whole_number(0, 1000))
      ->capture_default_str();
  cmd->add_option("--summary-md", args.summary_md,
                  "Also write the summary as a Markdown table (CI job summaries)");
  add_scenario_options(*cmd, args.scenario);
}

void add_merge_options(CLI::App* merge, SweepArgs& args) {
  set_examples(merge, {"dvp sweep merge out/shard-1 out/shard-2 -o out/safety"});
  merge->add_option("dirs", args.merge_dirs, "Shard folders (written by dvp sweep --shard i/n)")
      ->required();
  merge->add_option("-o,--output", args.merge_out, "Folder for the combined results")->required();
  merge->add_option("--worst", args.worst, "Runs shown as use-case pages with video (0: none)")
      ->check(whole_number(0, 1000))
      ->capture_default_str();
  merge->add_option("--summary-md", args.summary_md,
                    "Also write the summary as a Markdown table (CI job summaries)");
  // The worst runs are simulated again for their pages: with the shards' --weights.
  add_scenario_options(*merge, args.merge_scenario);
}

void merge_command(const SweepArgs& args) {
  check_summary_target(args.summary_md);
  std::vector<std::filesystem::path> dirs(args.merge_dirs.begin(), args.merge_dirs.end());
  pipeline::SweepOptions options;
  options.out_dir = args.merge_out;
  options.worst = args.worst;
  options.load = args.merge_scenario.load_options();
  if (!options.load.overrides.empty()) {
    throw InputError("--set",
                     "not taken by sweep merge: each run's overrides are in its shard's run file");
  }
  ProgressBar bar;
  const auto result = pipeline::merge_sweeps(dirs, options, [&](const pipeline::SweepProgress& p) {
    bar.update(p.stage, p.done, p.total, p.item);
  });
  print_summary(result, args.merge_out, args.summary_md);
}

void sweep_command(const SweepArgs& args) {
  if (args.spec.empty()) throw InputError("sweep", "no spec given (dvp sweep SPEC.toml -o DIR)");
  if (args.out.empty())
    throw InputError("-o", "required: the output folder (dvp sweep SPEC.toml -o DIR)");
  check_summary_target(args.summary_md);
  pipeline::SweepOptions options;
  options.out_dir = args.out;
  options.jobs = args.jobs;
  options.resume = args.resume;
  options.worst = args.worst;
  std::tie(options.shard_index, options.shard_count) = pipeline::parse_shard(args.shard);
  options.load = args.scenario.load_options();
  ProgressBar bar;
  const auto result =
      pipeline::run_sweep_file(args.spec, options, [&](const pipeline::SweepProgress& p) {
        if (p.stage == "resume") {
          fmt::print(stderr, "sweep: {} of {} runs already done in {}\n", p.done, p.total,
                     escape_control(p.item));
        } else {
          bar.update(p.stage, p.done, p.total, p.item);
        }
      });
  print_summary(result, args.out, args.summary_md);
}

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp sweep experiments/quick.toml -o out/quick",
                     "dvp sweep experiments/safety.toml -o out/safety --jobs 2 --resume",
                     "mpirun -np 4 dvp sweep experiments/safety.toml -o out/safety",
                     "dvp sweep experiments/safety.toml -o out/shard-1 --shard 1/2"});
  auto args = std::make_shared<SweepArgs>();
  add_sweep_options(cmd, *args);
  auto* merge = cmd->add_subcommand("merge", "Combine shard folders of one sweep into one");
  add_merge_options(merge, *args);
  merge->callback([args] { merge_command(*args); });
  cmd->callback([merge, args] {
    if (merge->parsed()) return;
    sweep_command(*args);
  });
}

}  // namespace

const Command kSweepCommand{
    "sweep", "Run every scenario x variant of a sweep spec; results.csv, summary.json, index.html",
    add_options};

}  // namespace dvp::cli
