#pragma once
// `dvp sweep SPEC.toml -o DIR` as a library call: every scenario x variant of a sweep
// spec (docs/sweeps.md), run on worker threads and, under mpirun, over the ranks
// (batch.hpp) in a fixed order, tabulated by reports/sweep.hpp into DIR/results.csv,
// summary.json and index.html, with the worst runs as use-case pages (video, plots)
// beside it. Each finished run is also kept as DIR/runs/<index>.json so --resume skips
// it and `dvp sweep merge` can combine shard folders. Under mpirun rank 0 writes
// everything; the other ranks only simulate.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/generate.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/reports/sweep.hpp"

namespace dvp::pipeline {

// Scenarios x variants: a larger sweep is refused when its spec is read (as many as
// --shard can split, and far more than any experiment here needs).
inline constexpr std::uint64_t kMaxSweepRuns = 100000;

struct SweepVariant {
  std::string name;
  std::vector<std::string> overrides;  // PATH=VALUE, as --set
};

struct SweepSpec {
  std::filesystem::path file;
  std::string text;  // the spec's bytes (part of what --resume checks is unchanged)
  std::string name;
  std::vector<std::filesystem::path> scenarios;  // the files and globs resolved, sorted
  std::optional<std::uint64_t> generate_count;
  std::uint64_t generate_seed = 0;
  record::GeneratorStyle generate_style = record::GeneratorStyle::kDefault;  // [generate] style
  std::vector<SweepVariant> variants;                                        // in spec order
};

// Reads and validates a spec; InputError ("SPEC:LINE:COL: problem") for bad TOML, unknown
// keys, wrong types, a glob or file that matches nothing, no scenarios, no variants, more
// than kMaxSweepRuns runs.
SweepSpec load_sweep_spec(const std::filesystem::path& file);
SweepSpec parse_sweep_spec(const std::string& toml_text, const std::filesystem::path& file);

struct SweepOptions {
  std::filesystem::path out_dir;
  int jobs = 0;  // worker threads, 0: all cores
  bool resume = false;
  std::size_t shard_index = 0;
  std::size_t shard_count = 1;
  std::size_t worst = 5;     // runs shown as use-case pages (highest score first); 0: none
  record::LoadOptions load;  // --weights, --max-work, --set (before the variant's overrides)
};

struct SweepResult {
  std::size_t total = 0;                // runs in the whole sweep
  std::size_t done = 0;                 // run now
  std::size_t resumed = 0;              // taken from DIR/runs
  std::vector<reports::SweepRow> rows;  // this shard's, in order
  reports::SweepSummary summary;
};

// Where a sweep is, for a progress bar or plain lines: `done` of `total` in a stage.
struct SweepProgress {
  std::string stage;  // "generate" (scenarios kept), "resume" (runs found done), "run", "page"
  std::size_t done = 0;
  std::size_t total = 0;
  std::string item;  // the last one: a scenario, "scenario variant", or the folder
};
using SweepProgressFn = std::function<void(const SweepProgress&)>;

// `progress` is called on rank 0 only, one call at a time.
SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options,
                      const SweepProgressFn& progress = {});
// `dvp sweep SPEC.toml`: load_sweep_spec(spec_file), then run_sweep.
SweepResult run_sweep_file(const std::filesystem::path& spec_file, const SweepOptions& options,
                           const SweepProgressFn& progress = {});

// Combines shard folders into options.out_dir (and draws the worst runs' pages with
// options.load, which must be what the shards had); InputError when they are of
// different sweeps, overlap, or leave runs out.
SweepResult merge_sweeps(const std::vector<std::filesystem::path>& dirs,
                         const SweepOptions& options, const SweepProgressFn& progress = {});

// A run file (DIR/runs/<k>.json): the run's row and overrides, and the digest of the
// inputs of the sweep that ran it. The file carries a digest of all that too: InputError
// naming `where` for text that is not a run file or does not match its digest (edited
// since dvp wrote it).
struct SweepRunFile {
  reports::SweepRow row;
  std::vector<std::string> overrides;
  std::string inputs;
};
SweepRunFile parse_sweep_run_file(const std::string& text, const std::string& where);

// "i/n" with 1 <= i <= n, as the zero-based shard index i - 1 and n; InputError naming
// --shard otherwise.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

}  // namespace dvp::pipeline
