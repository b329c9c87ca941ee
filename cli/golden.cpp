// dvp golden diff A.png B.png [-o DIFF.png] [--threshold T] [--include-aa]
//                  [--max-mismatched N] [--max-mismatched-fraction F]
//   Compares two images with the golden comparator (pixelmatch semantics; A plays the
//   baseline, faded into the diff image) and prints the mismatched pixel count. Exit 0
//   when the count is within the budget (default 0), 1 when not, 2 for bad input.
// dvp golden check [-o DIR] [--junit FILE] [--summary-md FILE] [--manifest FILE] [CASE...]
//   Renders every manifest case, compares it with its baseline, writes actual and diff
//   images of failures and DIR/golden.html (and JUnit XML, a Markdown summary for CI);
//   exit 1 when any case does not pass.
// dvp golden update [--missing-only] [--manifest FILE] [CASE...]
//   The only way baselines change: rewrites those that are missing or (without
//   --missing-only) fail their tolerance, lists what changed, never touches the rest.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/golden/check.hpp"
#include "dvp/golden/compare.hpp"
#include "dvp/pipeline/golden_run.hpp"
#include "option_checks.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {
namespace {

std::string summary_line(const golden::Diff& diff, double threshold) {
  const double percent = diff.pixel_count() > 0 ? 100.0 * static_cast<double>(diff.mismatched) /
                                                      static_cast<double>(diff.pixel_count())
                                                : 0.0;
  std::string line = fmt::format(
      "{} mismatched pixels of {} ({:.4f}%), {} anti-aliased, max delta {:.4f} "
      "(as a threshold; allowed {}), budget {}",
      diff.mismatched, diff.pixel_count(), percent, diff.anti_aliased,
      golden::threshold_of_delta(diff.max_delta), threshold, diff.budget);
  if (diff.identical) line += ", identical";
  return line;
}

void add_golden_diff(CLI::App& golden_cmd) {
  auto* cmd =
      golden_cmd.add_subcommand("diff", "Compare two images; print the mismatched pixel count");
  set_examples(cmd, {"dvp golden diff step40.png step40-gl.png -o diff.png",
                     "dvp golden diff step40.png step40-gl.png --max-mismatched-fraction 0.01"});
  struct Args {
    std::string a, b, output;
    golden::CompareOptions options;
    std::int64_t max_mismatched = -1;
    double max_fraction = -1.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("a", args->a, "First image (the baseline; faded into the diff image)")
      ->required();
  cmd->add_option("b", args->b, "Second image (the actual picture)")->required();
  cmd->add_option("-o,--output", args->output, "Write the diff image here (PNG)");
  cmd->add_option("--threshold", args->options.threshold,
                  "Per-pixel YIQ threshold, 0..1 (smaller is stricter)")
      ->check(finite_number(0.0, 1.0))
      ->capture_default_str();
  cmd->add_flag("--include-aa", args->options.include_aa,
                "Count anti-aliased pixels as mismatches");
  cmd->add_option("--max-mismatched", args->max_mismatched, "Mismatched pixels allowed (default 0)")
      ->check(whole_number(std::int64_t{0}));
  cmd->add_option("--max-mismatched-fraction", args->max_fraction,
                  "Fraction of all pixels allowed to mismatch")
      ->check(finite_number(0.0, 1.0));
  cmd->callback([args] {
    pipeline::ImageDiffOptions options{args->a, args->b, args->output, args->options};
    if (args->max_mismatched >= 0) options.compare.max_mismatched_pixels = args->max_mismatched;
    if (args->max_fraction >= 0.0) options.compare.max_mismatched_fraction = args->max_fraction;
    const golden::Diff diff = pipeline::diff_images(options);
    fmt::print("{}\n", summary_line(diff, options.compare.threshold));
    if (!diff.within_budget) {
      throw CheckFailed(fmt::format("{} vs {}: {} mismatched pixels exceed the budget of {}",
                                    args->a, args->b, diff.mismatched, diff.budget));
    }
  });
}

struct ManifestArgs {
  std::string manifest;
  std::vector<std::string> cases;
};

// The manifest named by --manifest (default: the tree's) and the cases chosen.
pipeline::CaseSelection case_selection(const ManifestArgs& args) {
  return {args.manifest.empty() ? tree_in_use().manifest() : std::filesystem::path(args.manifest),
          args.cases};
}

void add_manifest_options(CLI::App& cmd, ManifestArgs& args) {
  cmd.add_option("--manifest", args.manifest,
                 "Golden manifest (default: golden/manifest.toml of the checkout around the "
                 "current folder, else the built-in one)");
  cmd.add_option(
      "cases", args.cases,
      "Cases to use: ids (cairo/fig1_two_mevs/step-0040), id prefixes (cairo, gl/fig1_two_mevs) or "
      "scenario names; default all");
}

void add_golden_check(CLI::App& golden_cmd) {
  auto* cmd = golden_cmd.add_subcommand(
      "check", "Render every manifest case and compare it with its baseline");
  set_examples(cmd, {"dvp golden check", "dvp golden check -o out/golden --junit out/golden.xml"});
  struct Args {
    ManifestArgs manifest;
    std::string output;
    std::string junit;
    std::string summary_md;
  };
  auto args = std::make_shared<Args>();
  add_manifest_options(*cmd, args->manifest);
  cmd->add_option("-o,--output", args->output,
                  "Folder for actual and diff images of failures and golden.html");
  cmd->add_option("--junit", args->junit,
                  "Write the verdicts as JUnit XML (one testcase per case) for CI");
  cmd->add_option(
      "--summary-md", args->summary_md,
      "Write a Markdown table (failing cases first, diff images inline) for a CI job summary");
  cmd->callback([args] {
    const pipeline::GoldenCheckResult checked = pipeline::run_golden_check(
        {case_selection(args->manifest), args->output, args->junit, args->summary_md});
    const golden::CheckReport& report = checked.report;
    for (const auto& o : report.outcomes) {
      if (o.status == golden::CaseStatus::kPass) {
        fmt::print("pass    {}  ({} mismatched, budget {})\n", escape_control(o.golden_case.id),
                   o.diff ? o.diff->mismatched : 0, o.diff ? o.diff->budget : 0);
      } else {
        fmt::print("{}\n", escape_control(golden::failure_text(o, report.version_differences)));
      }
    }
    fmt::print("{}\n", report.summary());
    if (!checked.page.empty()) fmt::print("report: {}\n", escape_control(checked.page.string()));
    if (!report.passed())
      throw CheckFailed(fmt::format("golden check failed: {}", report.summary()));
  });
}

void add_golden_update(CLI::App& golden_cmd) {
  auto* cmd = golden_cmd.add_subcommand("update",
                                        "Re-bless baselines: write those that are missing or fail "
                                        "their tolerance (never the others)");
  set_examples(cmd, {"dvp golden update", "dvp golden update --missing-only"});
  struct Args {
    ManifestArgs manifest;
    bool missing_only = false;
  };
  auto args = std::make_shared<Args>();
  add_manifest_options(*cmd, args->manifest);
  cmd->add_flag("--missing-only", args->missing_only, "Only write baselines that do not exist yet");
  cmd->callback([args] {
    const pipeline::GoldenUpdateResult updated =
        pipeline::run_golden_update({case_selection(args->manifest), args->missing_only});
    const golden::UpdateReport& report = updated.report;
    for (const auto& c : report.changed) {
      fmt::print("wrote   {}  {}  ({})\n", escape_control(c.id),
                 escape_control(c.baseline.string()), escape_control(c.reason));
    }
    for (const auto& e : report.errors) fmt::print("ERROR   {}\n", escape_control(e));
    fmt::print("{} baselines written, {} unchanged, {} errors{}\n", report.changed.size(),
               report.unchanged.size(), report.errors.size(),
               report.changed.empty()
                   ? ""
                   : fmt::format("; versions recorded in {}",
                                 escape_control(updated.versions_file.string())));
    if (!report.errors.empty())
      throw CheckFailed(
          fmt::format("golden update: {} cases failed to render", report.errors.size()));
  });
}

void add_options(CLI::App* cmd) {
  cmd->require_subcommand(1);
  set_examples(cmd, {"dvp golden check", "dvp golden diff baseline.png actual.png -o diff.png"});
  add_golden_diff(*cmd);
  add_golden_check(*cmd);
  add_golden_update(*cmd);
}

}  // namespace

const Command kGoldenCommand{"golden", "Golden-image regression: compare images with baselines",
                             add_options};

}  // namespace dvp::cli
