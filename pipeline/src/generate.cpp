#include "dvp/pipeline/generate.hpp"

#include <fmt/format.h>

#include <system_error>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/sim/generate.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

GenerateSummary generate_scenarios(const GenerateOptions& options,
                                   const std::function<void(const GeneratedFile&)>& written) {
  if (options.count < 1 || options.count > kMaxCount) {
    throw InputError("--count", fmt::format("expected a whole number in 1..{}, got {}", kMaxCount, options.count));
  }
  std::error_code ec;
  if (fs::exists(options.out_dir, ec) && !fs::is_directory(options.out_dir, ec)) {
    throw InputError(options.out_dir.string(), "cannot write scenarios: exists and is not a folder");
  }
  fs::create_directories(options.out_dir, ec);
  if (!fs::is_directory(options.out_dir, ec)) {
    throw InputError(options.out_dir.string(), fmt::format("cannot create the output folder: {}", ec.message()));
  }
  const std::uint64_t max_candidates = options.keep_trivial ? options.count : options.max_candidates_per_file * options.count;
  GenerateSummary summary;
  while (summary.written < options.count) {
    if (summary.candidates == max_candidates) {
      throw InputError("--count",
                       fmt::format("only {} of {} candidates scored {} or more (seed {}); ask for fewer files or "
                                   "use --keep-trivial",
                                   summary.written, summary.candidates, options.trivial_score, options.seed));
    }
    const std::uint64_t index = summary.candidates++;
    const sim::GeneratedScenario g = sim::generate_scenario(options.seed, index);
    GeneratedFile out{options.out_dir / (g.scenario.name + ".toml"), index, false, 0.0};
    if (!options.keep_trivial) {
      // One thread: candidates are small, and the score does not depend on it.
      out.scored = true;
      out.score = sim::simulate(g.scenario, {1}).outcome.score;
      if (out.score < options.trivial_score) {
        ++summary.skipped;
        continue;
      }
    }
    write_file_atomically(out.file, g.toml_text);
    ++summary.written;
    if (written) written(out);
  }
  return summary;
}

}  // namespace dvp::pipeline
