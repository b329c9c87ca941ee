#pragma once
// The one project font (DejaVu Sans), loaded explicitly from its file through FreeType,
// never looked up through fontconfig. Glyph layout (advances, no kerning, no hinting)
// is computed here once and used by both backends, so text sits at the same place in
// Cairo and GL frames.
#include <ft2build.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>
#include FT_FREETYPE_H

#include "dvp/render/scene.hpp"

namespace dvp::render::font {

// DVP_FONT_FILE (compile-time), by default the Debian fonts-dejavu-core path.
std::filesystem::path font_file();

// A new FT_Face on the font file, owned by the caller's code for the whole process
// (the Cairo backend hands one to cairo). Throws std::runtime_error naming the file.
FT_Face open_face();

struct PlacedGlyph {
  std::uint32_t index = 0;  // glyph index in the face
  double x = 0.0;           // pen position in pixels, relative to the run's origin
};

struct Layout {
  std::vector<PlacedGlyph> glyphs;
  double advance_px = 0.0;
};

Layout layout(const std::string& utf8, double size_px);

// The baseline origin of `text` in pixels after applying its alignment.
Vec2 origin(const Text& text, double advance_px);

// The box `text` takes in pixels once aligned: its advance wide, from the font's ascender
// to its descender (what a label's background has to cover).
RectPx box(const Text& text);

// An 8-bit coverage bitmap of the text run, positioned in pixel space: its top-left
// pixel is (x0, y0). Glyph origins are rounded to whole pixels (as Cairo's image
// backend does).
struct Bitmap {
  int x0 = 0;
  int y0 = 0;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> coverage;
};

Bitmap rasterize(const Text& text);

}  // namespace dvp::render::font
