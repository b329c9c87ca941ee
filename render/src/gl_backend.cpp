// OpenGL backend: each of the Scene's shapes as a quad a pixel larger than the shape
// (strokes as one per segment with round caps and joins, so no reliance on wide-line
// support), whose fragment shader computes the share of each pixel the shape covers;
// drawn into a framebuffer object, optionally supersampled, read back and box-filtered
// to the scene size. Text is drawn from glyph textures. Built into each GL provider
// plugin (gl_plugin.hpp); context creation is in gl_context_*.cpp only.
#define GL_GLEXT_PROTOTYPES 1
#include "dvp/render/gl_backend.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "dvp/base/error.hpp"
#include "font.hpp"
#include "gl_context.hpp"
#include "gl_plugin.hpp"

namespace dvp::render {
namespace {

// Every shape is drawn as quads that reach a pixel beyond it; a fragment shader gives
// each pixel the share of it the shape covers. Coverage is the overlap of the pixel's
// 1-px box with the shape: along both axes for a rectangle, along the radius for a disc
// or ring. Straight edges get exactly Cairo's value; curves and corners come close.
// Why (Fig. 4 at 1600x600 on llvmpipe, docs/benchmarks.md#figures-the-code-relies-on): 4x
// multisampling takes 4.3x Cairo's frame time, most of it clearing and resolving the
// samples; tessellated discs with a fringe of alpha along every edge triple the triangles
// and take 2.2x; these quads take 1.4x.
class ShapeBatch {
 public:
  // `supersample`: framebuffer pixels per scene pixel, the unit of coverage.
  explicit ShapeBatch(double supersample) : ss_(supersample) {}

  void clear() {
    attributes_.clear();
    rgba_.clear();
  }

  // A rectangle: centre, half sizes `hu` along the unit axis u and `hv` along u turned
  // +90 degrees.
  void rect(Vec2 c, Vec2 u, double hu, double hv, Rgba col) {
    quad(c, u, hu + pad(), hv + pad(), col, {hu * ss_, hv * ss_, -1.0, 0.0});
  }
  void disc(Vec2 c, double r, Rgba col) { ring(c, -r, r, col); }
  // A ring between radii r_in and r_out; a negative r_in makes it a disc (its radius
  // seen as the interval [-r, r], which keeps the coverage of a disc smaller than a
  // pixel close to its area).
  void ring(Vec2 c, double r_in, double r_out, Rgba col) {
    const double reach = r_out + pad();
    quad(c, {1.0, 0.0}, reach, reach, col, {0.0, 0.0, r_out * ss_, r_in * ss_});
  }
  // A solid stroked path: one rectangle per segment, a disc at every vertex (round joins
  // and caps, as the Cairo backend draws them).
  void stroke_path(const std::vector<Vec2>& pts, double width, Rgba col) {
    const double h = width / 2.0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 a = pts[i], b = pts[i + 1];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      if (len <= 0.0) continue;
      // Its ends are the discs' to cover: no coverage falls off along the segment.
      const Vec2 u{(b.x - a.x) / len, (b.y - a.y) / len};
      quad({(a.x + b.x) / 2.0, (a.y + b.y) / 2.0}, u, len / 2.0, h + pad(), col,
           {1e9, h * ss_, -1.0, 0.0});
    }
    for (const Vec2& p : pts) disc(p, h, col);
  }
  void stroke(const std::vector<Vec2>& pts, bool closed, const Stroke& s) {
    for (const auto& dash : dash_polyline(pts, closed, s.dash_px))
      stroke_path(dash, s.width_px, s.color);
  }

  // Attribute locations as bound in GlState::program.
  static constexpr GLuint kPosition = 0, kColour = 1, kLocal = 2, kExtent = 3;

