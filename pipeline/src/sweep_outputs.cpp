// The tables, plots and pages of a sweep (sweep_outputs.hpp).
#include "sweep_outputs.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/pipeline/report.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline::sweep_internal {
namespace fs = std::filesystem;
using reports::SweepRow;

namespace {

// The worst runs, then for each pair of variants the first scenarios they disagree
// on, each way: both runs, the collision and the one that avoided it.
std::vector<std::size_t> runs_with_pages(const std::vector<SweepRow>& rows,
                                         const std::vector<std::string>& variants,
                                         std::size_t most) {
  std::vector<std::size_t> worst = reports::worst_runs(rows, most);
  const auto add = [&](std::size_t r) {
    if (std::find(worst.begin(), worst.end(), r) == worst.end()) worst.push_back(r);
  };
  // Every run with a collision braking would have avoided gets its page (video),
  // as many as the page lists.
  for (const std::size_t r : reports::avoidable_runs(rows, reports::kListedRuns)) add(r);
  for (std::size_t i = 0; i < variants.size(); ++i) {
    for (std::size_t j = 0; j < variants.size(); ++j) {
      if (i == j) continue;
      const auto list = reports::disagreements(rows, variants[i], variants[j]);
      for (std::size_t k = 0; k < list.size() && k < most; ++k) {
        for (const std::size_t r : {list[k].collided, list[k].avoided}) add(r);
      }
    }
  }
  return worst;
}

// The `worst` runs by score, the runs with a collision braking would have avoided, and
// the first `worst` scenarios each pair of variants disagrees on, simulated again and written
// through the report pipeline as use-case pages (video, plots, key frames) beside index.html:
// DIR/run-<index>.html. A run that comes out different from its row (merge given other --weights
// than the shards had) is an error, not a page that contradicts the table.
std::map<std::size_t, std::string> write_worst_pages(
    const fs::path& dir, const std::vector<SweepRow>& rows,
    const std::vector<std::string>& variants, const std::map<std::string, fs::path>& files,
    const std::vector<std::vector<std::string>>& overrides, const SweepOptions& options,
    const SweepProgressFn& progress) {
  std::map<std::size_t, std::string> links;
  const std::vector<std::size_t> worst = runs_with_pages(rows, variants, options.worst);
  ReportOptions report;
  report.out_dir = dir;
  report.back_label = "the sweep";
  std::size_t k = 0;
  for (const std::size_t w : worst) {
    const SweepRow& row = rows[w];
    record::LoadOptions load = options.load;
    load.overrides = overrides[w];
    const fs::path& file = files.at(row.scenario);
    const record::RunRecord record = sim::simulate(record::load_scenario(file, load), {1});
    if (!(record.outcome.score == row.score)) {
      throw InputError(
          file.string(),
          fmt::format("run {} ({} {}) scores {} now, {} in the sweep: give the same "
                      "--weights and --max-work as the sweep had",
                      row.index, row.scenario, row.variant, record.outcome.score, row.score));
    }
    const std::string stem = fmt::format("run-{}", row.index);
    report.variant = row.variant;
    if (!overrides[w].empty())
      report.variant += ": " + fmt::format("{}", fmt::join(overrides[w], ", "));
    report_use_case(record, file.string(), stem, report);
    links[row.index] = stem + ".html";
    if (progress)
      progress({"page", ++k, worst.size(), fmt::format("{} {}", row.scenario, row.variant)});
  }
  return links;
}

}  // namespace

void write_outputs(const fs::path& dir, const std::string& name,
                   const std::vector<std::string>& variants,
                   const std::map<std::string, fs::path>& files,
                   const std::vector<std::vector<std::string>>& overrides,
                   const SweepOptions& options, SweepResult& result,
                   const SweepProgressFn& progress) {
  result.summary = reports::summarize_sweep(name, variants, result.rows);
  const auto links =
      write_worst_pages(dir, result.rows, variants, files, overrides, options, progress);
  write_file_atomically(dir / "results.csv", reports::sweep_csv(result.rows));
  write_file_atomically(dir / "summary.json", reports::sweep_summary_json(result.summary));
  write_file_atomically(dir / reports::kCollisionRatePlot,
                        reports::collision_rate_svg(result.summary));
  write_file_atomically(dir / reports::kHaltingCostPlot,
                        reports::halting_cost_svg(result.summary, result.rows));
  write_file_atomically(dir / "index.html",
                        reports::sweep_page(result.summary, result.rows, options.worst, links));
}

}  // namespace dvp::pipeline::sweep_internal
