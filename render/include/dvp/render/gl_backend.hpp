#pragma once
// OpenGL backend on an offscreen context (Mesa's llvmpipe through EGL surfaceless or
// OSMesa: no display, no GPU), in a plugin opened on the first GL frame.
// Antialiased by 4x multisampling (optionally on a supersampled framebuffer, resolved
// and box-filtered to the Scene's size). Text uses the same FreeType glyph bitmaps as the
// Cairo backend, drawn as textures.
#include <string>

#include "dvp/render/image.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::render {

struct GlOptions {
  // Framebuffer is `supersample` x the scene size per axis. 1 (plain 4x MSAA) already
  // agrees with Cairo on all but ~0.05 % of a 1600x600 frame's pixels at half the time
  // of 2 (measured on llvmpipe: 24 ms against 51 ms).
  int supersample = 1;
  int msaa_samples = 4;  // per framebuffer pixel (clamped to what the driver offers)
};

// Throws std::runtime_error if no offscreen GL context can be created, and InputError
// (one line, "--backend gl: ...") if the driver cannot make a framebuffer of the scene's
// size (beyond its limit, or out of memory).
// Also InputError if the provider's plugin is missing beside dvp.
Image draw_gl(const Scene& scene, const GlOptions& options = {});

// The provider draw_gl uses, "egl" or "osmesa": the build's default (EGL when libEGL was
// present) unless the environment variable DVP_GL_PROVIDER names one. Loads nothing.
std::string gl_provider();
// What draws the GL frames, e.g. "EGL surfaceless: llvmpipe (LLVM 15.0.6, 256 bits),
// OpenGL 4.5 (Compatibility Profile) Mesa 22.3.6". Loads the provider.
std::string gl_provider_description();

}  // namespace dvp::render