  // With `program` in use, its uniform set (GlState).
  void draw(GLuint program) const {
    if (rgba_.empty()) return;
    glUseProgram(program);
    for (const GLuint a : {kPosition, kColour, kLocal, kExtent}) glEnableVertexAttribArray(a);
    constexpr GLsizei stride = kFloats * sizeof(float);
    glVertexAttribPointer(kPosition, 2, GL_FLOAT, GL_FALSE, stride, attributes_.data());
    glVertexAttribPointer(kLocal, 2, GL_FLOAT, GL_FALSE, stride, attributes_.data() + 2);
    glVertexAttribPointer(kExtent, 4, GL_FLOAT, GL_FALSE, stride, attributes_.data() + 4);
    glVertexAttribPointer(kColour, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, rgba_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(rgba_.size() / 4));
    for (const GLuint a : {kPosition, kColour, kLocal, kExtent}) glDisableVertexAttribArray(a);
    glUseProgram(0);
  }

 private:
  static constexpr int kFloats = 8;         // position 2, local 2, extent 4
  double pad() const { return 1.0 / ss_; }  // one framebuffer pixel, in scene pixels

  // A quad centred on c with half sizes `ha` along the unit axis u and `hb` across it;
  // each vertex carries its offset from c along u and across, in framebuffer pixels,
  // and the shape's extent for the fragment shader.
  void quad(Vec2 c, Vec2 u, double ha, double hb, Rgba col, std::array<double, 4> extent) {
    const Vec2 v{-u.y, u.x};
    const double corner[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
    for (const auto& k : corner) {
      const double a = k[0] * ha, b = k[1] * hb;
      attributes_.insert(
          attributes_.end(),
          {static_cast<float>(c.x + u.x * a + v.x * b), static_cast<float>(c.y + u.y * a + v.y * b),
           static_cast<float>(a * ss_), static_cast<float>(b * ss_), static_cast<float>(extent[0]),
           static_cast<float>(extent[1]), static_cast<float>(extent[2]),
           static_cast<float>(extent[3])});
      rgba_.insert(rgba_.end(), {col.r, col.g, col.b, col.a});
    }
  }

  double ss_;
  std::vector<float> attributes_;
  std::vector<std::uint8_t> rgba_;
};

// `smooth`: 1 gives each pixel its covered share; 0 covers a pixel whose centre is in
// the shape, fully (hard edges, GlOptions::smooth_edges).
constexpr const char* kVertexShader = R"(#version 120
attribute vec2 position;
attribute vec4 colour;
attribute vec2 local;
attribute vec4 extent;
varying vec4 v_colour;
varying vec2 v_local;
varying vec4 v_extent;
void main() {
  v_colour = colour;
  v_local = local;
  v_extent = extent;
  gl_Position = gl_ModelViewProjectionMatrix * vec4(position, 0.0, 1.0);
}
)";
constexpr const char* kFragmentShader = R"(#version 120
uniform float smooth;
varying vec4 v_colour;
varying vec2 v_local;
varying vec4 v_extent;
// The share of the pixel [t - 0.5, t + 0.5] inside [lo, hi].
float cover(float t, float lo, float hi) {
  if (smooth < 0.5) return t >= lo && t <= hi ? 1.0 : 0.0;
  return clamp(min(t + 0.5, hi) - max(t - 0.5, lo), 0.0, 1.0);
}
void main() {
  float c = v_extent.z < 0.0
      ? cover(v_local.x, -v_extent.x, v_extent.x) * cover(v_local.y, -v_extent.y, v_extent.y)
      : cover(length(v_local), v_extent.w, v_extent.z);
  if (c <= 0.0) discard;
  gl_FragColor = vec4(v_colour.rgb, v_colour.a * c);
}
)";

