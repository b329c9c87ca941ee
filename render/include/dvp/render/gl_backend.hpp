#pragma once
// OpenGL backend on an offscreen context (Mesa's llvmpipe through EGL surfaceless or
// OSMesa: no display, no GPU), in a plugin opened on the first GL frame.
// Antialiased by coverage computed per pixel in a fragment shader (optionally also on a
// supersampled framebuffer, box-filtered to the Scene's size). Text uses the same
// FreeType glyph bitmaps as the Cairo backend, drawn as textures.
#include <string>

#include "dvp/image/image.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::render {

struct GlOptions {
  // Framebuffer is `supersample` x the scene size per axis, box-filtered down.
  int supersample = 1;
  // Each framebuffer pixel gets the share of it a shape covers, computed in the fragment
  // shader (gl_backend.cpp); false covers the pixels whose centres are inside, wholly.
  bool smooth_edges = true;
};

// Throws std::runtime_error if no offscreen GL context can be created, and InputError
// (one line, "--backend gl: ...") if the driver cannot make a framebuffer of the scene's
// size (beyond its limit, or out of memory).
// Also InputError if the provider's plugin is missing beside dvp.
image::Image draw_gl(const Scene& scene, const GlOptions& options = {});

// The provider draw_gl uses, "egl" or "osmesa": the build's default (EGL when libEGL was
// present) unless the environment variable DVP_GL_PROVIDER names one. Loads nothing.
std::string gl_provider();
// What draws the GL frames, e.g. "EGL surfaceless: llvmpipe (LLVM 15.0.6, 256 bits),
// OpenGL 4.5 (Compatibility Profile) Mesa 22.3.6". Loads the provider.
std::string gl_provider_description();

}  // namespace dvp::render
