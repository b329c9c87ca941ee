#pragma once
// OpenGL backend on an offscreen context (OSMesa / llvmpipe today: no display, no GPU).
// Antialiased by 4x multisampling (optionally on a supersampled framebuffer, resolved
// and box-filtered to the Scene's size). Text uses the same FreeType glyph bitmaps as the
// Cairo backend, drawn as textures.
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
Image draw_gl(const Scene& scene, const GlOptions& options = {});

}  // namespace dvp::render
