#include "dvp/pipeline/generate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <optional>
#include <system_error>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/staged_folder.hpp"
#include "dvp/pipeline/batch.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/record/generate.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

namespace {

// The files go into a staging folder and appear in `dir` together once all are written
// (staged_folder.hpp), so a failure part-way leaves no partial set.
void make_out_dir(const fs::path& dir, std::optional<StagedFolder>& staged) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(dir.string(), "cannot write scenarios: exists and is not a folder");
  }
  staged.emplace(dir, StagedFolder::Mode::kMerge);
}

}  // namespace

GenerateSummary generate_scenarios(const GenerateOptions& options,
                                   const std::function<void(const GeneratedFile&)>& written) {
  if (options.count < 1 || options.count > kMaxCount) {
    throw InputError("--count", fmt::format("expected a whole number in 1..{}, got {}", kMaxCount,
                                            options.count));
  }
  const bool primary = ranks().primary();
  std::optional<StagedFolder> staged;
  if (primary) make_out_dir(options.out_dir, staged);
  const std::uint64_t max_candidates =
      options.keep_trivial ? options.count : options.max_candidates_per_file * options.count;
  // Candidates are scored a batch at a time, enough to keep every core and rank busy;
  // they are then taken in index order, so the files kept do not depend on the batch.
  const std::uint64_t batch =
      options.keep_trivial ? options.count
                           : static_cast<std::uint64_t>(std::max(
                                 16, 4 * worker_count(options.jobs, 1 << 20) * ranks().size));
  GenerateSummary summary;
  while (summary.written < options.count) {
    if (summary.candidates == max_candidates) {
      throw InputError(
          "--count",
          fmt::format(
              "only {} of {} candidates scored {} or more (seed {}); ask for fewer files or "
              "use --keep-trivial",
              summary.written, summary.candidates, options.trivial_score, options.seed));
    }
    const std::uint64_t first = summary.candidates;
    const std::uint64_t n = std::min(batch, max_candidates - first);
    // Each candidate drawn once: simulated from here, and written from here.
    std::vector<record::GeneratedScenario> drawn;
    drawn.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i)
      drawn.push_back(record::generate_scenario(options.seed, first + i, options.style));
    std::vector<std::string> scores;
    if (!options.keep_trivial) {
      BatchOptions b;
      b.jobs = options.jobs;
      b.first = first;
      // Shortest round-trip text: the score arrives on every rank bit for bit.
      scores = run_batch(n, b, [&](std::size_t i) {
        const record::Scenario paper = record::generated_under(drawn[i], record::Profile::kPaper);
        return fmt::format("{}", sim::simulate(paper, {1}).outcome.score);
      });
    }
    for (std::uint64_t i = 0; i < n && summary.written < options.count; ++i) {
      ++summary.candidates;
      const record::GeneratedScenario& g = drawn[i];
      GeneratedFile out{options.out_dir / (g.scenario.name + ".toml"), first + i, false, 0.0,
                        g.toml_text};
      if (!options.keep_trivial) {
        out.scored = true;
        std::from_chars(scores[i].data(), scores[i].data() + scores[i].size(), out.score);
        if (out.score < options.trivial_score) {
          ++summary.skipped;
          continue;
        }
      }
      if (staged) {
        try {
          write_file_atomically(staged->path() / out.file.filename(), out.toml_text);
        } catch (const InputError&) {
          staged->rethrow_naming_target();
        }
      }
      ++summary.written;
      if (written) written(out);
    }
  }
  if (staged) staged->commit();
  return summary;
}

}  // namespace dvp::pipeline
