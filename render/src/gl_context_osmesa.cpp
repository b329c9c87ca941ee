// GlContext on OSMesa (Mesa's offscreen, software llvmpipe driver: no display, no GPU).
#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "gl_context.hpp"

namespace dvp::render {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create an OpenGL context");
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current(int width, int height) override {
    // The drawing happens in FBOs; the window buffer only has to exist.
    const std::size_t need = static_cast<std::size_t>(width) * height * 4;
    if (buffer_.size() < need) buffer_.assign(need, 0);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> GlContext::create() { return std::make_unique<OsMesaContext>(); }
const char* GlContext::provider() { return "OSMesa"; }

}  // namespace dvp::render
