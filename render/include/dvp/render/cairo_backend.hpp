#pragma once
// Cairo backend: a Scene to an RGBA Image, or to a PNG, SVG or PDF file (vector output
// for paper figures). Text is DejaVu Sans through FreeType with hinting off and grey
// antialiasing, so a fresh machine draws the same pixels. Files are written atomically.
// Cairo itself lives in a plugin beside dvp (src/cairo_plugin.hpp), loaded by the first
// call that draws; InputError naming libdvp_cairo.so if it is missing.
#include <filesystem>
#include <string>

#include "dvp/image/image.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::render {

enum class FileFormat { kPng, kSvg, kPdf };

image::Image draw_cairo(const Scene& scene);

// The encoded bytes of `scene` as PNG, SVG or PDF (deterministic: fixed PDF dates).
std::string encode_cairo(const Scene& scene, FileFormat format);

// Chooses the format from the extension (.png, .svg, .pdf); throws InputError for any
// other extension, before anything is written.
FileFormat format_for_path(const std::filesystem::path& file);
void write_cairo(const Scene& scene, const std::filesystem::path& file);

// The versions of the libraries that draw Cairo's pixels, for the golden VERSIONS file
// and the report's versions table ("1.16.0", "0.42.2").
struct CairoVersions {
  std::string cairo;
  std::string pixman;
};
CairoVersions cairo_versions();

}  // namespace dvp::render
