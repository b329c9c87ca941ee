#pragma once
// An offscreen OpenGL (compatibility profile) context, current on the calling thread
// for the object's lifetime. The only code that knows which API creates it is
// gl_context_osmesa.cpp; an EGL surfaceless implementation can replace that file
// (Mesa 25.1 removed OSMesa) without touching the drawing code.
#include <memory>

namespace dvp::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current with a default framebuffer of at least width x height
  // (the drawing code renders into its own framebuffer objects).
  virtual void make_current(int width, int height) = 0;
  // Throws std::runtime_error when no context can be created.
  static std::unique_ptr<GlContext> create();
};

}  // namespace dvp::render
