// OpenGL backend: tessellates the Scene's primitives into triangles on the CPU (strokes
// as quads with round caps and joins, so no reliance on wide-line support), draws them
// with the fixed-function pipeline into a multisampled, supersampled framebuffer
// object, resolves, reads back and box-filters to the scene size. Built into each GL
// provider plugin (gl_plugin.hpp); context creation is in gl_context_*.cpp only.
#define GL_GLEXT_PROTOTYPES 1
#include "dvp/render/gl_backend.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "dvp/base/error.hpp"
#include "font.hpp"
#include "gl_context.hpp"
#include "gl_plugin.hpp"

namespace dvp::render {
namespace {

// Triangles with per-vertex colour, in scene pixels, drawn in submission order.
class TriangleBatch {
 public:
  void clear() {
    xy_.clear();
    rgba_.clear();
  }
  bool empty() const { return xy_.empty(); }

  void triangle(Vec2 a, Vec2 b, Vec2 c, Rgba col) {
    for (const Vec2& p : {a, b, c}) {
      xy_.push_back(static_cast<float>(p.x));
      xy_.push_back(static_cast<float>(p.y));
      rgba_.insert(rgba_.end(), {col.r, col.g, col.b, col.a});
    }
  }
  void quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgba col) {
    triangle(a, b, c, col);
    triangle(a, c, d, col);
  }
  void disc(Vec2 c, double r, Rgba col) {
    const int n = segments(r);
    Vec2 prev{c.x + r, c.y};
    for (int i = 1; i <= n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      const Vec2 next{c.x + r * std::cos(t), c.y + r * std::sin(t)};
      triangle(c, prev, next, col);
      prev = next;
    }
  }
  void ring(Vec2 c, double r_in, double r_out, Rgba col) {
    r_in = std::max(r_in, 0.0);
    const int n = segments(r_out);
    for (int i = 0; i < n; ++i) {
      const double t0 = 2.0 * std::numbers::pi * i / n, t1 = 2.0 * std::numbers::pi * (i + 1) / n;
      const Vec2 a{c.x + r_in * std::cos(t0), c.y + r_in * std::sin(t0)};
      const Vec2 b{c.x + r_out * std::cos(t0), c.y + r_out * std::sin(t0)};
      const Vec2 d{c.x + r_in * std::cos(t1), c.y + r_in * std::sin(t1)};
      const Vec2 e{c.x + r_out * std::cos(t1), c.y + r_out * std::sin(t1)};
      quad(a, b, e, d, col);
    }
  }
  // A solid stroked path: one quad per segment, a disc at every vertex (round joins
  // and caps, as the Cairo backend draws them).
  void stroke_path(const std::vector<Vec2>& pts, double width, Rgba col) {
    const double h = width / 2.0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 a = pts[i], b = pts[i + 1];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      if (len <= 0.0) continue;
      const double nx = -(b.y - a.y) / len * h, ny = (b.x - a.x) / len * h;
      quad({a.x + nx, a.y + ny}, {b.x + nx, b.y + ny}, {b.x - nx, b.y - ny}, {a.x - nx, a.y - ny},
           col);
    }
    for (const Vec2& p : pts) disc(p, h, col);
  }
  void stroke(const std::vector<Vec2>& pts, bool closed, const Stroke& s) {
    for (const auto& dash : dash_polyline(pts, closed, s.dash_px))
      stroke_path(dash, s.width_px, s.color);
  }

  void draw() const {
    if (xy_.empty()) return;
    glVertexPointer(2, GL_FLOAT, 0, xy_.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xy_.size() / 2));
  }

  double supersample = 1.0;

 private:
  int segments(double r) const {
    const double r_fb = r * supersample;
    return std::clamp(static_cast<int>(std::ceil(2.0 * std::numbers::pi * r_fb / 1.5)), 8, 256);
  }
  std::vector<float> xy_;
  std::vector<std::uint8_t> rgba_;
};

