#pragma once
// The pictures a golden check compares: each manifest case's scenario is simulated once
// (default weights, as `dvp run`) and the case's step drawn at the manifest's size by
// its backend. This is the glue between golden/ (which never renders) and sim/ +
// render/; it is its own target, dvp_golden_frames, so dvp_golden depends on Image only.
#include <filesystem>
#include <map>
#include <string>

#include "dvp/golden/manifest.hpp"
#include "dvp/golden/versions.hpp"
#include "dvp/render/frame.hpp"
#include "dvp/sim/record.hpp"

namespace dvp::golden {

class CaseRenderer {
 public:
  explicit CaseRenderer(const Manifest& manifest);

  // The case's frame. Throws InputError for a bad scenario or a step past the run's end.
  render::Image operator()(const GoldenCase& golden_case);

  // The (cached) run of the case's scenario.
  const sim::RunRecord& run_for(const GoldenCase& golden_case);
  // Draws `run` as the case would be drawn (tests move a vehicle and redraw).
  render::Image draw(const sim::RunRecord& run, const GoldenCase& golden_case) const;

  render::FrameOptions frame_options() const;

 private:
  std::filesystem::path manifest_file_;
  int width_px_;
  int height_px_;
  std::map<std::filesystem::path, sim::RunRecord> runs_;
};

// "cairo" -> kCairo, "gl" -> kGl; InputError otherwise.
render::Backend backend_named(const std::string& name);

// This machine's cairo, pixman, freetype and Mesa versions and the font file's name and
// SHA-256, for golden/baselines/VERSIONS.
Versions machine_versions();

// The source tree's golden/manifest.toml (compiled in), used when none is given.
std::filesystem::path default_manifest_path();

}  // namespace dvp::golden
