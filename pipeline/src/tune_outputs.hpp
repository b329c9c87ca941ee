#pragma once
// What `dvp tune` writes at the end (pipeline/tune.hpp): DIR/progress.csv and
// progress_<method>.csv, weights.toml with a header that tells how it was tuned, and
// index.html with every method's trace in the folder.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "dvp/pipeline/tune.hpp"
#include "dvp/reports/tune_page.hpp"

namespace dvp::pipeline::tune_outputs {

// How the run was set up, as the outputs tell it.
struct TuneSetup {
  std::uint64_t seed = 0;
  std::size_t budget = 0;
  std::size_t n_train = 0;
  std::size_t n_validation = 0;
  record::Parameters start;
};

// The scores of the tuned and the start weights on the validation set.
struct ValidationRows {
  reports::TuneScore best;
  reports::TuneScore start;
};

void write_tune_outputs(const std::filesystem::path& dir, const TuneSpec& spec,
                        const TuneSetup& setup, const TuneOutcome& out,
                        const std::vector<reports::TuneProgressRow>& rows,
                        const ValidationRows& scores);

}  // namespace dvp::pipeline::tune_outputs
