// diff_images, run_golden_check, run_golden_update: images or manifest cases ->
// golden verdicts -> the pages and baselines.
#include "dvp/pipeline/golden_run.hpp"

#include <fmt/format.h>

#include <exception>
#include <optional>
#include <thread>
#include <utility>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/image/png.hpp"
#include "dvp/pipeline/golden_frames.hpp"
#include "dvp/reports/ci_summary.hpp"
#include "dvp/reports/html.hpp"

namespace dvp::pipeline {
namespace {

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

// What check and update both work on: the manifest, the cases chosen, and a renderer
// that draws them.
struct SelectedCases {
  golden::Manifest manifest;
  std::vector<golden::GoldenCase> cases;
  CaseRenderer renderer;

  explicit SelectedCases(const CaseSelection& selection)
      : manifest(golden::load_manifest(selection.manifest)),
        cases(manifest.select(selection.cases)),
        renderer(manifest) {
    for (const auto& c : cases) renderer.validate(c);
  }

  golden::FrameSource frames() {
    return [this](const golden::GoldenCase& c) { return renderer(c); };
  }

  // Both record this machine's versions (golden/baselines/VERSIONS).
  golden::CheckReport check(golden::CheckOptions options) {
    options.machine_versions = machine_versions();
    return golden::check(manifest, cases, frames(), options);
  }
  golden::UpdateReport update(golden::UpdateOptions options) {
    options.machine_versions = machine_versions();
    return golden::update(manifest, cases, frames(), options);
  }
};

}  // namespace

golden::Diff diff_images(const ImageDiffOptions& options) {
  golden::CompareOptions compare = options.compare;
  compare.want_diff_image = !options.output.empty();
  if (!options.output.empty() && std::filesystem::path(options.output).extension() != ".png") {
    throw InputError(options.output, "-o must name a .png file (the diff image is a PNG)");
  }
  // Byte-identical files hold identical pixels: the first is decoded (so every check
  // on it runs) and stands for both, which halves the work of the common case.
  const std::string a_bytes = image::read_png_bytes(options.a);
  const std::string b_bytes = image::read_png_bytes(options.b);
  const auto [a, b_decoded] = decode_pair(a_bytes, options.a, b_bytes, options.b);
  const image::Image& b = b_decoded ? *b_decoded : a;
  golden::Diff diff;
  try {
    diff = golden::compare(b, a, compare);
  } catch (const golden::SizeMismatch& e) {
    throw InputError(fmt::format("{} vs {}", options.a, options.b),
                     fmt::format("image sizes differ: {}x{} against {}x{}", e.baseline_width,
                                 e.baseline_height, e.actual_width, e.actual_height));
  }
  if (diff.diff_image) image::write_png(*diff.diff_image, options.output);
  return diff;
}

GoldenCheckResult run_golden_check(const GoldenCheckOptions& options) {
  SelectedCases selected(options.selection);
  golden::CheckOptions check;
  check.output_dir = options.output_dir;
  GoldenCheckResult result{selected.check(check), {}};
  if (!options.output_dir.empty()) {
    reports::write_golden_page(result.report, selected.manifest, options.output_dir);
    result.page = options.output_dir / "golden.html";
  }
  if (!options.junit.empty())
    write_file_atomically(options.junit, reports::golden_junit(result.report));
  if (!options.summary_md.empty()) {
    write_file_atomically(options.summary_md, reports::golden_summary_markdown(
                                                  result.report, options.summary_md.parent_path()));
  }
  return result;
}

GoldenUpdateResult run_golden_update(const GoldenUpdateOptions& options) {
  SelectedCases selected(options.selection);
  golden::UpdateOptions update;
  update.missing_only = options.missing_only;
  return {selected.update(update), selected.manifest.versions_file()};
}

}  // namespace dvp::pipeline
