// Cairo backend: draws a Scene's primitives in order onto an image, SVG or PDF surface.
// Built into the Cairo plugin only (cairo_plugin.hpp); dvp reaches it through
// cairo_loader.cpp.
#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>
#include <pixman.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "cairo_plugin.hpp"
#include "font.hpp"

namespace dvp::render {
namespace {

// The project font as a cairo font face, created once for the process (cairo keeps its
// own reference in its font cache; the FT_Face lives as long as the process).
cairo_font_face_t* font_face() {
  static cairo_font_face_t* face = [] {
    FT_Face ft = font::open_face();
    cairo_font_face_t* f =
        cairo_ft_font_face_create_for_ft_face(ft, FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP);
    if (cairo_font_face_status(f) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cairo: cannot create font face");
    return f;
  }();
  return face;
}

// Fixed text options: no hinting of outlines or metrics, grey antialiasing.
cairo_font_options_t* font_options() {
  static cairo_font_options_t* o = [] {
    cairo_font_options_t* opt = cairo_font_options_create();
    cairo_font_options_set_antialias(opt, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_hint_style(opt, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(opt, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_subpixel_order(opt, CAIRO_SUBPIXEL_ORDER_DEFAULT);
    return opt;
  }();
  return o;
}

void set_colour(cairo_t* cr, Rgba c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

void apply_stroke(cairo_t* cr, const Stroke& s) {
  set_colour(cr, s.color);
  cairo_set_line_width(cr, s.width_px);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_dash(cr, s.dash_px.empty() ? nullptr : s.dash_px.data(),
                 static_cast<int>(s.dash_px.size()), 0.0);
}

void fill_then_stroke(cairo_t* cr, const std::optional<Rgba>& fill,
                      const std::optional<Stroke>& stroke) {
  if (fill) {
    set_colour(cr, *fill);
    if (stroke) {
      cairo_fill_preserve(cr);
    } else {
      cairo_fill(cr);
    }
  }
  if (stroke) {
    apply_stroke(cr, *stroke);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void draw_text(cairo_t* cr, const Text& t) {
  const font::Layout lay = font::layout(t.utf8, t.size_px);
  if (lay.glyphs.empty()) return;
  const Vec2 o = font::origin(t, lay.advance_px);
  std::vector<cairo_glyph_t> glyphs;
  glyphs.reserve(lay.glyphs.size());
  for (const auto& g : lay.glyphs) glyphs.push_back({g.index, o.x + g.x, o.y});
  cairo_set_font_face(cr, font_face());
  cairo_set_font_options(cr, font_options());
  cairo_set_font_size(cr, t.size_px);
  set_colour(cr, t.color);
  cairo_show_glyphs(cr, glyphs.data(), static_cast<int>(glyphs.size()));
}

void draw(cairo_t* cr, const Scene& scene) {
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  set_colour(cr, scene.background);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  cairo_paint(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  for (const auto& item : scene.items) {
    std::visit(
        [&](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, Polyline>) {
            if (p.points.size() < 2) return;
            cairo_move_to(cr, p.points[0].x, p.points[0].y);
            for (std::size_t i = 1; i < p.points.size(); ++i)
              cairo_line_to(cr, p.points[i].x, p.points[i].y);
            if (p.closed) cairo_close_path(cr);
            apply_stroke(cr, p.stroke);
            cairo_stroke(cr);
          } else if constexpr (std::is_same_v<T, Circle>) {
            cairo_new_sub_path(cr);
            cairo_arc(cr, p.centre.x, p.centre.y, p.radius_px, 0.0, 2.0 * std::numbers::pi);
            cairo_close_path(cr);
            fill_then_stroke(cr, p.fill, p.stroke);
          } else if constexpr (std::is_same_v<T, Cross>) {
            const double h = p.half_px;
            cairo_move_to(cr, p.centre.x - h, p.centre.y - h);
            cairo_line_to(cr, p.centre.x + h, p.centre.y + h);
            cairo_move_to(cr, p.centre.x - h, p.centre.y + h);
            cairo_line_to(cr, p.centre.x + h, p.centre.y - h);
            apply_stroke(cr, p.stroke);
            cairo_stroke(cr);
          } else if constexpr (std::is_same_v<T, Box>) {
            const double c = std::cos(p.angle_rad), s = std::sin(p.angle_rad);
            const double hl = p.length_px / 2.0, hw = p.width_px / 2.0;
            const double k[4][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
            for (int i = 0; i < 4; ++i) {
              const double x = p.centre.x + c * k[i][0] - s * k[i][1];
              const double y = p.centre.y + s * k[i][0] + c * k[i][1];
              if (i == 0) {
                cairo_move_to(cr, x, y);
              } else {
                cairo_line_to(cr, x, y);
              }
            }
            cairo_close_path(cr);
            fill_then_stroke(cr, p.fill, p.stroke);
          } else if constexpr (std::is_same_v<T, FilledRect>) {
            cairo_rectangle(cr, p.rect.x, p.rect.y, p.rect.w, p.rect.h);
            set_colour(cr, p.fill);
            cairo_fill(cr);
          } else if constexpr (std::is_same_v<T, Text>) {
            draw_text(cr, p);
          } else if constexpr (std::is_same_v<T, Clip>) {
            cairo_reset_clip(cr);
            if (p.rect) {
              cairo_rectangle(cr, p.rect->x, p.rect->y, p.rect->w, p.rect->h);
              cairo_clip(cr);
            }
          }
        },
        item);
  }
}

void check(cairo_status_t st, const char* what) {
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cairo: {}: {}", what, cairo_status_to_string(st)));
}

// cairo names SVG groups after a process-wide surface counter ("surface227"), so the
// same scene drawn twice would differ; renumber them in order of appearance.
std::string renumber_svg_surfaces(const std::string& svg) {
  static constexpr std::string_view kWord = "surface";
  std::string out;
  out.reserve(svg.size());
  std::vector<std::string> seen;
  std::size_t i = 0;
  while (i < svg.size()) {
    const std::size_t j = svg.find(kWord, i);
    if (j == std::string::npos) {
      out.append(svg, i, std::string::npos);
      break;
    }
    std::size_t k = j + kWord.size();
    while (k < svg.size() && svg[k] >= '0' && svg[k] <= '9') ++k;
    out.append(svg, i, j + kWord.size() - i);
    if (k > j + kWord.size()) {
      const std::string number = svg.substr(j + kWord.size(), k - j - kWord.size());
      auto it = std::find(seen.begin(), seen.end(), number);
      if (it == seen.end()) it = seen.insert(seen.end(), number);
      out += std::to_string(it - seen.begin() + 1);
    }
    i = k;
  }
  return out;
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

SurfacePtr new_image_surface(int width, int height) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  check(cairo_surface_status(surface.get()), "image surface");
  return surface;
}

void draw_into(cairo_surface_t* surface, const Scene& scene) {
  ContextPtr cr(cairo_create(surface));
  draw(cr.get(), scene);
  check(cairo_status(cr.get()), "drawing");
  cairo_surface_flush(surface);
}

void check_size(const Scene& scene) {
  if (scene.width_px <= 0 || scene.height_px <= 0)
    throw std::invalid_argument("draw_with_cairo: empty scene size");
}

// A surface on `pixels`, sized to the frame. draw() paints every pixel first
// (OPERATOR_SOURCE), so nothing of the previous frame survives.
SurfacePtr surface_on(CairoPixels& pixels, int width, int height) {
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, width);
  if (stride <= 0) throw std::invalid_argument("draw_with_cairo: scene too wide");
  pixels.resize(static_cast<std::size_t>(stride) * static_cast<std::size_t>(height));
  SurfacePtr surface(cairo_image_surface_create_for_data(pixels.data(), CAIRO_FORMAT_ARGB32, width,
                                                         height, stride));
  check(cairo_surface_status(surface.get()), "image surface");
  return surface;
}

}  // namespace

image::Image draw_with_cairo(const Scene& scene, CairoPixels& pixels) {
  check_size(scene);
  const SurfacePtr surface = surface_on(pixels, scene.width_px, scene.height_px);
  draw_into(surface.get(), scene);
  image::Image out(scene.width_px, scene.height_px);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < scene.height_px; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    std::uint8_t* dst = out.pixel(0, y);
    for (int x = 0; x < scene.width_px; ++x, dst += 4) {
      const std::uint32_t p = row[x];  // premultiplied ARGB in native endianness
      const std::uint32_t a = p >> 24;
      auto un = [a](std::uint32_t c) {
        return static_cast<std::uint8_t>(a == 0 ? 0 : a == 255 ? c : (c * 255 + a / 2) / a);
      };
      dst[0] = un((p >> 16) & 0xFF);
      dst[1] = un((p >> 8) & 0xFF);
      dst[2] = un(p & 0xFF);
      dst[3] = static_cast<std::uint8_t>(a);
    }
  }
  return out;
}

std::string encode_with_cairo(const Scene& scene, FileFormat format) {
  std::string bytes;
  if (format == FileFormat::kPng) {
    check_size(scene);
    SurfacePtr surface = new_image_surface(scene.width_px, scene.height_px);
    draw_into(surface.get(), scene);
    check(cairo_surface_write_to_png_stream(surface.get(), append_to_string, &bytes),
          "PNG encoding");
    return bytes;
  }
  const double w = scene.width_px, h = scene.height_px;
  SurfacePtr surface;
  if (format == FileFormat::kSvg) {
    surface.reset(cairo_svg_surface_create_for_stream(append_to_string, &bytes, w, h));
    check(cairo_surface_status(surface.get()), "SVG surface");
    cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
  } else {
    surface.reset(cairo_pdf_surface_create_for_stream(append_to_string, &bytes, w, h));
    check(cairo_surface_status(surface.get()), "PDF surface");
    // Fixed dates so the same scene always gives the same bytes.
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE,
                                   "2000-01-01T00:00:00Z");
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE,
                                   "2000-01-01T00:00:00Z");
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "dvpsim");
  }
  {
    ContextPtr cr(cairo_create(surface.get()));
    draw(cr.get(), scene);
    check(cairo_status(cr.get()), "drawing");
  }
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "finishing");
  surface.reset();
  return format == FileFormat::kSvg ? renumber_svg_surfaces(bytes) : bytes;
}

CairoVersions cairo_library_versions() { return {cairo_version_string(), pixman_version_string()}; }

}  // namespace dvp::render

extern "C" const dvp::render::CairoPlugin* dvp_cairo_plugin() {
  static const dvp::render::CairoPlugin plugin{
      dvp::render::kCairoPluginAbi, dvp::render::draw_with_cairo, dvp::render::encode_with_cairo,
      dvp::render::cairo_library_versions};
  return &plugin;
}