std::vector<Vec2> box_corners(const Box& b) {
  const double c = std::cos(b.angle_rad), s = std::sin(b.angle_rad);
  const double hl = b.length_px / 2.0, hw = b.width_px / 2.0;
  const double k[4][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  std::vector<Vec2> out;
  for (const auto& kk : k)
    out.push_back({b.centre.x + c * kk[0] - s * kk[1], b.centre.y + s * kk[0] + c * kk[1]});
  return out;
}

// Framebuffers cached per thread, reallocated when the size changes.
struct GlState {
  std::unique_ptr<GlContext> context;
  int fb_w = 0, fb_h = 0, samples = -1;
  GLuint msaa_fbo = 0, msaa_rb = 0, resolve_fbo = 0, resolve_rb = 0, text_tex = 0;

  void prepare(int w, int h, int want_samples) {
    if (!context) {
      context = GlContext::create();
      context->make_current(16, 16);
      glGenTextures(1, &text_tex);
    } else {
      context->make_current(16, 16);
    }
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const int s = std::clamp(want_samples, 0, static_cast<int>(max_samples));
    GLint max_rb = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
    // A size the driver cannot do is the user's choice of size and backend, not a bug:
    // one InputError line, and the state stays usable for the next, smaller frame.
    const auto refuse = [&](const std::string& why) {
      release();
      throw InputError("--backend gl",
                       fmt::format("cannot make a {}x{} framebuffer ({}); use a smaller --size or --backend cairo",
                                   w, h, why));
    };
    if (w > max_rb || h > max_rb) refuse(fmt::format("the driver's limit is {} a side", max_rb));
    if (w == fb_w && h == fb_h && s == samples) return;
    release();
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }  // start from a clean error state
    glGenFramebuffers(1, &msaa_fbo);
    glGenRenderbuffers(1, &msaa_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_rb);
    glGenFramebuffers(1, &resolve_fbo);
    glGenRenderbuffers(1, &resolve_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb);
    if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
      refuse(err == GL_OUT_OF_MEMORY ? std::string("out of memory")
                                     : fmt::format("GL error 0x{:x}", static_cast<unsigned>(err)));
    }
    for (const GLuint fbo : {msaa_fbo, resolve_fbo}) {
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        refuse(fmt::format("{} samples: incomplete framebuffer, out of memory?", s));
      }
    }
    fb_w = w;
    fb_h = h;
    samples = s;
  }
  void release() {
    if (msaa_fbo != 0) glDeleteFramebuffers(1, &msaa_fbo);
    if (resolve_fbo != 0) glDeleteFramebuffers(1, &resolve_fbo);
    if (msaa_rb != 0) glDeleteRenderbuffers(1, &msaa_rb);
    if (resolve_rb != 0) glDeleteRenderbuffers(1, &resolve_rb);
    msaa_fbo = msaa_rb = resolve_fbo = resolve_rb = 0;
    fb_w = fb_h = 0;
  }
};

GlState& state() {
  thread_local GlState s;
  return s;
}

void draw_text(const Text& t, GLuint tex) {
  const font::Bitmap bm = font::rasterize(t);
  if (bm.width == 0 || bm.height == 0) return;
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, bm.width, bm.height, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
               bm.coverage.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glDisableClientState(GL_COLOR_ARRAY);
  glColor4ub(t.color.r, t.color.g, t.color.b, t.color.a);
  const auto x0 = static_cast<float>(bm.x0), y0 = static_cast<float>(bm.y0);
  const auto x1 = static_cast<float>(bm.x0 + bm.width), y1 = static_cast<float>(bm.y0 + bm.height);
  const float xy[] = {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1};
  const float uv[] = {0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1};
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, uv);
  glVertexPointer(2, GL_FLOAT, 0, xy);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDisable(GL_TEXTURE_2D);
}

}  // namespace

namespace {

// Fresh state for one frame: the multisampled framebuffer cleared to the background,
// scene pixels with y down, straight-alpha blending.
void begin_frame(const Scene& scene, const GlState& st, int W, int H) {
  glBindFramebuffer(GL_FRAMEBUFFER, st.msaa_fbo);
  glViewport(0, 0, W, H);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  if (st.samples > 0) glEnable(GL_MULTISAMPLE);
  glClearColor(scene.background.r / 255.0f, scene.background.g / 255.0f, scene.background.b / 255.0f,
               scene.background.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene.width_px, scene.height_px, 0.0, -1.0, 1.0);  // scene pixels, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
}

// Each primitive as triangles in `batch`; text and clips flush it first (they change GL
// state the batch's triangles must not see).
struct PrimitiveDrawer {
  TriangleBatch& batch;
  GlState& st;
  int ss;
  int H;