std::vector<Vec2> box_corners(const Box& b) {
  const double c = std::cos(b.angle_rad), s = std::sin(b.angle_rad);
  const double hl = b.length_px / 2.0, hw = b.width_px / 2.0;
  const double k[4][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  std::vector<Vec2> out;
  for (const auto& kk : k)
    out.push_back({b.centre.x + c * kk[0] - s * kk[1], b.centre.y + s * kk[0] + c * kk[1]});
  return out;
}

// The shape program, compiled once per context.
GLuint compile_program() {
  const auto compile = [](GLenum kind, const char* source) {
    const GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[1024] = {};
      glGetShaderInfoLog(shader, sizeof log, nullptr, log);
      glDeleteShader(shader);
      throw std::runtime_error(fmt::format("GL: shader does not compile: {}", log));
    }
    return shader;
  };
  const GLuint program = glCreateProgram();
  const GLuint vertex = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glBindAttribLocation(program, ShapeBatch::kPosition, "position");
  glBindAttribLocation(program, ShapeBatch::kColour, "colour");
  glBindAttribLocation(program, ShapeBatch::kLocal, "local");
  glBindAttribLocation(program, ShapeBatch::kExtent, "extent");
  glLinkProgram(program);
  // Flagged for deletion: they go with the program.
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) throw std::runtime_error("GL: shape program does not link");
  return program;
}

// The context, its program and the framebuffer, cached per thread; the framebuffer is
// reallocated when the size changes.
struct GlState {
  std::unique_ptr<GlContext> context;
  int fb_w = 0, fb_h = 0;
  GLuint fbo = 0, rb = 0, text_tex = 0, program = 0;
  GLint smooth = -1;  // the program's uniform

  void prepare(int w, int h) {
    if (!context) {
      context = GlContext::create();
      context->make_current(16, 16);
      glGenTextures(1, &text_tex);
      program = compile_program();
      smooth = glGetUniformLocation(program, "smooth");
    } else {
      context->make_current(16, 16);
    }
    GLint max_rb = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
    // A size the driver cannot do is the user's choice of size and backend, not a bug:
    // one InputError line, and the state stays usable for the next, smaller frame.
    const auto refuse = [&](const std::string& why) {
      release();
      throw InputError(
          "--backend gl",
          fmt::format(
              "cannot make a {}x{} framebuffer ({}); use a smaller --size or --backend cairo", w, h,
              why));
    };
    if (w > max_rb || h > max_rb) refuse(fmt::format("the driver's limit is {} a side", max_rb));
    if (w == fb_w && h == fb_h) return;
    release();
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }  // start from a clean error state
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
      refuse(err == GL_OUT_OF_MEMORY ? std::string("out of memory")
                                     : fmt::format("GL error 0x{:x}", static_cast<unsigned>(err)));
    }
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!complete) refuse("incomplete framebuffer, out of memory?");
    fb_w = w;
    fb_h = h;
  }
  void release() {
    if (fbo != 0) glDeleteFramebuffers(1, &fbo);
    if (rb != 0) glDeleteRenderbuffers(1, &rb);
    fbo = rb = 0;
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
  glColor4ub(t.color.r, t.color.g, t.color.b, t.color.a);
  const auto x0 = static_cast<float>(bm.x0), y0 = static_cast<float>(bm.y0);
  const auto x1 = static_cast<float>(bm.x0 + bm.width), y1 = static_cast<float>(bm.y0 + bm.height);
  const float xy[] = {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1};
  const float uv[] = {0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, uv);
  glVertexPointer(2, GL_FLOAT, 0, xy);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_TEXTURE_2D);
}

}  // namespace

