// dvp golden diff A.png B.png [-o DIFF.png] [--threshold T] [--include-aa]
//                  [--max-mismatched N] [--max-mismatched-fraction F]
//
// Compares two images with the golden comparator (pixelmatch semantics; A plays the
// baseline, faded into the diff image) and prints the mismatched pixel count. Exit 0
// when the count is within the budget (default 0), 1 when not, 2 for bad input.
// `check` and `update` register on the same `golden` subcommand.
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/golden/compare.hpp"
#include "dvp/render/png.hpp"

namespace dvp::cli {
namespace {

std::string summary_line(const golden::Diff& diff, double threshold) {
  const double percent = diff.pixel_count() > 0 ? 100.0 * static_cast<double>(diff.mismatched) /
                                                       static_cast<double>(diff.pixel_count())
                                                 : 0.0;
  std::string line = fmt::format("{} mismatched pixels of {} ({:.4f}%), {} anti-aliased, max delta {:.4f} "
                                 "(as a threshold; allowed {}), budget {}",
                                 diff.mismatched, diff.pixel_count(), percent, diff.anti_aliased,
                                 golden::threshold_of_delta(diff.max_delta), threshold, diff.budget);
  if (diff.identical) line += ", identical";
  return line;
}

void add_diff_command(CLI::App& golden_cmd) {
  auto* cmd = golden_cmd.add_subcommand("diff", "Compare two images; print the mismatched pixel count");
  struct Args {
    std::string a, b, output;
    golden::CompareOptions options;
    std::int64_t max_mismatched = -1;
    double max_fraction = -1.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("a", args->a, "First image (the baseline; faded into the diff image)")->required();
  cmd->add_option("b", args->b, "Second image (the actual picture)")->required();
  cmd->add_option("-o,--output", args->output, "Write the diff image here (PNG)");
  cmd->add_option("--threshold", args->options.threshold, "Per-pixel YIQ threshold, 0..1 (smaller is stricter)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_flag("--include-aa", args->options.include_aa, "Count anti-aliased pixels as mismatches");
  cmd->add_option("--max-mismatched", args->max_mismatched, "Mismatched pixels allowed (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-mismatched-fraction", args->max_fraction, "Fraction of all pixels allowed to mismatch")
      ->check(CLI::Range(0.0, 1.0));
  cmd->callback([args] {
    golden::CompareOptions options = args->options;
    if (args->max_mismatched >= 0) options.max_mismatched_pixels = args->max_mismatched;
    if (args->max_fraction >= 0.0) options.max_mismatched_fraction = args->max_fraction;
    options.want_diff_image = !args->output.empty();
    const render::Image a = render::read_png(args->a);
    const render::Image b = render::read_png(args->b);
    golden::Diff diff;
    try {
      diff = golden::compare(b, a, options);
    } catch (const golden::SizeMismatch& e) {
      throw InputError(fmt::format("{} vs {}", args->a, args->b),
                       fmt::format("image sizes differ: {}x{} against {}x{}", e.baseline_width, e.baseline_height,
                                   e.actual_width, e.actual_height));
    }
    if (diff.diff_image) render::write_png(*diff.diff_image, args->output);
    fmt::print("{}\n", summary_line(diff, options.threshold));
    if (!diff.within_budget) {
      throw CheckFailed(fmt::format("{} vs {}: {} mismatched pixels exceed the budget of {}", args->a, args->b,
                                    diff.mismatched, diff.budget));
    }
  });
}

}  // namespace

void add_golden_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("golden", "Golden-image regression: compare images with baselines");
  cmd->require_subcommand(1);
  add_diff_command(*cmd);
}

}  // namespace dvp::cli
