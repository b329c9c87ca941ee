#pragma once
// `dvp sweep SPEC.toml -o DIR` as a library call: every scenario x variant of a sweep
// spec (README "Sweeps"), run on worker threads in a fixed order, tabulated by
// reports/sweep.hpp into DIR/results.csv, summary.json and index.html. Each finished
// run is also kept as DIR/runs/<index>.json so --resume skips it and `dvp sweep merge`
// can combine shard folders.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dvp/reports/sweep.hpp"
#include "dvp/sim/scenario.hpp"

namespace dvp::pipeline {

struct SweepVariant {
  std::string name;
  std::vector<std::string> overrides;  // PATH=VALUE, as --set
};

struct SweepSpec {
  std::filesystem::path file;
  std::string name;
  std::vector<std::filesystem::path> scenarios;  // the files and globs resolved, sorted
  std::optional<std::uint64_t> generate_count;
  std::uint64_t generate_seed = 0;
  std::vector<SweepVariant> variants;  // in spec order
};

// Reads and validates a spec; InputError ("SPEC:LINE:COL: problem") for bad TOML, unknown
// keys, wrong types, a glob or file that matches nothing, no scenarios, no variants.
SweepSpec load_sweep_spec(const std::filesystem::path& file);
SweepSpec parse_sweep_spec(const std::string& toml_text, const std::filesystem::path& file);

struct SweepOptions {
  std::filesystem::path out_dir;
  int jobs = 0;  // worker threads, 0: all cores
  bool resume = false;
  std::size_t shard_index = 0;
  std::size_t shard_count = 1;
  sim::LoadOptions load;  // --weights, --max-work, --set (before the variant's overrides)
};

struct SweepResult {
  std::size_t total = 0;    // runs in the whole sweep
  std::size_t done = 0;     // run now
  std::size_t resumed = 0;  // taken from DIR/runs
  std::vector<reports::SweepRow> rows;  // this shard's, in order
  reports::SweepSummary summary;
};

// `progress` gets one line per finished run ("sweep: [k/N] scenario variant: score S").
SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options,
                      const std::function<void(const std::string&)>& progress);

// Combines shard folders into `out_dir`; InputError when they are of different sweeps,
// overlap, or leave runs out.
SweepResult merge_sweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir);

// "i/n" with 0 <= i < n; InputError naming --shard otherwise.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

}  // namespace dvp::pipeline
