#pragma once
// The one entry point of a GL provider plugin: libdvp_gl_egl.so (EGL, Mesa's surfaceless
// platform) or libdvp_gl_osmesa.so (OSMesa). Each holds the same drawing code
// (gl_backend.cpp) on its own context provider (gl_context_*.cpp); dvp opens one of
// them (gl_loader.cpp) the first time a frame is drawn with --backend gl, so no other
// command loads Mesa and libLLVM. Plugin and executable come from one build (same
// compiler, same headers), so C++ types cross the boundary; the ABI number catches a
// plugin left from another build.
#include <string>

#include "dvp/render/gl_backend.hpp"

namespace dvp::render {

// 2: Image pixels on PixelAllocator; a plugin from before allocates them otherwise, and
// dvp freeing such a frame crashed.
// 3: GlOptions without multisampling.
inline constexpr int kGlPluginAbi = 3;

struct GlPlugin {
  int abi = kGlPluginAbi;
  image::Image (*draw)(const Scene& scene, const GlOptions& options) = nullptr;
  // "EGL surfaceless: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Compatibility
  // Profile) Mesa 22.3.6" (creates the calling thread's context if needed).
  std::string (*describe)() = nullptr;
};

// Defined by the plugin's drawing code on top of its GlContext (gl_backend.cpp).
image::Image draw_in_gl_context(const Scene& scene, const GlOptions& options);
std::string describe_gl_context();

}  // namespace dvp::render

extern "C" const dvp::render::GlPlugin* dvp_gl_plugin();
