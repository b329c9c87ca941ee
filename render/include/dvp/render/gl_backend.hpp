#pragma once
// OpenGL backend on an offscreen context (OSMesa / llvmpipe today: no display, no GPU).
// Antialiased by 4x multisampling on a 2x supersampled framebuffer, resolved and
// box-filtered to the Scene's size. Text uses the same FreeType glyph bitmaps as the
// Cairo backend, drawn as textures.
#include "dvp/render/image.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::render {

struct GlOptions {
  int supersample = 2;  // framebuffer is supersample x the scene size per axis
  int msaa_samples = 4; // per framebuffer pixel (clamped to what the driver offers)
};

// Throws std::runtime_error if no offscreen GL context can be created.
Image draw_gl(const Scene& scene, const GlOptions& options = {});

}  // namespace dvp::render
