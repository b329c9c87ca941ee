// Running a sweep (pipeline/sweep.hpp): this shard's runs, those --resume finds done
// skipped, the rest a chunk at a time over threads and ranks, each kept in DIR/runs as
// it finishes; then the tables and pages.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/pipeline/batch.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/pipeline/sweep.hpp"
#include "dvp/sim/simulator.hpp"
#include "make_dir.hpp"
#include "sweep_folder.hpp"
#include "sweep_outputs.hpp"
#include "sweep_plan.hpp"
#include "sweep_rows.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;
using reports::SweepRow;

namespace {

using namespace sweep_internal;

// This shard's runs in the sweep's order, a row for each once it is run or resumed, and
// the positions in `mine` still to run.
struct ShardRuns {
  std::vector<const PlannedRun*> mine;
  std::vector<std::optional<SweepRow>> rows;
  std::vector<std::size_t> todo;
};

// The sources and runs of the sweep. Bad input (two scenarios of one name, an override
// a scenario refuses) is found before sweep.json and runs/ are written; a folder this
// sweep made for its generated scenarios goes with it.
void plan_sweep(const SweepSpec& spec, const SweepOptions& options, const SweepProgressFn& progress,
                std::vector<Source>& sources, std::vector<PlannedRun>& runs) {
  std::error_code ec;
  const bool existed = fs::exists(options.out_dir, ec);
  sources = sweep_sources(spec, options, progress);
  try {
    runs = plan_runs(spec, sources, options);
  } catch (const InputError&) {
    if (ranks().primary() && !existed) fs::remove_all(options.out_dir, ec);
    throw;
  }
}

// This shard's runs. With --resume rank 0 reads back the ones already done, and the
// other ranks (perhaps on machines without that disk) take its list of what is left,
// or its refusal, so all run the same batch or stop with the same line. Rank 0 also
// writes sweep.json and clears runs/ of other runs.
ShardRuns shard_runs(const SweepSpec& spec, const std::vector<Source>& sources,
                     const std::vector<PlannedRun>& runs, const std::string& inputs,
                     const SweepOptions& options) {
  ShardRuns shard;
  for (const auto& r : runs) {
    if (r.index % options.shard_count != options.shard_index) continue;
    shard.mine.push_back(&r);
    shard.rows.emplace_back();
  }
  check_on_rank_zero([&] {
    for (std::size_t m = 0; m < shard.mine.size(); ++m) {
      if (options.resume) {
        shard.rows[m] =
            resumed_row(run_file(options.out_dir, shard.mine[m]->index), *shard.mine[m], inputs);
        if (shard.rows[m]) continue;
      }
      shard.todo.push_back(m);
    }
    make_dir(options.out_dir);
    make_dir(options.out_dir / "runs");
    write_file_atomically(options.out_dir / "sweep.json",
                          manifest_json(spec, sources, runs, inputs).dump(1) + "\n");
    remove_stale_runs(options.out_dir, shard.mine);
  });
  if (ranks().size > 1) {
    nlohmann::json left = shard.todo;
    shard.todo =
        nlohmann::json::parse(allgather(left.dump()).front()).get<std::vector<std::size_t>>();
  }
  return shard;
}

// Runs shard.todo[first, first + n) of `scenarios` (loaded in todo's order) on the
// threads and ranks, and fills their rows. Rank 0 keeps each finished run on disk: its
// own as they finish, the others' after the chunk.
void run_chunk(ShardRuns& shard, const std::vector<record::Scenario>& scenarios, std::size_t first,
               std::size_t n, const std::string& inputs, const SweepOptions& options,
               const SweepProgressFn& progress, std::size_t& finished) {
  const bool primary = ranks().primary();
  BatchOptions b;
  b.jobs = options.jobs;
  b.first = first;
  std::vector<bool> written(n, false);
  const auto keep = [&](std::size_t i, const std::string& text) {
    const PlannedRun& r = *shard.mine[shard.todo[first + i]];
    write_file_atomically(run_file(options.out_dir, r.index), run_file_text(text, inputs));
    written[i] = true;
    if (progress)
      progress({"run", ++finished, shard.mine.size(),
                fmt::format("{} {}", r.source->name, r.variant->name)});
  };
  const std::vector<std::string> texts = run_batch(
      n, b,
      [&](std::size_t i) {
        const PlannedRun& r = *shard.mine[shard.todo[first + i]];
        const auto start = std::chrono::steady_clock::now();
        const record::RunRecord record = sim::simulate(scenarios[first + i], {1});
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return row_json(row_of(r.index, r.source->name, r.variant->name, record, wall), r.overrides)
            .dump();
      },
      [&](std::size_t i, const std::string& text) {
        if (primary) keep(i, text);
      });
  for (std::size_t i = 0; i < n; ++i) {
    shard.rows[shard.todo[first + i]] = row_from_json(nlohmann::json::parse(texts[i]));
    if (primary && !written[i]) keep(i, texts[i]);
  }
}

// Every run of shard.todo, in chunks, so rank 0 has every rank's finished runs on disk
// (for --resume) after each.
void run_todo(const SweepSpec& spec, ShardRuns& shard, std::size_t resumed,
              const std::string& inputs, const SweepOptions& options,
              const SweepProgressFn& progress) {
  // Every scenario x variant to run is loaded first, so a bad override is reported
  // before anything runs (and always the same one, on every rank).
  std::vector<record::Scenario> scenarios;
  scenarios.reserve(shard.todo.size());
  for (const std::size_t m : shard.todo)
    scenarios.push_back(load_run(spec, *shard.mine[m], options.load));
  if (resumed > 0 && progress)
    progress({"resume", resumed, shard.mine.size(), options.out_dir.string()});

  const std::size_t chunk =
      std::max<std::size_t>(64, 16 * static_cast<std::size_t>(ranks().size) *
                                    static_cast<std::size_t>(worker_count(options.jobs, 1 << 20)));
  std::size_t finished = resumed;
  for (std::size_t first = 0; first < shard.todo.size(); first += chunk) {
    const std::size_t n = std::min(chunk, shard.todo.size() - first);
    run_chunk(shard, scenarios, first, n, inputs, options, progress, finished);
  }
}

// Rank 0: the shard's rows into `result` and every output written.
void write_shard_outputs(const SweepSpec& spec, const std::vector<Source>& sources,
                         const ShardRuns& shard, const SweepOptions& options, SweepResult& result,
                         const SweepProgressFn& progress) {
  std::vector<std::vector<std::string>> overrides;
  for (std::size_t m = 0; m < shard.mine.size(); ++m) {
    result.rows.push_back(*shard.rows[m]);
    overrides.push_back(shard.mine[m]->overrides);
  }
  std::vector<std::string> variants;
  for (const auto& v : spec.variants) variants.push_back(v.name);
  std::map<std::string, fs::path> files;
  for (const auto& src : sources) files[src.name] = src.file;
  write_outputs(options.out_dir, spec.name, variants, files, overrides, options, result, progress);
}

}  // namespace

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  std::size_t i = 0, n = 0;
  char slash = 0;
  std::istringstream in(text);
  std::string rest;
  if (text.find_first_not_of("0123456789/") != std::string::npos || !(in >> i >> slash >> n) ||
      slash != '/' || (in >> rest) || n < 1 || i > n || n > 100000) {
    throw InputError("--shard",
                     fmt::format("expected i/n with 1 <= i <= n <= 100000, got '{}'", text));
  }
  // Shards count from 1, as Playwright's, Jest's and Vitest's --shard do.
  if (i == 0)
    throw InputError("--shard",
                     fmt::format("shards count from 1 (1/{} is the first), got '{}'", n, text));
  return {i - 1, n};
}

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options,
                      const SweepProgressFn& progress) {
  // --resume is refused before anything is generated into DIR.
  const std::string inputs = inputs_digest(spec, options);
  if (options.resume) check_on_rank_zero([&] { check_resumable(options.out_dir, inputs); });
  std::vector<Source> sources;
  std::vector<PlannedRun> runs;
  plan_sweep(spec, options, progress, sources, runs);
  SweepResult result;
  result.total = runs.size();
  ShardRuns shard = shard_runs(spec, sources, runs, inputs, options);
  result.resumed = shard.mine.size() - shard.todo.size();
  run_todo(spec, shard, result.resumed, inputs, options, progress);
  result.done = shard.todo.size();
  if (!ranks().primary()) return result;  // its rows of runs rank 0 resumed are not read here
  write_shard_outputs(spec, sources, shard, options, result, progress);
  return result;
}

SweepResult run_sweep_file(const fs::path& spec_file, const SweepOptions& options,
                           const SweepProgressFn& progress) {
  return run_sweep(load_sweep_spec(spec_file), options, progress);
}

}  // namespace dvp::pipeline
