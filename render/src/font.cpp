#include "font.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include FT_TRUETYPE_TABLES_H

#include "dvp/base/printable.hpp"

#ifndef DVP_FONT_FILE
#define DVP_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif

namespace dvp::render::font {
namespace {

// Fixed rasterisation options: no hinting (outline-exact, size-independent advances),
// no embedded bitmaps, grey antialiasing.
constexpr FT_Int32 kLoadFlags = FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP;

struct Library {
  FT_Library library = nullptr;
  FT_Face face = nullptr;  // used by layout/rasterize under `mutex`
  std::mutex mutex;
  Library() {
    if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType: cannot initialise");
    face = open_in(library);
  }
  static FT_Face open_in(FT_Library lib) {
    FT_Face f = nullptr;
    const std::string path = font_file().string();
    if (FT_New_Face(lib, path.c_str(), 0, &f) != 0) {
      throw std::runtime_error(fmt::format(
          "{}: cannot load the project font (install fonts-dejavu-core: scripts/install-deps.sh)",
          path));
    }
    return f;
  }
};

// Process-wide and intentionally never destroyed: cairo may hold faces until exit.
Library& library() {
  static Library* lib = new Library();
  return *lib;
}

std::vector<std::uint32_t> decode_utf8(const std::string& s) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::uint32_t cp = 0xFFFD;
    std::size_t n = 1;
    if (c < 0x80) {
      cp = c;
    } else if ((c >> 5) == 0x6 && i + 1 < s.size()) {
      cp = ((c & 0x1Fu) << 6) | (static_cast<unsigned char>(s[i + 1]) & 0x3Fu);
      n = 2;
    } else if ((c >> 4) == 0xE && i + 2 < s.size()) {
      cp = ((c & 0x0Fu) << 12) | ((static_cast<unsigned char>(s[i + 1]) & 0x3Fu) << 6) |
           (static_cast<unsigned char>(s[i + 2]) & 0x3Fu);
      n = 3;
    } else if ((c >> 3) == 0x1E && i + 3 < s.size()) {
      cp = ((c & 0x07u) << 18) | ((static_cast<unsigned char>(s[i + 1]) & 0x3Fu) << 12) |
           ((static_cast<unsigned char>(s[i + 2]) & 0x3Fu) << 6) |
           (static_cast<unsigned char>(s[i + 3]) & 0x3Fu);
      n = 4;
    }
    out.push_back(cp);
    i += n;
  }
  return out;
}

double units_to_px(FT_Face face, long units, double size_px) {
  return static_cast<double>(units) * size_px / face->units_per_EM;
}

}  // namespace

std::filesystem::path font_file() { return DVP_FONT_FILE; }

FT_Face open_face() {
  auto& lib = library();
  std::lock_guard lock(lib.mutex);
  return Library::open_in(lib.library);
}

Layout layout(const std::string& utf8, double size_px) {
  auto& lib = library();
  std::lock_guard lock(lib.mutex);
  FT_Face face = lib.face;
  Layout out;
  double pen = 0.0;
  // A control character in a label (an id from a scenario) has no glyph: draw it as its
  // visible escape ("\n", "\x1b"), as every other output shows it.
  for (const std::uint32_t cp : decode_utf8(escape_control(utf8))) {
    const FT_UInt index = FT_Get_Char_Index(face, cp);
    double advance = 0.0;
    if (FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_BITMAP) == 0) {
      advance = units_to_px(face, face->glyph->metrics.horiAdvance, size_px);
    }
    out.glyphs.push_back({index, pen});
    pen += advance;
  }
  out.advance_px = pen;
  return out;
}

