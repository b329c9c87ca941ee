// GlContext on EGL with Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): no
// display and no window system; the context is made current without a surface
// (EGL_KHR_surfaceless_context) and draws only into the framebuffer objects of
// gl_backend.cpp. GL calls go through glvnd's libOpenGL to whichever driver EGL picked;
// gl_loader.cpp asks Mesa for its software rasteriser (llvmpipe), as OSMesa uses, so a
// GPU in the machine does not change the golden pixels.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "gl_context.hpp"

namespace dvp::render {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(
      fmt::format("EGL: {} (error 0x{:x})", what, static_cast<unsigned>(eglGetError())));
}

// One display per process, initialised on first use; eglTerminate is left to exit
// (contexts of other threads may still live on it).
EGLDisplay surfaceless_display() {
  static const EGLDisplay display = [] {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client == nullptr ||
        std::string(client).find("EGL_MESA_platform_surfaceless") == std::string::npos) {
      fail("this libEGL has no Mesa surfaceless platform (install libegl-mesa0)");
    }
    const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr) fail("no eglGetPlatformDisplayEXT");
    EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) fail("cannot open the surfaceless display");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) fail("cannot initialise the surfaceless display");
    return d;
  }();
  return display;
}

class EglContext final : public GlContext {
 public:
  EglContext() : display_(surfaceless_display()) {
    if (!eglBindAPI(EGL_OPENGL_API)) fail("no desktop OpenGL API");
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_ALPHA_SIZE,
                                     8,
                                     EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1)
      fail("no RGBA8 config");
    // The fixed-function pipeline of gl_backend.cpp needs the compatibility profile.
    const EGLint context_attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) fail("cannot create an OpenGL context");
  }
  ~EglContext() override {
    if (eglGetCurrentContext() == context_)
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current(int, int) override {
    // Surfaceless: no default framebuffer at all, so the size does not matter.
    if (eglGetCurrentContext() == context_) return;
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      fail("cannot make the context current");
  }

 private:
  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> GlContext::create() { return std::make_unique<EglContext>(); }
const char* GlContext::provider() { return "EGL surfaceless"; }

}  // namespace dvp::render
