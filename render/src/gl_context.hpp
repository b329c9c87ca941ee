#pragma once
// An offscreen OpenGL (compatibility profile) context, current on the calling thread
// for the object's lifetime. Two implementations, each built into its own plugin
// (gl_plugin.hpp): gl_context_egl.cpp (EGL on Mesa's surfaceless platform, the default
// when libEGL is present at build time) and gl_context_osmesa.cpp (OSMesa, which Mesa
// 25.1 removed). The drawing code does not know which one it runs on.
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
  // "EGL surfaceless" or "OSMesa": which provider this plugin is.
  static const char* provider();
};

}  // namespace dvp::render
