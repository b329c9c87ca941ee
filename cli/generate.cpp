// dvp generate --count N --seed S -o DIR [--keep-trivial]
// Random scenario files (IV.B.1) that `dvp run` accepts; trivial ones (almost no cost at
// the first attempt) are skipped unless --keep-trivial (pipeline/generate.hpp).
#include "dvp/pipeline/generate.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "commands.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "option_checks.hpp"

namespace dvp::cli {

namespace {

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp generate --count 10 --seed 5 -o generated",
                     "dvp generate --style dense --count 10 --seed 5 -o dense"});
  struct Args {
    std::uint64_t count = 10;
    std::uint64_t seed = 0;
    std::string out;
    bool keep_trivial = false;
    int jobs = 0;
    std::string style = "default";
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--count", args->count, "How many scenario files to write")
      ->check(whole_number(1, static_cast<std::int64_t>(pipeline::kMaxCount)))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed,
                  "Seed; candidate i (gen_<seed>_<i>.toml) depends only on it and i")
      ->check(whole_number(0, std::numeric_limits<std::int64_t>::max()))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->out,
                  "Folder to write gen_<seed>_<i>.toml into (created if missing)")
      ->required();
  cmd->add_flag(
      "--keep-trivial", args->keep_trivial,
      fmt::format(
          "Write the first candidates without simulating (default: skip those scoring under {})",
          pipeline::kTrivialScore));
  cmd->add_option("--style", args->style,
                  "default: IV.B.1's traffic (up to 6 vehicles); dense: up to 10, with slow "
                  "traffic and cut-ins (dense_<seed>_<i>.toml; "
                  "docs/scenarios.md#random-scenarios-dvp-generate)")
      ->check(CLI::IsMember({"default", "dense"}))
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs,
                  "Candidates simulated at once, each on one thread (0: all cores)")
      ->check(whole_number(0, 4096))
      ->capture_default_str();
  cmd->callback([args] {
    pipeline::GenerateOptions options;
    options.jobs = args->jobs;
    options.count = args->count;
    options.seed = args->seed;
    options.out_dir = args->out;
    options.keep_trivial = args->keep_trivial;
    options.style = *record::generator_style_named(args->style);
    const bool quiet = pipeline::is_secondary_rank();  // under mpirun rank 0 speaks
    const auto summary =
        pipeline::generate_scenarios(options, [quiet](const pipeline::GeneratedFile& f) {
          if (quiet) return;
          if (f.scored)
            fmt::print("{} score {:.4f}\n", escape_control(f.file.string()), f.score);
          else
            fmt::print("{} (not simulated)\n", escape_control(f.file.string()));
        });
    if (quiet) return;
    if (args->keep_trivial) {
      fmt::print("{} scenarios written, trivial ones kept (seed {})\n", summary.written,
                 args->seed);
    } else {
      fmt::print(
          "{} scenarios written, {} of {} candidates skipped as trivial (score under {}; seed "
          "{})\n",
          summary.written, summary.skipped, summary.candidates, pipeline::kTrivialScore,
          args->seed);
    }
  });
}

}  // namespace

const Command kGenerateCommand{
    "generate", "Write random scenario files (paper IV.B.1), skipping trivial ones", add_options};

}  // namespace dvp::cli
