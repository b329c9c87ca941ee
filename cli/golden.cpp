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

#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/golden/check.hpp"
#include "dvp/golden/compare.hpp"
#include "dvp/golden/manifest.hpp"
#include "dvp/image/png.hpp"
#include "dvp/pipeline/golden_frames.hpp"
#include "dvp/reports/ci_summary.hpp"
#include "dvp/reports/html.hpp"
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

// Two different files are decoded at once, the second on a thread of its own: decoding
// is most of `dvp golden diff`'s time, and the two inflate independently. When both
// files are bad, the first one's error is the one reported, as when decoding in turn.
std::pair<image::Image, std::optional<image::Image>> decode_pair(const std::string& a_bytes,
                                                                 const std::string& a_name,
                                                                 const std::string& b_bytes,
                                                                 const std::string& b_name) {
  if (a_bytes == b_bytes) return {image::decode_png(a_bytes, a_name), std::nullopt};
  std::optional<image::Image> b;
  std::exception_ptr b_error;
  std::exception_ptr a_error;
  image::Image a;
  {
    std::jthread second([&] {
      try {
        b = image::decode_png(b_bytes, b_name);
      } catch (...) {
        b_error = std::current_exception();
      }
    });
    try {
      a = image::decode_png(a_bytes, a_name);
    } catch (...) {
      a_error = std::current_exception();
    }
  }  // joins the second decoder
  if (a_error) std::rethrow_exception(a_error);
  if (b_error) std::rethrow_exception(b_error);
  return {std::move(a), std::move(b)};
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
    golden::CompareOptions options = args->options;
    if (args->max_mismatched >= 0) options.max_mismatched_pixels = args->max_mismatched;
    if (args->max_fraction >= 0.0) options.max_mismatched_fraction = args->max_fraction;
    options.want_diff_image = !args->output.empty();
    if (!args->output.empty() && std::filesystem::path(args->output).extension() != ".png") {
      throw InputError(args->output, "-o must name a .png file (the diff image is a PNG)");
    }
    // Byte-identical files hold identical pixels: the first is decoded (so every check
    // on it runs) and stands for both, which halves the work of the common case.
    const std::string a_bytes = image::read_png_bytes(args->a);
    const std::string b_bytes = image::read_png_bytes(args->b);
    const auto [a, b_decoded] = decode_pair(a_bytes, args->a, b_bytes, args->b);
    const image::Image& b = b_decoded ? *b_decoded : a;
    golden::Diff diff;
    try {
      diff = golden::compare(b, a, options);
    } catch (const golden::SizeMismatch& e) {
      throw InputError(fmt::format("{} vs {}", args->a, args->b),
                       fmt::format("image sizes differ: {}x{} against {}x{}", e.baseline_width,
                                   e.baseline_height, e.actual_width, e.actual_height));
    }
    if (diff.diff_image) image::write_png(*diff.diff_image, args->output);
    fmt::print("{}\n", summary_line(diff, options.threshold));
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

// What check and update both work on: the manifest, the cases chosen on the command
// line, and a renderer that draws them.
struct SelectedCases {
  golden::Manifest manifest;
  std::vector<golden::GoldenCase> cases;
  pipeline::CaseRenderer renderer;

  explicit SelectedCases(const ManifestArgs& args)
      : manifest(golden::load_manifest(args.manifest.empty()
                                           ? tree_in_use().manifest()
                                           : std::filesystem::path(args.manifest))),
        cases(manifest.select(args.cases)),
        renderer(manifest) {
    for (const auto& c : cases) renderer.validate(c);
  }

  golden::FrameSource frames() {
    return [this](const golden::GoldenCase& c) { return renderer(c); };
  }
};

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
    SelectedCases selected(args->manifest);
    golden::CheckOptions options;
    options.output_dir = args->output;
    options.machine_versions = pipeline::machine_versions();
    const golden::CheckReport report =
        golden::check(selected.manifest, selected.cases, selected.frames(), options);
    if (!args->output.empty()) reports::write_golden_page(report, selected.manifest, args->output);
    if (!args->junit.empty()) write_file_atomically(args->junit, reports::golden_junit(report));
    if (!args->summary_md.empty()) {
      write_file_atomically(args->summary_md,
                            reports::golden_summary_markdown(
                                report, std::filesystem::path(args->summary_md).parent_path()));
    }
    for (const auto& o : report.outcomes) {
      if (o.status == golden::CaseStatus::kPass) {
        fmt::print("pass    {}  ({} mismatched, budget {})\n", escape_control(o.golden_case.id),
                   o.diff ? o.diff->mismatched : 0, o.diff ? o.diff->budget : 0);
      } else {
        fmt::print("{}\n", escape_control(golden::failure_text(o, report.version_differences)));
      }
    }
    fmt::print("{}\n", report.summary());
    if (!args->output.empty()) {
      fmt::print("report: {}\n",
                 escape_control((std::filesystem::path(args->output) / "golden.html").string()));
    }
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
    SelectedCases selected(args->manifest);
    golden::UpdateOptions options;
    options.missing_only = args->missing_only;
    options.machine_versions = pipeline::machine_versions();
    const golden::UpdateReport report =
        golden::update(selected.manifest, selected.cases, selected.frames(), options);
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
                                 escape_control(selected.manifest.versions_file().string())));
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
