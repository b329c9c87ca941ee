// Golden case -> picture (see frames.hpp), and the machine's library versions.
#include "dvp/pipeline/golden_frames.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <fmt/format.h>

#include <algorithm>

#include "dvp/base/error.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/gl_backend.hpp"
#include "dvp/render/paper_figures.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline {
namespace {

// The manifest only names backends it knows (golden::kBackendNames).
render::Backend backend_of(const golden::GoldenCase& c) {
  const auto backend = render::backend_named(c.backend);
  if (!backend)
    throw InputError("backend",
                     fmt::format("unknown backend '{}' (expected cairo or gl)", c.backend));
  return *backend;
}

}  // namespace

CaseRenderer::CaseRenderer(const golden::Manifest& manifest)
    : manifest_file_(manifest.file), width_px_(manifest.width_px), height_px_(manifest.height_px) {}

const record::RunRecord& CaseRenderer::run_for(const golden::GoldenCase& c) {
  auto it = runs_.find(c.scenario_file);
  if (it == runs_.end()) {
    const record::Scenario scenario = record::load_scenario(c.scenario_file);
    it = runs_.emplace(c.scenario_file, sim::simulate(scenario)).first;
  }
  return it->second;
}

render::FrameOptions CaseRenderer::frame_options() const {
  render::FrameOptions options;
  options.width_px = width_px_;
  options.height_px = height_px_;
  return options;
}

void CaseRenderer::check_case(const record::RunRecord& run, const golden::GoldenCase& c) const {
  if (c.figure > 0) {
    const render::PaperFigure* figure = render::paper_figure_for(c.scenario);
    if (figure == nullptr || figure->number != c.figure) {
      throw InputError(manifest_file_.string(),
                       fmt::format("case {}: the paper's figure {} is not drawn from {}", c.id,
                                   c.figure, c.scenario));
    }
  } else if (c.step < 0 || static_cast<std::size_t>(c.step) >= run.steps.size()) {
    throw InputError(manifest_file_.string(),
                     fmt::format("case {}: step {} is past the end of the run ({} steps)", c.id,
                                 c.step, run.steps.size()));
  }
}

void CaseRenderer::validate(const golden::GoldenCase& c) {
  try {
    check_case(run_for(c), c);
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (message.starts_with(manifest_file_.string() + ": case ")) throw;
    throw InputError(manifest_file_.string(), fmt::format("case {}: {}", c.id, message));
  }
}

image::Image CaseRenderer::draw(const record::RunRecord& run, const golden::GoldenCase& c) const {
  check_case(run, c);
  if (c.figure > 0) {
    render::FigureSpec spec = render::paper_figure_spec(c.figure, run);
    spec.width_px = width_px_;
    const render::Scene scene = render::compose_figure(spec);
    return backend_of(c) == render::Backend::kGl ? render::draw_gl(scene)
                                                 : render::draw_cairo(scene);
  }
  return render::render_frame(run, c.step, frame_options(), backend_of(c));
}

image::Image CaseRenderer::operator()(const golden::GoldenCase& c) { return draw(run_for(c), c); }

golden::Versions machine_versions() {
  golden::Versions v;
  const render::CairoVersions cairo = render::cairo_versions();
  v["cairo"] = cairo.cairo;
  v["pixman"] = cairo.pixman;
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) == 0) {
    FT_Int major = 0, minor = 0, patch = 0;
    FT_Library_Version(library, &major, &minor, &patch);
    v["freetype"] = fmt::format("{}.{}.{}", major, minor, patch);
    FT_Done_FreeType(library);
  } else {
    v["freetype"] = "unknown";
  }
  v["mesa"] = DVP_MESA_VERSION;
  v["gl_provider"] = render::gl_provider();  // egl or osmesa: both llvmpipe, recorded all the same
  const std::filesystem::path font = DVP_FONT_FILE;
  v["font"] = font.filename().string();
  try {
    v["font_sha256"] = golden::sha256_file(font);
  } catch (const InputError&) {
    v["font_sha256"] = "missing: " + font.string();
  }
  return v;
}

}  // namespace dvp::pipeline
