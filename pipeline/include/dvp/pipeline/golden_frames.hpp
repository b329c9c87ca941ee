#pragma once
// The pictures a golden check compares: each manifest case's scenario is simulated once
// (default weights, as `dvp run`) and the case's step drawn at the manifest's size by
// its backend. The pipeline's glue between golden/ (images and verdicts only) and sim/ +
// render/.
#include <filesystem>
#include <map>
#include <string>

#include "dvp/golden/manifest.hpp"
#include "dvp/golden/versions.hpp"
#include "dvp/record/record.hpp"
#include "dvp/render/frame.hpp"

namespace dvp::pipeline {

class CaseRenderer {
 public:
  explicit CaseRenderer(const golden::Manifest& manifest);

  // The case's frame. Throws InputError for a bad scenario or a step past the run's end.
  image::Image operator()(const golden::GoldenCase& golden_case);

  // Throws InputError naming the manifest and the case when the case cannot be drawn (a
  // bad scenario, a step past the run's end, a figure its scenario does not make), so
  // bad input is refused before any case is checked or any baseline written.
  void validate(const golden::GoldenCase& golden_case);

  // The (cached) run of the case's scenario.
  const record::RunRecord& run_for(const golden::GoldenCase& golden_case);
  // Draws `run` as the case would be drawn (tests move a vehicle and redraw).
  image::Image draw(const record::RunRecord& run, const golden::GoldenCase& golden_case) const;

  render::FrameOptions frame_options() const;

 private:
  void check_case(const record::RunRecord& run, const golden::GoldenCase& golden_case) const;

  std::filesystem::path manifest_file_;
  int width_px_;
  int height_px_;
  std::map<std::filesystem::path, record::RunRecord> runs_;
};

// This machine's cairo, pixman, freetype and Mesa versions and the font file's name and
// SHA-256, for golden/baselines/VERSIONS.
golden::Versions machine_versions();

}  // namespace dvp::pipeline