Vec2 origin(const Text& text, double advance_px) {
  auto& lib = library();
  double ascender = 0.0;
  double descender = 0.0;
  double cap_height = 0.0;
  {
    std::lock_guard lock(lib.mutex);
    FT_Face face = lib.face;
    ascender = units_to_px(face, face->ascender, text.size_px);
    descender = units_to_px(face, face->descender, text.size_px);  // negative
    const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
    cap_height = os2 != nullptr && os2->sCapHeight > 0
                     ? units_to_px(face, os2->sCapHeight, text.size_px)
                     : 0.73 * text.size_px;
  }
  Vec2 o = text.anchor;
  switch (text.h_align) {
    case HAlign::kLeft:
      break;
    case HAlign::kCentre:
      o.x -= advance_px / 2.0;
      break;
    case HAlign::kRight:
      o.x -= advance_px;
      break;
  }
  switch (text.v_align) {
    case VAlign::kBaseline:
      break;
    case VAlign::kMiddle:
      o.y += cap_height / 2.0;
      break;
    case VAlign::kTop:
      o.y += ascender;
      break;
    case VAlign::kBottom:
      o.y += descender;
      break;
  }
  return o;
}

RectPx box(const Text& text) {
  const double advance = layout(text.utf8, text.size_px).advance_px;
  const Vec2 o = origin(text, advance);
  double ascender = 0.0;
  double descender = 0.0;
  {
    auto& lib = library();
    std::lock_guard lock(lib.mutex);
    ascender = units_to_px(lib.face, lib.face->ascender, text.size_px);
    descender = units_to_px(lib.face, lib.face->descender, text.size_px);  // negative
  }
  return {o.x, o.y - ascender, advance, ascender - descender};
}

Bitmap rasterize(const Text& text) {
  const Layout lay = layout(text.utf8, text.size_px);
  const Vec2 o = origin(text, lay.advance_px);
  auto& lib = library();
  std::lock_guard lock(lib.mutex);
  FT_Face face = lib.face;
  // Size in 26.6 points at 72 dpi, i.e. pixels.
  FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(std::lround(text.size_px * 64.0)), 72, 72);

  struct Piece {
    int left, top, w, h;
    std::vector<std::uint8_t> pixels;
  };
  std::vector<Piece> pieces;
  for (const auto& g : lay.glyphs) {
    if (FT_Load_Glyph(face, g.index, kLoadFlags) != 0) continue;
    if (FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) != 0) continue;
    const FT_Bitmap& bm = face->glyph->bitmap;
    if (bm.width == 0 || bm.rows == 0) continue;
    const int gx = static_cast<int>(std::lround(o.x + g.x));
    const int gy = static_cast<int>(std::lround(o.y));
    Piece p{gx + face->glyph->bitmap_left,
            gy - face->glyph->bitmap_top,
            static_cast<int>(bm.width),
            static_cast<int>(bm.rows),
            {}};
    p.pixels.resize(static_cast<std::size_t>(p.w) * p.h);
    for (int r = 0; r < p.h; ++r) {
      const unsigned char* row = bm.buffer + static_cast<std::ptrdiff_t>(r) * bm.pitch;
      std::copy(row, row + p.w, p.pixels.begin() + static_cast<std::ptrdiff_t>(r) * p.w);
    }
    pieces.push_back(std::move(p));
  }
  Bitmap out;
  if (pieces.empty()) return out;
  int x0 = pieces[0].left, y0 = pieces[0].top, x1 = x0, y1 = y0;
  for (const auto& p : pieces) {
    x0 = std::min(x0, p.left);
    y0 = std::min(y0, p.top);
    x1 = std::max(x1, p.left + p.w);
    y1 = std::max(y1, p.top + p.h);
  }
  out.x0 = x0;
  out.y0 = y0;
  out.width = x1 - x0;
  out.height = y1 - y0;
  out.coverage.assign(static_cast<std::size_t>(out.width) * out.height, 0);
  for (const auto& p : pieces) {
    for (int r = 0; r < p.h; ++r) {
      for (int c = 0; c < p.w; ++c) {
        auto& dst =
            out.coverage[static_cast<std::size_t>(p.top - y0 + r) * out.width + (p.left - x0 + c)];
        const int sum = dst + p.pixels[static_cast<std::size_t>(r) * p.w + c];
        dst = static_cast<std::uint8_t>(std::min(sum, 255));
      }
    }
  }
  return out;
}

}  // namespace dvp::render::font
