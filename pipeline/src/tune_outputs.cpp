// The files `dvp tune` leaves in its folder (tune_outputs.hpp).
#include "tune_outputs.hpp"

#include <fmt/format.h>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/whole_file.hpp"
#include "run_inputs.hpp"
#include "tune_objective.hpp"

namespace dvp::pipeline::tune_outputs {
namespace fs = std::filesystem;

namespace {

std::string weights_header(const TuneSpec& spec, const TuneSetup& setup, const TuneOutcome& out) {
  std::string names;
  for (const auto& w : spec.weights) names += (names.empty() ? "" : ", ") + w.name;
  return fmt::format(
      "# Cost weights tuned by `dvp tune` (IV.B meta-optimisation; docs/tuning.md).\n"
      "# spec {} ({}), method {}, seed {}, budget {} training runs ({} weight sets scored on {} "
      "training and {} "
      "validation scenarios)\n"
      "# training objective (IV.B.2 score per run): start {:.6g}, tuned {:.6g}\n"
      "# validation objective: start {:.6g}, tuned {:.6g}; MEV collisions in {} / {} (start) and "
      "{} / {} (tuned) runs\n"
      "# paper checks on validation use-cases: start {} / {}, tuned {} / {}\n"
      "# tuned: {}\n\n",
      spec.file.string(), spec.name, method_name(out.method), setup.seed, setup.budget,
      out.evaluations, setup.n_train, setup.n_validation, out.train_start, out.train_best,
      out.validation_start, out.validation_best, out.validation_collided_start, out.validation_runs,
      out.validation_collided_best, out.validation_runs, out.checks_passed_start, out.checks_total,
      out.checks_passed_best, out.checks_total, names);
}

// The page, with the trace of every method whose progress file is in `dir`.
reports::TunePage tune_page(const fs::path& dir, const TuneSpec& spec, const TuneSetup& setup,
                            const TuneOutcome& out, const ValidationRows& scores) {
  reports::TunePage page;
  page.title = fmt::format("dvp tune: {}", spec.name);
  page.spec = spec.file.string();
  page.summary = fmt::format(
      "Last run: {}, seed {}, budget {} training runs ({} weight sets, {} training and {} "
      "validation scenarios){}.",
      method_name(out.method), setup.seed, setup.budget, out.evaluations, setup.n_train,
      setup.n_validation,
      out.method == TuneMethod::kTwiddle
          ? (out.converged ? "; Twiddle converged" : "; Twiddle did not converge")
          : "");
  for (const char* m : {"twiddle", "ga", "cmaes", "random"}) {
    const fs::path f = dir / fmt::format("progress_{}.csv", m);
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) continue;
    page.traces.push_back(
        {m, reports::parse_tune_progress_csv(read_whole_file(f, "progress"), f.string())});
  }
  page.scores = {scores.best, scores.start};
  for (const auto& w : spec.weights) {
    page.weights.push_back({w.name,
                            {tune_objective::tuned_value(out.best, w.name),
                             tune_objective::tuned_value(setup.start, w.name)}});
  }
  return page;
}

}  // namespace

void write_tune_outputs(const fs::path& dir, const TuneSpec& spec, const TuneSetup& setup,
                        const TuneOutcome& out, const std::vector<reports::TuneProgressRow>& rows,
                        const ValidationRows& scores) {
  const std::string progress_text = reports::tune_progress_csv(rows);
  write_file_atomically(dir / "progress.csv", progress_text);
  write_file_atomically(dir / fmt::format("progress_{}.csv", method_name(out.method)),
                        progress_text);
  write_file_atomically(dir / "weights.toml",
                        weights_header(spec, setup, out) + parameters_toml(out.best));
  write_file_atomically(dir / "index.html",
                        reports::tune_index_html(tune_page(dir, spec, setup, out, scores)));
}

}  // namespace dvp::pipeline::tune_outputs