  void flush() {
    batch.draw();
    batch.clear();
  }
  void operator()(const Polyline& p) { batch.stroke(p.points, p.closed, p.stroke); }
  void operator()(const Circle& p) {
    if (p.fill) batch.disc(p.centre, p.radius_px, *p.fill);
    if (!p.stroke) return;
    if (p.stroke->dash_px.empty()) {
      batch.ring(p.centre, p.radius_px - p.stroke->width_px / 2.0, p.radius_px + p.stroke->width_px / 2.0,
                 p.stroke->color);
      return;
    }
    std::vector<Vec2> pts;
    const int n = 64;
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      pts.push_back({p.centre.x + p.radius_px * std::cos(t), p.centre.y + p.radius_px * std::sin(t)});
    }
    batch.stroke(pts, true, *p.stroke);
  }
  void operator()(const Cross& p) {
    const double h = p.half_px;
    const Vec2 c = p.centre;
    batch.stroke({{c.x - h, c.y - h}, {c.x + h, c.y + h}}, false, p.stroke);
    batch.stroke({{c.x - h, c.y + h}, {c.x + h, c.y - h}}, false, p.stroke);
  }
  void operator()(const Box& p) {
    const auto k = box_corners(p);
    if (p.fill) batch.quad(k[0], k[1], k[2], k[3], *p.fill);
    if (p.stroke) batch.stroke(k, true, *p.stroke);
  }
  void operator()(const FilledRect& p) {
    const RectPx& r = p.rect;
    batch.quad({r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}, p.fill);
  }
  void operator()(const Text& p) {
    flush();
    draw_text(p, st.text_tex);
  }
  void operator()(const Clip& p) {
    flush();
    if (!p.rect) {
      glDisable(GL_SCISSOR_TEST);
      return;
    }
    const auto x0 = static_cast<GLint>(std::lround(p.rect->x * ss));
    const auto x1 = static_cast<GLint>(std::lround((p.rect->x + p.rect->w) * ss));
    const auto y0 = static_cast<GLint>(std::lround(p.rect->y * ss));
    const auto y1 = static_cast<GLint>(std::lround((p.rect->y + p.rect->h) * ss));
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, H - y1, std::max(0, x1 - x0), std::max(0, y1 - y0));  // GL rows count from the bottom
  }
};

// Resolves the multisampled frame, reads it back, and box-filters ss x ss, flipping GL's
// bottom-up rows to the Image's top-down order.
Image read_back(const Scene& scene, const GlState& st, int ss, int W, int H) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, st.msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, st.resolve_fbo);
  glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, st.resolve_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (ss == 1) {
    // No filter to apply: read straight into the image and put the rows in top-down
    // order in place. The general loop below cost more than the drawing at 1600x600
    // (a division per channel per pixel); this is a memcpy-speed pass.
    Image out(scene.width_px, scene.height_px);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
      throw std::runtime_error(fmt::format("GL: error 0x{:x} while drawing", static_cast<unsigned>(err)));
    }
    const std::size_t row = static_cast<std::size_t>(W) * 4;
    for (int top = 0, bottom = H - 1; top < bottom; ++top, --bottom) {
      std::swap_ranges(out.rgba.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(top)),
                       out.rgba.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(top + 1)),
                       out.rgba.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(bottom)));
    }
    return out;
  }
  // Reused per thread: a fresh 15 MB buffer per frame costs more in page faults than
  // reading it back.
  thread_local std::vector<std::uint8_t> fb;
  fb.resize(static_cast<std::size_t>(W) * H * 4);
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
    throw std::runtime_error(fmt::format("GL: error 0x{:x} while drawing", static_cast<unsigned>(err)));
  }
  Image out(scene.width_px, scene.height_px);
  const int n = ss * ss;
  for (int y = 0; y < scene.height_px; ++y) {
    for (int x = 0; x < scene.width_px; ++x) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < ss; ++dy) {
        const std::size_t row = static_cast<std::size_t>(H - 1 - (y * ss + dy)) * W;
        for (int dx = 0; dx < ss; ++dx) {
          const std::uint8_t* p = fb.data() + (row + static_cast<std::size_t>(x * ss + dx)) * 4;
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      }
      std::uint8_t* d = out.pixel(x, y);
      for (int c = 0; c < 4; ++c) d[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

}  // namespace

Image draw_in_gl_context(const Scene& scene, const GlOptions& options) {
  if (scene.width_px <= 0 || scene.height_px <= 0) throw std::invalid_argument("draw_gl: empty scene size");
  const int ss = std::max(1, options.supersample);
  const int W = scene.width_px * ss, H = scene.height_px * ss;
  GlState& st = state();
  st.prepare(W, H, options.msaa_samples);
  begin_frame(scene, st, W, H);
  TriangleBatch batch;
  batch.supersample = ss;
  PrimitiveDrawer drawer{batch, st, ss, H};
  for (const auto& item : scene.items) std::visit(drawer, item);
  drawer.flush();
  glDisable(GL_SCISSOR_TEST);
  return read_back(scene, st, ss, W, H);
}

std::string describe_gl_context() {
  GlState& st = state();
  if (!st.context) st.prepare(16, 16, 0);
  st.context->make_current(16, 16);
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s != nullptr ? s : "?");
  };
  return fmt::format("{}: {}, OpenGL {}", GlContext::provider(), text(GL_RENDERER), text(GL_VERSION));
}

}  // namespace dvp::render

extern "C" const dvp::render::GlPlugin* dvp_gl_plugin() {
  static const dvp::render::GlPlugin plugin{dvp::render::kGlPluginAbi, dvp::render::draw_in_gl_context,
                                            dvp::render::describe_gl_context};
  return &plugin;
}
