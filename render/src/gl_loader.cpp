// draw_gl for dvp: opens the GL provider plugin (gl_plugin.hpp) on first use. Which one
// is the build's choice (EGL when libEGL was found, else OSMesa), unless DVP_GL_PROVIDER
// names the other (the tests draw with both).
#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "dvp/base/error.hpp"
#include "dvp/base/plugin.hpp"
#include "dvp/render/gl_backend.hpp"
#include "gl_plugin.hpp"

namespace dvp::render {
namespace {

std::string plugin_file(const std::string& provider) { return "libdvp_gl_" + provider + ".so"; }

const GlPlugin& plugin() {
  // A failed load throws out of the initialiser, so the next call tries again.
  static const GlPlugin& loaded = []() -> const GlPlugin& {
    const std::string provider = gl_provider();
    const std::string file = plugin_file(provider);
    // Mesa's EGL would take a GPU's driver if the machine has one; the golden GL
    // baselines are llvmpipe's pixels, as OSMesa draws them. Set once, before Mesa
    // is loaded and reads it; a value the user set is kept.
    if (provider == "egl") ::setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    return load_plugin<GlPlugin>(file, "--backend gl", "dvp_gl_plugin", kGlPluginAbi);
  }();
  return loaded;
}

}  // namespace

std::string gl_provider() {
  const char* chosen = std::getenv("DVP_GL_PROVIDER");
  if (chosen == nullptr || *chosen == '\0') return DVP_GL_DEFAULT_PROVIDER;
  const std::string name = chosen;
  if (name != "egl" && name != "osmesa") {
    throw InputError("DVP_GL_PROVIDER",
                     fmt::format("unknown GL provider '{}' (expected egl or osmesa)", name));
  }
  return name;
}

std::string gl_provider_description() { return plugin().describe(); }

image::Image draw_gl(const Scene& scene, const GlOptions& options) {
  return plugin().draw(scene, options);
}

}  // namespace dvp::render