namespace {

// Fresh state for one frame: the framebuffer drawn into cleared to the background,
// scene pixels with y down, straight-alpha blending.
void begin_frame(const Scene& scene, const GlState& st, int W, int H, bool smooth) {
  glBindFramebuffer(GL_FRAMEBUFFER, st.fbo);
  glViewport(0, 0, W, H);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glUseProgram(st.program);
  glUniform1f(st.smooth, smooth ? 1.0f : 0.0f);
  glUseProgram(0);
  glClearColor(scene.background.r / 255.0f, scene.background.g / 255.0f,
               scene.background.b / 255.0f, scene.background.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene.width_px, scene.height_px, 0.0, -1.0, 1.0);  // scene pixels, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

// Each primitive as quads in `batch`; text and clips flush it first (they change GL
// state the batch's quads must not see).
struct PrimitiveDrawer {
  ShapeBatch& batch;
  GlState& st;
  int ss;
  int H;

  void flush() {
    batch.draw(st.program);
    batch.clear();
  }
  void operator()(const Polyline& p) { batch.stroke(p.points, p.closed, p.stroke); }
  void operator()(const Circle& p) {
    if (p.fill) batch.disc(p.centre, p.radius_px, *p.fill);
    if (!p.stroke) return;
    if (p.stroke->dash_px.empty()) {
      batch.ring(p.centre, p.radius_px - p.stroke->width_px / 2.0,
                 p.radius_px + p.stroke->width_px / 2.0, p.stroke->color);
      return;
    }
    std::vector<Vec2> pts;
    const int n = 64;
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      pts.push_back(
          {p.centre.x + p.radius_px * std::cos(t), p.centre.y + p.radius_px * std::sin(t)});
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
    if (p.fill) {
      batch.rect(p.centre, {std::cos(p.angle_rad), std::sin(p.angle_rad)}, p.length_px / 2.0,
                 p.width_px / 2.0, *p.fill);
    }
    if (p.stroke) batch.stroke(box_corners(p), true, *p.stroke);
  }
  void operator()(const FilledRect& p) {
    const RectPx& r = p.rect;
    batch.rect({r.x + r.w / 2.0, r.y + r.h / 2.0}, {1.0, 0.0}, r.w / 2.0, r.h / 2.0, p.fill);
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
    glScissor(x0, H - y1, std::max(0, x1 - x0),
              std::max(0, y1 - y0));  // GL rows count from the bottom
  }
};

// Reads the frame back and box-filters ss x ss, flipping GL's
// bottom-up rows to the Image's top-down order.
image::Image read_back(const Scene& scene, const GlState& st, int ss, int W, int H) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, st.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (ss == 1) {
    // No filter to apply: read straight into the image and put the rows in top-down
    // order in place. The general loop below cost more than the drawing at 1600x600
    // (a division per channel per pixel); this is a memcpy-speed pass.
    image::Image out(scene.width_px, scene.height_px);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
      throw std::runtime_error(
          fmt::format("GL: error 0x{:x} while drawing", static_cast<unsigned>(err)));
    }
    const std::size_t row = static_cast<std::size_t>(W) * 4;
    for (int top = 0, bottom = H - 1; top < bottom; ++top, --bottom) {
      std::swap_ranges(
          out.rgba.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(top)),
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
    throw std::runtime_error(
        fmt::format("GL: error 0x{:x} while drawing", static_cast<unsigned>(err)));
  }
  image::Image out(scene.width_px, scene.height_px);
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

image::Image draw_in_gl_context(const Scene& scene, const GlOptions& options) {
  if (scene.width_px <= 0 || scene.height_px <= 0)
    throw std::invalid_argument("draw_gl: empty scene size");
  const int ss = std::max(1, options.supersample);
  const int W = scene.width_px * ss, H = scene.height_px * ss;
  GlState& st = state();
  st.prepare(W, H);
  begin_frame(scene, st, W, H, options.smooth_edges);
  ShapeBatch batch(ss);
  PrimitiveDrawer drawer{batch, st, ss, H};
  for (const auto& item : scene.items) std::visit(drawer, item);
  drawer.flush();
  glDisable(GL_SCISSOR_TEST);
  return read_back(scene, st, ss, W, H);
}

std::string describe_gl_context() {
  GlState& st = state();
  if (!st.context) st.prepare(16, 16);
  st.context->make_current(16, 16);
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s != nullptr ? s : "?");
  };
  return fmt::format("{}: {}, OpenGL {}", GlContext::provider(), text(GL_RENDERER),
                     text(GL_VERSION));
}

}  // namespace dvp::render

extern "C" const dvp::render::GlPlugin* dvp_gl_plugin() {
  static const dvp::render::GlPlugin plugin{
      dvp::render::kGlPluginAbi, dvp::render::draw_in_gl_context, dvp::render::describe_gl_context};
  return &plugin;
}
